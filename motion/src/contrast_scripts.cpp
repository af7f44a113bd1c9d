// The contrast set's scripts (script_parts.h, InteractionClipParameters::contrast_variants):
// three pairs of classes in which the body moves alike and the interaction differs, as the
// thesis's classes share motions across objects (5.5.3). Each twin is its partner's script with
// the interaction changed and nothing else: squatting beside a seat is sit down's descent with
// the seat beside the body; reaching past an object is pick up's crouch with the hands on the
// floor beside it; hands on a box is lean's walk and bend with the palms on a box on the table.
#include "script_parts.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace pcl {
namespace ibs {
namespace detail {

namespace {

/** The knee of leg \a side with the hip joint at \a hip and the ankle at \a ankle (character
 * coordinates), bent forward in the leg's plane as the IK bends it. */
Eigen::Vector3f kneeOf(const Rig& rig, int side, const Eigen::Vector3f& hip,
                       const Eigen::Vector3f& ankle) {
  const Skeleton& sk = rig.skeleton();
  const float thigh = sk.joints[rig.leg[side]].offset.norm() * rig.unit(),
              shin = sk.joints[rig.foot[side]].offset.norm() * rig.unit();
  const Eigen::Vector3f axis = ankle - hip;
  const float d = std::clamp(axis.norm(), std::abs(thigh - shin) + 1e-3f, thigh + shin - 1e-3f);
  const Eigen::Vector3f u = axis.normalized();
  const float along = (thigh * thigh - shin * shin + d * d) / (2.f * d);
  const Eigen::Vector3f forward = (Eigen::Vector3f::UnitX() - u.x() * u).normalized();
  return hip + along * u + std::sqrt(std::max(0.f, thigh * thigh - along * along)) * forward;
}

} // namespace

Script squatBeside(const Rig& rig, std::mt19937& rng, const Timing& time,
                   const InteractionClipParameters& /*params*/, Seat kind) {
  SeatDraw drawn = drawSeat(kind, rng);
  drawn.object.solid = {drawn.bounds};
  for (int attempt = 0; attempt < kTries; ++attempt) {
    // Sit down's lowering key, then the squat: the hips down to about a seat's height (what
    // sitting reaches), held over the feet by a trunk bent forward (a body sitting on nothing
    // falls back), the hands on the knees as a sitter's are on the thighs.
    KeyPose lowering = standing(rig);
    lowering.root = Eigen::Vector3f(rig.standingAnkle(0).x() - uniform(rng, 0.11f, 0.17f), 0.f,
                                    rig.stand_height - uniform(rng, 0.2f, 0.28f));
    lowering.bend = uniform(rng, 0.45f, 0.65f);
    KeyPose squat = standing(rig);
    squat.root = Eigen::Vector3f(rig.standingAnkle(0).x() - uniform(rng, 0.12f, 0.22f), 0.f,
                                 drawn.height + 0.08f - rig.hip[0].z() - uniform(rng, 0.f, 0.12f));
    squat.bend = uniform(rng, 0.45f, 0.8f);
    squat.ankle[0].x() += uniform(rng, 0.f, 0.1f);
    squat.ankle[1].x() += uniform(rng, 0.f, 0.1f);
    const auto sh = shoulders(rig, squat);
    std::array<Eigen::Vector3f, 2> hands;
    for (int side = 0; side < 2; ++side) {
      const Eigen::Vector3f knee = kneeOf(rig, side, squat.root + rig.hip[side], squat.ankle[side]);
      hands[side] = knee + Eigen::Vector3f(-0.03f, 0.f, 0.07f); // the palm over the kneecap
      squat.wrist[side] = onShoulder(hands[side] - sh[side]);
    }
    if (!armsReach(rig, squat, hands))
      continue;
    // The seat on the left (mirroring gives the right), turned any of four ways (a little off),
    // its nearest side 12-30 cm outside the left hip joint, along the body anywhere from behind
    // the hips to beside the knees.
    const float yaw =
        static_cast<float>(rng() % 4) * 0.5f * static_cast<float>(M_PI) + uniform(rng, -0.3f, 0.3f);
    const float ey = std::abs(std::sin(yaw)) * drawn.hd + std::abs(std::cos(yaw)) * drawn.hw;
    Eigen::Isometry3f pose =
        placed(Eigen::Vector3f(squat.root.x() + uniform(rng, -0.2f, 0.3f),
                               rig.hip[0].y() + uniform(rng, 0.12f, 0.3f) + ey, 0.f));
    pose.linear() = Eigen::AngleAxisf(yaw, Eigen::Vector3f::UnitZ()).toRotationMatrix();
    drawn.object.keys = {{0.0, pose}};
    Script s;
    s.objects.push_back(drawn.object);
    s.variant = drawn.object.object.name;
    s.keys = {standing(rig), after(lowering, time(0.8)), after(squat, time(0.7)),
              after(squat, time(0.8))};
    return s;
  }
  throw std::runtime_error("interaction clips: the hands do not reach the knees in a squat");
}

Script reachPast(const Rig& rig, std::mt19937& rng, const Timing& time,
                 const InteractionClipParameters& params, int which) {
  const float c = params.hand_clearance;
  // The object and where it lies, as pick up draws them (floorLift), and the hands that take it.
  BoxLift b;
  ScriptObject object;
  std::array<Eigen::Vector3f, 2> touch;
  const float out = uniform(rng, 0.03f, 0.1f);
  if (which == 0) {
    b = boxLift(rig, rng, params);
    object = boxObject(b.half);
    // Beside its left and right faces, on the floor.
    const float x = uniform(rng, -0.5f, 0.5f) * b.half.x(), z = -b.half.z() + c;
    touch = {{Eigen::Vector3f(x, b.half.y() + c + out, z),
              Eigen::Vector3f(x, -b.half.y() - c - out, z)}};
  } else {
    const Liftable l = liftable(which, rig, rng, c);
    b = liftOf(rig, rng, l);
    object = l.object;
    const float z = -l.rest_z + c;
    if (which == 1) // the ball: the floor on its inner side
      touch[1] = Eigen::Vector3f(uniform(rng, -0.05f, 0.05f), l.near + c + out, z);
    else if (which == 2) // the hoop: the floor inside its near rim, `out` clear of the tube
      touch = {{l.grasp[0] + Eigen::Vector3f(out + 2.f * l.rest_z, 0.f, z - l.grasp[0].z()),
                l.grasp[1] + Eigen::Vector3f(out + 2.f * l.rest_z, 0.f, z - l.grasp[1].z())}};
    else // the stick: the floor beyond it
      touch[1] = Eigen::Vector3f(l.near + c + out, l.grasp[1].y(), z);
  }
  // The floor is lower than a grasp: the crouch drawn again, as deep as a hoop's or a stick's
  // (Liftable's) or a little deeper and further forward, until the touching hands reach.
  float best = 1e9f;
  for (int t = 0; t < kTries; ++t) {
    KeyPose k = b.crouch;
    k.root.x() += uniform(rng, -0.02f, 0.06f);
    k.root.z() = rig.stand_height - uniform(rng, 0.5f, 0.7f);
    k.bend = uniform(rng, 1.25f, 1.6f);
    {
      const auto sh = shoulders(rig, k);
      for (int side = 0; side < 2; ++side)
        if (b.holds[side])
          best = std::min(best, (b.on_floor * touch[side] - sh[side]).norm() / rig.arm_reach);
    }
    const auto sh = shoulders(rig, k);
    bool reach = true;
    for (int side = 0; side < 2; ++side)
      if (b.holds[side]) {
        reach &= (b.on_floor * touch[side] - sh[side]).norm() <= kArmReach * rig.arm_reach;
        k.wrist[side] = onObject(0, touch[side]);
      }
    if (!reach)
      continue;
    KeyPose near = k;
    for (int side = 0; side < 2; ++side)
      if (b.holds[side])
        near.wrist[side] = onObject(0, touch[side] + Eigen::Vector3f(0.f, 0.f, 0.08f));
    Script s;
    s.objects.push_back(std::move(object));
    s.variant = s.objects[0].object.name;
    s.keys = {
        standing(rig),        after(near, time(1.0)),          after(k, time(0.35)),
        after(k, time(0.25)), after(standing(rig), time(1.1)), after(standing(rig), time(0.4))};
    keyObject(s.objects[0], s.keys, std::vector<Eigen::Isometry3f>(s.keys.size(), b.on_floor));
    return s;
  }
  throw std::runtime_error("interaction clips: the hands do not reach the floor beside a " +
                           object.object.name + " " + std::to_string(best));
}

Script handsOnBox(const Rig& rig, std::mt19937& rng, const Timing& time,
                  const InteractionClipParameters& params) {
  BoxOnTop box;
  box.half = Eigen::Vector3f(uniform(rng, 0.1f, 0.18f), uniform(rng, 0.12f, 0.2f),
                             uniform(rng, 0.06f, 0.16f));
  box.in = uniform(rng, 0.02f, 0.1f);
  box.sides = rng() % 2 == 1;
  return lean(rig, rng, time, params, SupportKind::Table, true, &box);
}

Script makeContrastScript(InteractionClass label, const Rig& rig, std::mt19937& rng,
                          const Timing& time, const InteractionClipParameters& params) {
  switch (label) {
  case InteractionClass::PickUp:
    return floorLift(rig, rng, time, params, static_cast<int>(rng() % 4), true);
  case InteractionClass::ReachPast:
    return reachPast(rig, rng, time, params, static_cast<int>(rng() % 4));
  case InteractionClass::SitDown:
    return sitOrStand(rig, rng, time, params, true, static_cast<Seat>(rng() % 4));
  case InteractionClass::SquatBeside:
    return squatBeside(rig, rng, time, params, static_cast<Seat>(rng() % 4));
  case InteractionClass::Lean:
    return lean(rig, rng, time, params, SupportKind::Table, true);
  case InteractionClass::HandsOnBox:
    return handsOnBox(rig, rng, time, params);
  default: {
    InteractionClipParameters pooled = params;
    pooled.contrast_variants = false;
    return makePooledScript(label, rig, rng, time, pooled);
  }
  }
}

} // namespace detail
} // namespace ibs
} // namespace pcl
