#pragma once
// pcl_ibs classify report on data sets of the honest generator: the benchmark of issue 8
// (relation_benchmark.h) over several data seeds and split seeds, with the statistics of
// benchmark_statistics.h, as tables, instead of thesis tables 4.2 / 4.3.
#include "dataset_descriptors.h"

#include <pcl/ibs/analysis/benchmark_report.h>
#include <pcl/ibs/analysis/relation_classifier.h>

#include <string>
#include <vector>

namespace pcl_ibs_cli {

struct BenchmarkReportOptions {
  std::string dir; ///< where benchmark.md and benchmark.json go
  /** The data set folders, grid, split count, commit and descriptor key; the runs use its
   * grid and splits. */
  pcl::ibs::BenchmarkManifest manifest;
  /** The rows; empty: BenchmarkParameters's. */
  std::vector<pcl::ibs::FeatureSet> sets;
  bool quiet = false;
};

/** Runs the benchmark on every data set and split, writes DIR/benchmark.md and
 * DIR/benchmark.json (tables, statistics and the manifest) and prints the tables. */
int benchmarkReport(const std::vector<LabelledDescriptors>& data,
                    const BenchmarkReportOptions& options);

/** Whether the data set records groups (the honest generator's), so report runs the benchmark. */
bool recordsGroups(const std::string& dataset);

} // namespace pcl_ibs_cli
