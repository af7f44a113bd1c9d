#pragma once
/**
 * \file benchmark_report.h
 * The relation benchmark's tables (issue 8): the runs of runBenchmarkRuns over data seeds and
 * split seeds as one Markdown page and one JSON record, what `pcl_ibs classify report` writes
 * to DIR/benchmark.md and DIR/benchmark.json.
 */
#include <pcl/ibs/analysis/benchmark_statistics.h>
#include <pcl/ibs/analysis/dataset_features.h>
#include <pcl/ibs/analysis/relation_classifier.h>

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace pcl {
namespace ibs {

/** \brief What the benchmark's manifest records beside the runs. */
struct BenchmarkManifest {
  std::vector<std::string> datasets; ///< the data set folders, parallel to the described data
  GridSearchParameters grid;         ///< the grid search of every cell
  unsigned splits = 1;               ///< split seeds per data set: grid.seed, grid.seed + 1, ...
  std::string commit;                ///< the commit ("unknown" if empty)
  std::string descriptor_key;        ///< parametersKey of the descriptors
};

/** \brief The benchmark's tables, as a page and as a record. */
struct BenchmarkReport {
  /** Accuracy per feature set and test set with group-bootstrap intervals, each IBS row
   * against BOX on the same pairs (difference, McNemar), hard negatives by kind, the runs and
   * the manifest. */
  std::string markdown;
  /** {"manifest", "rows", "pddb_vs_box", "vs_box", "runs"}. */
  nlohmann::json json;
};

/** \brief The tables of a benchmark's runs.
 * \param[in] runs the runs (runBenchmarkRuns), all with the same rows
 * \param[in] data the described data sets, parallel to manifest.datasets (seeds, pair counts)
 * \param[in] manifest what the runs were made with
 * \return the Markdown page and the JSON record
 * \throws std::invalid_argument without runs, or when data and manifest.datasets differ in size */
BenchmarkReport benchmarkReport(const std::vector<BenchmarkRun>& runs,
                                const std::vector<const LabelledDescriptors*>& data,
                                const BenchmarkManifest& manifest);

} // namespace ibs
} // namespace pcl
