#pragma once
// A line chart as a PNG (OpenCV): named series over a shared x axis, axes with ticks, a legend.
// For the curves the reports draw (precision-recall per measure).
#include <string>
#include <vector>

namespace pcl_ibs_cli {

struct PlotSeries {
  std::string name;
  std::vector<double> x, y;
  bool dashed = false;
};

struct LinePlot {
  std::string title, x_label, y_label;
  double x_min = 0.0, x_max = 1.0, y_min = 0.0, y_max = 1.0;
  std::vector<PlotSeries> series;
};

/** Draws the plot (width x height pixels) to `png`; throws (one line) if it cannot be written. */
void writeLinePlot(const LinePlot& plot, const std::string& png, int width = 760, int height = 520);

} // namespace pcl_ibs_cli
