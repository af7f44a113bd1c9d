#include <pcl/ibs/analysis/confusion_matrix.h>

#include <pcl/console/print.h>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cstdio>

namespace pcl {
namespace ibs {

ConfusionMatrix::ConfusionMatrix(std::vector<int> classes)
    : classes_(std::move(classes)),
      counts_(classes_.size(), std::vector<std::size_t>(classes_.size(), 0)) {}

bool ConfusionMatrix::add(int true_class, int predicted_class) {
  const auto t = std::find(classes_.begin(), classes_.end(), true_class);
  const auto p = std::find(classes_.begin(), classes_.end(), predicted_class);
  if (t == classes_.end() || p == classes_.end())
    return false;
  ++counts_[t - classes_.begin()][p - classes_.begin()];
  return true;
}

std::size_t ConfusionMatrix::total() const {
  std::size_t n = 0;
  for (const auto& row : counts_)
    for (std::size_t c : row)
      n += c;
  return n;
}

double ConfusionMatrix::accuracy() const {
  std::size_t correct = 0;
  for (std::size_t i = 0; i < counts_.size(); ++i)
    correct += counts_[i][i];
  const std::size_t n = total();
  return n > 0 ? static_cast<double>(correct) / static_cast<double>(n) : 0.0;
}

double ConfusionMatrix::classAccuracy(std::size_t t) const {
  std::size_t n = 0;
  for (std::size_t c : counts_[t])
    n += c;
  return n > 0 ? static_cast<double>(counts_[t][t]) / static_cast<double>(n) : -1.0;
}

bool writeConfusionMatrixPNG(const ConfusionMatrix& m, const std::vector<std::string>& names,
                             const std::string& title, const std::string& path) {
  const int n = static_cast<int>(m.classes().size());
  const int cell = 44, left = 190, top = 70, bottom = 190;
  cv::Mat image(top + n * cell + bottom, left + n * cell + 20, CV_8UC3, cv::Scalar(255, 255, 255));
  const auto font = cv::FONT_HERSHEY_SIMPLEX;
  auto label = [&](int i) {
    return i < static_cast<int>(names.size()) && !names[i].empty()
               ? std::to_string(m.classes()[i]) + " " + names[i]
               : std::to_string(m.classes()[i]);
  };
  cv::putText(image, title, {left, 30}, font, 0.6, cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
  for (int t = 0; t < n; ++t) { // column = true class
    std::size_t column_total = 0;
    for (int p = 0; p < n; ++p)
      column_total += m.count(t, p);
    for (int p = 0; p < n; ++p) { // row = predicted class
      const double share =
          column_total > 0 ? static_cast<double>(m.count(t, p)) / column_total : 0.0;
      // White (0) to dark blue (1); the diagonal is what a perfect classifier fills.
      const cv::Scalar colour(255 - 75 * share, 255 - 200 * share, 255 - 230 * share);
      const cv::Point corner(left + t * cell, top + p * cell);
      cv::rectangle(image, cv::Rect(corner, cv::Size(cell, cell)), colour, cv::FILLED);
      cv::rectangle(image, cv::Rect(corner, cv::Size(cell, cell)), cv::Scalar(200, 200, 200));
      if (m.count(t, p) > 0) {
        char text[8];
        std::snprintf(text, sizeof text, "%.2f", share);
        cv::putText(image, text, corner + cv::Point(5, 27), font, 0.38,
                    share > 0.5 ? cv::Scalar(255, 255, 255) : cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
      }
    }
    cv::putText(image, label(t), {4, top + t * cell + 27}, font, 0.4, cv::Scalar(0, 0, 0), 1,
                cv::LINE_AA);
  }
  // Column labels, written vertically: render horizontally, rotate, paste.
  for (int t = 0; t < n; ++t) {
    cv::Mat text(cell, bottom - 10, CV_8UC3, cv::Scalar(255, 255, 255));
    cv::putText(text, label(t), {4, 27}, font, 0.4, cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
    cv::Mat rotated;
    cv::rotate(text, rotated, cv::ROTATE_90_COUNTERCLOCKWISE);
    rotated.copyTo(
        image(cv::Rect(left + t * cell, top + n * cell + 5, rotated.cols, rotated.rows)));
  }
  cv::putText(image, "rows: predicted, columns: true class (each column sums to 1)",
              {left, top - 12}, font, 0.4, cv::Scalar(80, 80, 80), 1, cv::LINE_AA);
  bool ok = false;
  try {
    ok = cv::imwrite(path, image);
  } catch (const cv::Exception&) {
    ok = false;
  }
  if (!ok)
    PCL_ERROR("[pcl::ibs::writeConfusionMatrixPNG] Cannot write '%s'.\n", path.c_str());
  return ok;
}

} // namespace ibs
} // namespace pcl
