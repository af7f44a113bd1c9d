#pragma once
/**
 * \file confusion_matrix.h
 * Counts of (true class, predicted class) over a test set, the accuracies read from them, and a
 * picture of them as in thesis fig. 4.2 (columns: true class, each normalised to 1).
 */
#include <cstddef>
#include <string>
#include <vector>

namespace pcl {
namespace ibs {

class ConfusionMatrix {
public:
  /** A matrix over these class ids (any order; kept as given). */
  explicit ConfusionMatrix(std::vector<int> classes = {});

  /** Count one test sample. Ids not in classes() are ignored and return false. */
  bool add(int true_class, int predicted_class);

  const std::vector<int>& classes() const { return classes_; }
  /** Samples of true class index t predicted as class index p. */
  std::size_t count(std::size_t t, std::size_t p) const { return counts_[t][p]; }
  std::size_t total() const;
  /** Correct / total (0 when empty). */
  double accuracy() const;
  /** Correct share of the samples whose true class has index t (its recall); -1 if none. */
  double classAccuracy(std::size_t t) const;

private:
  std::vector<int> classes_;
  std::vector<std::vector<std::size_t>> counts_; ///< [true][predicted]
};

/**
 * Draw the matrix as a PNG: one column per true class, normalised to sum 1 (thesis fig. 4.2),
 * rows the predicted classes, the share written in each cell; `names` label the classes
 * (parallel to classes(); their ids are used where empty). Returns false with a PCL_ERROR if the
 * file cannot be written.
 */
bool writeConfusionMatrixPNG(const ConfusionMatrix& matrix, const std::vector<std::string>& names,
                             const std::string& title, const std::string& path);

} // namespace ibs
} // namespace pcl
