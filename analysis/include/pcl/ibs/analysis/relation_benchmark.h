#pragma once
/**
 * \file relation_benchmark.h
 * The benchmark of issue 8 on a data set of the honest generator (honest_pair_dataset.h): every
 * feature set (the IBS descriptors P, PDI, PDD, PDDB, the thesis's DIS, and the box baselines
 * DISN and BOX of box_baseline.h, and PDDBN = PDDB + DISN) trained and scored on
 * - the plain and the hard pairs of one 70/30 split by group and by real mesh file (a pair's
 *   mirrored twin, a hard-negative group's pairs and every pair using a mesh file stay on one
 *   side; groupSplit), and
 * - an out-of-distribution split: trained on some shape families at the smaller sizes, scored
 *   on pairs with an object of the other families (either object) or of the larger sizes, mesh
 *   files kept apart the same way (oodSplit).
 * benchmark_statistics.h repeats it over data and split seeds, with intervals and McNemar.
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
  /** The classifiers' grid search; its seed also seeds both splits (the split seed). */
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
  /** Pairs on neither side because their group uses real mesh files dealt to both sides (the
   * OOD split also leaves out the size band between its sides, not counted here). */
  std::size_t mixed_left_out = 0;
  /** Real mesh files (LabelledDescriptors::sources_a / sources_b) dealt to each side. */
  std::size_t train_meshes = 0, test_meshes = 0;
};

/** The real mesh files a pair uses (its sources other than "primitive" and empty). */
std::vector<std::string> pairMeshFiles(const LabelledDescriptors& data, std::size_t pair);

/**
 * 70/30 by group and by mesh file: the real mesh files are dealt first (train_fraction of each
 * folder's files to training, after a shuffle seeded with `seed`); a group that uses mesh files
 * goes to the side that holds all of them, or to neither (counted in mixed_left_out); the groups
 * of procedural objects only are dealt 70/30, stratified by their first class (hard groups by
 * their kind). So no group and no mesh file is on both sides.
 */
BenchmarkSplit groupSplit(const LabelledDescriptors& data, double train_fraction, unsigned seed);

/** The out-of-distribution split of the parameters: a group is a test group if either object of
 * any of its pairs is of a held-out family (ood_families) or a pair is larger than the test
 * quantile; a training group has no held-out family and pairs up to the training quantile. The
 * mesh files of the other families are dealt to the sides as in groupSplit (seeded by
 * params.grid.seed), and a group goes to a side only if all its mesh files are there.
 * size_train_max / size_test_min receive the size bounds used (may be null). */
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
  /** The predicted class of every test pair, parallel to BenchmarkResult::plain, ::hard and
   * ood.test (what paired tests and bootstraps of benchmark_statistics.h need). */
  std::vector<int> plain_predicted, hard_predicted, ood_predicted;
};

struct BenchmarkResult {
  std::vector<BenchmarkCell> cells; ///< parallel to BenchmarkParameters::sets
  /** The majority-class baseline: every test pair gets its split's most frequent training
   * class (`set` is meaningless here; no search). */
  BenchmarkCell majority;
  BenchmarkSplit split, ood;
  std::vector<std::size_t> plain, hard; ///< the group split's test pairs, plain and hard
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
