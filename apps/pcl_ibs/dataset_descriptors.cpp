#include "classify_commands.h"

#include "progress_bar.h"

#include <pcl/ibs/analysis/dataset_features.h>
#include <pcl/ibs/features/ibs_layout.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <memory>
#include <stdexcept>

namespace pcl_ibs_cli {

bool needsLayout(pcl::ibs::FeatureSet set) {
  for (const auto& part : pcl::ibs::featureParts(pcl::ibs::RelationDescriptor(), set))
    if (std::strcmp(part.name, "layout") == 0)
      return true;
  return false;
}

DescriptorOptions parseDescriptorOptions(const Options& opt, bool layout) {
  DescriptorOptions o;
  auto& p = o.pipeline;
  p.sampling.samples_per_object =
      opt.getCount("samples", p.sampling.samples_per_object, 10000000UL);
  if (p.sampling.samples_per_object < 4)
    throw UsageError("--samples must be at least 4");
  p.sampling.seed = static_cast<unsigned>(opt.getCount("seed", p.sampling.seed, 0xffffffffUL));
  p.relation.seed = p.sampling.seed;
  p.relation.ibs_samples = opt.getCount("ibs-samples", p.relation.ibs_samples, 50000000UL);
  if (p.relation.ibs_samples < 2)
    throw UsageError("--ibs-samples must be at least 2");
  // A feature set with the layout part gets the benchmark's sample count unless told otherwise.
  p.relation.layout_samples = opt.getCount(
      "layout-samples", layout ? pcl::ibs::kDefaultLayoutSamples : p.relation.layout_samples,
      50000000UL);
  if (layout && p.relation.layout_samples == 0)
    throw UsageError("--layout-samples 0: the feature set needs the layout part");
  p.relation.betti_hole_rim_ratio =
      static_cast<float>(opt.getNumber("betti-hole-ratio", p.relation.betti_hole_rim_ratio));
  if (!(std::isfinite(p.relation.betti_hole_rim_ratio) && p.relation.betti_hole_rim_ratio >= 0.f))
    throw UsageError("--betti-hole-ratio must be a finite number >= 0");
  o.threads = static_cast<unsigned>(opt.getCount("threads", 0, 1024));
  return o;
}

pcl::ibs::DescribedDataset describeDatasetWithProgress(const std::string& dir,
                                                       const DescriptorOptions& o, bool quiet) {
  ProgressBar bar("features", quiet);
  const pcl::ibs::DatasetFeatures features = pcl::ibs::describeDataset(
      dir, o.pipeline, o.threads,
      [&](std::size_t done, std::size_t total) { bar.update(done, total); });
  for (const auto& f : features.failed)
    std::fprintf(stderr, "[pcl_ibs] warning: left out %s\n", f.c_str());
  if (!features.cache_warning.empty() && !quiet)
    std::fprintf(stderr, "[pcl_ibs] warning: %s\n", features.cache_warning.c_str());
  pcl::ibs::DescribedDataset out;
  try {
    static_cast<pcl::ibs::LabelledDescriptors&>(out) = pcl::ibs::labelledDescriptors(features);
  } catch (const std::runtime_error&) {
    throw std::runtime_error("no pair of '" + dir + "' could be described");
  }
  out.milliseconds = features.milliseconds;
  out.computed = features.computed;
  out.from_cache = features.from_cache;
  bar.finish(std::to_string(out.descriptors.size()) + " pairs (" +
             std::to_string(features.from_cache) + " from the cache, " +
             std::to_string(features.computed) + " computed, " +
             std::to_string(features.failed.size()) + " failed)");
  return out;
}

bool trainWithProgress(pcl::ibs::RelationClassifier& classifier,
                       const std::vector<pcl::ibs::RelationDescriptor>& descriptors,
                       const std::vector<int>& labels, bool quiet,
                       pcl::ibs::GridSearchResult& search) {
  std::unique_ptr<ProgressBar> bar;
  unsigned current_round = ~0u;
  classifier.setProgressCallback([&](unsigned round, std::size_t done, std::size_t total) {
    if (round != current_round) {
      if (bar)
        bar->finish(current_round == 0 ? "coarse grid"
                                       : "refinement round " + std::to_string(current_round));
      bar = std::make_unique<ProgressBar>(round == 0 ? "grid" : "grid +" + std::to_string(round),
                                          quiet);
      current_round = round;
    }
    bar->update(done, total);
  });
  const bool ok = classifier.train(descriptors, labels, &search);
  classifier.setProgressCallback({});
  if (bar)
    bar->finish(std::string(pcl::ibs::toString(classifier.getFeatureSet())) + ": " +
                std::to_string(search.evaluated.size()) + " grid points");
  return ok;
}

} // namespace pcl_ibs_cli
