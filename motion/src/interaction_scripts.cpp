// The classes' scripts (interaction_script.h): key poses and object keys in the character's
// coordinates, with sizes, placements and durations drawn per clip. Nominal durations are
// seconds at tempo 1; placements are drawn, then checked against the rig's reach (an arm's
// target within 0.92 of its reach from the shoulder, a leg's within 0.95), and drawn again if
// the body could not reach them.
#include "interaction_script.h"

#include <pcl/ibs/primitives.h>

#include <cmath>
#include <functional>
#include <stdexcept>

namespace pcl {
namespace ibs {
namespace detail {

namespace {

constexpr int kTries = 200;
constexpr float kArmReach = 0.96f, kLegReach = 0.95f;

Eigen::Isometry3f placed(const Eigen::Vector3f& t) {
  Eigen::Isometry3f p = Eigen::Isometry3f::Identity();
  p.translation() = t;
  return p;
}

WristAnchor onShoulder(const Eigen::Vector3f& point) {
  WristAnchor a;
  a.point = point;
  return a;
}

WristAnchor onObject(std::size_t object, const Eigen::Vector3f& point) {
  WristAnchor a;
  a.kind = WristAnchor::Kind::Object;
  a.object = object;
  a.point = point;
  return a;
}

/** Arms hanging, the hands a little forward and out. */
std::array<WristAnchor, 2> freeArms(const Rig& rig) {
  const float down = -0.93f * rig.arm_reach;
  return {{onShoulder(Eigen::Vector3f(0.05f, 0.06f, down)),
           onShoulder(Eigen::Vector3f(0.05f, -0.06f, down))}};
}

KeyPose standing(const Rig& rig) {
  KeyPose k;
  k.root = rig.standingRoot();
  k.ankle = {{rig.standingAnkle(0), rig.standingAnkle(1)}};
  k.wrist = freeArms(rig);
  return k;
}

KeyPose after(KeyPose k, double seconds) {
  k.duration = seconds;
  return k;
}

/** The shoulders of a trunk pose (character coordinates). */
std::array<Eigen::Vector3f, 2> shoulders(const Rig& rig, const KeyPose& k) {
  const JointFrames f = rig.trunk(Eigen::Isometry3f::Identity(), k.root, k.bend, k.twist);
  return {{f[rig.arm[0]].translation(), f[rig.arm[1]].translation()}};
}

/** The farther wrist target's distance from its shoulder, over the arm's reach. */
float armStretch(const Rig& rig, const KeyPose& k, const std::array<Eigen::Vector3f, 2>& wrists) {
  const auto sh = shoulders(rig, k);
  return std::max((wrists[0] - sh[0]).norm(), (wrists[1] - sh[1]).norm()) / rig.arm_reach;
}

bool armsReach(const Rig& rig, const KeyPose& k, const std::array<Eigen::Vector3f, 2>& wrists) {
  return armStretch(rig, k, wrists) <= kArmReach;
}

/** A box's grasp points: on its left and right faces, in the middle and up toward the top edge
 * (where hands take a box), hand_clearance out. */
std::array<Eigen::Vector3f, 2> boxGrasp(const Eigen::Vector3f& half, float clearance) {
  return {{Eigen::Vector3f(0.f, half.y() + clearance, 0.4f * half.z()),
           Eigen::Vector3f(0.f, -half.y() - clearance, 0.4f * half.z())}};
}

std::array<Eigen::Vector3f, 2> worldPoints(const Eigen::Isometry3f& pose,
                                           const std::array<Eigen::Vector3f, 2>& p) {
  return {{pose * p[0], pose * p[1]}};
}

std::array<WristAnchor, 2> grasp(std::size_t object, const std::array<Eigen::Vector3f, 2>& p,
                                 const Eigen::Vector3f& away = Eigen::Vector3f::Zero()) {
  return {{onObject(object, p[0] + Eigen::Vector3f(away.x(), away.y(), away.z())),
           onObject(object, p[1] + Eigen::Vector3f(away.x(), -away.y(), away.z()))}};
}

/** Scales a nominal duration by the clip's tempo and a per-phase factor. */
struct Timing {
  std::mt19937& rng;
  float tempo;
  double operator()(double nominal) const { return nominal * tempo * uniform(rng, 0.85f, 1.15f); }
};

/** The poses of lifting a box from the floor to the chest, shared by pick up, put down and carry.
 */
struct BoxLift {
  Eigen::Vector3f half;
  std::array<Eigen::Vector3f, 2> grasp;
  Eigen::Isometry3f on_floor, at_chest;
  KeyPose crouch, stand_hold;
};

/** Holding a box in front with both hands: at the chest, or (\a low) at the hips with the arms
 * nearly straight, as a heavier box is carried. */
KeyPose holdingBox(const Rig& rig, std::mt19937& rng, const Eigen::Vector3f& half,
                   const std::array<Eigen::Vector3f, 2>& grasp, bool low,
                   Eigen::Isometry3f& at_chest) {
  float best = 1e9f;
  for (int t = 0; t < kTries; ++t) {
    KeyPose k = standing(rig);
    k.bend = uniform(rng, 0.f, 0.15f);
    const auto sh = shoulders(rig, k);
    // The box's back 13-16 cm ahead of the root: clear of the chest (the torso capsule's radius
    // is 13 cm); low, 36-44 cm below the shoulders (for a 55 cm arm), the arms nearly straight.
    // Low: the later a draw, the higher, so a short-armed body finds a hold it reaches.
    const float lower = 1.f - 0.4f * static_cast<float>(t) / kTries;
    const float x = (low ? 0.14f : 0.13f) + half.x() + uniform(rng, 0.f, low ? 0.02f : 0.03f);
    const float z = sh[0].z() - (low ? lower * uniform(rng, 0.36f, 0.44f) * rig.arm_reach / 0.55f
                                     : uniform(rng, 0.25f, 0.35f));
    at_chest = placed(Eigen::Vector3f(x, 0.f, z));
    const float stretch = armStretch(rig, k, worldPoints(at_chest, grasp));
    best = std::min(best, stretch);
    if (stretch <= kArmReach) {
      k.wrist = ::pcl::ibs::detail::grasp(0, grasp);
      return k;
    }
  }
  throw std::runtime_error(std::string("interaction clips: the arms do not reach a box at the ") +
                           (low ? "hips" : "chest") + " (" + std::to_string(best) +
                           " of their length)");
}

/** Whether a clip holds its box low (InteractionClipParameters::low_hold_share). */
bool holdLow(std::mt19937& rng, const InteractionClipParameters& params) {
  return uniform(rng, 0.f, 1.f) < params.low_hold_share;
}

BoxLift boxLift(const Rig& rig, std::mt19937& rng, const InteractionClipParameters& params) {
  BoxLift b;
  b.half = Eigen::Vector3f(uniform(rng, 0.125f, 0.2f), uniform(rng, 0.14f, 0.2f),
                           uniform(rng, 0.12f, 0.2f));
  b.grasp = boxGrasp(b.half, params.hand_clearance);
  const float toes = rig.hip[1].x() + rig.toe_tip[1].x();
  bool found = false;
  float best = 1e9f;
  for (int t = 0; t < kTries && !found; ++t) {
    KeyPose k = standing(rig);
    k.root = Eigen::Vector3f(-uniform(rng, 0.02f, 0.06f), 0.f,
                             rig.stand_height - uniform(rng, 0.42f, 0.6f));
    k.bend = uniform(rng, 1.0f, 1.4f);
    const float x = toes + b.half.x() + uniform(rng, 0.02f, 0.06f);
    b.on_floor = placed(Eigen::Vector3f(x, uniform(rng, -0.03f, 0.03f), b.half.z()));
    const float stretch = armStretch(rig, k, worldPoints(b.on_floor, b.grasp));
    best = std::min(best, stretch);
    if (stretch <= kArmReach) {
      k.wrist = grasp(0, b.grasp);
      b.crouch = k;
      found = true;
    }
  }
  if (!found)
    throw std::runtime_error("interaction clips: the arms do not reach a box on the floor (" +
                             std::to_string(best) + " of their length)");
  b.stand_hold = holdingBox(rig, rng, b.half, b.grasp, holdLow(rng, params), b.at_chest);
  return b;
}

ScriptObject boxObject(const Eigen::Vector3f& half) {
  ScriptObject o;
  o.object.name = "box";
  o.object.mesh = primitives::makeBox(-half, half);
  o.object.placement = GeneratedObject::Placement::Track;
  return o;
}

/** Object keys at the keys' times: \a poses[i] at key i. */
void keyObject(ScriptObject& o, const std::vector<KeyPose>& keys,
               const std::vector<Eigen::Isometry3f>& poses) {
  double t = 0.0;
  for (std::size_t i = 0; i < keys.size(); ++i) {
    t += keys[i].duration;
    o.keys.push_back({t, poses[i]});
  }
}

Script pickUpOrPutDown(const Rig& rig, std::mt19937& rng, const Timing& time,
                       const InteractionClipParameters& params, bool pick_up) {
  const BoxLift b = boxLift(rig, rng, params);
  KeyPose near = b.crouch; // the hands beside the box, not yet on it
  near.wrist = grasp(0, b.grasp, Eigen::Vector3f(0.f, 0.08f, 0.06f));
  Script s;
  s.objects.push_back(boxObject(b.half));
  std::vector<Eigen::Isometry3f> poses;
  if (pick_up) {
    s.keys = {standing(rig),
              after(near, time(1.0)),
              after(b.crouch, time(0.35)),
              after(b.crouch, time(0.25)),
              after(b.stand_hold, time(1.1)),
              after(b.stand_hold, time(0.4))};
    poses = {b.on_floor, b.on_floor, b.on_floor, b.on_floor, b.at_chest, b.at_chest};
  } else {
    s.keys = {b.stand_hold,
              after(b.stand_hold, time(0.4)),
              after(b.crouch, time(1.1)),
              after(b.crouch, time(0.25)),
              after(near, time(0.35)),
              after(standing(rig), time(1.0))};
    poses = {b.at_chest, b.at_chest, b.on_floor, b.on_floor, b.on_floor, b.on_floor};
  }
  keyObject(s.objects[0], s.keys, poses);
  return s;
}

/** A walk forward (+x) from \a k: \a steps steps of \a step metres, the first with foot
 * \a swing, the last closing the feet; each half step a key (the swing foot at mid-step, lifted
 * by a height drawn from [lift_min, lift_max]; then landed), appended by \a add(key, duration).
 * \a k ends as the last key. */
void walk(std::mt19937& rng, const Timing& time, KeyPose& k, float step, int steps, int swing,
          float lift_min, float lift_max, const std::function<void(const KeyPose&, double)>& add) {
  std::array<float, 2> foot{{k.ankle[0].x(), k.ankle[1].x()}};
  for (int i = 0; i < steps; ++i, swing = 1 - swing) {
    const float from = foot[swing];
    const float to = i + 1 == steps ? foot[1 - swing] : foot[1 - swing] + step;
    const double half_step = time(0.28);
    KeyPose mid = k;
    mid.ankle[swing].x() = 0.5f * (from + to);
    mid.ankle[swing].z() += uniform(rng, lift_min, lift_max);
    mid.root.x() = 0.5f * (0.5f * (from + foot[1 - swing]) + 0.5f * (to + foot[1 - swing]));
    mid.root.z() += 0.01f;
    add(mid, half_step);
    foot[swing] = to;
    k.ankle[swing].x() = to;
    k.root.x() = 0.5f * (foot[0] + foot[1]);
    add(k, half_step);
  }
}

float stepLength(const Rig& rig, std::mt19937& rng) {
  return uniform(rng, 0.28f, 0.42f) * rig.leg_length / 0.82f;
}

Script carry(const Rig& rig, std::mt19937& rng, const Timing& time,
             const InteractionClipParameters& params) {
  const Eigen::Vector3f half(uniform(rng, 0.125f, 0.2f), uniform(rng, 0.14f, 0.2f),
                             uniform(rng, 0.12f, 0.18f));
  Eigen::Isometry3f at_chest;
  const KeyPose hold = holdingBox(rig, rng, half, boxGrasp(half, params.hand_clearance),
                                  holdLow(rng, params), at_chest);
  Script s;
  s.objects.push_back(boxObject(half));
  const float step = stepLength(rig, rng);
  const int steps = 3 + static_cast<int>(rng() % 3);
  const int swing = static_cast<int>(rng() % 2);
  std::vector<Eigen::Isometry3f> poses;
  const auto add = [&](KeyPose k, double duration) {
    k.duration = duration;
    Eigen::Isometry3f box = at_chest;
    box.translation().x() += k.root.x();
    s.keys.push_back(k);
    poses.push_back(box);
  };
  add(hold, 0.0);
  KeyPose k = hold;
  walk(rng, time, k, step, steps, swing, 0.06f, 0.1f, add);
  add(k, time(0.3));
  keyObject(s.objects[0], s.keys, poses);
  return s;
}

/** Distance in the floor plane from a point to a hoop's rim (a circle of \a radius). */
float toRim(const Eigen::Vector3f& p, const Eigen::Vector3f& centre, float radius) {
  return std::abs((p - centre).head<2>().norm() - radius);
}

/** Stepping over a hula hoop lying on the floor (thesis 5.5.3's "stepping over an object", 27
 * clips, hoops most of them): a walk across it, the swing foot lifted high; the hoop's place
 * is drawn so no foot lands on the rim. */
Script stepOver(const Rig& rig, std::mt19937& rng, const Timing& time) {
  const float radius = uniform(rng, 0.35f, 0.5f), tube = uniform(rng, 0.01f, 0.02f);
  ScriptObject hoop;
  hoop.object.name = "hoop";
  hoop.object.mesh =
      primitives::makeTorus(Eigen::Vector3f::Zero(), Eigen::Vector3f::UnitZ(), radius, tube, 48, 8);
  hoop.object.placement = GeneratedObject::Placement::Fixed;
  const float toes = rig.standingAnkle(0).x() + rig.toe_tip[0].x();
  const float heel = 0.08f; // behind the ankle
  // Landings a stride apart leave gaps of a few decimetres for the rims: draws are cheap, and
  // some bodies and strides need many.
  for (int attempt = 0; attempt < 20 * kTries; ++attempt) {
    const float step = stepLength(rig, rng);
    const int swing = static_cast<int>(rng() % 2);
    const float near = toes + uniform(rng, 0.1f, 0.3f);
    const Eigen::Vector3f centre(near + radius, uniform(rng, -0.08f, 0.08f), tube);
    // Enough steps to be past the far rim with both feet.
    const int steps = 2 + static_cast<int>(std::ceil((near + 2.f * radius + 0.25f) / step));
    Script s;
    const auto add = [&](KeyPose k, double duration) {
      k.duration = duration;
      s.keys.push_back(k);
    };
    KeyPose k = standing(rig);
    add(k, 0.0);
    walk(rng, time, k, step, steps, swing, 0.14f, 0.22f, add);
    add(k, time(0.3));
    bool clear = true;
    for (const KeyPose& key : s.keys)
      for (int side = 0; side < 2 && clear; ++side) {
        const Eigen::Vector3f& a = key.ankle[side];
        if (a.z() > rig.ankle_height + 0.05f)
          continue; // in the air
        for (const float dx : {-heel, 0.f, rig.toe_tip[side].x()})
          clear = clear && toRim(a + Eigen::Vector3f(dx, 0.f, 0.f), centre, radius) > tube + 0.03f;
      }
    if (!clear)
      continue;
    hoop.keys.push_back({0.0, placed(centre)});
    s.objects.push_back(hoop);
    return s;
  }
  throw std::runtime_error("interaction clips: no hoop placement clear of the feet");
}

Script sitOrStand(const Rig& rig, std::mt19937& rng, const Timing& time,
                  const InteractionClipParameters& params, bool sit) {
  const float seat = uniform(rng, 0.40f, 0.48f), depth = uniform(rng, 0.40f, 0.48f),
              width = uniform(rng, 0.42f, 0.5f), back = uniform(rng, 0.35f, 0.5f);
  const float t = 0.04f, hd = 0.5f * depth, hw = 0.5f * width;
  std::vector<pcl::PolygonMesh> parts{
      primitives::makeBox(Eigen::Vector3f(-hd, -hw, seat - t), Eigen::Vector3f(hd, hw, seat)),
      primitives::makeBox(Eigen::Vector3f(-hd, -hw, seat),
                          Eigen::Vector3f(-hd + t, hw, seat + back))};
  for (float x : {-hd, hd - t})
    for (float y : {-hw, hw - t})
      parts.push_back(
          primitives::makeBox(Eigen::Vector3f(x, y, 0.f), Eigen::Vector3f(x + t, y + t, seat - t)));
  ScriptObject chair;
  chair.object.name = "chair";
  chair.object.mesh = primitives::merge(parts);
  chair.object.placement = GeneratedObject::Placement::Fixed;
  // Behind the heels, facing the way the character faces, or turned by 75-90 degrees either
  // way: people sit sideways on a chair, its back at their side (the thesis's chair clips are
  // sitting down in more than one way).
  const bool sideways = uniform(rng, 0.f, 1.f) < params.sideways_share;
  const float yaw = sideways ? (rng() % 2 ? 1.f : -1.f) * uniform(rng, 1.31f, 1.571f) : 0.f;
  const float front = rig.standingAnkle(0).x() - uniform(rng, 0.06f, 0.12f);
  // The seat's front edge at `front`; sideways, the back 26 cm or more beside the root.
  const float side = sideways ? (yaw > 0.f ? 1.f : -1.f) * std::max(0.f, 0.26f - hd) : 0.f;
  Eigen::Isometry3f pose = placed(
      Eigen::Vector3f(front - (sideways ? hw : hd), side + uniform(rng, -0.02f, 0.02f), 0.f));
  pose.linear() = Eigen::AngleAxisf(yaw, Eigen::Vector3f::UnitZ()).toRotationMatrix();
  chair.keys.push_back({0.0, pose});

  KeyPose lowering = standing(rig);
  lowering.root = Eigen::Vector3f(front - 0.05f, 0.f, rig.stand_height - uniform(rng, 0.2f, 0.28f));
  lowering.bend = uniform(rng, 0.45f, 0.65f);
  KeyPose seated = standing(rig);
  // Against the back, or across the middle of the seat when sideways.
  const float seated_x = sideways ? pose.translation().x() - uniform(rng, 0.02f, 0.06f)
                                  : pose.translation().x() - hd + t + uniform(rng, 0.13f, 0.17f);
  seated.root =
      Eigen::Vector3f(seated_x, 0.f, seat + 0.08f - rig.hip[0].z() + uniform(rng, 0.f, 0.02f));
  seated.bend = -uniform(rng, 0.05f, 0.2f);
  seated.ankle[0].x() += uniform(rng, 0.f, 0.1f);
  seated.ankle[1].x() += uniform(rng, 0.f, 0.1f);
  // The hands on the thighs.
  seated.wrist = {{onShoulder(Eigen::Vector3f(0.28f, -0.02f, -0.36f)),
                   onShoulder(Eigen::Vector3f(0.28f, 0.02f, -0.36f))}};
  Script s;
  s.objects.push_back(chair);
  if (sit)
    s.keys = {standing(rig), after(lowering, time(0.8)), after(seated, time(0.7)),
              after(seated, time(0.8))};
  else
    s.keys = {seated, after(seated, time(0.6)), after(lowering, time(0.8)),
              after(standing(rig), time(0.8))};
  return s;
}

/** Lowers the root (the other knee bends) until the right leg reaches its ankle target. */
void supportKick(const Rig& rig, KeyPose& k) {
  for (int i = 0; i < 20; ++i) {
    const JointFrames f = rig.trunk(Eigen::Isometry3f::Identity(), k.root, k.bend, k.twist);
    const float d = (k.ankle[1] - f[rig.upleg[1]].translation()).norm();
    if (d <= kLegReach * rig.leg_length)
      return;
    k.root.z() -= d - kLegReach * rig.leg_length + 0.005f;
  }
}

Script kick(const Rig& rig, std::mt19937& rng, const Timing& time) {
  const float r = uniform(rng, 0.10f, 0.13f);
  const Eigen::Vector3f ankle = rig.standingAnkle(1);
  const Eigen::Vector3f ball(ankle.x() + rig.toe_tip[1].x() + r + uniform(rng, 0.12f, 0.22f),
                             ankle.y() + uniform(rng, -0.03f, 0.03f), r);
  ScriptObject o;
  o.object.name = "ball";
  o.object.mesh = primitives::makeSphere(Eigen::Vector3f::Zero(), r, 2);
  o.object.placement = GeneratedObject::Placement::Track;
  o.linear = true;

  KeyPose windup = standing(rig);
  windup.root.y() += uniform(rng, 0.03f, 0.06f);
  windup.root.z() -= 0.03f;
  windup.bend = -0.1f;
  windup.ankle[1] = Eigen::Vector3f(ankle.x() - uniform(rng, 0.2f, 0.3f), ankle.y(),
                                    rig.ankle_height + uniform(rng, 0.18f, 0.26f));
  supportKick(rig, windup);
  KeyPose contact = windup;
  contact.bend = 0.f;
  // The toes' End Site on the back of the ball.
  contact.ankle[1] = ball - Eigen::Vector3f(r + 0.01f, 0.f, 0.f) - rig.toe_tip[1];
  contact.ankle[1].z() = std::max(contact.ankle[1].z(), rig.ankle_height);
  contact.kick = true;
  supportKick(rig, contact);
  KeyPose follow = contact;
  follow.kick = false;
  follow.bend = 0.1f;
  follow.ankle[1] = Eigen::Vector3f(ball.x() - 0.5f * r, ankle.y(), uniform(rng, 0.25f, 0.35f));
  supportKick(rig, follow);
  Script s;
  s.keys = {standing(rig), after(windup, time(0.55)), after(contact, time(0.18)),
            after(follow, time(0.25)), after(standing(rig), time(0.55))};
  double contact_time = 0.0, end = 0.0;
  for (std::size_t i = 0; i < s.keys.size(); ++i) {
    end += s.keys[i].duration;
    if (i == 2)
      contact_time = end;
  }
  const float speed = uniform(rng, 2.5f, 4.5f);
  o.keys = {{0.0, placed(ball)},
            {contact_time, placed(ball)},
            {end, placed(ball + Eigen::Vector3f(speed * static_cast<float>(end - contact_time), 0.f,
                                                0.f))}};
  s.objects.push_back(o);
  return s;
}

Script lean(const Rig& rig, std::mt19937& rng, const Timing& time,
            const InteractionClipParameters& params) {
  const float height = uniform(rng, 0.70f, 0.8f), depth = uniform(rng, 0.5f, 0.8f),
              width = uniform(rng, 0.8f, 1.2f), t = 0.04f, leg = 0.05f;
  const float hd = 0.5f * depth, hw = 0.5f * width;
  std::vector<pcl::PolygonMesh> parts{
      primitives::makeBox(Eigen::Vector3f(-hd, -hw, height - t), Eigen::Vector3f(hd, hw, height))};
  for (float x : {-hd, hd - leg})
    for (float y : {-hw, hw - leg})
      parts.push_back(primitives::makeBox(Eigen::Vector3f(x, y, 0.f),
                                          Eigen::Vector3f(x + leg, y + leg, height - t)));
  ScriptObject table;
  table.object.name = "table";
  table.object.mesh = primitives::merge(parts);
  table.object.placement = GeneratedObject::Placement::Fixed;
  const float toes = rig.standingAnkle(0).x() + rig.toe_tip[0].x();
  for (int attempt = 0; attempt < kTries; ++attempt) {
    KeyPose leaning = standing(rig);
    leaning.root.x() -= uniform(rng, 0.f, 0.05f);
    leaning.root.z() -= uniform(rng, 0.02f, 0.08f);
    leaning.bend = uniform(rng, 0.7f, 1.1f);
    const float edge = toes + uniform(rng, 0.f, 0.12f);
    const Eigen::Isometry3f pose =
        placed(Eigen::Vector3f(edge + hd, uniform(rng, -0.05f, 0.05f), 0.f));
    const float in = uniform(rng, 0.04f, 0.1f), apart = uniform(rng, 0.18f, 0.28f);
    const std::array<Eigen::Vector3f, 2> palms{
        {Eigen::Vector3f(-hd + in, apart, height + 0.5f * params.hand_clearance),
         Eigen::Vector3f(-hd + in, -apart, height + 0.5f * params.hand_clearance)}};
    if (!armsReach(rig, leaning, worldPoints(pose, palms)))
      continue;
    leaning.wrist = grasp(0, palms);
    KeyPose near = leaning;
    near.wrist = grasp(0, palms, Eigen::Vector3f(0.f, 0.f, 0.08f));
    table.keys.push_back({0.0, pose});
    Script s;
    s.objects.push_back(table);
    s.keys = {standing(rig),
              after(near, time(0.9)),
              after(leaning, time(0.3)),
              after(leaning, uniform(rng, 0.8f, 1.4f) * time(1.0)),
              after(near, time(0.3)),
              after(standing(rig), time(0.9))};
    return s;
  }
  throw std::runtime_error("interaction clips: the arms do not reach a table");
}

Script swing(const Rig& rig, std::mt19937& rng, const Timing& time) {
  const float length = uniform(rng, 0.7f, 1.0f), radius = uniform(rng, 0.015f, 0.025f);
  ScriptObject stick;
  stick.object.name = "stick";
  stick.object.mesh = primitives::makeCylinder(Eigen::Vector3f(0.f, 0.f, -0.1f),
                                               Eigen::Vector3f::UnitZ(), radius, length, 16);
  // In the fist: along the hand's thumb side (its frame's +z), 5 cm toward the fingers (-x for
  // the right hand of a CMU skeleton), below the palm.
  stick.object.placement = GeneratedObject::Placement::Attached;
  stick.object.joint = "RightHand";
  stick.object.transform = placed(Eigen::Vector3f(-0.05f, -0.03f, 0.f));
  const auto at = [&](float x, float y, float z, float twist) {
    KeyPose k = standing(rig);
    k.twist = twist;
    k.wrist[1] =
        onShoulder(Eigen::Vector3f(x, y, z) + Eigen::Vector3f(uniform(rng, -0.04f, 0.04f),
                                                              uniform(rng, -0.04f, 0.04f),
                                                              uniform(rng, -0.04f, 0.04f)));
    return k;
  };
  const float power = uniform(rng, 0.8f, 1.2f);
  Script s;
  s.objects.push_back(stick);
  s.keys = {standing(rig),
            after(at(0.3f, 0.05f, -0.3f, 0.f), time(0.6)),
            after(at(-0.05f, -0.2f, 0.2f, -0.35f * power), time(0.55)),
            after(at(0.4f, 0.3f, -0.15f, 0.3f * power), time(0.3)),
            after(at(0.1f, 0.4f, 0.1f, 0.45f * power), time(0.35)),
            after(standing(rig), time(0.7))};
  return s;
}

} // namespace

void mirror(Script& script) {
  // Character axes: x forward, y left, z up; a joint's own axes are the file's in the rest pose,
  // where x is the body's left.
  const Eigen::Matrix3f m = Eigen::Vector3f(1.f, -1.f, 1.f).asDiagonal();
  const Eigen::Matrix3f mx = Eigen::Vector3f(-1.f, 1.f, 1.f).asDiagonal();
  const auto reflect = [](const Eigen::Isometry3f& pose, const Eigen::Matrix3f& r) {
    Eigen::Isometry3f out = Eigen::Isometry3f::Identity();
    out.linear() = r * pose.linear() * r;
    out.translation() = r * pose.translation();
    return out;
  };
  for (KeyPose& k : script.keys) {
    k.root = m * k.root;
    k.twist = -k.twist;
    std::swap(k.ankle[0], k.ankle[1]);
    std::swap(k.wrist[0], k.wrist[1]);
    for (int side = 0; side < 2; ++side) {
      k.ankle[side] = m * k.ankle[side];
      k.wrist[side].point = m * k.wrist[side].point; // shoulder or object axes, both mirrored
    }
    k.kick_side = 1 - k.kick_side;
  }
  for (ScriptObject& o : script.objects) {
    for (ObjectKey& key : o.keys)
      key.pose = reflect(key.pose, m);
    if (o.object.placement != GeneratedObject::Placement::Attached)
      continue;
    std::string& joint = o.object.joint;
    if (joint.rfind("Right", 0) == 0)
      joint = "Left" + joint.substr(5);
    else if (joint.rfind("Left", 0) == 0)
      joint = "Right" + joint.substr(4);
    o.object.transform = reflect(o.object.transform, mx);
  }
}

Script makeScript(InteractionClass label, const Rig& rig, std::mt19937& rng, float tempo,
                  const InteractionClipParameters& params) {
  const Timing time{rng, tempo};
  switch (label) {
  case InteractionClass::PickUp:
    return pickUpOrPutDown(rig, rng, time, params, true);
  case InteractionClass::PutDown:
    return pickUpOrPutDown(rig, rng, time, params, false);
  case InteractionClass::Carry:
    return carry(rig, rng, time, params);
  case InteractionClass::SitDown:
    return sitOrStand(rig, rng, time, params, true);
  case InteractionClass::StandUp:
    return sitOrStand(rig, rng, time, params, false);
  case InteractionClass::Kick:
    return kick(rig, rng, time);
  case InteractionClass::Lean:
    return lean(rig, rng, time, params);
  case InteractionClass::Swing:
    return swing(rig, rng, time);
  case InteractionClass::StepOver:
    return stepOver(rig, rng, time);
  }
  throw std::invalid_argument("interaction clips: unknown class");
}

} // namespace detail
} // namespace ibs
} // namespace pcl
