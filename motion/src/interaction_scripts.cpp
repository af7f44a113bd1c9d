// The classes' scripts (interaction_script.h): key poses and object keys in the character's
// coordinates, with sizes, placements and durations drawn per clip. Nominal durations are
// seconds at tempo 1; placements are drawn, then checked against the rig's reach (an arm's
// target within 0.96 of its reach from the shoulder, a leg's within 0.95), and drawn again if
// the body could not reach them.
#include "script_parts.h"

#include <pcl/ibs/primitives.h>

#include <cmath>
#include <functional>
#include <stdexcept>

namespace pcl {
namespace ibs {
namespace detail {

Script liftScript(const Rig& rig, const BoxLift& b, ScriptObject object, const Timing& time,
                  bool pick_up, const Eigen::Vector3f& approach) {
  KeyPose near = b.crouch; // the hands beside the object, not yet on it
  near.wrist = grasp(0, b.grasp, approach);
  for (int side = 0; side < 2; ++side)
    if (!b.holds[side])
      near.wrist[side] = b.crouch.wrist[side];
  Script s;
  s.objects.push_back(std::move(object));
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

Script pickUpOrPutDown(const Rig& rig, std::mt19937& rng, const Timing& time,
                       const InteractionClipParameters& params, bool pick_up) {
  const BoxLift b = boxLift(rig, rng, params);
  Script s = liftScript(rig, b, boxObject(b.half), time, pick_up);
  s.variant = "box";
  return s;
}

Script carryHeld(const Rig& rig, std::mt19937& rng, const Timing& time, const KeyPose& hold,
                 const Eigen::Isometry3f& held, ScriptObject object) {
  Script s;
  s.objects.push_back(std::move(object));
  const float step = stepLength(rig, rng);
  const int steps = 3 + static_cast<int>(rng() % 3);
  const int swing = static_cast<int>(rng() % 2);
  std::vector<Eigen::Isometry3f> poses;
  const auto add = [&](KeyPose k, double duration) {
    k.duration = duration;
    Eigen::Isometry3f pose = held;
    pose.translation().x() += k.root.x();
    s.keys.push_back(k);
    poses.push_back(pose);
  };
  add(hold, 0.0);
  KeyPose k = hold;
  walk(rng, time, k, step, steps, swing, 0.06f, 0.1f, add);
  add(k, time(0.3));
  keyObject(s.objects[0], s.keys, poses);
  return s;
}

Script carry(const Rig& rig, std::mt19937& rng, const Timing& time,
             const InteractionClipParameters& params) {
  const Eigen::Vector3f half(uniform(rng, 0.125f, 0.2f), uniform(rng, 0.14f, 0.2f),
                             uniform(rng, 0.12f, 0.18f));
  Eigen::Isometry3f at_chest;
  const KeyPose hold = holdingBox(rig, rng, half, boxGrasp(half, params.hand_clearance),
                                  holdLow(rng, params), at_chest);
  Script s = carryHeld(rig, rng, time, hold, at_chest, boxObject(half));
  s.variant = "box";
  return s;
}

/** Stepping over (or through) an obstacle (thesis 5.5.3's "stepping over an object", 27 clips,
 * hoops most of them): a walk across it, the swing foot lifted high; the obstacle's place is
 * drawn so no foot lands on it. Through an upright hoop the walk ducks (the trunk bent, the root
 * lowered) while the body passes its plane; only the feet are checked against the rim. */
Script stepOver(const Rig& rig, std::mt19937& rng, const Timing& time, Obstacle obstacle) {
  ScriptObject o;
  o.object.placement = GeneratedObject::Placement::Fixed;
  // The obstacle's extent along the walk and its centre's height; whether a foot point (relative
  // to the centre) is clear of it in the floor plane.
  float depth = 0.f, height = 0.f;
  std::function<bool(const Eigen::Vector3f&)> clear_of;
  switch (obstacle) {
  case Obstacle::FlatHoop: {
    const float radius = uniform(rng, 0.35f, 0.5f), tube = uniform(rng, 0.01f, 0.02f);
    o.object.name = "hoop";
    o.object.mesh = primitives::makeTorus(Eigen::Vector3f::Zero(), Eigen::Vector3f::UnitZ(), radius,
                                          tube, 48, 8);
    depth = 2.f * radius;
    height = tube;
    clear_of = [=](const Eigen::Vector3f& p) {
      return toRim(p, Eigen::Vector3f::Zero(), radius) > tube + 0.03f;
    };
    break;
  }
  case Obstacle::UprightHoop: {
    // Large hoops (1-1.2 m across), standing in the plane across the walk.
    const float radius = uniform(rng, 0.5f, 0.6f), tube = uniform(rng, 0.01f, 0.02f);
    o.object.name = "upright_hoop";
    o.object.mesh = primitives::makeTorus(Eigen::Vector3f::Zero(), Eigen::Vector3f::UnitX(), radius,
                                          tube, 48, 8);
    depth = 2.f * tube;
    height = radius + tube;
    clear_of = [=](const Eigen::Vector3f& p) { return std::abs(p.x()) > tube + 0.03f; };
    break;
  }
  case Obstacle::Stick: {
    const float length = uniform(rng, 0.8f, 1.2f), radius = uniform(rng, 0.015f, 0.025f);
    o.object.name = "stick";
    o.object.mesh = primitives::makeCylinder(Eigen::Vector3f(0.f, -0.5f * length, 0.f),
                                             Eigen::Vector3f::UnitY(), radius, length, 16);
    depth = 2.f * radius;
    height = radius;
    clear_of = [=](const Eigen::Vector3f& p) { return std::abs(p.x()) > radius + 0.03f; };
    break;
  }
  case Obstacle::Beam: {
    // A beam on the floor, 4-7 cm deep: a walk's landings leave no room for a deeper box.
    const Eigen::Vector3f half(uniform(rng, 0.02f, 0.035f), uniform(rng, 0.25f, 0.4f),
                               uniform(rng, 0.04f, 0.07f));
    o.object.name = "beam";
    o.object.mesh = primitives::makeBox(-half, half);
    depth = 2.f * half.x();
    height = half.z();
    clear_of = [=](const Eigen::Vector3f& p) { return std::abs(p.x()) > half.x() + 0.03f; };
    break;
  }
  }
  // Under a rim 0.9-1.1 m up the head must pass below about 0.85 m: the trunk bent by 70-80
  // degrees, the root 30-38 cm down. The hoop stands farther ahead than a lying obstacle, so the
  // duck is made before the head (leading the root by some 60 cm) reaches it.
  const bool duck = obstacle == Obstacle::UprightHoop;
  const float duck_bend = duck ? uniform(rng, 1.2f, 1.4f) : 0.f;
  const float duck_drop = duck ? uniform(rng, 0.3f, 0.38f) : 0.f;
  const float ahead = duck ? 0.8f : 0.f;
  const float toes = rig.standingAnkle(0).x() + rig.toe_tip[0].x();
  const float heel = 0.08f; // behind the ankle
  // Landings a stride apart leave gaps of a few decimetres for the rims: draws are cheap, and
  // some bodies and strides need many.
  for (int attempt = 0; attempt < 20 * kTries; ++attempt) {
    const float step = stepLength(rig, rng);
    const int swing = static_cast<int>(rng() % 2);
    const float near = toes + ahead + uniform(rng, 0.1f, 0.3f);
    const Eigen::Vector3f centre(near + 0.5f * depth, uniform(rng, -0.08f, 0.08f), height);
    // Enough steps to be past the far side with both feet.
    const int steps = 2 + static_cast<int>(std::ceil((near + depth + 0.25f) / step));
    Script s;
    const auto add = [&](KeyPose k, double duration) {
      k.duration = duration;
      // Bent under the rim from 1.1 m before its plane (the head leads the root) to 25 cm past.
      if (duck && k.root.x() > centre.x() - 1.1f && k.root.x() < centre.x() + 0.25f) {
        k.bend = duck_bend;
        k.root.z() -= duck_drop;
      }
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
          clear = clear && clear_of(a + Eigen::Vector3f(dx, 0.f, 0.f) - centre);
      }
    if (!clear)
      continue;
    o.keys.push_back({0.0, placed(centre)});
    s.objects.push_back(o);
    s.variant = o.object.name;
    return s;
  }
  throw std::runtime_error("interaction clips: no obstacle placement clear of the feet");
}

pcl::PolygonMesh seatMesh(Seat seat, float height, float hd, float hw, float back, float t) {
  if (seat == Seat::Box)
    return primitives::makeBox(Eigen::Vector3f(-hd, -hw, 0.f), Eigen::Vector3f(hd, hw, height));
  std::vector<pcl::PolygonMesh> parts{
      primitives::makeBox(Eigen::Vector3f(-hd, -hw, height - t), Eigen::Vector3f(hd, hw, height))};
  if (seat == Seat::Chair)
    parts.push_back(primitives::makeBox(Eigen::Vector3f(-hd, -hw, height),
                                        Eigen::Vector3f(-hd + t, hw, height + back)));
  if (seat == Seat::Bench) // two end panels
    for (float y : {-hw, hw - t})
      parts.push_back(primitives::makeBox(Eigen::Vector3f(-hd, y, 0.f),
                                          Eigen::Vector3f(hd, y + t, height - t)));
  else
    for (float x : {-hd, hd - t})
      for (float y : {-hw, hw - t})
        parts.push_back(primitives::makeBox(Eigen::Vector3f(x, y, 0.f),
                                            Eigen::Vector3f(x + t, y + t, height - t)));
  return primitives::merge(parts);
}

const char* seatName(Seat seat) {
  switch (seat) {
  case Seat::Chair:
    return "chair";
  case Seat::Stool:
    return "stool";
  case Seat::Box:
    return "box_seat";
  case Seat::Bench:
    return "bench";
  }
  return "seat";
}

SeatDraw drawSeat(Seat kind, std::mt19937& rng) {
  SeatDraw d;
  d.height = uniform(rng, 0.40f, 0.48f);
  const float depth = uniform(rng, 0.40f, 0.48f);
  float width = uniform(rng, 0.42f, 0.5f);
  d.back = uniform(rng, 0.35f, 0.5f);
  if (kind == Seat::Bench) // for two or three
    width *= uniform(rng, 2.4f, 3.2f);
  d.hd = 0.5f * depth;
  d.hw = 0.5f * width;
  d.object.object.name = seatName(kind);
  d.object.object.mesh = seatMesh(kind, d.height, d.hd, d.hw, d.back, d.t);
  d.object.object.placement = GeneratedObject::Placement::Fixed;
  // What no bone may enter when the seat is not sat on: its whole box, the chair's back too.
  d.bounds = Eigen::AlignedBox3f(
      Eigen::Vector3f(-d.hd, -d.hw, 0.f),
      Eigen::Vector3f(d.hd, d.hw, d.height + (kind == Seat::Chair ? d.back : 0.f)));
  return d;
}

Script sitOrStand(const Rig& rig, std::mt19937& rng, const Timing& time,
                  const InteractionClipParameters& params, bool sit, Seat kind) {
  const SeatDraw drawn = drawSeat(kind, rng);
  const float seat = drawn.height, t = drawn.t, hd = drawn.hd, hw = drawn.hw;
  ScriptObject chair = drawn.object;
  // Behind the heels, facing the way the character faces, or turned by 75-90 degrees either
  // way: people sit sideways on a chair, its back at their side (the thesis's chair clips are
  // sitting down in more than one way).
  // (Only a chair: on a stool, box or bench turning changes nothing of the interaction.)
  const bool sideways = uniform(rng, 0.f, 1.f) < params.sideways_share && kind == Seat::Chair;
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
  s.variant = chair.object.name;
  if (sit)
    s.keys = {standing(rig), after(lowering, time(0.8)), after(seated, time(0.7)),
              after(seated, time(0.8))};
  else
    s.keys = {seated, after(seated, time(0.6)), after(lowering, time(0.8)),
              after(standing(rig), time(0.8))};
  return s;
}

namespace {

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

} // namespace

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
  s.variant = "ball";
  return s;
}

Support makeSupport(SupportKind kind, std::mt19937& rng) {
  Support sup;
  sup.object.object.placement = GeneratedObject::Placement::Fixed;
  switch (kind) {
  case SupportKind::Table: {
    const float height = uniform(rng, 0.70f, 0.8f), depth = uniform(rng, 0.5f, 0.8f),
                width = uniform(rng, 0.8f, 1.2f), t = 0.04f, leg = 0.05f;
    const float hd = 0.5f * depth, hw = 0.5f * width;
    std::vector<Eigen::AlignedBox3f> parts;
    parts.emplace_back(Eigen::Vector3f(-hd, -hw, height - t), Eigen::Vector3f(hd, hw, height));
    for (float x : {-hd, hd - leg})
      for (float y : {-hw, hw - leg})
        parts.emplace_back(Eigen::Vector3f(x, y, 0.f),
                           Eigen::Vector3f(x + leg, y + leg, height - t));
    sup.object.object.name = "table";
    sup.object.object.mesh = boxesMesh(parts);
    sup = {sup.object, height, -hd, 0.04f, 0.1f, hw, parts};
    break;
  }
  case SupportKind::ChairBack: {
    // Leaning on a chair's back from behind it: the back toward the character, the palms on its
    // top edge.
    const float seat = uniform(rng, 0.42f, 0.48f), depth = uniform(rng, 0.40f, 0.48f),
                width = uniform(rng, 0.42f, 0.5f), back = uniform(rng, 0.35f, 0.5f), t = 0.04f;
    sup.object.object.name = "chair";
    sup.object.object.mesh = seatMesh(Seat::Chair, seat, 0.5f * depth, 0.5f * width, back, t);
    sup = {sup.object, seat + back, -0.5f * depth, 0.5f * t, 0.5f * t, 0.5f * width, {}};
    break;
  }
  case SupportKind::TallBox: {
    const Eigen::Vector3f half(uniform(rng, 0.2f, 0.3f), uniform(rng, 0.25f, 0.4f),
                               uniform(rng, 0.42f, 0.5f));
    sup.object.object.name = "tall_box";
    sup.object.object.mesh =
        primitives::makeBox(Eigen::Vector3f(-half.x(), -half.y(), 0.f),
                            Eigen::Vector3f(half.x(), half.y(), 2.f * half.z()));
    sup = {sup.object, 2.f * half.z(), -half.x(), 0.04f, 0.1f, half.y(), {}};
    break;
  }
  }
  return sup;
}

Script lean(const Rig& rig, std::mt19937& rng, const Timing& time,
            const InteractionClipParameters& params, SupportKind kind, bool walk_in,
            const BoxOnTop* box) {
  Support sup = makeSupport(kind, rng);
  ScriptObject& table = sup.object;
  ScriptObject boxed;
  if (box) {
    boxed.object.name = "box";
    boxed.object.mesh = primitives::makeBox(-box->half, box->half);
    boxed.object.placement = GeneratedObject::Placement::Fixed;
    table.solid = sup.parts; // the body clear of the table (the box: where the hands are)
  }
  const float toes = rig.standingAnkle(0).x() + rig.toe_tip[0].x();
  for (int attempt = 0; attempt < kTries; ++attempt) {
    KeyPose leaning = standing(rig);
    leaning.root.x() -= uniform(rng, 0.f, 0.05f);
    leaning.root.z() -= uniform(rng, 0.02f, 0.08f);
    leaning.bend = uniform(rng, 0.7f, 1.1f);
    const float edge = toes + uniform(rng, 0.f, 0.12f);
    const Eigen::Isometry3f pose =
        placed(Eigen::Vector3f(edge - sup.edge, uniform(rng, -0.05f, 0.05f), 0.f));
    const float in = uniform(rng, sup.in_min, sup.in_max);
    const float apart = std::min(uniform(rng, 0.18f, 0.28f), sup.half_width - 0.04f);
    const float z = sup.top + 0.5f * params.hand_clearance;
    std::array<Eigen::Vector3f, 2> palms{
        {Eigen::Vector3f(sup.edge + in, apart, z), Eigen::Vector3f(sup.edge + in, -apart, z)}};
    // With a box: it stands on the top, its near face box->in from the edge; the palms on its
    // top (as far apart as it allows) or on its side faces, in its frame.
    Eigen::Isometry3f box_pose = pose;
    if (box) {
      box_pose =
          pose * placed(Eigen::Vector3f(sup.edge + box->in + box->half.x(),
                                        uniform(rng, -0.05f, 0.05f), sup.top + box->half.z()));
      const float on = std::min(apart, box->half.y() - 0.03f);
      const float x = uniform(rng, -0.3f, 0.3f) * box->half.x(),
                  top = box->half.z() + 0.5f * params.hand_clearance;
      palms = box->sides ? boxGrasp(box->half, params.hand_clearance)
                         : std::array<Eigen::Vector3f, 2>{
                               {Eigen::Vector3f(x, on, top), Eigen::Vector3f(x, -on, top)}};
    }
    if (!armsReach(rig, leaning, worldPoints(box ? box_pose : pose, palms)))
      continue;
    leaning.wrist = grasp(0, palms);
    KeyPose near = leaning;
    near.wrist = grasp(0, palms, Eigen::Vector3f(0.f, 0.f, 0.08f));
    table.keys.push_back({0.0, pose});
    Script s;
    if (box) {
      boxed.keys.push_back({0.0, box_pose});
      s.objects.push_back(boxed);
    }
    s.objects.push_back(table);
    s.variant = box ? std::string(box->sides ? "box_sides_" : "box_top_") + table.object.name
                    : table.object.name;
    s.keys = {standing(rig),
              after(near, time(0.9)),
              after(leaning, time(0.3)),
              after(leaning, uniform(rng, 0.8f, 1.4f) * time(1.0)),
              after(near, time(0.3)),
              after(standing(rig), time(0.9))};
    if (walk_in) {
      // Two or three steps up to where the lean begins (the walk ends standing at the origin).
      const float step = stepLength(rig, rng);
      const int steps = 2 + static_cast<int>(rng() % 2);
      const int swing = static_cast<int>(rng() % 2);
      KeyPose k = standing(rig);
      const float from = static_cast<float>(steps - 1) * step;
      k.root.x() -= from;
      k.ankle[0].x() -= from;
      k.ankle[1].x() -= from;
      std::vector<KeyPose> keys{k};
      walk(rng, time, k, step, steps, swing, 0.06f, 0.1f,
           [&](const KeyPose& key, double d) { keys.push_back(after(key, d)); });
      keys.insert(keys.end(), s.keys.begin() + 1, s.keys.end());
      s.keys = std::move(keys);
    }
    return s;
  }
  throw std::runtime_error(std::string("interaction clips: the arms do not reach a ") +
                           table.object.name);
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
  s.variant = "stick";
  s.keys = {standing(rig),
            after(at(0.3f, 0.05f, -0.3f, 0.f), time(0.6)),
            after(at(-0.05f, -0.2f, 0.2f, -0.35f * power), time(0.55)),
            after(at(0.4f, 0.3f, -0.15f, 0.3f * power), time(0.3)),
            after(at(0.1f, 0.4f, 0.1f, 0.45f * power), time(0.35)),
            after(standing(rig), time(0.7))};
  return s;
}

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
  if (params.pool_variants && params.contrast_variants)
    return makeContrastScript(label, rig, rng, time, params);
  if (params.pool_variants)
    return makePooledScript(label, rig, rng, time, params);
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
  case InteractionClass::StepThrough:
    return stepOver(rig, rng, time, Obstacle::UprightHoop);
  case InteractionClass::Push:
    return push(rig, rng, time, params, false);
  case InteractionClass::WalkPast:
    return walkPast(rig, rng, time, SupportKind::Table);
  case InteractionClass::SquatBeside:
    return squatBeside(rig, rng, time, params, Seat::Chair);
  case InteractionClass::ReachPast:
    return reachPast(rig, rng, time, params, 0);
  case InteractionClass::HandsOnBox:
    return handsOnBox(rig, rng, time, params);
  }
  throw std::invalid_argument("interaction clips: unknown class");
}

} // namespace detail
} // namespace ibs
} // namespace pcl
