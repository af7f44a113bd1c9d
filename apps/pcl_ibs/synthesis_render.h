#pragma once
// Pictures of synthesized scenes: one panel per scene (its objects shaded in their own colours,
// a legend naming each object's mesh, a title), and a sheet of panels side by side.
#include <pcl/ibs/scene.h>

#include <opencv2/core.hpp>

#include <string>
#include <vector>

namespace pcl_ibs_cli {

/** The scene seen from `view` (a direction toward the camera; zero: a raised three-quarter
 * view about the scene's up), `size` pixels square, with `title` on top. Needs a display.
 * Framed on every object but `unframed` (a scan's table, a metre across, would leave the boxes
 * on it a few pixels; it is drawn, cut by the frame). */
cv::Mat renderSynthesizedScene(const pcl::ibs::Scene& scene, const std::string& title,
                               const Eigen::Vector3f& view, int size,
                               const std::string& unframed = "");

/** Panels side by side into one PNG. \throws std::runtime_error if it cannot be written. */
void writeSheet(const std::vector<cv::Mat>& panels, const std::string& png);

} // namespace pcl_ibs_cli
