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

/** \brief The pictures of a synthesis run (`pcl_ibs synthesize --render`): each result scene's
 * panel beside its file (result_NN.json -> result_NN.png) and one sheet, the example's panel
 * beside the first five results'. Needs a display.
 * \param[in] example_file the example as a scene file (a scan's: the one writeScanExampleScene
 * wrote)
 * \param[in] result_files the ranked results' scene files, best first
 * \param[in] titles one caption per result file
 * \param[in] view the direction toward the camera (zero: renderSynthesizedScene's default)
 * \param[in] unframed an object drawn but not framed (a scan's support); empty: none
 * \param[in] overview_png the sheet's file
 * \throws SceneError if a scene cannot be read, std::runtime_error if a picture cannot be
 * written or there is no display. */
void writeSynthesisPictures(const std::string& example_file,
                            const std::vector<std::string>& result_files,
                            const std::vector<std::string>& titles, const Eigen::Vector3f& view,
                            const std::string& unframed, const std::string& overview_png);

} // namespace ibs
} // namespace pcl
