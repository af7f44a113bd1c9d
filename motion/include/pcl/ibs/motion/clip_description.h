#pragma once
/**
 * \file clip_description.h
 * What `pcl_ibs motion describe` reports, per frame of a range: the correspondence vectors V^r,
 * the IBS shape descriptor (the PFH of eq. 5.3), POS+OBJ,
 * the Betti numbers of the body's IBS (thesis 3.3; ch. 5 leaves them out of its distance because
 * mocap bodies penetrate objects, but they say whether the interaction encloses anything), the
 * IBS's size and what the frame cost. Frames are independent, so a range is computed in parallel
 * (parallelFor); each frame's IBS is dropped once described, so memory does not grow with the
 * clip.
 */
#include <pcl/ibs/betti_numbers.h>
#include <pcl/ibs/motion/motion_ibs.h>

#include <functional>
#include <limits>
#include <vector>

namespace pcl {
namespace ibs {

struct FrameDescription {
  std::size_t frame = 0;
  CorrespondenceVectors V;
  /** The body IBS's shape descriptor (FrameIBS::shape) and POS+OBJ (MotionIBS::posObj). */
  Eigen::VectorXf shape, pos_obj;
  /** Of the polygons between the body and the objects. */
  BettiNumbers betti;
  std::size_t polygons = 0;  ///< body-object polygons
  std::size_t samples = 0;   ///< samples the IBS was computed from (refinement's included)
  double raw_weight = 0.0;   ///< FrameIBS::raw_weight
  double milliseconds = 0.0; ///< wall time of the frame (IBS, weights, Betti numbers)
};

struct ClipDescriptionParameters {
  /** Frames [first, last) every step-th; last is clamped to the clip's frames. */
  std::size_t first = 0;
  std::size_t last = std::numeric_limits<std::size_t>::max();
  std::size_t step = 1;
  /** Threads over frames (0: every core). */
  unsigned threads = 0;
};

/** Describe the frames of a range, in frame order. \a progress (optional) is called with the
 * frames done so far and the total, from any thread, one call at a time.
 * \throws std::invalid_argument for an empty range or step 0; what MotionIBS::compute throws. */
std::vector<FrameDescription>
describeClip(const MotionIBS& ibs, std::size_t frames, const ClipDescriptionParameters& params,
             const std::function<void(std::size_t, std::size_t)>& progress = {});

} // namespace ibs
} // namespace pcl
