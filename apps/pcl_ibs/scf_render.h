#pragma once
// The picture of a shape coverage feature (thesis fig. 6.10): the object(s) shaded and the
// query points coloured by one signature dimension per panel, side by side.
#include <pcl/ibs/features/shape_coverage.h>
#include <pcl/ibs/scene.h>

#include <string>
#include <vector>

namespace pcl_ibs_cli {

/** One panel per name in `dimensions` (the name of signature row k = panel k), `size` pixels
 * square, tiled left to right into `png`. A volume of points hides itself, so each panel is a
 * section: the points within 4 % of the scene's size of the vertical plane through its centre,
 * seen straight on from the side (`up` up). Colours run red (low) to blue (high) over the 2nd to
 * 98th percentile of each dimension, as in the thesis. Throws (one line) without a display or
 * if the file cannot be written. */
void renderSCF(const pcl::ibs::Scene& objects, const pcl::ibs::ShapeCoverage::Points& points,
               const Eigen::MatrixXf& signatures, const std::vector<std::string>& dimensions,
               const Eigen::Vector3f& up, int size, const std::string& png);

} // namespace pcl_ibs_cli
