#pragma once
// The line plot lives in the visualization module (pcl/ibs/visualization/line_plot.h); this
// name keeps the reports that include it building unchanged.
#include <pcl/ibs/visualization/line_plot.h>

namespace pcl_ibs_cli {
using pcl::ibs::LinePlot;
using pcl::ibs::PlotSeries;
using pcl::ibs::writeLinePlot;
} // namespace pcl_ibs_cli
