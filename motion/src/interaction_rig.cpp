// The rig of generated clips: a frame from a root place, a spine bend and twist, and ankle and
// wrist targets (interaction_script.h).
#include "interaction_script.h"

#include <pcl/ibs/motion/inverse_kinematics.h>
#include <pcl/ibs/motion/pose_encoding.h>

#include <algorithm>
#include <stdexcept>

namespace pcl {
namespace ibs {
namespace detail {

namespace {

/** The file's axes (BVH: x left of a CMU character in its rest pose, y up, z forward) in the
 * character's (x forward, y left, z up). */
Eigen::Matrix3f characterFromFileAxes() {
  Eigen::Matrix3f m;
  m.col(0) = Eigen::Vector3f::UnitY();
  m.col(1) = Eigen::Vector3f::UnitZ();
  m.col(2) = Eigen::Vector3f::UnitX();
  return m;
}

int need(const Skeleton& s, const std::string& name) {
  const int j = s.find(name);
  if (j < 0)
    throw std::invalid_argument("interaction clips: the skeleton has no joint '" + name +
                                "' (a CMU skeleton is needed)");
  int rotations = 0;
  for (Channel c : s.joints[j].channels)
    rotations += c == Channel::Xrotation || c == Channel::Yrotation || c == Channel::Zrotation;
  if (rotations != 3)
    throw std::invalid_argument("interaction clips: joint '" + name +
                                "' does not have three rotation channels");
  return j;
}

/** Turns joint j to world rotation r, its subtree carried along (joints are parents first). */
void setWorldRotation(const Skeleton& s, JointFrames& frames, int j, const Eigen::Matrix3f& r) {
  Eigen::Isometry3f turned = frames[j];
  turned.linear() = r;
  const Eigen::Isometry3f change = turned * frames[j].inverse();
  std::vector<bool> below(s.joints.size(), false);
  below[j] = true;
  frames[j] = turned;
  for (std::size_t k = j + 1; k < s.joints.size(); ++k) {
    const int p = s.joints[k].parent;
    if (p >= 0 && below[p]) {
      below[k] = true;
      frames[k] = change * frames[k];
    }
  }
}

} // namespace

float uniform(std::mt19937& rng, float lo, float hi) {
  return std::uniform_real_distribution<float>(lo, hi)(rng);
}

Rig::Rig(const Skeleton& skeleton, float unit, float sole) : skeleton_(skeleton), unit_(unit) {
  pose_params_.unit = unit;
  pose_params_.up = Eigen::Vector3f::UnitY();
  hips = 0;
  if (skeleton_.joints.empty() || skeleton_.joints[0].channels.size() != 6)
    throw std::invalid_argument("interaction clips: the root needs 3 position and 3 rotation "
                                "channels");
  lower_back = need(skeleton_, "LowerBack");
  spine = need(skeleton_, "Spine");
  spine1 = need(skeleton_, "Spine1");
  const char* sides[2] = {"Left", "Right"};
  const char* toes[2] = {"LeftToeBase", "RightToeBase"};
  for (int s = 0; s < 2; ++s) {
    const std::string side = sides[s];
    arm[s] = need(skeleton_, side + "Arm");
    forearm[s] = need(skeleton_, side + "ForeArm");
    hand[s] = need(skeleton_, side + "Hand");
    upleg[s] = need(skeleton_, side + "UpLeg");
    leg[s] = need(skeleton_, side + "Leg");
    foot[s] = need(skeleton_, side + "Foot");
    toe[s] = need(skeleton_, toes[s]);
    if (skeleton_.joints[forearm[s]].parent != arm[s] ||
        skeleton_.joints[hand[s]].parent != forearm[s] ||
        skeleton_.joints[leg[s]].parent != upleg[s] || skeleton_.joints[foot[s]].parent != leg[s] ||
        skeleton_.joints[toe[s]].parent != foot[s] || !skeleton_.joints[toe[s]].has_end_site)
      throw std::invalid_argument("interaction clips: the " + side +
                                  " arm or leg is not a CMU chain");
  }
  const JointFrames rest = trunk(Eigen::Isometry3f::Identity(), Eigen::Vector3f::Zero(), 0.f, 0.f);
  float lowest = 0.f;
  for (int s = 0; s < 2; ++s) {
    hip[s] = rest[upleg[s]].translation();
    shoulder[s] = rest[arm[s]].translation();
    toe_tip[s] =
        endSitePosition(skeleton_, toe[s], rest, pose_params_) - rest[foot[s]].translation();
    lowest = std::min(
        {lowest, toe_tip[s].z(), (rest[toe[s]].translation() - rest[foot[s]].translation()).z()});
  }
  const auto length = [&](int j) { return unit_ * skeleton_.joints[j].offset.norm(); };
  arm_reach = std::min(length(forearm[0]) + length(hand[0]), length(forearm[1]) + length(hand[1]));
  leg_length = std::min(length(leg[0]) + length(foot[0]), length(leg[1]) + length(foot[1]));
  ankle_height = sole - lowest;
  stand_height = ankle_height - std::min(hip[0].z(), hip[1].z()) + 0.985f * leg_length;
}

Eigen::Vector3f Rig::standingAnkle(int side) const {
  return Eigen::Vector3f(hip[side].x(), hip[side].y(), ankle_height);
}

Eigen::Vector3f Rig::standingRoot() const {
  return Eigen::Vector3f(0.f, 0.f, stand_height);
}

JointFrames Rig::trunk(const Eigen::Isometry3f& world, const Eigen::Vector3f& root, float bend,
                       float twist) const {
  std::vector<Eigen::Isometry3f> local(skeleton_.joints.size());
  for (std::size_t j = 0; j < local.size(); ++j) {
    local[j] = Eigen::Isometry3f::Identity();
    local[j].translation() = skeleton_.joints[j].offset;
  }
  // The root relative to the file's origin (file units and axes).
  Eigen::Isometry3f root_world = world * Eigen::Translation3f(root);
  root_world.linear() = root_world.linear() * characterFromFileAxes();
  Eigen::Isometry3f root_file = worldFromFile(pose_params_).inverse() * root_world;
  root_file.translation() /= unit_;
  local[hips] = root_file;
  // Rest axes of the spine are the file's: x is the body's left, y up. The bend goes mostly to
  // LowerBack and Spine, below the long bones of the back (Spine1 is 7 cm below the shoulders).
  const auto about = [](float angle, const Eigen::Vector3f& axis) {
    return Eigen::AngleAxisf(angle, axis).toRotationMatrix();
  };
  local[lower_back].linear() = about(0.6f * bend, Eigen::Vector3f::UnitX());
  local[spine].linear() =
      about(0.4f * bend, Eigen::Vector3f::UnitX()) * about(0.5f * twist, Eigen::Vector3f::UnitY());
  local[spine1].linear() = about(0.5f * twist, Eigen::Vector3f::UnitY());
  JointFrames frames;
  const std::vector<float> values = encodePose(skeleton_, local);
  jointFrames(skeleton_, values.data(), pose_params_, frames);
  return frames;
}

PoseState Rig::pose(const Eigen::Isometry3f& world, const Eigen::Vector3f& root, float bend,
                    float twist, const std::array<Eigen::Vector3f, 2>& ankle_world,
                    const std::array<Eigen::Vector3f, 2>& wrist_world) const {
  PoseState state;
  state.frames = trunk(world, root, bend, twist);
  JointFrames& f = state.frames;
  const Eigen::Matrix3f level = world.linear() * characterFromFileAxes();
  const Eigen::Vector3f forward = world.linear() * Eigen::Vector3f::UnitX();
  const Eigen::Vector3f up = world.linear() * Eigen::Vector3f::UnitZ();
  for (int s = 0; s < 2; ++s) {
    const Eigen::Vector3f out = world.linear() * Eigen::Vector3f(0.f, s == 0 ? 1.f : -1.f, 0.f);
    // Knees forward; elbows back, out and down (a grasp at the sides of a box).
    const Eigen::Vector3f h = f[upleg[s]].translation();
    reachTwoBone(skeleton_, f, upleg[s], leg[s], foot[s], ankle_world[s],
                 h + 0.5f * (ankle_world[s] - h) + 0.5f * forward + 0.05f * out);
    setWorldRotation(skeleton_, f, foot[s], level);
    const Eigen::Vector3f sh = f[arm[s]].translation();
    reachTwoBone(skeleton_, f, arm[s], forearm[s], hand[s], wrist_world[s],
                 sh + 0.5f * (wrist_world[s] - sh) - 0.3f * forward + 0.3f * out - 0.1f * up);
  }
  // What the written channels give, so residuals are of the clip as read back.
  JointFrames written;
  const std::vector<float> values = encode(f);
  jointFrames(skeleton_, values.data(), pose_params_, written);
  f = written;
  for (int s = 0; s < 2; ++s) {
    state.ankle_target[s] = ankle_world[s];
    state.wrist_target[s] = wrist_world[s];
    state.ankle_residual[s] = (f[foot[s]].translation() - ankle_world[s]).norm();
    state.wrist_residual[s] = (f[hand[s]].translation() - wrist_world[s]).norm();
  }
  return state;
}

std::vector<float> Rig::encode(const JointFrames& frames) const {
  const Eigen::Isometry3f file_from_world = worldFromFile(pose_params_).inverse();
  std::vector<Eigen::Isometry3f> local(frames.size());
  for (std::size_t j = 0; j < frames.size(); ++j) {
    const int parent = skeleton_.joints[j].parent;
    local[j] = parent < 0 ? file_from_world * frames[j] : frames[parent].inverse() * frames[j];
    local[j].translation() /= unit_;
  }
  return encodePose(skeleton_, local);
}

} // namespace detail
} // namespace ibs
} // namespace pcl
