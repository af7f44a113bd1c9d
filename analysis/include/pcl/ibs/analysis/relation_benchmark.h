#pragma once
/**
 * \file relation_benchmark.h
 * The benchmark of issue 8 on a data set of the honest generator (honest_pair_dataset.h): every
 * feature set (the IBS descriptors P, PDI, PDD, PDDB, the thesis's DIS, and the box baselines
 * DISN and BOX of box_baseline.h, and PDDBN = PDDB + DISN) trained and scored on
 * - the plain and the hard pairs of one 70/30 split by group (a pair's mirrored twin and a
 *   hard-negative group's pairs stay on one side), and
 * - an out-of-distribution split: trained on some shape families at the smaller sizes, scored
 *   on the other families and the larger sizes.
 * Cross-validation inside each training deals whole groups to the folds as well
 * (RelationClassifier::setFoldGroups). `pcl_ibs classify report` prints it when the data set
 * records groups.
 */
#include <pcl/ibs/analysis/confusion_matrix.h>
#include <pcl/ibs/analysis/dataset_features.h>
#include <pcl/ibs/analysis/relation_classifier.h>
#include <pcl/ibs/features/relation_descriptor.h>

#include <cstddef>
#include <functional>
#include <map>
#include <string>
#include <vector>

namespace pcl {
namespace ibs {

struct BenchmarkParameters {
  /** The classifiers' grid search; its seed also seeds the group split. */
  GridSearchParameters grid;
  double train_fraction = 0.7;
  std::vector<FeatureSet> sets = {FeatureSet::P,    FeatureSet::PDI,  FeatureSet::PDD,
                                  FeatureSet::PDDB, FeatureSet::DIS,  FeatureSet::DISN,
                                  FeatureSet::BOX,  FeatureSet::PDDBN};
  /** Out of distribution: pairs of these families are test pairs only ... */
  std::vector<std::string> ood_families = {"furniture", "household"};
  /** ... and so are pairs larger than this quantile of the sizes; training takes the other
   * families' pairs up to ood_train_quantile. The band between is left out, so the sizes do not
   * meet. */
  double ood_train_quantile = 0.5, ood_test_quantile = 0.67;
};

/** Pair indices of the two sides of a split. */
struct BenchmarkSplit {
  std::vector<std::size_t> train, test;
};

/** 70/30 by group, stratified by each group's first class (hard groups by their kind). */
BenchmarkSplit groupSplit(const LabelledDescriptors& data, double train_fraction, unsigned seed);

/** The out-of-distribution split of the parameters; size_train_max / size_test_min receive the
 * size bounds used (may be null). */
BenchmarkSplit oodSplit(const LabelledDescriptors& data, const BenchmarkParameters& params,
                        float* size_train_max = nullptr, float* size_test_min = nullptr);

struct BenchmarkCell {
  FeatureSet set = FeatureSet::PDDB;
  GridSearchResult search, ood_search;
  ConfusionMatrix plain, hard, ood; ///< test pairs: plain, hard-negative, out of distribution
  /** Hard-negative groups on the test side whose every pair is labelled right, and in all. */
  std::size_t hard_groups_right = 0, hard_groups = 0;
  /** Per hard-negative kind: {test pairs labelled right, test pairs}. */
  std::map<std::string, std::pair<std::size_t, std::size_t>> hard_by_kind;
};

struct BenchmarkResult {
  std::vector<BenchmarkCell> cells; ///< parallel to BenchmarkParameters::sets
  BenchmarkSplit split, ood;
  std::size_t plain_test = 0, hard_test = 0;
  float ood_size_train_max = 0, ood_size_test_min = 0;
};

/** How a benchmark classifier is trained (classifier.train by default); `what` names the split
 * ("group split", "OOD split"). Returns false on failure. */
using BenchmarkTrainer = std::function<bool(const char* what, RelationClassifier& classifier,
                                            const std::vector<RelationDescriptor>&,
                                            const std::vector<int>&, GridSearchResult& search)>;

/**
 * Runs the benchmark.
 * \throws std::runtime_error (one line) if the data set records no groups, a side of a split is
 * empty, or a training fails.
 */
BenchmarkResult runRelationBenchmark(const LabelledDescriptors& data,
                                     const BenchmarkParameters& params,
                                     const BenchmarkTrainer& trainer = {});

} // namespace ibs
} // namespace pcl
