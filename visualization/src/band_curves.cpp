#include <pcl/ibs/visualization/band_curves.h>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cstdio>
#include <stdexcept>

namespace pcl {
namespace ibs {

void writeBandCurves(const std::vector<int>& bands, const std::vector<Eigen::VectorXd>& diff,
                     const std::string& title, const std::string& png) {
  const int w = 900, h = 560, left = 80, right = 150, top = 50, bottom = 60;
  cv::Mat image(h, w, CV_8UC3, cv::Scalar(255, 255, 255));
  double top_value = 1e-6;
  for (const auto& d : diff)
    top_value = std::max(top_value, d.maxCoeff());
  const auto x = [&](double b) {
    return left + static_cast<int>((b - bands.front()) / (bands.back() - bands.front()) *
                                   (w - left - right));
  };
  const auto y = [&](double v) {
    return h - bottom - static_cast<int>(v / top_value * (h - top - bottom));
  };
  cv::line(image, {left, h - bottom}, {w - right, h - bottom}, {0, 0, 0}, 1, cv::LINE_AA);
  cv::line(image, {left, h - bottom}, {left, top}, {0, 0, 0}, 1, cv::LINE_AA);
  for (int b : bands)
    if (b % 4 == 0 || b == bands.front())
      cv::putText(image, std::to_string(b), {x(b) - 8, h - bottom + 20}, cv::FONT_HERSHEY_SIMPLEX,
                  0.45, {0, 0, 0}, 1, cv::LINE_AA);
  for (int t = 0; t <= 4; ++t) {
    char label[32];
    std::snprintf(label, sizeof label, "%.3f", top_value * t / 4);
    cv::putText(image, label, {8, y(top_value * t / 4) + 5}, cv::FONT_HERSHEY_SIMPLEX, 0.45,
                {0, 0, 0}, 1, cv::LINE_AA);
  }
  cv::putText(image, "bandwidth B", {w / 2 - 60, h - 15}, cv::FONT_HERSHEY_SIMPLEX, 0.55, {0, 0, 0},
              1, cv::LINE_AA);
  cv::putText(image, title, {left, 30}, cv::FONT_HERSHEY_SIMPLEX, 0.65, {0, 0, 0}, 1, cv::LINE_AA);
  const int dims = static_cast<int>(diff.front().size());
  for (int k = 0; k < dims; ++k) {
    cv::Mat1b in(1, 1, static_cast<std::uint8_t>(255 * k / std::max(1, dims - 1)));
    cv::Mat3b colour;
    cv::applyColorMap(in, colour, cv::COLORMAP_TURBO);
    const cv::Scalar c(colour(0, 0)[0], colour(0, 0)[1], colour(0, 0)[2]);
    for (std::size_t i = 1; i < bands.size(); ++i)
      cv::line(image, {x(bands[i - 1]), y(diff[i - 1][k])}, {x(bands[i]), y(diff[i][k])}, c, 2,
               cv::LINE_AA);
    cv::line(image, {w - right + 15, top + 22 * k}, {w - right + 45, top + 22 * k}, c, 2);
    cv::putText(image, "dim " + std::to_string(k + 1), {w - right + 52, top + 22 * k + 5},
                cv::FONT_HERSHEY_SIMPLEX, 0.45, {0, 0, 0}, 1, cv::LINE_AA);
  }
  if (!cv::imwrite(png, image))
    throw std::runtime_error("cannot write '" + png + "'");
}

} // namespace ibs
} // namespace pcl
