#pragma once
/**
 * \file motion_frame_render.h
 * One frame of an interaction clip as thesis fig. 5.8 shows it: the character's body (its
 * capsule samples), the objects, and the IBS between body and objects, each polygon in the
 * colour of the body region its body sample belongs to (legend: region and its share of V).
 */
#include <pcl/ibs/motion/body_model.h>
#include <pcl/ibs/motion/clip.h>
#include <pcl/ibs/motion/motion_ibs.h>

#include <opencv2/core.hpp>

#include <cstddef>

namespace pcl {
namespace ibs {

/** \brief What renderMotionFrame draws. */
struct MotionFrameRenderParameters {
  int level = 2;    ///< body region level 1..kBodyLevels that colours the IBS
  int width = 1000; ///< image width in pixels
  int height = 800; ///< image height in pixels
};

/** \brief Renders one frame of a clip off screen.
 * \param[in] clip the clip
 * \param[in] body the body model the frame's IBS was computed with
 * \param[in] frame the frame's IBS (MotionIBS::compute), its polygon_regions filled
 * \param[in] params region level and image size
 * \return the picture, BGR.
 * \throws std::runtime_error (one line) without a display. */
cv::Mat renderMotionFrame(const Clip& clip, const BodyModel& body, const FrameIBS& frame,
                          const MotionFrameRenderParameters& params = {});

} // namespace ibs
} // namespace pcl
