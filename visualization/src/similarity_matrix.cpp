#include <pcl/ibs/visualization/similarity_matrix.h>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <stdexcept>

namespace pcl {
namespace ibs {

namespace {

/** Items in class order (then their own order). */
std::vector<std::size_t> byClass(const std::vector<std::string>& labels) {
  std::vector<std::size_t> order(labels.size());
  for (std::size_t i = 0; i < order.size(); ++i)
    order[i] = i;
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return labels[a] < labels[b]; });
  return order;
}

} // namespace

void writeSimilarityMatrix(const Eigen::MatrixXd& d, const std::vector<std::string>& labels,
                           const std::string& title, const std::string& png) {
  const std::vector<std::size_t> order = byClass(labels);
  const int n = static_cast<int>(order.size());
  const int cell = std::max(4, 640 / std::max(n, 1)), margin = 150, top = 40;
  const double max = d.maxCoeff() > 0.0 ? d.maxCoeff() : 1.0;
  cv::Mat grey(n * cell, n * cell, CV_8UC1);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      grey(cv::Rect(j * cell, i * cell, cell, cell))
          .setTo(cv::Scalar(255.0 * (1.0 - d(order[i], order[j]) / max)));
  cv::Mat colour;
  cv::applyColorMap(grey, colour, cv::COLORMAP_VIRIDIS);
  cv::Mat sheet(n * cell + top + 10, n * cell + margin + 10, CV_8UC3, cv::Scalar(255, 255, 255));
  colour.copyTo(sheet(cv::Rect(margin, top, n * cell, n * cell)));
  cv::putText(sheet, title, cv::Point(10, 25), cv::FONT_HERSHEY_SIMPLEX, 0.6, cv::Scalar(0, 0, 0),
              1, cv::LINE_AA);
  for (int i = 0; i <= n; ++i) {
    if (i < n && i > 0 && labels[order[i]] == labels[order[i - 1]])
      continue;
    const int at = i * cell;
    cv::line(sheet, cv::Point(margin, top + at), cv::Point(margin + n * cell, top + at),
             cv::Scalar(255, 255, 255), 1);
    cv::line(sheet, cv::Point(margin + at, top), cv::Point(margin + at, top + n * cell),
             cv::Scalar(255, 255, 255), 1);
    if (i < n) {
      int end = i;
      while (end < n && labels[order[end]] == labels[order[i]])
        ++end;
      cv::putText(sheet, labels[order[i]], cv::Point(5, top + (i + end) * cell / 2 + 5),
                  cv::FONT_HERSHEY_SIMPLEX, 0.45, cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
    }
  }
  if (!cv::imwrite(png, sheet))
    throw std::runtime_error("cannot write '" + png + "'");
}

} // namespace ibs
} // namespace pcl
