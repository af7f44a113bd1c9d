#pragma once
/**
 * \file relation_experiment.h
 * The experiment of thesis 4.1.2, tables 4.2 and 4.3: for each row (the simple pairs S, the
 * complex pairs C, both S+C) a stratified 70/30 split, and for each feature set (P, PDI, PDD,
 * PDDB, DIS) a classifier grid-searched and trained on the 70 % and scored on the 30 %;
 * optionally the S+C models also scored on a held-out data set generated with another seed.
 * `pcl_ibs classify report` is this function plus the tables and pictures it writes.
 */
#include <pcl/ibs/analysis/confusion_matrix.h>
#include <pcl/ibs/analysis/dataset_features.h>
#include <pcl/ibs/analysis/relation_classifier.h>
#include <pcl/ibs/features/relation_descriptor.h>

#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace pcl {
namespace ibs {

/** Which pairs a row of table 4.2 takes. */
enum class ExperimentRows { Simple, Complex, All };

struct RelationExperimentParameters {
  /** The classifiers' grid search; its seed also seeds the split. */
  GridSearchParameters grid;
  /** Share of each row's pairs (per class) that trains; the rest tests (thesis: 70 %). */
  double train_fraction = 0.7;
  std::vector<ExperimentRows> rows = {ExperimentRows::Simple, ExperimentRows::Complex,
                                      ExperimentRows::All};
  std::vector<FeatureSet> sets = {FeatureSet::P, FeatureSet::PDI, FeatureSet::PDD, FeatureSet::PDDB,
                                  FeatureSet::DIS};
};

/** One (row, feature set) of the tables. */
struct ExperimentCell {
  FeatureSet set = FeatureSet::PDDB;
  std::size_t train_pairs = 0, test_pairs = 0;
  GridSearchResult search; ///< the cross-validated grid search on the training pairs
  double train_ms = 0.0;   ///< the final training
  ConfusionMatrix test;    ///< on the test split
  /** On the held-out data set (row S+C only, when one was given). */
  std::optional<ConfusionMatrix> heldout;
  /** The trained model (its class names and parameters, e.g. to label the matrices). */
  RelationClassifier::Ptr classifier;
};

struct ExperimentRow {
  ExperimentRows rows = ExperimentRows::All;
  std::vector<ExperimentCell> cells; ///< parallel to RelationExperimentParameters::sets
};

/** "S", "C", "S+C". */
const char* toString(ExperimentRows rows);

/** The thesis's table 4.2 accuracy (%) of a cell, to print beside ours (NaN for the sets the
 * thesis does not have: BOX, DISN, PDDBN). */
double thesisTable42(ExperimentRows rows, FeatureSet set);

/** Thesis table 4.3 (S+C): best cross-validation accuracy %, grid search s, training s; for
 * PDDB and DIS (NaN for the other sets, which the table does not list). */
struct ThesisTable43 {
  double cv_accuracy, grid_search_s, training_s;
};
ThesisTable43 thesisTable43(FeatureSet set);

/** The classifier's predictions for labelled descriptors, as a confusion matrix over the
 * classes of both the model and the labels (a class the model never saw counts as missed). */
ConfusionMatrix evaluateClassifier(const RelationClassifier& classifier,
                                   const std::vector<RelationDescriptor>& descriptors,
                                   const std::vector<int>& labels);

/** How a cell's classifier is trained: classifier.train by default; a caller may wrap it (e.g.
 * with a progress bar over the grid search, naming the row). Returns false on failure. */
using ExperimentTrainer = std::function<bool(ExperimentRows rows, RelationClassifier& classifier,
                                             const std::vector<RelationDescriptor>&,
                                             const std::vector<int>&, GridSearchResult& search)>;

/**
 * Runs the experiment. `heldout` (may be null) must come from another generator seed than
 * `data` (checked when both seeds are known).
 * \throws std::runtime_error (one line) if the held-out set has the training set's seed, a row
 * has too few pairs, or a training fails.
 */
std::vector<ExperimentRow> runRelationExperiment(const LabelledDescriptors& data,
                                                 const LabelledDescriptors* heldout,
                                                 const RelationExperimentParameters& params,
                                                 const ExperimentTrainer& trainer = {});

} // namespace ibs
} // namespace pcl
