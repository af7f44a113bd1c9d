#include "dataset_descriptors.h"

#include "progress_bar.h"

#include <pcl/ibs/analysis/dataset_features.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <stdexcept>

namespace pcl_ibs_cli {

DescriptorOptions parseDescriptorOptions(const Options& opt) {
  DescriptorOptions o;
  auto& p = o.pipeline;
  p.sampling.samples_per_object =
      opt.getCount("samples", p.sampling.samples_per_object, 10000000UL);
  if (p.sampling.samples_per_object < 4)
    throw UsageError("--samples must be at least 4");
  p.sampling.seed = static_cast<unsigned>(opt.getCount("seed", 1, 0xffffffffUL));
  p.relation.seed = p.sampling.seed;
  p.relation.ibs_samples = opt.getCount("ibs-samples", p.relation.ibs_samples, 50000000UL);
  if (p.relation.ibs_samples < 2)
    throw UsageError("--ibs-samples must be at least 2");
  o.threads = static_cast<unsigned>(opt.getCount("threads", 0, 1024));
  return o;
}

std::map<std::string, std::string> descriptorMetadata(const DescriptorOptions& o) {
  const auto& p = o.pipeline;
  char sphere[32];
  std::snprintf(sphere, sizeof sphere, "%.9g", p.bounding_sphere_scale);
  return {{"samples_per_object", std::to_string(p.sampling.samples_per_object)},
          {"ibs_samples", std::to_string(p.relation.ibs_samples)},
          {"refinement_rounds", std::to_string(p.max_refinement_rounds)},
          {"sphere_scale", sphere},
          {"seed", std::to_string(p.sampling.seed)},
          {"descriptor_parameters", pcl::ibs::parametersKey(p)}};
}

DescriptorOptions descriptorOptionsFromMetadata(const std::map<std::string, std::string>& m) {
  DescriptorOptions o;
  auto number = [&](const char* key, double fallback) {
    const auto it = m.find(key);
    if (it == m.end())
      return fallback;
    char* end = nullptr;
    const double v = std::strtod(it->second.c_str(), &end);
    if (it->second.empty() || *end != '\0' || !std::isfinite(v) || v < 0)
      throw std::runtime_error(std::string("the model's metadata '") + key +
                               "' is not a number ('" + it->second + "')");
    return v;
  };
  auto& p = o.pipeline;
  p.sampling.samples_per_object =
      static_cast<std::size_t>(number("samples_per_object", p.sampling.samples_per_object));
  p.relation.ibs_samples = static_cast<std::size_t>(number("ibs_samples", p.relation.ibs_samples));
  p.max_refinement_rounds =
      static_cast<unsigned>(number("refinement_rounds", p.max_refinement_rounds));
  p.bounding_sphere_scale = static_cast<float>(number("sphere_scale", p.bounding_sphere_scale));
  p.sampling.seed = static_cast<unsigned>(number("seed", p.sampling.seed));
  p.relation.seed = p.sampling.seed;
  return o;
}

LabelledDescriptors describeDatasetWithProgress(const std::string& dir, const DescriptorOptions& o,
                                                bool quiet) {
  ProgressBar bar("features", quiet);
  const pcl::ibs::DatasetFeatures features = pcl::ibs::describeDataset(
      dir, o.pipeline, o.threads,
      [&](std::size_t done, std::size_t total) { bar.update(done, total); });
  for (const auto& f : features.failed)
    std::fprintf(stderr, "[pcl_ibs] warning: left out %s\n", f.c_str());
  if (!features.cache_warning.empty() && !quiet)
    std::fprintf(stderr, "[pcl_ibs] warning: %s\n", features.cache_warning.c_str());
  LabelledDescriptors out;
  out.class_names = features.index.classes;
  out.seed = features.index.seed;
  out.milliseconds = features.milliseconds;
  out.computed = features.computed;
  out.from_cache = features.from_cache;
  for (std::size_t i = 0; i < features.index.pairs.size(); ++i) {
    if (features.descriptors[i].shape.empty())
      continue;
    out.descriptors.push_back(features.descriptors[i]);
    out.labels.push_back(features.index.pairs[i].class_id);
    out.complex.push_back(features.index.pairs[i].complex);
  }
  if (out.descriptors.empty())
    throw std::runtime_error("no pair of '" + dir + "' could be described");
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
