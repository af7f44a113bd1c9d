#pragma once
// The picture of a scene hierarchy (thesis fig. 4.4): one panel per level, every object drawn in
// the colour of the community it belongs to at that level.
#include <pcl/ibs/analysis/scene_hierarchy.h>
#include <pcl/ibs/scene.h>

#include <Eigen/Core>

#include <string>

namespace pcl_ibs_cli {

/** Renders the panels (panel_width x panel_height each, up to four a row) off screen, seen from
 * `view` (toward the camera; zero: defaultViewDirection of the scene's up), and writes them to
 * `png`; throws (one line) without a display or if the image cannot be written. */
void writeHierarchyPicture(const pcl::ibs::Scene& scene, const pcl::ibs::Hierarchy& hierarchy,
                           const std::string& png,
                           const Eigen::Vector3f& view = Eigen::Vector3f::Zero(),
                           int panel_width = 480, int panel_height = 360);

} // namespace pcl_ibs_cli
