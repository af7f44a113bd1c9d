#include "classify_benchmark.h"

#include "json_output.h"

#include <pcl/ibs/analysis/benchmark_report.h>
#include <pcl/ibs/analysis/relation_benchmark.h>
#include <pcl/ibs/generators/pair_dataset.h>

#include <cstdio>
#include <filesystem>
#include <stdexcept>

namespace pcl_ibs_cli {

bool recordsGroups(const std::string& dataset) {
  for (const auto& e : pcl::ibs::readPairIndex(dataset).pairs)
    if (!e.group.empty())
      return true;
  return false;
}

int benchmarkReport(const std::vector<LabelledDescriptors>& data,
                    const BenchmarkReportOptions& options) {
  namespace fs = std::filesystem;
  pcl::ibs::BenchmarkParameters params;
  params.grid = options.manifest.grid;
  if (!options.sets.empty())
    params.sets = options.sets;
  std::vector<const pcl::ibs::LabelledDescriptors*> sets;
  for (const auto& d : data)
    sets.push_back(&d);
  const std::vector<pcl::ibs::BenchmarkRun> runs = pcl::ibs::runBenchmarkRuns(
      sets, params, options.manifest.splits,
      [&](const char* what, pcl::ibs::RelationClassifier& classifier,
          const std::vector<pcl::ibs::RelationDescriptor>& descriptors,
          const std::vector<int>& labels, pcl::ibs::GridSearchResult& search) {
        if (!options.quiet)
          std::fprintf(stderr, "[pcl_ibs] %s, %s: %zu training pairs\n",
                       pcl::ibs::toString(classifier.getFeatureSet()), what, labels.size());
        return trainWithProgress(classifier, descriptors, labels, options.quiet, search);
      });
  const pcl::ibs::BenchmarkReport report = pcl::ibs::benchmarkReport(runs, sets, options.manifest);
  std::error_code ec;
  fs::create_directories(options.dir, ec);
  try {
    writeTextFile(report.markdown, (fs::path(options.dir) / "benchmark.md").string());
    writeJsonFile(report.json, (fs::path(options.dir) / "benchmark.json").string());
  } catch (const std::runtime_error&) {
    throw std::runtime_error("cannot write the benchmark into '" + options.dir + "'");
  }
  std::printf("%s", report.markdown.c_str());
  return 0;
}

} // namespace pcl_ibs_cli
