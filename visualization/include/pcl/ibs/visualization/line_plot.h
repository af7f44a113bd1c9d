#pragma once
/**
 * \file line_plot.h
 * A line chart as a PNG (OpenCV): named series over a shared x axis, axes with ticks, a legend.
 * For the curves the reports draw (precision-recall per measure).
 */
#include <string>
#include <vector>

namespace pcl {
namespace ibs {

/** \brief One curve of a plot. */
struct PlotSeries {
  std::string name;      ///< its legend text
  std::vector<double> x; ///< abscissae
  std::vector<double> y; ///< ordinates, one per abscissa
  bool dashed = false;   ///< drawn dashed (a baseline)
};

/** \brief A plot: its labels, axis ranges and curves. */
struct LinePlot {
  std::string title;              ///< over the plot
  std::string x_label;            ///< under the x axis
  std::string y_label;            ///< over the y axis
  double x_min = 0.0;             ///< left end of the x axis
  double x_max = 1.0;             ///< right end of the x axis
  double y_min = 0.0;             ///< bottom of the y axis
  double y_max = 1.0;             ///< top of the y axis
  std::vector<PlotSeries> series; ///< the curves, in the palette's order
};

/** \brief Draws the plot to a PNG.
 * \param[in] plot the plot
 * \param[in] png the file
 * \param[in] width image width in pixels
 * \param[in] height image height in pixels
 * \throws std::runtime_error (one line) if it cannot be written. */
void writeLinePlot(const LinePlot& plot, const std::string& png, int width = 760, int height = 520);

} // namespace ibs
} // namespace pcl
