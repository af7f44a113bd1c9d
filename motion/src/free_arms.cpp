// What a clip's free hands do (interaction_script.h, varyFreeArms): a capture's actors do not
// hold an idle arm the same way, and that arm is no part of the interaction a class is.
#include "interaction_script.h"
#include "script_parts.h"

#include <cmath>

namespace pcl {
namespace ibs {
namespace detail {

namespace {

/** The most a free arm's trunk bends forward (radians) for the arm to be held otherwise. */
constexpr float kMaxBend = 0.35f;

/** A free wrist's place off its shoulder (character axes, side 0 the left, its outside +y), in
 * arm reaches: clear of the torso's and the thigh's capsules (13 and 8 cm) by a hand's
 * thickness, within the IK's reach. */
Eigen::Vector3f freeWrist(int style, int side, float reach) {
  const float out = side == 0 ? 1.f : -1.f;
  switch (style) {
  case 0: // on the hip, the elbow out
    return Eigen::Vector3f(-0.02f, out * 0.08f, -0.78f * reach);
  case 1: // on the belly, across the front
    return Eigen::Vector3f(0.4f * reach, -out * 0.12f, -0.62f * reach);
  case 2: // behind the back
    return Eigen::Vector3f(-0.36f * reach, -out * 0.08f, -0.75f * reach);
  default: // raised in front of the chest (a phone, a watch)
    return Eigen::Vector3f(0.5f * reach, -out * 0.05f, -0.3f * reach);
  }
}

} // namespace

void varyFreeArms(Script& script, const Rig& rig, std::mt19937& rng, float share) {
  const std::array<WristAnchor, 2> hanging = freeArms(rig);
  for (int side = 0; side < 2; ++side) {
    const bool draw = uniform(rng, 0.f, 1.f) < share;
    const int style = static_cast<int>(rng() % 4);
    // Only an arm that hangs through the whole script, on a trunk that stays nearly upright:
    // the way from a held style to a grasp, a knee or a shelf could cross the trunk, and on a
    // trunk bent forward (a duck) the styles, set off the shoulder in the character's axes,
    // would be in it.
    bool hangs = true;
    for (const KeyPose& k : script.keys)
      hangs &= k.wrist[side].kind == WristAnchor::Kind::Shoulder &&
               (k.wrist[side].point - hanging[side].point).norm() < 1e-5f &&
               std::abs(k.bend) <= kMaxBend;
    if (!draw || !hangs)
      continue;
    const Eigen::Vector3f to = freeWrist(style, side, rig.arm_reach);
    for (KeyPose& k : script.keys) {
      WristAnchor& w = k.wrist[side];
      if (w.kind == WristAnchor::Kind::Shoulder && (w.point - hanging[side].point).norm() < 1e-5f)
        w.point = to;
    }
  }
}

} // namespace detail
} // namespace ibs
} // namespace pcl
