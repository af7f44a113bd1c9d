#include <pcl/ibs/visualization/line_plot.h>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cstdio>
#include <stdexcept>

namespace pcl {
namespace ibs {
namespace {

cv::Scalar seriesColour(std::size_t k) {
  // ColorBrewer Set1 (BGR).
  static const cv::Scalar palette[] = {{28, 26, 228},   {184, 126, 55}, {74, 175, 77},
                                       {163, 78, 152},  {0, 127, 255},  {40, 86, 166},
                                       {191, 129, 247}, {102, 102, 102}};
  return palette[k % (sizeof(palette) / sizeof(palette[0]))];
}

void dashedLine(cv::Mat& image, cv::Point a, cv::Point b, const cv::Scalar& c) {
  const double length = cv::norm(b - a);
  const int dashes = std::max(1, static_cast<int>(length / 8.0));
  for (int k = 0; k < dashes; k += 2) {
    const cv::Point p = a + (b - a) * (static_cast<double>(k) / dashes);
    const cv::Point q = a + (b - a) * (std::min(1.0, static_cast<double>(k + 1) / dashes));
    cv::line(image, p, q, c, 2, cv::LINE_AA);
  }
}

} // namespace

void writeLinePlot(const LinePlot& plot, const std::string& png, int width, int height) {
  const int left = 70, right = 220, top = 50, bottom = 60;
  cv::Mat image(height, width, CV_8UC3, cv::Scalar(255, 255, 255));
  const auto x = [&](double v) {
    return left +
           static_cast<int>((v - plot.x_min) / (plot.x_max - plot.x_min) * (width - left - right));
  };
  const auto y = [&](double v) {
    return height - bottom -
           static_cast<int>((v - plot.y_min) / (plot.y_max - plot.y_min) * (height - top - bottom));
  };
  const cv::Scalar black(0, 0, 0), grid(225, 225, 225);
  for (int t = 0; t <= 5; ++t) {
    const double fx = plot.x_min + (plot.x_max - plot.x_min) * t / 5.0;
    const double fy = plot.y_min + (plot.y_max - plot.y_min) * t / 5.0;
    cv::line(image, {x(fx), top}, {x(fx), height - bottom}, grid, 1);
    cv::line(image, {left, y(fy)}, {width - right, y(fy)}, grid, 1);
    char label[32];
    std::snprintf(label, sizeof label, "%.1f", fx);
    cv::putText(image, label, {x(fx) - 10, height - bottom + 20}, cv::FONT_HERSHEY_SIMPLEX, 0.45,
                black, 1, cv::LINE_AA);
    std::snprintf(label, sizeof label, "%.1f", fy);
    cv::putText(image, label, {left - 35, y(fy) + 5}, cv::FONT_HERSHEY_SIMPLEX, 0.45, black, 1,
                cv::LINE_AA);
  }
  cv::line(image, {left, height - bottom}, {width - right, height - bottom}, black, 1, cv::LINE_AA);
  cv::line(image, {left, height - bottom}, {left, top}, black, 1, cv::LINE_AA);
  cv::putText(image, plot.x_label, {(left + width - right) / 2 - 30, height - 18},
              cv::FONT_HERSHEY_SIMPLEX, 0.55, black, 1, cv::LINE_AA);
  cv::putText(image, plot.y_label, {8, top - 12}, cv::FONT_HERSHEY_SIMPLEX, 0.55, black, 1,
              cv::LINE_AA);
  int baseline = 0;
  const int title_width =
      cv::getTextSize(plot.title, cv::FONT_HERSHEY_SIMPLEX, 0.6, 1, &baseline).width;
  cv::putText(image, plot.title, {(left + width - right - title_width) / 2, 22},
              cv::FONT_HERSHEY_SIMPLEX, 0.6, black, 1, cv::LINE_AA);
  for (std::size_t s = 0; s < plot.series.size(); ++s) {
    const PlotSeries& series = plot.series[s];
    const cv::Scalar c = seriesColour(s);
    for (std::size_t i = 1; i < std::min(series.x.size(), series.y.size()); ++i) {
      const cv::Point a(x(series.x[i - 1]), y(series.y[i - 1])), b(x(series.x[i]), y(series.y[i]));
      if (series.dashed)
        dashedLine(image, a, b, c);
      else
        cv::line(image, a, b, c, 2, cv::LINE_AA);
    }
    const int ly = top + 22 * static_cast<int>(s);
    if (series.dashed)
      dashedLine(image, {width - right + 12, ly}, {width - right + 42, ly}, c);
    else
      cv::line(image, {width - right + 12, ly}, {width - right + 42, ly}, c, 2, cv::LINE_AA);
    cv::putText(image, series.name, {width - right + 48, ly + 5}, cv::FONT_HERSHEY_SIMPLEX, 0.45,
                black, 1, cv::LINE_AA);
  }
  if (!cv::imwrite(png, image))
    throw std::runtime_error("cannot write '" + png + "'");
}

} // namespace ibs
} // namespace pcl
