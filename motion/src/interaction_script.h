#pragma once
// The machinery behind InteractionClipGenerator (private to motion/): a script of key poses in
// the character's coordinates (x forward, y left, z up, the floor at z = 0, the character's
// feet about the origin), the objects' key poses, and the rig that poses a frame of it.
#include <pcl/ibs/motion/interaction_clip_generator.h>

#include <array>
#include <random>

namespace pcl {
namespace ibs {
namespace detail {

/** Where a wrist goes: a point off its shoulder (character axes: a free arm) or a point of an
 * object (its frame: a grasp), evaluated at the frame, so both follow what they are tied to. */
struct WristAnchor {
  enum class Kind { Shoulder, Object } kind = Kind::Shoulder;
  std::size_t object = 0;
  Eigen::Vector3f point = Eigen::Vector3f::Zero();
};

struct KeyPose {
  /** Seconds since the previous key (0 for the first). */
  double duration = 0.0;
  /** The Hips joint's place (character coordinates). */
  Eigen::Vector3f root = Eigen::Vector3f::Zero();
  /** Forward bend of the spine (radians; 0.6 of it at LowerBack, 0.4 at Spine) and its leftward
   * twist (half at Spine, half at Spine1). */
  float bend = 0.f, twist = 0.f;
  /** Ankle (Foot joint) targets, left then right (character coordinates). */
  std::array<Eigen::Vector3f, 2> ankle{{Eigen::Vector3f::Zero(), Eigen::Vector3f::Zero()}};
  std::array<WristAnchor, 2> wrist;
  /** Set for a key whose ankle target of side kick_side (0 left, 1 right) is a kick's contact
   * with object kick_object. */
  bool kick = false;
  int kick_side = 1;
  std::size_t kick_object = 0;
};

struct ObjectKey {
  double time = 0.0;
  /** character_from_object. */
  Eigen::Isometry3f pose = Eigen::Isometry3f::Identity();
};

struct ScriptObject {
  /** Name, mesh, placement (Track or Attached; a Fixed one has one key). */
  GeneratedObject object;
  std::vector<ObjectKey> keys;
  /** Linear between keys (a ball rolling away), else minimum jerk (a box carried). */
  bool linear = false;
  /** The solid parts of furniture (its frame: a table's top and legs, a shelf's boards and
   * panels) that no bone of the body may pass through; the generator redraws a clip whose body
   * does (requireClearOfSolids). Empty: not checked. */
  std::vector<Eigen::AlignedBox3f> solid;
};

struct Script {
  std::vector<KeyPose> keys;
  std::vector<ScriptObject> objects;
  /** Which of its class's objects and motions the script is ("box", "ball", "stool", ...). */
  std::string variant;
};

/** A pose in progress: joint frames in the world and how they were reached. */
struct PoseState {
  JointFrames frames;
  std::array<Eigen::Vector3f, 2> wrist_target, ankle_target;
  std::array<float, 2> wrist_residual{{0.f, 0.f}}, ankle_residual{{0.f, 0.f}};
};

/** The CMU skeleton's joints the scripts move, and its measures (metres, character axes). */
class Rig {
public:
  Rig(const Skeleton& skeleton, float unit, float sole);

  const Skeleton& skeleton() const { return skeleton_; }
  float unit() const { return unit_; }

  int hips = -1, lower_back = -1, spine = -1, spine1 = -1;
  std::array<int, 2> arm{{-1, -1}}, forearm{{-1, -1}}, hand{{-1, -1}};
  std::array<int, 2> upleg{{-1, -1}}, leg{{-1, -1}}, foot{{-1, -1}}, toe{{-1, -1}};

  /** Upright at the origin: hips' and shoulders' places relative to the root. */
  std::array<Eigen::Vector3f, 2> hip, shoulder;
  /** The toes' End Sites relative to the ankle, the foot level. */
  std::array<Eigen::Vector3f, 2> toe_tip;
  float arm_reach = 0.f, leg_length = 0.f;
  /** Ankle height that puts the toes' End Sites at the sole height; the root's height standing
   * with straight legs and the ankles under the hips. */
  float ankle_height = 0.f, stand_height = 0.f;

  /** Standing ankles (left, right) and the standing root (character coordinates). */
  Eigen::Vector3f standingAnkle(int side) const;
  Eigen::Vector3f standingRoot() const;

  /** The root and spine of a key on the rest pose, no IK (world_from_character \a world). */
  JointFrames trunk(const Eigen::Isometry3f& world, const Eigen::Vector3f& root, float bend,
                    float twist) const;
  /** The whole pose: trunk, legs to the ankle targets (feet level), arms to the wrist targets
   * (world points). */
  PoseState pose(const Eigen::Isometry3f& world, const Eigen::Vector3f& root, float bend,
                 float twist, const std::array<Eigen::Vector3f, 2>& ankle_world,
                 const std::array<Eigen::Vector3f, 2>& wrist_world) const;
  /** The channel values of joint frames (file units of unit()). */
  std::vector<float> encode(const JointFrames& frames) const;

private:
  Skeleton skeleton_;
  float unit_;
  PoseParameters pose_params_;
};

/** A uniform number in [lo, hi]. */
float uniform(std::mt19937& rng, float lo, float hi);

/** The script of a class for \a rig, its durations at \a tempo (seconds are nominal / tempo... a
 * factor on every duration). \throws std::runtime_error if no placement the rig reaches is found
 * (a skeleton too far from CMU's). */
Script makeScript(InteractionClass label, const Rig& rig, std::mt19937& rng, float tempo,
                  const InteractionClipParameters& params);

/** Throws std::runtime_error if a bone of \a frames (points along each joint's segment to its
 * parent) is inside an object's solid parts (\a poses: world_from_object per object), the arms'
 * bones on the box itself (hands rest on furniture), the legs' 5 cm and the trunk's and head's
 * 10 cm outside it (their capsules' flesh). */
void requireClearOfSolids(const Rig& rig, const JointFrames& frames,
                          const std::vector<ScriptObject>& objects,
                          const std::vector<Eigen::Isometry3f>& poses);

/** The script done by the other side of the body: mirrored in the character's sagittal plane
 * (y -> -y), left and right limbs swapped, an object attached to a joint moved to the joint of
 * the other side. The scripts' objects are symmetric in their own y, so only their poses move. */
void mirror(Script& script);

/** What a clip's free hands do (InteractionClipParameters::free_arm_share): each side's hanging
 * wrist anchors (freeArms, the arm no key gives another place) moved, for the whole clip, to one
 * drawn from a hand on the hip, on the belly, behind the back or raised in front of the chest,
 * with probability \a share per side (else left hanging). Only a side that hangs through the
 * whole script on a trunk bent 0.35 rad or less is varied (never one that grasps, is braced on
 * the knee or in the lap, or ducks). */
void varyFreeArms(Script& script, const Rig& rig, std::mt19937& rng, float share);

} // namespace detail
} // namespace ibs
} // namespace pcl
