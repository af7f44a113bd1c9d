#include "classify_commands.h"

#include <pcl/ibs/analysis/relation_report.h>
#include <pcl/ibs/generators/pair_dataset.h>

#include <cstdio>
#include <filesystem>
#include <sstream>
#include <stdexcept>

namespace pcl_ibs_cli {
namespace {

using pcl::ibs::FeatureSet;

/** The benchmark's rows: --sets A,B,... or the library's (defaultBenchmarkSets). */
std::vector<FeatureSet> benchmarkSets(const Options& opt, bool layout) {
  std::vector<FeatureSet> sets;
  if (opt.has("sets")) {
    std::stringstream list(opt.get("sets"));
    std::string name;
    while (std::getline(list, name, ',')) {
      FeatureSet set;
      if (!pcl::ibs::parseFeatureSet(name, set))
        throw UsageError("--sets: '" + name + "' is not a feature set");
      sets.push_back(set);
    }
    if (sets.empty())
      throw UsageError("--sets needs at least one feature set");
  } else {
    sets = pcl::ibs::defaultBenchmarkSets(layout);
  }
  for (const FeatureSet set : sets)
    if (!layout && needsLayout(set))
      throw UsageError(std::string("--sets: ") + pcl::ibs::toString(set) +
                       " needs the layout part (--layout-samples N)");
  return sets;
}

} // namespace

int report(const Options& opt, const pcl::ibs::GridSearchParameters& grid) {
  namespace fs = std::filesystem;
  if (opt.positional().size() < 2)
    throw UsageError("expected 'pcl_ibs classify report DATASET... --output DIR' (see --help)");
  const std::vector<std::string> datasets(opt.positional().begin() + 1, opt.positional().end());
  const std::string dir = opt.get("output");
  if (dir.empty())
    throw UsageError("--output DIR is required");
  if (fs::exists(dir) && !fs::is_directory(dir))
    throw UsageError("--output '" + dir + "' is not a folder");
  const DescriptorOptions descriptor_options = parseDescriptorOptions(opt);
  const bool quiet = opt.has("quiet");
  const bool has_heldout = opt.has("test");
  // Before anything is computed or written: a held-out set must come from another seed.
  const long long train_seed = pcl::ibs::readPairIndex(datasets.front()).seed;
  if (has_heldout) {
    const long long test_seed = pcl::ibs::readPairIndex(opt.get("test")).seed;
    if (test_seed >= 0 && test_seed == train_seed)
      throw UsageError("--test '" + opt.get("test") +
                       "' was generated with the training data set's seed (" +
                       std::to_string(train_seed) + "); generate it with another");
  }
  const fs::path out(dir);
  // Data sets that record groups (the honest generator's) get the benchmark of issue 8, over
  // every data set and --splits split seeds.
  const bool benchmark = pcl::ibs::recordsGroups(datasets.front());
  for (const auto& d : datasets)
    if (pcl::ibs::recordsGroups(d) != benchmark)
      throw UsageError("'" + d + "' and '" + datasets.front() +
                       "' are not both benchmark data sets (honest generator)");
  if (!benchmark && (datasets.size() > 1 || opt.has("splits")))
    throw UsageError("several data sets and --splits need benchmark data sets (generated with "
                     "'--generator honest')");
  if (opt.has("commit") && !benchmark)
    throw UsageError("--commit applies to the benchmark's manifest only");
  if (opt.has("sets") && !benchmark)
    throw UsageError("--sets applies to benchmark data sets only (thesis table 4.2 has its own)");
  if (benchmark && has_heldout)
    throw UsageError("--test does not apply to a benchmark data set (its splits are inside it)");
  pcl::ibs::RelationReportParameters params;
  params.datasets = datasets;
  params.heldout = opt.get("test");
  params.grid = grid;
  params.descriptor_key = pcl::ibs::parametersKey(descriptor_options.pipeline);
  if (benchmark) {
    params.splits = static_cast<unsigned>(opt.getCount("splits", 1, 1000));
    if (params.splits == 0)
      throw UsageError("--splits must be at least 1");
    params.commit = opt.get("commit");
    params.sets = benchmarkSets(opt, descriptor_options.pipeline.relation.layout_samples > 0);
  }
  // An existing folder is checked now; a new one is made only when the report is written, so
  // a run that fails leaves nothing behind. Its parent must exist.
  if (fs::is_directory(out))
    for (const auto& f : pcl::ibs::relationReportFiles(benchmark))
      checkWritableOutput((out / f).string(), opt.has("overwrite"));
  else
    checkWritableOutput(out.string(), false);

  std::vector<pcl::ibs::DescribedDataset> data;
  for (const auto& d : datasets)
    data.push_back(describeDatasetWithProgress(d, descriptor_options, quiet));
  pcl::ibs::DescribedDataset heldout;
  if (has_heldout)
    heldout = describeDatasetWithProgress(opt.get("test"), descriptor_options, quiet);
  const pcl::ibs::RelationReport report = pcl::ibs::relationReport(
      data, has_heldout ? &heldout : nullptr, params,
      [&](const std::string& what, pcl::ibs::RelationClassifier& classifier,
          const std::vector<pcl::ibs::RelationDescriptor>& descriptors,
          const std::vector<int>& labels, pcl::ibs::GridSearchResult& search) {
        if (!quiet)
          std::fprintf(stderr, "[pcl_ibs] %s: %zu training pairs\n", what.c_str(), labels.size());
        return trainWithProgress(classifier, descriptors, labels, quiet, search);
      });
  pcl::ibs::writeRelationReport(report, dir);
  std::printf("%s", report.markdown.c_str());
  return 0;
}

} // namespace pcl_ibs_cli
