#pragma once
/**
 * \file hierarchy_picture.h
 * The picture of a scene hierarchy (thesis fig. 4.4): one panel per level, every object drawn
 * in the colour of the community it belongs to at that level.
 */
#include <pcl/ibs/analysis/scene_hierarchy.h>
#include <pcl/ibs/scene.h>

#include <Eigen/Core>

#include <string>

namespace pcl {
namespace ibs {

/** \brief Renders the levels off screen, up to four panels a row, into a PNG.
 * \param[in] scene the scene
 * \param[in] hierarchy its hierarchy (buildHierarchy)
 * \param[in] png the file
 * \param[in] view the direction toward the camera (zero: defaultViewDirection of the scene's up)
 * \param[in] panel_width a panel's width in pixels
 * \param[in] panel_height a panel's height in pixels
 * \throws std::runtime_error (one line) without a display or if the image cannot be written. */
void writeHierarchyPicture(const pcl::ibs::Scene& scene, const pcl::ibs::Hierarchy& hierarchy,
                           const std::string& png,
                           const Eigen::Vector3f& view = Eigen::Vector3f::Zero(),
                           int panel_width = 480, int panel_height = 360);

} // namespace ibs
} // namespace pcl
