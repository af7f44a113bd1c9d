#pragma once
/**
 * \file clip.h
 * An interaction clip: a BVH motion and the objects the character interacts with, each a mesh or
 * a cloud with a rigid pose per frame: fixed in the world, read from a track, or attached to a
 * joint. One JSON file names them:
 *
 *     {"skeleton": "clip.bvh", "unit": 0.056444, "up": [0, 1, 0], "class": "carry",
 *      "objects": [{"name": "ladder", "mesh": "ladder.obj", "transform": [16 numbers]},
 *                  {"name": "ball", "cloud": "ball.pcd", "track": "ball_track.json"},
 *                  {"name": "stick", "mesh": "stick.obj",
 *                   "attach": {"joint": "RightHand", "transform": [16 numbers]}}]}
 *
 * Paths are relative to the clip file. unit (metres per file unit, default 1) and up (the file's
 * up axis, default y as in BVH) hold for the skeleton, the meshes and every transform: objects
 * are placed in the BVH file's frame, and the whole clip then goes to the world of
 * forward_kinematics.h (metres, z up). A transform is a row-major 4x4 and must be rigid (scale
 * the mesh file instead); without one an object has the identity. A track file is
 * {"poses": [{"frame": 0, "transform": [16 numbers]}, ...]}: frames increasing from 0, each pose
 * held until the next key. An attached object's transform places it in the joint's coordinates
 * (the joint's axes are the file's in the rest pose). "class" is optional (ground truth for
 * evaluation only).
 */
#include <pcl/ibs/motion/forward_kinematics.h>
#include <pcl/ibs/motion/skeleton.h>

#include <pcl/PolygonMesh.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace pcl {
namespace ibs {

/** A clip could not be read. what() is one line naming the file. */
class ClipError : public std::runtime_error {
public:
  using std::runtime_error::runtime_error;
};

struct ClipObject {
  enum class Placement { Fixed, Track, Attached };

  std::string name;
  /** The geometry in the object's own frame, in metres: a mesh or a cloud (the other is null). */
  pcl::PolygonMesh::Ptr mesh;
  pcl::PointCloud<pcl::PointXYZ>::Ptr cloud;

  Placement placement = Placement::Fixed;
  /** Fixed: world_from_object. Attached: joint_from_object (metres). */
  Eigen::Isometry3f transform = Eigen::Isometry3f::Identity();
  /** Attached: the joint's index in the skeleton. */
  int joint = -1;
  /** Track: (first frame, world_from_object) keys, frames increasing from 0. */
  std::vector<std::pair<std::size_t, Eigen::Isometry3f>> track;
};

struct Clip {
  /** The clip file. */
  std::string source;
  Motion motion;
  /** unit and up of the clip file: use them for jointFrames. */
  PoseParameters pose;
  std::vector<ClipObject> objects;
  /** "class" of the file, or empty. */
  std::string label;

  /** world_from_object of object i at a frame whose joint frames are \a frames (needed by
   * attached objects). \throws std::out_of_range for a bad index, or a track (built in code)
   * with no key at or before the frame. */
  Eigen::Isometry3f objectPose(std::size_t i, std::size_t frame, const JointFrames& frames) const;
};

/** Read a clip file, its BVH, meshes, clouds and tracks.
 * \throws ClipError (one line) for a missing or malformed file, a bad BVH (its BVHError's line
 * follows), an object with no or two geometries, no or two placements, a non-rigid transform, an
 * unknown joint, a track that does not start at frame 0, repeats or goes back in frames, or names
 * a frame the motion does not have, duplicate object names, or a non-positive unit. */
Clip loadClip(const std::string& path);

} // namespace ibs
} // namespace pcl
