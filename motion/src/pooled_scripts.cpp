// The pooled classes' scripts (script_parts.h, InteractionClipParameters::pool_variants): a class
// is an interaction, and a clip draws one of the objects and motions the class pools, as the
// thesis's classes (5.5.3: "pick up an object", 39 clips over bins, boxes, hoops, brooms...)
// pool them. Beside them, classes that share a motion with one of these but not the interaction
// (push: pick up's crouch without the hold; walk past: lean's walk without the lean; step
// through: step over's walk through an upright hoop).
#include "script_parts.h"

#include <pcl/ibs/primitives.h>

#include <cmath>
#include <stdexcept>

namespace pcl {
namespace ibs {
namespace detail {

namespace {

ScriptObject tracked(const std::string& name, pcl::PolygonMesh mesh) {
  ScriptObject o;
  o.object.name = name;
  o.object.mesh = std::move(mesh);
  o.object.placement = GeneratedObject::Placement::Track;
  return o;
}

/** A ball taken by the right hand on its inner side, so that held it hangs outside the thigh. */
Liftable ball(const Rig& rig, std::mt19937& rng, float clearance) {
  Liftable l;
  const float r = uniform(rng, 0.10f, 0.13f);
  l.object = tracked("ball", primitives::makeSphere(Eigen::Vector3f::Zero(), r, 2));
  l.near = r;
  l.rest_z = r;
  l.lateral = rig.hip[1].y();
  l.grasp[1] = Eigen::Vector3f(0.f, r + clearance, 0.3f * r);
  l.holds = {{false, true}};
  l.approach = Eigen::Vector3f(0.f, -0.08f, 0.06f); // the right hand waits inward, off the ball
  return l;
}

/** A hula hoop lying flat, both hands on its near rim from above. */
Liftable hoop(std::mt19937& rng, float clearance) {
  Liftable l;
  const float r = uniform(rng, 0.35f, 0.5f), tube = uniform(rng, 0.01f, 0.02f),
              apart = uniform(rng, 0.15f, 0.22f);
  l.object = tracked("hoop", primitives::makeTorus(Eigen::Vector3f::Zero(),
                                                   Eigen::Vector3f::UnitZ(), r, tube, 48, 8));
  l.near = r;
  l.rest_z = tube;
  const float x = -std::sqrt(r * r - apart * apart);
  l.grasp = {
      {Eigen::Vector3f(x, apart, tube + clearance), Eigen::Vector3f(x, -apart, tube + clearance)}};
  l.approach = Eigen::Vector3f(0.f, 0.f, 0.08f);
  return l;
}

/** A stick lying across the way, the right hand on it from above; carried pointing forward. */
Liftable stick(const Rig& rig, std::mt19937& rng, float clearance) {
  Liftable l;
  const float length = uniform(rng, 0.8f, 1.1f), r = uniform(rng, 0.015f, 0.025f);
  l.object = tracked("stick", primitives::makeCylinder(Eigen::Vector3f(0.f, -0.5f * length, 0.f),
                                                       Eigen::Vector3f::UnitY(), r, length, 16));
  l.near = r;
  l.rest_z = r;
  l.lateral = rig.hip[1].y();
  l.grasp[1] = Eigen::Vector3f(0.f, uniform(rng, -0.1f, 0.1f), r + clearance);
  l.holds = {{false, true}};
  l.approach = Eigen::Vector3f(0.f, 0.f, 0.08f);
  l.held_rotation = Eigen::AngleAxisf(0.5f * static_cast<float>(M_PI), Eigen::Vector3f::UnitZ())
                        .toRotationMatrix();
  return l;
}

/** A box on the right shoulder, the right hand on its outer face steadying it. */
Script shoulderCarry(const Rig& rig, std::mt19937& rng, const Timing& time,
                     const InteractionClipParameters& params) {
  const Eigen::Vector3f half(uniform(rng, 0.12f, 0.18f), uniform(rng, 0.1f, 0.14f),
                             uniform(rng, 0.08f, 0.12f));
  KeyPose hold = standing(rig);
  hold.bend = uniform(rng, 0.f, 0.08f);
  const auto sh = shoulders(rig, hold);
  // Its bottom 7 cm above the shoulder joint (on the shoulder's surface), moved out by 8 cm so it
  // clears the head.
  const Eigen::Isometry3f held =
      placed(sh[1] + Eigen::Vector3f(uniform(rng, -0.03f, 0.03f), -0.08f, 0.07f + half.z()));
  const Eigen::Vector3f palm(0.f, -half.y() - params.hand_clearance, 0.f);
  if ((held * palm - sh[1]).norm() > kArmReach * rig.arm_reach)
    throw std::runtime_error("interaction clips: the arm does not reach a box on the shoulder");
  hold.wrist[1] = onObject(0, palm);
  Script s = carryHeld(rig, rng, time, hold, held, boxObject(half));
  s.variant = "box_on_shoulder";
  return s;
}

} // namespace

Liftable liftable(int which, const Rig& rig, std::mt19937& rng, float clearance) {
  if (which == 1)
    return ball(rig, rng, clearance);
  if (which == 2)
    return hoop(rng, clearance);
  return stick(rig, rng, clearance);
}

BoxLift liftOf(const Rig& rig, std::mt19937& rng, const Liftable& l) {
  BoxLift b;
  b.half = Eigen::Vector3f::Zero();
  b.grasp = l.grasp;
  b.holds = l.holds;
  // A free hand on the knee while crouching (hanging, it would reach the floor).
  const float knee = -0.6f * rig.arm_reach;
  const std::array<WristAnchor, 2> braced{{onShoulder(Eigen::Vector3f(0.12f, 0.05f, knee)),
                                           onShoulder(Eigen::Vector3f(0.12f, -0.05f, knee))}};
  const float toes = rig.hip[1].x() + rig.toe_tip[1].x();
  bool found = false;
  for (int t = 0; t < kTries && !found; ++t) {
    KeyPose k = standing(rig);
    k.root = Eigen::Vector3f(-uniform(rng, 0.02f, 0.06f), 0.f,
                             rig.stand_height - uniform(rng, l.drop_min, l.drop_max));
    k.bend = uniform(rng, l.bend_min, l.bend_max);
    const Eigen::Isometry3f pose =
        placed(Eigen::Vector3f(toes + l.near + uniform(rng, 0.02f, 0.06f),
                               l.lateral + uniform(rng, -0.03f, 0.03f), l.rest_z));
    if (holdStretch(rig, k, l, pose) <= kArmReach) {
      k.wrist = holding(l, braced);
      b.crouch = k;
      b.on_floor = pose;
      found = true;
    }
  }
  if (!found)
    throw std::runtime_error("interaction clips: the arms do not reach a " + l.object.object.name +
                             " on the floor");
  holdStanding(rig, rng, l, b);
  return b;
}

/** The farthest holding hand's grasp from its shoulder, over the arm's reach. */
float holdStretch(const Rig& rig, const KeyPose& k, const Liftable& l,
                  const Eigen::Isometry3f& pose) {
  const auto sh = shoulders(rig, k);
  float worst = 0.f;
  for (int side = 0; side < 2; ++side)
    if (l.holds[side])
      worst = std::max(worst, (pose * l.grasp[side] - sh[side]).norm() / rig.arm_reach);
  return worst;
}

/** The holding hands on the object, the others on \a free. */
std::array<WristAnchor, 2> holding(const Liftable& l, std::array<WristAnchor, 2> free) {
  for (int side = 0; side < 2; ++side)
    if (l.holds[side])
      free[side] = onObject(0, l.grasp[side]);
  return free;
}

void holdStanding(const Rig& rig, std::mt19937& rng, const Liftable& l, BoxLift& b) {
  const bool both = l.holds[0] && l.holds[1];
  const int side = l.holds[0] ? 0 : 1;
  for (int t = 0; t < kTries; ++t) {
    KeyPose k = standing(rig);
    k.bend = uniform(rng, 0.f, 0.1f);
    const auto sh = shoulders(rig, k);
    Eigen::Isometry3f held = Eigen::Isometry3f::Identity();
    held.linear() = l.held_rotation;
    if (both) {
      const Eigen::Vector3f target =
          0.5f * (sh[0] + sh[1]) +
          Eigen::Vector3f(uniform(rng, 0.2f, 0.3f), 0.f, -uniform(rng, 0.25f, 0.38f));
      held.translation() = target - l.held_rotation * (0.5f * (l.grasp[0] + l.grasp[1]));
    } else {
      const float out = side == 0 ? 1.f : -1.f;
      const Eigen::Vector3f target =
          sh[side] + Eigen::Vector3f(uniform(rng, 0.08f, 0.18f), out * uniform(rng, 0.03f, 0.07f),
                                     -uniform(rng, 0.8f, 0.88f) * rig.arm_reach);
      held.translation() = target - l.held_rotation * l.grasp[side];
    }
    if (holdStretch(rig, k, l, held) <= kArmReach) {
      k.wrist = holding(l, freeArms(rig));
      b.stand_hold = k;
      b.at_chest = held;
      return;
    }
  }
  throw std::runtime_error("interaction clips: the arms do not reach a held " +
                           l.object.object.name);
}

Script push(const Rig& rig, std::mt19937& rng, const Timing& time,
            const InteractionClipParameters& params, bool tall) {
  const float c = params.hand_clearance;
  const float toes = rig.standingAnkle(0).x() + rig.toe_tip[0].x();
  for (int attempt = 0; attempt < kTries; ++attempt) {
    KeyPose touch;
    Eigen::Isometry3f at;
    Eigen::Vector3f half;
    std::array<Eigen::Vector3f, 2> palms;
    float slide = 0.f;
    if (!tall) {
      // Pick up's crouch over a box on the floor; the palms on its back face.
      const BoxLift b = boxLift(rig, rng, params);
      half = b.half;
      at = b.on_floor;
      touch = b.crouch;
      const float y = 0.5f * half.y(), z = 0.2f * half.z();
      palms = {{Eigen::Vector3f(-half.x() - c, y, z), Eigen::Vector3f(-half.x() - c, -y, z)}};
      slide = uniform(rng, 0.08f, 0.2f);
    } else {
      // A box as tall as a cabinet, pushed at chest height standing.
      half = Eigen::Vector3f(uniform(rng, 0.2f, 0.3f), uniform(rng, 0.25f, 0.4f),
                             uniform(rng, 0.45f, 0.6f));
      touch = standing(rig);
      touch.bend = uniform(rng, 0.05f, 0.25f);
      const auto sh = shoulders(rig, touch);
      at = placed(Eigen::Vector3f(toes + uniform(rng, 0.12f, 0.3f) + half.x(),
                                  uniform(rng, -0.03f, 0.03f), half.z()));
      const float y = uniform(rng, 0.12f, 0.2f);
      const float z = sh[0].z() - uniform(rng, 0.15f, 0.35f) - half.z();
      palms = {{Eigen::Vector3f(-half.x() - c, y, z), Eigen::Vector3f(-half.x() - c, -y, z)}};
      slide = uniform(rng, 0.05f, 0.15f);
    }
    Eigen::Isometry3f pushed = at;
    pushed.translation().x() += slide;
    if (!armsReach(rig, touch, worldPoints(at, palms)) ||
        !armsReach(rig, touch, worldPoints(pushed, palms)))
      continue;
    touch.wrist = grasp(0, palms);
    KeyPose near = touch;
    near.wrist = grasp(0, palms, Eigen::Vector3f(-0.08f, 0.f, 0.04f));
    Script s;
    s.objects.push_back(boxObject(half));
    s.variant = tall ? "tall_box" : "box";
    s.objects[0].object.name = s.variant;
    s.keys = {standing(rig),           after(near, time(1.0)),  after(touch, time(0.35)),
              after(touch, time(0.6)), after(near, time(0.35)), after(standing(rig), time(1.0))};
    keyObject(s.objects[0], s.keys, {at, at, at, pushed, pushed, pushed});
    return s;
  }
  throw std::runtime_error("interaction clips: the arms do not reach a box to push");
}

Script walkPast(const Rig& rig, std::mt19937& rng, const Timing& time, SupportKind kind) {
  Support sup = makeSupport(kind, rng);
  const float step = stepLength(rig, rng);
  const int steps = 4 + static_cast<int>(rng() % 3);
  const int swing = static_cast<int>(rng() % 2);
  Script s;
  KeyPose k = standing(rig);
  s.keys.push_back(k);
  walk(rng, time, k, step, steps, swing, 0.06f, 0.1f,
       [&](const KeyPose& key, double d) { s.keys.push_back(after(key, d)); });
  s.keys.push_back(after(k, time(0.3)));
  // Beside the path, its near side 45-65 cm from the path's line: out of the swinging hands'
  // way (they swing some 25 cm out), near enough to be part of the scene.
  const float length = static_cast<float>(steps - 1) * step;
  const float side = rng() % 2 ? 1.f : -1.f;
  const float x = uniform(rng, 0.3f, 0.7f) * length;
  const float y = side * (uniform(rng, 0.45f, 0.65f) + sup.half_width);
  sup.object.keys.push_back({0.0, placed(Eigen::Vector3f(x, y, 0.f))});
  s.objects.push_back(sup.object);
  s.variant = sup.object.object.name;
  return s;
}

Script makePooledScript(InteractionClass label, const Rig& rig, std::mt19937& rng,
                        const Timing& time, const InteractionClipParameters& params) {
  const float c = params.hand_clearance;
  switch (label) {
  case InteractionClass::PickUp:
  case InteractionClass::PutDown: {
    const bool pick_up = label == InteractionClass::PickUp;
    // From (onto) the floor: a box, a ball, a hoop, a stick; or from (onto) a table, a shelf or
    // a rack (raised_lift.cpp).
    const int which = static_cast<int>(rng() % 8);
    if (which >= 4)
      return raisedLift(rig, rng, time, params, static_cast<Raised>(which - 4), pick_up);
    return floorLift(rig, rng, time, params, which, pick_up);
  }
  case InteractionClass::Carry: {
    const int which = static_cast<int>(rng() % 5);
    if (which == 0)
      return carry(rig, rng, time, params); // a box at the chest or low
    if (which == 4)
      return shoulderCarry(rig, rng, time, params);
    const Liftable l = liftable(which, rig, rng, c);
    const BoxLift b = liftOf(rig, rng, l);
    Script s = carryHeld(rig, rng, time, b.stand_hold, b.at_chest, l.object);
    s.variant = l.object.object.name;
    return s;
  }
  case InteractionClass::SitDown:
  case InteractionClass::StandUp:
    return sitOrStand(rig, rng, time, params, label == InteractionClass::SitDown,
                      static_cast<Seat>(rng() % 4));
  case InteractionClass::StepOver: {
    constexpr Obstacle kLying[] = {Obstacle::FlatHoop, Obstacle::Stick, Obstacle::Beam};
    return stepOver(rig, rng, time, kLying[rng() % 3]);
  }
  case InteractionClass::StepThrough:
    return stepOver(rig, rng, time, Obstacle::UprightHoop);
  case InteractionClass::Push:
    return push(rig, rng, time, params, rng() % 2 == 1);
  case InteractionClass::Lean:
    return lean(rig, rng, time, params, static_cast<SupportKind>(rng() % 3), true);
  case InteractionClass::WalkPast:
    return walkPast(rig, rng, time, static_cast<SupportKind>(rng() % 3));
  case InteractionClass::Kick:
    return kick(rig, rng, time);
  case InteractionClass::Swing:
    return swing(rig, rng, time);
  case InteractionClass::SquatBeside:
  case InteractionClass::ReachPast:
  case InteractionClass::HandsOnBox:
    return makeContrastScript(label, rig, rng, time, params);
  }
  throw std::invalid_argument("interaction clips: unknown class");
}

Script floorLift(const Rig& rig, std::mt19937& rng, const Timing& time,
                 const InteractionClipParameters& params, int which, bool pick_up) {
  if (which == 0)
    return pickUpOrPutDown(rig, rng, time, params, pick_up);
  const Liftable l = liftable(which, rig, rng, params.hand_clearance);
  const BoxLift b = liftOf(rig, rng, l);
  Script s = liftScript(rig, b, l.object, time, pick_up, l.approach);
  s.variant = l.object.object.name;
  return s;
}

} // namespace detail
} // namespace ibs
} // namespace pcl
