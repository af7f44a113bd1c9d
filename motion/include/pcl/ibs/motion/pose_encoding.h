#pragma once
/**
 * \file pose_encoding.h
 * The inverse of forward kinematics' local step: BVH channel values from each joint's frame
 * relative to its parent, so that a pose made by hand or by inverse kinematics (issue 19, item 5:
 * generated clips) becomes a frame of a Motion. A joint's rotation R = R_1 R_2 R_3 over its three
 * rotation channels (Tait-Bryan angles in channel order, Eigen's eulerAngles); its position
 * channels take the translation less the offset.
 */
#include <pcl/ibs/motion/skeleton.h>

#include <Eigen/Geometry>

#include <vector>

namespace pcl {
namespace ibs {

/** Writes joint's channels (values[joint.first_channel ...]) so that its frame relative to its
 * parent is \a parent_from_joint (file units and axes).
 * \throws std::invalid_argument (one line) if the joint cannot hold it: rotation channels other
 * than three distinct axes (or none, for no rotation), or a rotation or a translation off the
 * offset along an axis it has no channel for (beyond 1e-4 of a unit or of the rotation's
 * entries). */
void encodeJoint(const Joint& joint, const Eigen::Isometry3f& parent_from_joint, float* values);

/** A frame's channel values (skeleton.channel_count) from every joint's parent_from_joint (file
 * units; the root's relative to the file's origin), Skeleton::joints order.
 * \throws std::invalid_argument for a count that is not one per joint, or what encodeJoint
 * throws. */
std::vector<float> encodePose(const Skeleton& skeleton,
                              const std::vector<Eigen::Isometry3f>& parent_from_joint);

} // namespace ibs
} // namespace pcl
