#pragma once
/**
 * \file forward_kinematics.h
 * Joint frames of a BVH frame in the project's world: metres, z up (the Scene convention, so a
 * clip's body and objects meet the IBS and everything above it like any scene).
 *
 * BVH convention: a joint's frame relative to its parent is translate(offset + position
 * channels) * R_1 * R_2 * R_3, the rotations about the axes of its rotation channels in file
 * order (degrees). The root's offset is normally 0, so its position channels are its place; a
 * non-root joint with position channels moves by them from its offset.
 */
#include <pcl/ibs/motion/skeleton.h>

#include <Eigen/Geometry>

#include <vector>

namespace pcl {
namespace ibs {

struct PoseParameters {
  /** Metres per file unit (CMU's cgspeed conversion: 0.056444 = 1/0.45 inch; clip files state
   * their own). */
  float unit = 1.f;
  /** The file's up axis (BVH files are normally y up); it becomes +z of the world. */
  Eigen::Vector3f up = Eigen::Vector3f::UnitY();
};

/** Joint frames in metres, one per joint (Skeleton::joints order). */
using JointFrames = std::vector<Eigen::Isometry3f>;

/** The rigid change from the file's axes to the world's (up -> +z); with the unit it maps a
 * file point p to worldFromFile(params) * (unit * p).
 * \throws std::invalid_argument if up is zero or not finite. */
Eigen::Isometry3f worldFromFile(const PoseParameters& params);

/** Joint frames of frame \a frame: world_from_joint for every joint (its origin is the joint's
 * position, its axes the joint's rotated axes; points of a bone in joint coordinates, metres).
 * \throws std::out_of_range if frame >= motion.frameCount(); std::invalid_argument for a bad
 * unit or up. */
void jointFrames(const Motion& motion, std::size_t frame, const PoseParameters& params,
                 JointFrames& out);

/** The same from explicit channel values (skeleton.channel_count numbers, file order). */
void jointFrames(const Skeleton& skeleton, const float* values, const PoseParameters& params,
                 JointFrames& out);

/** The world position of joint j's End Site under its joint frame (metres). */
Eigen::Vector3f endSitePosition(const Skeleton& skeleton, std::size_t joint,
                                const JointFrames& frames, const PoseParameters& params);

} // namespace ibs
} // namespace pcl
