#pragma once
/**
 * \file relation_report.h
 * `pcl_ibs classify report` as one library call: on data sets of the thesis generator, thesis
 * tables 4.2 and 4.3 (runRelationExperiment, experimentReport); on data sets of the honest
 * generator (they record groups), the benchmark of issue 8 over every data set and split seed
 * (runBenchmarkRuns, benchmarkReport); and the report's files in its folder.
 */
#include <pcl/ibs/analysis/benchmark_report.h>
#include <pcl/ibs/analysis/dataset_features.h>
#include <pcl/ibs/analysis/experiment_report.h>
#include <pcl/ibs/analysis/relation_classifier.h>

#include <nlohmann/json.hpp>

#include <cstddef>
#include <functional>
#include <string>
#include <vector>

namespace pcl {
namespace ibs {

/** \brief A data set's described pairs and how they were obtained (for the report's inputs). */
struct DescribedDataset : LabelledDescriptors {
  double milliseconds = 0.0;  ///< describing took
  std::size_t computed = 0;   ///< descriptors computed
  std::size_t from_cache = 0; ///< descriptors read from the data set's cache
};

/** \brief Whether a pair data set records groups (the honest generator's), so that its report
 * is the benchmark rather than thesis tables 4.2 / 4.3.
 * \param[in] dataset the data set's folder (its index.json is read) */
bool recordsGroups(const std::string& dataset);

/** \brief The benchmark's rows when none are asked for: BenchmarkParameters's, and with the
 * layout part (descriptors with layout samples) PDIL, PDDBL, PDDBBOX and PDDBLBOX too.
 * \param[in] layout whether the descriptors have the layout part */
std::vector<FeatureSet> defaultBenchmarkSets(bool layout);

/** \brief What a relation report is made from beside the described data sets. */
struct RelationReportParameters {
  std::vector<std::string> datasets; ///< the data set folders, parallel to the described data
  std::string heldout;               ///< thesis tables only: the held-out folder ("" none)
  GridSearchParameters grid;         ///< every cell's grid search (folds, split seed)
  std::string descriptor_key;        ///< parametersKey of the descriptors
  unsigned splits = 1;               ///< benchmark only: split seeds per data set
  std::string commit;                ///< benchmark only: for the manifest
  std::vector<FeatureSet> sets;      ///< benchmark only: its rows (empty: BenchmarkParameters's)
};

/** \brief How a report's classifier is trained (classifier.train when empty): `what` names the
 * cell ("S+C PDDB" for the thesis tables, "PDDB, group split" for the benchmark), for a caller
 * that shows progress. Returns false on failure. */
using RelationReportTrainer =
    std::function<bool(const std::string& what, RelationClassifier& classifier,
                       const std::vector<RelationDescriptor>& descriptors,
                       const std::vector<int>& labels, GridSearchResult& search)>;

/** \brief A relation report: its page, its record and the pictures to draw. */
struct RelationReport {
  bool benchmark = false; ///< the benchmark's (benchmark.md, .json) or tables 4.2/4.3's
  std::string markdown;   ///< the page (what the command prints)
  nlohmann::json json;    ///< the record
  std::vector<ExperimentPicture> pictures; ///< tables 4.2/4.3's confusion matrices
};

/** \brief The files a report writes in its folder.
 * \param[in] benchmark the benchmark's (benchmark.md, benchmark.json) or tables 4.2/4.3's
 * (report.md, report.json, confusion_PDDB.png, confusion_DIS.png) */
std::vector<std::string> relationReportFiles(bool benchmark);

/** \brief The report of described pair data sets: the benchmark when they record groups
 * (recordsGroups of params.datasets.front()), else thesis tables 4.2 and 4.3 of the first.
 * \param[in] data the described data sets, parallel to params.datasets
 * \param[in] heldout tables 4.2/4.3 only: the held-out data set, or null
 * \param[in] params what the report is made with
 * \param[in] trainer how each cell's classifier is trained (classifier.train when empty)
 * \return the page, the record and the pictures
 * \throws std::runtime_error (one line) if a training fails or a row has too few pairs */
RelationReport relationReport(const std::vector<DescribedDataset>& data,
                              const DescribedDataset* heldout,
                              const RelationReportParameters& params,
                              const RelationReportTrainer& trainer = {});

/** \brief Writes the report's files into `dir` (made if missing).
 * \throws std::runtime_error "cannot write the report into 'dir'" (or the picture's path) */
void writeRelationReport(const RelationReport& report, const std::string& dir);

} // namespace ibs
} // namespace pcl
