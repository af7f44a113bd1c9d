#pragma once
/**
 * \file synthesis_render.h
 * Pictures of whole scenes (synthesized ones, thesis 6.4): one panel per scene, its objects
 * shaded in their own colours, a legend naming each object, a title; and a sheet of panels side
 * by side.
 */
#include <pcl/ibs/scene.h>

#include <opencv2/core.hpp>

#include <string>
#include <vector>

namespace pcl {
namespace ibs {

/** \brief One panel of a scene. Needs a display.
 * \param[in] scene the scene
 * \param[in] title the caption at the bottom
 * \param[in] view the direction toward the camera (zero: a raised three-quarter view about the
 * scene's up)
 * \param[in] size the panel's side in pixels
 * \param[in] unframed the name of an object drawn but not framed (a scan's table, a metre
 * across, would leave the boxes on it a few pixels); empty: frame every object
 * \return the panel, BGR. */
cv::Mat renderSynthesizedScene(const pcl::ibs::Scene& scene, const std::string& title,
                               const Eigen::Vector3f& view, int size,
                               const std::string& unframed = "");

/** \brief Panels side by side into one PNG (nothing is written for no panel).
 * \param[in] panels images of one height
 * \param[in] png the file
 * \throws std::runtime_error if it cannot be written. */
void writeSheet(const std::vector<cv::Mat>& panels, const std::string& png);

} // namespace ibs
} // namespace pcl
