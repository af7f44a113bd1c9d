#pragma once
/**
 * \file motion_distance.h
 * The distance of two clips (thesis 5.4.2): DTW between their keyframe sequences with a frame
 * distance as the cost. The thesis's is d_relation (eq. 5.3, MULTI+PFH); its baselines in 5.5.3
 * are PFH alone and POS+OBJ, and d_multi alone (MULTI, 5.5.2) completes the set.
 */
#include <pcl/ibs/motion/clip_description.h>
#include <pcl/ibs/motion/dynamic_time_warping.h>
#include <pcl/ibs/motion/motion_ibs.h>

#include <string>
#include <vector>

namespace pcl {
namespace ibs {

/** The frame distances of thesis 5.5. */
enum class FrameMeasure {
  Relation, ///< "multi+pfh": d_relation, eq. 5.3 (the thesis's)
  Multi,    ///< "multi": d_multi, eq. 5.2
  Shape,    ///< "pfh": d_PFH, the IBS shape descriptor alone
  PosObj    ///< "pos+obj": L1 of joint positions and the interacted object's centre (root frame)
};

/** "multi+pfh", "multi", "pfh", "pos+obj". */
const char* frameMeasureName(FrameMeasure measure);
/** The measure of a name of frameMeasureName. \throws std::invalid_argument naming the choices. */
FrameMeasure parseFrameMeasure(const std::string& name);

struct MotionDistanceParameters {
  FrameMeasure measure = FrameMeasure::Relation;
  /** w1, w2 and w_r (d_relation; RelationDistanceParameters::multi also serves Multi). */
  RelationDistanceParameters relation;
  DTWParameters dtw;
};

/** The distance of two described frames by \a measure. NaN (Relation, Shape) if either frame's
 * shape descriptor is NaN. \throws std::invalid_argument for vectors of different sizes. */
double frameDistance(const FrameDescription& a, const FrameDescription& b,
                     const MotionDistanceParameters& params = {});

/** DTW between the keyframes \a keys_a of \a a and \a keys_b of \a b (indices into the frames,
 * in time order; KeyframeSelection::indices), the frame distance as the cost. The path's cells
 * are positions in keys_a and keys_b.
 * \throws std::invalid_argument for no keyframe, an index out of range, or a frame distance that
 * is not finite (an undescribed shape: the message names both frames). */
DTWResult motionDistance(const std::vector<FrameDescription>& a,
                         const std::vector<std::size_t>& keys_a,
                         const std::vector<FrameDescription>& b,
                         const std::vector<std::size_t>& keys_b,
                         const MotionDistanceParameters& params = {});

} // namespace ibs
} // namespace pcl
