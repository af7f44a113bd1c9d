#include <pcl/ibs/analysis/relation_classifier.h>
#include <pcl/ibs/progress.h>

#include <pcl/ibs/parallel_for.h>

#include <pcl/console/print.h>

#include <opencv2/core.hpp>
#include <opencv2/ml.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <limits>
#include <map>
#include <mutex>
#include <random>
#include <set>
#include <string>

namespace pcl {
namespace ibs {
namespace {

using Clock = std::chrono::steady_clock;

/** Fisher-Yates on std::mt19937's raw output: the same order on every platform (std::shuffle's
 * use of the engine is implementation-defined). */
void shuffle(std::vector<std::size_t>& v, std::mt19937& rng) {
  for (std::size_t i = v.size(); i > 1; --i)
    std::swap(v[i - 1], v[rng() % i]);
}

cv::Ptr<cv::ml::SVM> makeSVM(double c, double gamma) {
  auto svm = cv::ml::SVM::create();
  svm->setType(cv::ml::SVM::C_SVC);
  svm->setKernel(cv::ml::SVM::RBF);
  svm->setC(c);
  svm->setGamma(gamma);
  // libsvm's stopping tolerance (1e-3); OpenCV's default stops after 1000 iterations, which
  // ends large-C problems before they converge.
  svm->setTermCriteria(
      cv::TermCriteria(cv::TermCriteria::MAX_ITER + cv::TermCriteria::EPS, 1000000, 1e-3));
  return svm;
}

/** The indices of each class, each list shuffled by one generator seeded with `seed` (classes
 * in ascending order, so the result depends on the seed and the labels only). */
std::map<int, std::vector<std::size_t>> shuffledClasses(const std::vector<int>& labels,
                                                        unsigned seed) {
  std::map<int, std::vector<std::size_t>> by_class;
  for (std::size_t i = 0; i < labels.size(); ++i)
    by_class[labels[i]].push_back(i);
  std::mt19937 rng(seed);
  for (auto& [label, members] : by_class)
    shuffle(members, rng);
  return by_class;
}

/** Rows `rows` of the scaled feature matrix, and their labels. */
void subset(const cv::Mat& x, const std::vector<int>& y, const std::vector<std::size_t>& rows,
            cv::Mat& xs, cv::Mat& ys) {
  xs.create(static_cast<int>(rows.size()), x.cols, CV_32F);
  ys.create(static_cast<int>(rows.size()), 1, CV_32S);
  for (std::size_t i = 0; i < rows.size(); ++i) {
    x.row(static_cast<int>(rows[i])).copyTo(xs.row(static_cast<int>(i)));
    ys.at<int>(static_cast<int>(i)) = y[rows[i]];
  }
}

/** Better: higher accuracy; on a tie the smaller C, then the smaller gamma (the smoother
 * model). */
bool better(const GridPoint& a, const GridPoint& b) {
  if (a.accuracy != b.accuracy)
    return a.accuracy > b.accuracy;
  if (a.log2_c != b.log2_c)
    return a.log2_c < b.log2_c;
  return a.log2_gamma < b.log2_gamma;
}

/** The scaled feature vectors as the rows of a CV_32F matrix. */
bool scaledMatrix(const std::vector<RelationDescriptor>& descriptors, const FeatureScaling& scaling,
                  cv::Mat& x) {
  x.create(static_cast<int>(descriptors.size()), static_cast<int>(featureSetSize(scaling.set)),
           CV_32F);
  for (std::size_t i = 0; i < descriptors.size(); ++i) {
    const std::vector<float> v = scaling.apply(descriptors[i]);
    if (v.size() != static_cast<std::size_t>(x.cols))
      return false;
    std::copy(v.begin(), v.end(), x.ptr<float>(static_cast<int>(i)));
  }
  return true;
}

/** Checks the training input, fits the scaling on it and scales it into x. Returns what is
 * wrong, or an empty string. */
std::string prepareTraining(const std::vector<RelationDescriptor>& descriptors,
                            const std::vector<int>& labels, FeatureSet set, FeatureScaling& scaling,
                            cv::Mat& x) {
  if (descriptors.size() != labels.size() || std::set<int>(labels.begin(), labels.end()).size() < 2)
    return "need as many labels as descriptors and at least two classes (got " +
           std::to_string(descriptors.size()) + " descriptors, " + std::to_string(labels.size()) +
           " labels)";
  if (!scaling.fit(descriptors, set) || !scaledMatrix(descriptors, scaling, x))
    return std::string("a descriptor lacks a part of feature set ") + toString(set) +
           " (or holds a NaN)";
  return {};
}

/** The box baselines' parts mix heights, gaps, ratios and overlaps in one vector: they get one
 * range per dimension, as any SVM baseline on such numbers is scaled; the IBS parts keep one
 * range per part (thesis 4.1.2). */
bool perDimension(const char* part) {
  return std::strcmp(part, "box") == 0 || std::strcmp(part, "DISN") == 0;
}

/** Scaling ranges of a part: its dimension count if scaled per dimension, else 1. */
std::size_t partUnits(const char* part) {
  if (std::strcmp(part, "box") == 0)
    return featureSetSize(FeatureSet::BOX);
  if (std::strcmp(part, "DISN") == 0)
    return featureSetSize(FeatureSet::DISN);
  return 1;
}

} // namespace

std::size_t scalingUnits(FeatureSet set) {
  std::size_t units = 0;
  for (const auto& part : featureParts(RelationDescriptor(), set))
    units += partUnits(part.name);
  return units;
}

bool FeatureScaling::fit(const std::vector<RelationDescriptor>& descriptors, FeatureSet s) {
  set = s;
  min.clear();
  max.clear();
  if (descriptors.empty()) {
    PCL_ERROR("[pcl::ibs::FeatureScaling::fit] No descriptors.\n");
    return false;
  }
  for (const auto& d : descriptors) {
    const auto parts = featureParts(d, set);
    if (min.empty()) {
      const std::size_t units = scalingUnits(set);
      min.assign(units, std::numeric_limits<float>::max());
      max.assign(units, std::numeric_limits<float>::lowest());
    }
    std::size_t unit = 0;
    for (const auto& part : parts) {
      if (part.values->empty() ||
          (perDimension(part.name) && part.values->size() != partUnits(part.name))) {
        PCL_ERROR("[pcl::ibs::FeatureScaling::fit] A descriptor has no %s part.\n", part.name);
        min.clear();
        max.clear();
        return false;
      }
      for (std::size_t k = 0; k < part.values->size(); ++k) {
        const std::size_t u = unit + (perDimension(part.name) ? k : 0);
        min[u] = std::min(min[u], (*part.values)[k]);
        max[u] = std::max(max[u], (*part.values)[k]);
      }
      unit += partUnits(part.name);
    }
  }
  return true;
}

std::vector<float> FeatureScaling::apply(const RelationDescriptor& d) const {
  std::vector<float> out = concatenate(d, set);
  const auto parts = featureParts(d, set);
  if (out.empty() || min.size() != scalingUnits(set)) {
    PCL_ERROR("[pcl::ibs::FeatureScaling::apply] The descriptor lacks a part of feature set %s, "
              "or the scaling is not fitted.\n",
              toString(set));
    return {};
  }
  std::size_t at = 0, unit = 0;
  for (const auto& part : parts) {
    for (std::size_t k = 0; k < part.values->size(); ++k, ++at) {
      const std::size_t u = unit + (perDimension(part.name) ? k : 0);
      // A unit constant over the training set carries no information: map it to 0.
      const float range = max[u] - min[u];
      out[at] = (out[at] - min[u]) * (range > 0.f ? 1.f / range : 0.f);
    }
    unit += partUnits(part.name);
  }
  return out;
}

void stratifiedSplit(const std::vector<int>& labels, double fraction, unsigned seed,
                     std::vector<std::size_t>& first, std::vector<std::size_t>& second) {
  first.clear();
  second.clear();
  for (const auto& [label, members] : shuffledClasses(labels, seed)) {
    std::size_t k = static_cast<std::size_t>(std::lround(fraction * members.size()));
    if (members.size() >= 2)
      k = std::clamp<std::size_t>(k, 1, members.size() - 1);
    first.insert(first.end(), members.begin(), members.begin() + k);
    second.insert(second.end(), members.begin() + k, members.end());
  }
  std::sort(first.begin(), first.end());
  std::sort(second.begin(), second.end());
}

RelationClassifier::RelationClassifier() = default;
RelationClassifier::~RelationClassifier() = default;
RelationClassifier::RelationClassifier(RelationClassifier&&) noexcept = default;
RelationClassifier& RelationClassifier::operator=(RelationClassifier&&) noexcept = default;

bool RelationClassifier::isTrained() const {
  return svm_ && svm_->isTrained();
}

std::string RelationClassifier::className(int class_id) const {
  if (class_id >= 1 && static_cast<std::size_t>(class_id) <= class_names_.size())
    return class_names_[class_id - 1];
  return std::to_string(class_id);
}

bool RelationClassifier::fail(const char* method, const std::string& message) const {
  error_ = message;
  PCL_ERROR("[pcl::ibs::RelationClassifier::%s] %s.\n", method, message.c_str());
  return false;
}

bool RelationClassifier::trainWith(const std::vector<RelationDescriptor>& descriptors,
                                   const std::vector<int>& labels, double c, double gamma) {
  FeatureScaling scaling;
  cv::Mat x;
  const std::string problem = prepareTraining(descriptors, labels, set_, scaling, x);
  if (!problem.empty())
    return fail("trainWith", problem);
  const auto start = Clock::now();
  cv::Ptr<cv::ml::SVM> svm = makeSVM(c, gamma);
  try {
    if (!svm->train(x, cv::ml::ROW_SAMPLE, cv::Mat(labels, true)))
      return fail("trainWith", "OpenCV's SVM training failed");
  } catch (const cv::Exception& e) {
    return fail("trainWith", "OpenCV's SVM training failed: " + e.err);
  }
  train_ms_ = millisecondsSince(start);
  svm_ = svm;
  scaling_ = scaling;
  const std::set<int> classes(labels.begin(), labels.end());
  classes_.assign(classes.begin(), classes.end());
  c_ = c;
  gamma_ = gamma;
  return true;
}

bool RelationClassifier::train(const std::vector<RelationDescriptor>& descriptors,
                               const std::vector<int>& labels, GridSearchResult* search) {
  const auto start = Clock::now();
  if (grid_.folds < 2 || !(grid_.coarse_step > 0.0) || grid_.log2_c_max < grid_.log2_c_min ||
      grid_.log2_gamma_max < grid_.log2_gamma_min)
    return fail("train", "need two folds at least and a non-empty grid");
  // Scale once with the whole training set, as libsvm's svm-scale does before grid.py.
  FeatureScaling scaling;
  cv::Mat x;
  const std::string problem = prepareTraining(descriptors, labels, set_, scaling, x);
  if (!problem.empty())
    return fail("train", problem);

  // Stratified folds: each class dealt round-robin over the folds after a seeded shuffle.
  std::vector<int> fold_of(labels.size());
  if (!fold_groups_.empty()) {
    if (fold_groups_.size() != labels.size())
      return fail("train", "need one fold group per sample (got " +
                               std::to_string(fold_groups_.size()) + " for " +
                               std::to_string(labels.size()) + ")");
    // Whole groups dealt like samples: each group stands for its first sample's class.
    std::map<int, std::size_t> group_index;
    std::vector<int> group_labels;
    for (std::size_t i = 0; i < labels.size(); ++i)
      if (group_index.emplace(fold_groups_[i], group_labels.size()).second)
        group_labels.push_back(labels[i]);
    std::vector<int> group_fold(group_labels.size());
    std::size_t dealt = 0;
    for (const auto& [label, members] : shuffledClasses(group_labels, grid_.seed))
      for (std::size_t g : members)
        group_fold[g] = static_cast<int>(dealt++ % grid_.folds);
    for (std::size_t i = 0; i < labels.size(); ++i)
      fold_of[i] = group_fold[group_index[fold_groups_[i]]];
  } else {
    std::size_t dealt = 0;
    for (const auto& [label, members] : shuffledClasses(labels, grid_.seed))
      for (std::size_t k : members)
        fold_of[k] = static_cast<int>(dealt++ % grid_.folds);
  }
  struct Fold {
    cv::Mat train_x, train_y, test_x, test_y;
  };
  std::vector<Fold> folds(grid_.folds);
  for (unsigned f = 0; f < grid_.folds; ++f) {
    std::vector<std::size_t> in, out;
    for (std::size_t i = 0; i < labels.size(); ++i)
      (fold_of[i] == static_cast<int>(f) ? out : in).push_back(i);
    subset(x, labels, in, folds[f].train_x, folds[f].train_y);
    subset(x, labels, out, folds[f].test_x, folds[f].test_y);
  }

  // Correct predictions of one (point, fold); a fold whose training part has one class only
  // predicts that class.
  auto correct = [&](const GridPoint& p, const Fold& fold) {
    if (fold.test_x.rows == 0)
      return 0;
    int hits = 0;
    const std::set<int> seen_classes(fold.train_y.begin<int>(), fold.train_y.end<int>());
    if (seen_classes.size() < 2) { // OpenCV refuses to train on one class (a rare class)
      for (int r = 0; r < fold.test_y.rows; ++r)
        hits += seen_classes.count(fold.test_y.at<int>(r)) > 0;
      return hits;
    }
    cv::Ptr<cv::ml::SVM> svm = makeSVM(std::exp2(p.log2_c), std::exp2(p.log2_gamma));
    cv::Mat predicted;
    try {
      if (!svm->train(fold.train_x, cv::ml::ROW_SAMPLE, fold.train_y))
        return 0;
      svm->predict(fold.test_x, predicted);
    } catch (const cv::Exception&) { // a parameter pair OpenCV cannot train: it scores 0
      return 0;
    }
    for (int r = 0; r < fold.test_x.rows; ++r)
      hits += static_cast<int>(std::lround(predicted.at<float>(r))) == fold.test_y.at<int>(r);
    return hits;
  };

  GridSearchResult result;
  std::set<std::pair<double, double>> seen;
  auto evaluate = [&](std::vector<GridPoint> points, unsigned round) {
    std::vector<GridPoint> fresh;
    for (auto& p : points)
      if (seen.insert({p.log2_c, p.log2_gamma}).second) {
        p.round = round;
        fresh.push_back(p);
      }
    const std::size_t jobs = fresh.size() * grid_.folds;
    std::vector<int> hits(jobs, 0);
    std::mutex progress_mutex;
    std::size_t done = 0;
    parallelFor(jobs, grid_.threads, [&](std::size_t j) {
      hits[j] = correct(fresh[j / grid_.folds], folds[j % grid_.folds]);
      std::lock_guard<std::mutex> lock(progress_mutex);
      ++done;
      if (progress_)
        progress_(round, done, jobs);
    });
    for (std::size_t k = 0; k < fresh.size(); ++k) {
      int total = 0;
      for (unsigned f = 0; f < grid_.folds; ++f)
        total += hits[k * grid_.folds + f];
      fresh[k].accuracy = static_cast<double>(total) / static_cast<double>(labels.size());
      result.evaluated.push_back(fresh[k]);
      if (result.evaluated.size() == 1 || better(fresh[k], result.best))
        result.best = fresh[k];
    }
  };

  std::vector<GridPoint> coarse;
  for (double c = grid_.log2_c_min; c <= grid_.log2_c_max + 1e-9; c += grid_.coarse_step)
    for (double g = grid_.log2_gamma_min; g <= grid_.log2_gamma_max + 1e-9; g += grid_.coarse_step)
      coarse.push_back({c, g, 0.0, 0});
  evaluate(coarse, 0);
  double step = grid_.coarse_step;
  for (unsigned round = 1; round <= grid_.max_rounds; ++round) {
    // Subdivide the best cell: the 8 neighbours of the best point at half the spacing.
    step /= 2.0;
    const GridPoint centre = result.best;
    std::vector<GridPoint> ring;
    for (int dc = -1; dc <= 1; ++dc)
      for (int dg = -1; dg <= 1; ++dg)
        if (dc != 0 || dg != 0)
          ring.push_back({centre.log2_c + dc * step, centre.log2_gamma + dg * step, 0.0, round});
    evaluate(ring, round);
    result.rounds = round;
    if (result.best.accuracy - centre.accuracy < grid_.min_gain)
      break;
  }
  result.milliseconds = millisecondsSince(start);
  if (!trainWith(descriptors, labels, std::exp2(result.best.log2_c),
                 std::exp2(result.best.log2_gamma)))
    return false;
  if (search)
    *search = result;
  return true;
}

RelationPrediction RelationClassifier::predict(const RelationDescriptor& d) const {
  RelationPrediction out;
  if (!isTrained()) {
    PCL_ERROR("[pcl::ibs::RelationClassifier::predict] The classifier is not trained.\n");
    return out;
  }
  const std::vector<float> v = scaling_.apply(d);
  const cv::Mat sv = svm_->getSupportVectors();
  if (v.empty() || static_cast<int>(v.size()) != sv.cols)
    return out;
  // The label is OpenCV's own prediction. The one-vs-one decision values are recomputed the way
  // OpenCV computes them (decision function k is the pair (i, j), i < j in ascending class
  // order; i wins when the value is positive), to be kept instead of reduced to a label. OpenCV
  // rounds the kernel to float, this does not: in a near-tie the vote winner may then differ
  // from the label by one contest.
  std::vector<double> kernel(static_cast<std::size_t>(sv.rows));
  for (int s = 0; s < sv.rows; ++s) {
    const float* row = sv.ptr<float>(s);
    double d2 = 0.0;
    for (std::size_t k = 0; k < v.size(); ++k)
      d2 += (row[k] - v[k]) * static_cast<double>(row[k] - v[k]);
    kernel[s] = std::exp(-gamma_ * d2);
  }
  const std::size_t n = classes_.size();
  out.votes.assign(n, 0);
  out.decision.assign(n, 0.0);
  int df = 0;
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 1; j < n; ++j, ++df) {
      cv::Mat alpha, index;
      double sum = -svm_->getDecisionFunction(df, alpha, index);
      for (int k = 0; k < alpha.rows * alpha.cols; ++k)
        sum += alpha.at<double>(k) * kernel[index.at<int>(k)];
      ++out.votes[sum > 0 ? i : j];
      out.decision[i] += sum;
      out.decision[j] -= sum;
    }
  for (auto& value : out.decision)
    value /= static_cast<double>(n - 1);
  out.class_id = static_cast<int>(std::lround(svm_->predict(cv::Mat(v, false).t())));
  return out;
}

bool RelationClassifier::save(const std::string& path) const {
  if (!isTrained())
    return fail("save", "the classifier is not trained");
  try {
    cv::FileStorage fs(path, cv::FileStorage::WRITE);
    if (!fs.isOpened())
      return fail("save", "cannot write '" + path + "'");
    fs << "format"
       << "pcl_ibs relation classifier 1";
    fs << "feature_set" << toString(set_);
    fs << "scaling_min" << scaling_.min << "scaling_max" << scaling_.max;
    fs << "classes" << classes_;
    fs << "class_names" << class_names_;
    fs << "C" << c_ << "gamma" << gamma_;
    fs << "metadata"
       << "{";
    for (const auto& [key, value] : metadata_)
      fs << key << value;
    fs << "}";
    fs << "descriptor_parameters"
       << "{";
    for (const auto& [key, value] : toKeyValues(description_))
      fs << key << value;
    fs << "}";
    fs << "svm"
       << "{";
    svm_->write(fs);
    fs << "}";
    fs.release();
  } catch (const cv::Exception& e) {
    return fail("save", "cannot write '" + path + "': " + e.err);
  }
  return true;
}

bool RelationClassifier::load(const std::string& path) {
  // Checked first: OpenCV would log its own multi-line message for a missing file.
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec))
    return fail("load", "no model file '" + path + "'");
  try {
    cv::FileStorage fs(path, cv::FileStorage::READ);
    if (!fs.isOpened() || static_cast<std::string>(fs["format"]) != "pcl_ibs relation classifier 1")
      return fail("load", "'" + path + "' is not a pcl_ibs relation model");
    FeatureSet set;
    if (!parseFeatureSet(static_cast<std::string>(fs["feature_set"]), set))
      return fail("load", "'" + path + "' names no known feature set");
    FeatureScaling scaling;
    scaling.set = set;
    std::vector<int> classes, svm_classes;
    std::vector<std::string> names;
    fs["scaling_min"] >> scaling.min;
    fs["scaling_max"] >> scaling.max;
    fs["classes"] >> classes;
    fs["class_names"] >> names;
    cv::Mat svm_labels; // written by OpenCV as a matrix
    fs["svm"]["class_labels"] >> svm_labels;
    if (svm_labels.type() == CV_32S)
      svm_classes.assign(svm_labels.begin<int>(), svm_labels.end<int>());
    std::map<std::string, std::string> metadata;
    for (const auto& node : fs["metadata"])
      metadata[node.name()] = static_cast<std::string>(node);
    // Models written before the parameters had a node of their own kept them in the metadata.
    std::map<std::string, std::string> description_values = metadata;
    if (!fs["descriptor_parameters"].empty()) {
      description_values.clear();
      for (const auto& node : fs["descriptor_parameters"])
        description_values[node.name()] = static_cast<std::string>(node);
    }
    PairDescriptionParameters description;
    try {
      description = descriptionFromKeyValues(description_values);
    } catch (const std::runtime_error& e) {
      return fail("load", "'" + path + "': " + e.what());
    }
    cv::Ptr<cv::ml::SVM> svm = cv::ml::SVM::create();
    svm->read(fs["svm"]);
    // Everything predict() relies on: an RBF C-SVC over this feature set whose classes are the
    // ones listed, ascending, one decision function per pair of them.
    const std::size_t n = classes.size();
    const bool consistent =
        svm->isTrained() && svm->getType() == cv::ml::SVM::C_SVC &&
        svm->getKernelType() == cv::ml::SVM::RBF && n >= 2 && svm_classes == classes &&
        std::is_sorted(classes.begin(), classes.end()) &&
        std::adjacent_find(classes.begin(), classes.end()) == classes.end() &&
        scaling.min.size() == scalingUnits(set) && scaling.max.size() == scaling.min.size() &&
        svm->getVarCount() == static_cast<int>(featureSetSize(set)) &&
        svm->getSupportVectors().cols == static_cast<int>(featureSetSize(set)) &&
        svm->getSupportVectors().type() == CV_32F;
    if (!consistent)
      return fail("load", "'" + path + "' is incomplete or inconsistent");
    cv::Mat alpha, index;
    const int last = static_cast<int>(n * (n - 1) / 2) - 1;
    svm->getDecisionFunction(last, alpha, index); // throws if there are fewer
    set_ = set;
    scaling_ = scaling;
    classes_ = classes;
    class_names_ = names;
    metadata_ = metadata;
    description_ = description;
    c_ = svm->getC();
    gamma_ = svm->getGamma();
    svm_ = svm;
  } catch (const cv::Exception& e) {
    return fail("load", "cannot read '" + path + "': " + e.err);
  }
  return true;
}

} // namespace ibs
} // namespace pcl
