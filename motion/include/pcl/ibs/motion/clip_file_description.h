#pragma once
/**
 * \file clip_file_description.h
 * A clip file described as `pcl_ibs motion describe` describes it (thesis 5.3.2, 5.4.1): the
 * clip loaded, the body model of its skeleton (the skeleton's own bone regions), the per-frame
 * IBS between body and objects, the frames of a range described in parallel, and the keyframes
 * chosen among them. What clipDescriptionJson (clip_description_json.h) records.
 */
#include <pcl/ibs/motion/body_model.h>
#include <pcl/ibs/motion/clip.h>
#include <pcl/ibs/motion/clip_description.h>
#include <pcl/ibs/motion/keyframes.h>
#include <pcl/ibs/motion/motion_ibs.h>

#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace pcl {
namespace ibs {

/** \brief A described clip file: what describeClipFile made and found. */
struct ClipFileDescription {
  std::shared_ptr<const Clip> clip;     ///< the clip as loaded
  BodyModel::ConstPtr body;             ///< the body model of its skeleton
  std::shared_ptr<const MotionIBS> ibs; ///< the per-frame IBS of body and objects
  std::vector<FrameDescription> frames; ///< the range's frames, in frame order
  KeyframeSelection keyframes;          ///< chosen among `frames`
  double frames_ms = 0.0;               ///< the frames' own times, summed over the threads
};

/** \brief Loads a clip file and describes the frames of a range, then chooses keyframes.
 * \param[in] path the clip file (clip.h)
 * \param[in] body the body model's parameters; its regions are replaced by the clip skeleton's
 * (boneRegionsFor)
 * \param[in] ibs the per-frame IBS's parameters
 * \param[in] range the frames described, and the threads
 * \param[in] keys how keyframes are chosen
 * \param[in] progress optional: frames done and their total, one call at a time
 * \return the description.
 * \throws what loadClip, BodyModel and describeClip throw (one line). */
ClipFileDescription
describeClipFile(const std::string& path, BodyModelParameters body, const MotionIBSParameters& ibs,
                 const ClipDescriptionParameters& range, const KeyframeParameters& keys,
                 const std::function<void(std::size_t, std::size_t)>& progress = {});

} // namespace ibs
} // namespace pcl
