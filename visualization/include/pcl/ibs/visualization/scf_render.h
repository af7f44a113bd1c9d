#pragma once
/**
 * \file scf_render.h
 * The picture of a shape coverage feature (thesis fig. 6.10): the object(s) shaded and the
 * query points coloured by one signature dimension per panel, side by side.
 */
#include <pcl/ibs/features/shape_coverage.h>
#include <pcl/ibs/scene.h>

#include <string>
#include <vector>

namespace pcl {
namespace ibs {

/** \brief Renders one panel per signature dimension, tiled left to right into a PNG.
 *
 * A volume of points hides itself, so each panel is a section: the points within 4 % of the
 * scene's size of the vertical plane through its centre, seen straight on from the side.
 * Colours run red (low) to blue (high) over the 2nd to 98th percentile of each dimension, as in
 * the thesis.
 * \param[in] objects the object(s) the feature describes
 * \param[in] points the query points
 * \param[in] signatures one column per point (ShapeCoverage::compute)
 * \param[in] dimensions the caption of signature row k = panel k, one per panel
 * \param[in] up the scene's up axis
 * \param[in] size a panel's side in pixels
 * \param[in] png the file
 * \throws std::runtime_error (one line) without a display or if the file cannot be written. */
void renderSCF(const pcl::ibs::Scene& objects, const pcl::ibs::ShapeCoverage::Points& points,
               const Eigen::MatrixXf& signatures, const std::vector<std::string>& dimensions,
               const Eigen::Vector3f& up, int size, const std::string& png);

} // namespace ibs
} // namespace pcl
