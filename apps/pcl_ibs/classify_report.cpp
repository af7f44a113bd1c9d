#include "classify_report.h"

#include "classify_benchmark.h"
#include "dataset_descriptors.h"
#include "json_output.h"

#include <pcl/ibs/analysis/confusion_matrix.h>
#include <pcl/ibs/analysis/dataset_features.h>
#include <pcl/ibs/analysis/experiment_report.h>
#include <pcl/ibs/analysis/relation_benchmark.h>
#include <pcl/ibs/analysis/relation_experiment.h>

#include <cstdio>
#include <filesystem>
#include <sstream>
#include <stdexcept>

namespace pcl_ibs_cli {
namespace {

using pcl::ibs::FeatureSet;

/** The benchmark's rows: --sets A,B,... or the library's, with the layout rows when the
 * descriptors have the layout part. */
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
    sets = pcl::ibs::BenchmarkParameters().sets;
    if (layout)
      sets.insert(sets.end(),
                  {FeatureSet::PDIL, FeatureSet::PDDBL, FeatureSet::PDDBBOX, FeatureSet::PDDBLBOX});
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
  const bool benchmark = recordsGroups(datasets.front());
  for (const auto& d : datasets)
    if (recordsGroups(d) != benchmark)
      throw UsageError("'" + d + "' and '" + datasets.front() +
                       "' are not both benchmark data sets (honest generator)");
  if (!benchmark && (datasets.size() > 1 || opt.has("splits")))
    throw UsageError("several data sets and --splits need benchmark data sets (generated with "
                     "'--generator honest')");
  if (opt.has("commit") && !benchmark)
    throw UsageError("--commit applies to the benchmark's manifest only");
  if (opt.has("sets") && !benchmark)
    throw UsageError("--sets applies to benchmark data sets only (thesis table 4.2 has its own)");
  if (benchmark) {
    if (has_heldout)
      throw UsageError("--test does not apply to a benchmark data set (its splits are inside it)");
    for (const char* f : {"benchmark.md", "benchmark.json"})
      if (fs::is_directory(out))
        checkWritableOutput((out / f).string(), opt.has("overwrite"));
    if (!fs::is_directory(out))
      checkWritableOutput(out.string(), false);
    BenchmarkReportOptions options;
    options.manifest.datasets = datasets;
    options.dir = dir;
    options.manifest.grid = grid;
    options.manifest.splits = static_cast<unsigned>(opt.getCount("splits", 1, 1000));
    if (options.manifest.splits == 0)
      throw UsageError("--splits must be at least 1");
    options.manifest.commit = opt.get("commit");
    options.manifest.descriptor_key = pcl::ibs::parametersKey(descriptor_options.pipeline);
    options.sets = benchmarkSets(opt, descriptor_options.pipeline.relation.layout_samples > 0);
    options.quiet = quiet;
    std::vector<LabelledDescriptors> data;
    for (const auto& d : datasets)
      data.push_back(describeDatasetWithProgress(d, descriptor_options, quiet));
    return benchmarkReport(data, options);
  }
  const std::vector<std::string> files = {"report.md", "report.json", "confusion_PDDB.png",
                                          "confusion_DIS.png"};
  // An existing folder is checked now; a new one is made only when the report is written, so
  // a run that fails leaves nothing behind. Its parent must exist.
  if (fs::is_directory(out))
    for (const auto& f : files)
      checkWritableOutput((out / f).string(), opt.has("overwrite"));
  else
    checkWritableOutput(out.string(), false);

  const LabelledDescriptors data =
      describeDatasetWithProgress(datasets.front(), descriptor_options, quiet);
  LabelledDescriptors heldout;
  if (has_heldout)
    heldout = describeDatasetWithProgress(opt.get("test"), descriptor_options, quiet);

  pcl::ibs::RelationExperimentParameters experiment;
  experiment.grid = grid;
  const auto rows = pcl::ibs::runRelationExperiment(
      data, has_heldout ? &heldout : nullptr, experiment,
      [&](pcl::ibs::ExperimentRows row, pcl::ibs::RelationClassifier& classifier,
          const std::vector<pcl::ibs::RelationDescriptor>& descriptors,
          const std::vector<int>& labels, pcl::ibs::GridSearchResult& search) {
        if (!quiet)
          std::fprintf(stderr, "[pcl_ibs] %s %s: %zu training pairs\n", pcl::ibs::toString(row),
                       pcl::ibs::toString(classifier.getFeatureSet()), labels.size());
        return trainWithProgress(classifier, descriptors, labels, quiet, search);
      });

  pcl::ibs::ExperimentReportInputs inputs;
  inputs.dataset = datasets.front();
  inputs.heldout = has_heldout ? opt.get("test") : "";
  inputs.descriptor_key = pcl::ibs::parametersKey(descriptor_options.pipeline);
  inputs.grid = grid;
  inputs.computed = data.computed;
  inputs.from_cache = data.from_cache;
  inputs.milliseconds = data.milliseconds;
  const pcl::ibs::ExperimentReport report =
      pcl::ibs::experimentReport(rows, data, has_heldout ? &heldout : nullptr, inputs);
  std::error_code ec;
  fs::create_directories(out, ec);
  for (const auto& p : report.pictures) {
    const std::string path = (out / p.file).string();
    if (!pcl::ibs::writeConfusionMatrixPNG(p.matrix, p.names, p.title, path))
      throw std::runtime_error("cannot write '" + path + "'");
  }
  try {
    writeTextFile(report.markdown, (out / "report.md").string());
    writeJsonFile(report.json, (out / "report.json").string());
  } catch (const std::runtime_error&) {
    throw std::runtime_error("cannot write the report into '" + dir + "'");
  }
  std::printf("%s", report.markdown.c_str());
  return 0;
}

} // namespace pcl_ibs_cli
