#pragma once
/**
 * \file experiment_report.h
 * Thesis tables 4.2 and 4.3 of a relation experiment (runRelationExperiment) beside the
 * thesis's numbers, per-class accuracy and the confusion matrices to draw: what
 * `pcl_ibs classify report` writes to DIR/report.md, DIR/report.json and DIR/confusion_*.png.
 */
#include <pcl/ibs/analysis/confusion_matrix.h>
#include <pcl/ibs/analysis/dataset_features.h>
#include <pcl/ibs/analysis/relation_experiment.h>

#include <nlohmann/json.hpp>

#include <cstddef>
#include <string>
#include <vector>

namespace pcl {
namespace ibs {

/** \brief What the report says of its inputs beside the rows. */
struct ExperimentReportInputs {
  std::string dataset;        ///< the training data set's folder
  std::string heldout;        ///< the held-out data set's folder (empty: none)
  std::string descriptor_key; ///< parametersKey of the descriptors
  GridSearchParameters grid;  ///< the experiment's grid search (folds, split seed)
  std::size_t computed = 0;   ///< the training data set's descriptors computed
  std::size_t from_cache = 0; ///< and read from its cache
  double milliseconds = 0.0;  ///< describing it took
};

/** \brief A confusion matrix the report shows as a picture. */
struct ExperimentPicture {
  ConfusionMatrix matrix;         ///< the S+C test split's
  std::vector<std::string> names; ///< its classes' names
  std::string title;              ///< the feature set, the split and its accuracy
  std::string file;               ///< its file name in the report's folder
};

/** \brief Tables 4.2 and 4.3 as a page, a record and the pictures. */
struct ExperimentReport {
  std::string markdown; ///< tables 4.2 and 4.3, per-class accuracy of PDDB and DIS
  /** {"dataset", "dataset_seed", "heldout", "heldout_seed", "descriptor_parameters",
   * "split_seed", "rows": {row: {set: {test_accuracy, heldout_accuracy (-1: none),
   * thesis_accuracy, cv_accuracy, log2_c, log2_gamma, ...}}}}. */
  nlohmann::json json;
  std::vector<ExperimentPicture> pictures; ///< S+C's PDDB and DIS confusion matrices
};

/** \brief The report of a relation experiment.
 * \param[in] rows the experiment (runRelationExperiment with PDDB and DIS among its sets)
 * \param[in] data the training data set's descriptors (seed, pair count)
 * \param[in] heldout the held-out data set's descriptors, or null
 * \param[in] inputs what the report names beside the rows
 * \return the page, the record and the pictures.
 * \throws std::runtime_error if the S+C row lacks PDDB or DIS. */
ExperimentReport experimentReport(const std::vector<ExperimentRow>& rows,
                                  const LabelledDescriptors& data,
                                  const LabelledDescriptors* heldout,
                                  const ExperimentReportInputs& inputs);

} // namespace ibs
} // namespace pcl
