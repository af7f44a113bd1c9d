#pragma once
/**
 * \file inverse_kinematics.h
 * Two-bone inverse kinematics on a posed skeleton (issue 19, item 5: generated clips reach for
 * an object's contact points): turn joints a and b of a chain a -> b -> c (shoulder, elbow,
 * wrist; hip, knee, ankle) so that c's origin reaches a target, the bend in the plane of a, the
 * target and a pole point (where the elbow or knee should point). Analytic: the law of cosines
 * places b, the least rotation of each bone gives its joint's new frame, and everything below a
 * moves with it (the hand keeps its orientation relative to the forearm).
 */
#include <pcl/ibs/motion/forward_kinematics.h>
#include <pcl/ibs/motion/skeleton.h>

namespace pcl {
namespace ibs {

struct TwoBoneIKParameters {
  /** The chain is stretched to at most this share of its length: a straight chain has no bend
   * plane, and a bend this small keeps the pole's side. */
  float max_extension = 0.999f;
};

/** Moves \a frames (world_from_joint of every joint, as jointFrames gives them) so that joint
 * \a c's origin is at \a target, or as near as the bones reach (toward it). Returns the distance
 * left between c and the target (0 when reached, up to float error).
 * \throws std::invalid_argument unless b is a child of a and c of b, or if the pole lies on the
 * line from a to the target, or a bone has no length. */
float reachTwoBone(const Skeleton& skeleton, JointFrames& frames, int a, int b, int c,
                   const Eigen::Vector3f& target, const Eigen::Vector3f& pole,
                   const TwoBoneIKParameters& params = {});

} // namespace ibs
} // namespace pcl
