#pragma once
/**
 * \file relation_classifier.h
 * The pairwise relationship classifier of thesis 4.1.2: each feature type scaled to [0, 1] and
 * concatenated, a C-SVC with an RBF kernel (OpenCV's cv::ml::SVM, one-vs-one for many classes),
 * C and gamma chosen by 5-fold cross-validation with a hierarchical grid search, then trained
 * again on the whole training set.
 *
 * \code
 * pcl::ibs::RelationClassifier classifier;
 * classifier.setFeatureSet(pcl::ibs::FeatureSet::PDDB);
 * classifier.train(descriptors, class_ids);          // grid search + final training
 * classifier.save("relations.yml");
 * int class_id = classifier.predict(descriptor).class_id;
 * \endcode
 */
#include <pcl/ibs/analysis/relation_extraction.h>
#include <pcl/ibs/features/relation_descriptor.h>

#include <cstddef>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace cv {
namespace ml {
class SVM;
}
} // namespace cv

namespace pcl {
namespace ibs {

/**
 * Each feature type of a set mapped to [0, 1] by one affine map: (v - min) / (max - min), with
 * min and max over every value of that type in the training set (thesis 4.1.2: "each type of
 * features is first normalized into the range [0, 1]"). One map per type, not per dimension, so
 * a histogram keeps its shape and every type weighs the same whatever its units (metres for
 * DIS, counts for Betti numbers). The box baselines (parts "box" and "DISN") are the exception:
 * their numbers are heterogeneous (gaps, ratios, overlaps), so each dimension gets its own range,
 * the strongest simple form of that baseline. Values outside the training range are not clipped.
 */
struct FeatureScaling {
  FeatureSet set = FeatureSet::PDDB;
  std::vector<float> min, max; ///< one per scaling unit of `set` (scalingUnits)

  /** Fit on the descriptors. Returns false (PCL_ERROR) if one lacks a part of the set. */
  bool fit(const std::vector<RelationDescriptor>& descriptors, FeatureSet set);
  /** The scaled feature vector; empty (PCL_ERROR) if d lacks a part or the scaling is unfit. */
  std::vector<float> apply(const RelationDescriptor& d) const;
};

/** The number of ranges FeatureScaling fits for a set: one per part, one per dimension of the
 * box baselines' parts. */
std::size_t scalingUnits(FeatureSet set);

/** The hierarchical grid search over (log2 C, log2 gamma). Defaults: libsvm's grid ranges. */
struct GridSearchParameters {
  double log2_c_min = -5.0, log2_c_max = 15.0;
  double log2_gamma_min = -15.0, log2_gamma_max = 3.0;
  /** Spacing of the first (coarse) grid in log2 units; each further round halves it around the
   * best point so far. */
  double coarse_step = 4.0;
  unsigned folds = 5;
  /** Stop when a round improves the best cross-validation accuracy by less than this. */
  double min_gain = 0.001;
  /** Refinement rounds after the coarse grid, at most. */
  unsigned max_rounds = 4;
  /** Parallel (point, fold) trainings; 0 = all cores. */
  unsigned threads = 0;
  /** Seed of the (stratified) fold assignment. */
  unsigned seed = 1;
};

struct GridPoint {
  double log2_c = 0.0, log2_gamma = 0.0;
  double accuracy = 0.0; ///< correct validation predictions of all folds / samples, in [0, 1]
  unsigned round = 0;    ///< 0 = coarse grid
};

struct GridSearchResult {
  GridPoint best;
  std::vector<GridPoint> evaluated; ///< in evaluation order
  unsigned rounds = 0;              ///< refinement rounds run after the coarse grid
  double milliseconds = 0.0;        ///< the whole search
};

/** Called as (point, fold) trainings finish: (round, done, total of the round). Never
 * concurrently. */
using GridProgressCallback = std::function<void(unsigned, std::size_t, std::size_t)>;

/** A prediction with its one-vs-one evidence. */
struct RelationPrediction {
  int class_id = 0;
  /** Parallel to RelationClassifier::classes(): pairwise contests won (out of classes - 1). */
  std::vector<int> votes;
  /** Parallel to classes(): the mean signed decision value of the class's pairwise SVMs
   * (positive where it won), a confidence that separates classes with equal votes. */
  std::vector<double> decision;
};

/** Indices of a stratified split: per class, round(fraction x count) go to `first` (at least
 * one when the class has two or more), after a seeded shuffle. */
void stratifiedSplit(const std::vector<int>& labels, double fraction, unsigned seed,
                     std::vector<std::size_t>& first, std::vector<std::size_t>& second);

class RelationClassifier {
public:
  using Ptr = std::shared_ptr<RelationClassifier>;
  using ConstPtr = std::shared_ptr<const RelationClassifier>;

  RelationClassifier();
  ~RelationClassifier();
  RelationClassifier(RelationClassifier&&) noexcept;
  RelationClassifier& operator=(RelationClassifier&&) noexcept;

  void setFeatureSet(FeatureSet set) { set_ = set; }
  FeatureSet getFeatureSet() const { return set_; }
  void setGridSearchParameters(const GridSearchParameters& p) { grid_ = p; }
  const GridSearchParameters& getGridSearchParameters() const { return grid_; }
  void setProgressCallback(const GridProgressCallback& cb) { progress_ = cb; }
  /** Group ids parallel to the next train()'s samples: the cross-validation then deals whole
   * groups to the folds (stratified by each group's first label), so a pair's mirrored twin or
   * hard-negative sibling never trains the model that validates it. Empty (default): samples
   * are dealt one by one. */
  void setFoldGroups(const std::vector<int>& groups) { fold_groups_ = groups; }
  /** Names for the class ids, saved with the model (index 0 = class 1). */
  void setClassNames(const std::vector<std::string>& names) { class_names_ = names; }
  const std::vector<std::string>& getClassNames() const { return class_names_; }
  /** How the training descriptors were computed (sampling, IBS, importance sampling), saved
   * with the model and read back by load(), so that a scene is described for prediction the way
   * the training pairs were: SceneRelationPipeline::setClassifier adopts them. */
  void setDescriptionParameters(const PairDescriptionParameters& p) { description_ = p; }
  const PairDescriptionParameters& getDescriptionParameters() const { return description_; }
  /** Free-form key/value notes saved with the model. */
  void setMetadata(const std::map<std::string, std::string>& m) { metadata_ = m; }
  const std::map<std::string, std::string>& getMetadata() const { return metadata_; }
  /** The name of a class id, or its number when no name is known. */
  std::string className(int class_id) const;

  /**
   * Fit the scaling, grid-search C and gamma by cross-validation, and train on all the data
   * with the best values. Needs at least two classes and, per class, as many samples as folds
   * would be best (a class with fewer is simply absent from some folds). Returns false with a
   * PCL_ERROR on bad input (sizes differ, fewer than two classes, a descriptor lacks a part).
   */
  bool train(const std::vector<RelationDescriptor>& descriptors, const std::vector<int>& labels,
             GridSearchResult* search = nullptr);

  /** Fit the scaling and train with given C and gamma (no search). */
  bool trainWith(const std::vector<RelationDescriptor>& descriptors, const std::vector<int>& labels,
                 double c, double gamma);

  bool isTrained() const;
  /** What the last failed train/trainWith/save/load found wrong (one line, no trailing dot). */
  const std::string& getLastError() const { return error_; }
  double getC() const { return c_; }
  double getGamma() const { return gamma_; }
  /** Milliseconds of the last final training (after the search). */
  double getTrainingMilliseconds() const { return train_ms_; }
  /** The class ids the model knows, ascending. */
  const std::vector<int>& classes() const { return classes_; }
  const FeatureScaling& getScaling() const { return scaling_; }

  /** Predicted class (OpenCV's predict) and per-class evidence. class_id 0 (PCL_ERROR) if
   * untrained or d lacks a part of the feature set. Safe to call from several threads. */
  RelationPrediction predict(const RelationDescriptor& d) const;

  /** Save as an OpenCV FileStorage file (.yml, .xml or .json): the SVM plus feature set,
   * scaling, classes, names and the description parameters. Returns false (PCL_ERROR) on
   * failure. */
  bool save(const std::string& path) const;
  /** Load a model written by save(). Returns false (PCL_ERROR, model unchanged) on failure. */
  bool load(const std::string& path);

private:
  /** Records message as the last error, prints it with PCL_ERROR, returns false. */
  bool fail(const char* method, const std::string& message) const;

  FeatureSet set_ = FeatureSet::PDDB;
  GridSearchParameters grid_;
  GridProgressCallback progress_;
  std::vector<int> fold_groups_;
  std::vector<std::string> class_names_;
  std::map<std::string, std::string> metadata_;
  PairDescriptionParameters description_;
  FeatureScaling scaling_;
  std::vector<int> classes_;
  double c_ = 1.0, gamma_ = 1.0, train_ms_ = 0.0;
  std::shared_ptr<cv::ml::SVM> svm_;
  mutable std::string error_; ///< set by fail(); save() is const
};

} // namespace ibs
} // namespace pcl
