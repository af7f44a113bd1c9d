#pragma once
/**
 * \file clip_description_json.h
 * A described clip as JSON: what `pcl_ibs motion describe` writes (the skeleton, the body's
 * regions, the objects, every described frame with its V^1..V^5, PFH and POS+OBJ, and the
 * keyframes), so a library user gets the same record from describeClip and selectKeyframes.
 */
#include <pcl/ibs/motion/body_model.h>
#include <pcl/ibs/motion/clip.h>
#include <pcl/ibs/motion/clip_description.h>
#include <pcl/ibs/motion/keyframes.h>
#include <pcl/ibs/motion/motion_ibs.h>

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace pcl {
namespace ibs {

/** \brief The name of an object's placement in a clip file.
 * \param[in] p the placement
 * \return "fixed", "track" or "attached". */
const char* placementName(ClipObject::Placement p);

/** \brief A clip's description as `pcl_ibs motion describe` writes it.
 * \param[in] clip_path the clip file, as the record names it
 * \param[in] clip the clip (loadClip)
 * \param[in] body its body model
 * \param[in] ibs the per-frame IBS the frames were described with
 * \param[in] frames the described frames (describeClip)
 * \param[in] keys their keyframes (selectKeyframes)
 * \param[in] key_params the keyframe threshold used
 * \param[in] frames_ms the frames' own times summed
 * \param[in] wall_ms the wall time of describing them
 * \return {"clip", "class", "skeleton", "body", "objects", "frames", "keyframes",
 * "timings_ms"}; a shape not described (NaN) is null. */
nlohmann::json clipDescriptionJson(const std::string& clip_path, const Clip& clip,
                                   const BodyModel& body, const MotionIBS& ibs,
                                   const std::vector<FrameDescription>& frames,
                                   const KeyframeSelection& keys,
                                   const KeyframeParameters& key_params, double frames_ms,
                                   double wall_ms);

} // namespace ibs
} // namespace pcl
