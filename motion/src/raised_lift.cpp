// Pick up and put down at another height than the floor (script_parts.h, raisedLift): a box taken
// from a table or a shelf, a ball from a table, a stick from a rack. The thesis's "pick up an
// object" (5.5.3) pools clips whose postures differ in this way (a crouch to the floor, a reach to
// a shelf), which is what a posture-based measure cannot pool; the support is the clip's second
// object, in the IBS with the body as every object is. Heights are those of real furniture (a
// table 0.70-0.80 m, a wall shelf 0.9-1.5 m, a wall rack 0.9-1.3 m), each draw checked against
// the drawn body's reach.
#include "script_parts.h"

#include <pcl/ibs/primitives.h>

#include <pcl/conversions.h>

#include <pcl/point_types.h>

#include <algorithm>
#include <limits>
#include <stdexcept>

namespace pcl {
namespace ibs {
namespace detail {

namespace {

/** A wall shelf: a board at 0.9-1.5 m (30-40 cm deep, or 10 cm more than \a fits; 80-120 cm
 * wide) on two brackets near its ends, fixed to a back panel standing on the floor and rising 40-50
 * cm above the board. No side panels: the elbows of two hands on a box flare out past them. */
Support shelf(std::mt19937& rng, float fits) {
  const float height = uniform(rng, 0.9f, 1.5f),
              depth = std::max(uniform(rng, 0.3f, 0.4f), fits + 0.1f),
              width = uniform(rng, 0.8f, 1.2f), above = uniform(rng, 0.4f, 0.5f), t = 0.03f;
  const float hd = 0.5f * depth, hw = 0.5f * width;
  Support sup;
  std::vector<Eigen::AlignedBox3f>& parts = sup.parts;
  // Parts that touch but do not overlap (a closed surface each).
  parts.emplace_back(Eigen::Vector3f(-hd, -hw, height - t), Eigen::Vector3f(hd - t, hw, height));
  for (const float y : {-hw + 0.05f, hw - 0.08f})
    parts.emplace_back(Eigen::Vector3f(-hd + 0.05f, y, height - t - 0.2f),
                       Eigen::Vector3f(hd - t, y + 0.03f, height - t));
  parts.emplace_back(Eigen::Vector3f(hd - t, -hw, 0.f), Eigen::Vector3f(hd, hw, height + above));
  sup.object.object.name = "shelf";
  sup.object.object.mesh = boxesMesh(parts);
  sup.object.object.placement = GeneratedObject::Placement::Fixed;
  sup.top = height;
  sup.edge = -hd;
  sup.in_min = 0.02f;
  sup.in_max = 0.06f;
  sup.half_width = hw;
  return sup;
}

/** A wall rack: two posts 4 cm square, each with a peg 7 cm long toward the character whose top
 * is at 0.9-1.3 m; a stick of \a length lies across the pegs, 8-12 cm of it past each post. */
Support rack(std::mt19937& rng, float length) {
  const float height = uniform(rng, 0.9f, 1.3f), w = 0.5f * length - uniform(rng, 0.08f, 0.12f);
  Support sup;
  std::vector<Eigen::AlignedBox3f>& parts = sup.parts;
  for (const float y : {-w, w}) {
    parts.emplace_back(Eigen::Vector3f(-0.02f, y - 0.02f, 0.f),
                       Eigen::Vector3f(0.02f, y + 0.02f, height + 0.15f));
    parts.emplace_back(Eigen::Vector3f(-0.09f, y - 0.02f, height - 0.03f),
                       Eigen::Vector3f(-0.02f, y + 0.02f, height));
  }
  sup.object.object.name = "rack";
  sup.object.object.mesh = boxesMesh(parts);
  sup.object.object.placement = GeneratedObject::Placement::Fixed;
  sup.top = height;
  sup.edge = -0.09f;
  // The stick's axis over the pegs' middle, 3.5 cm in from their tips.
  sup.in_min = sup.in_max = 0.035f;
  sup.half_width = w - 0.02f;
  return sup;
}

/** A box of half extents \a half, both hands on its sides. */
Liftable box(const Eigen::Vector3f& half, float clearance) {
  Liftable l;
  l.object = boxObject(half);
  l.near = half.x();
  l.rest_z = half.z();
  l.grasp = boxGrasp(half, clearance);
  return l;
}

/** A stick (0.8-1.1 m) lying across, both hands on it from above 12-20 cm either side of its
 * middle, held so in front of the waist (taken off a rack as a bar is; turned to point forward
 * in one hand, its front half would sweep through the rack's posts). */
Liftable bar(std::mt19937& rng, float clearance) {
  Liftable l;
  const float length = uniform(rng, 0.8f, 1.1f), r = uniform(rng, 0.015f, 0.025f),
              apart = uniform(rng, 0.12f, 0.2f);
  ScriptObject& o = l.object;
  o.object.name = "stick";
  o.object.mesh = primitives::makeCylinder(Eigen::Vector3f(0.f, -0.5f * length, 0.f),
                                           Eigen::Vector3f::UnitY(), r, length, 16);
  o.object.placement = GeneratedObject::Placement::Track;
  l.near = r;
  l.rest_z = r;
  l.grasp = {
      {Eigen::Vector3f(0.f, apart, r + clearance), Eigen::Vector3f(0.f, -apart, r + clearance)}};
  l.approach = Eigen::Vector3f(0.f, 0.f, 0.08f);
  return l;
}

/** The largest x of \a mesh's vertices turned by \a r (how far it reaches forward). */
float reachX(const pcl::PolygonMesh& mesh, const Eigen::Matrix3f& r) {
  pcl::PointCloud<pcl::PointXYZ> v;
  pcl::fromPCLPointCloud2(mesh.cloud, v);
  float x = -std::numeric_limits<float>::max();
  for (const auto& p : v)
    x = std::max(x, (r * p.getVector3fMap()).x());
  return x;
}

Eigen::Isometry3f lerp(const Eigen::Isometry3f& a, const Eigen::Isometry3f& b, float u) {
  Eigen::Isometry3f out = a;
  out.translation() = (1.f - u) * a.translation() + u * b.translation();
  return out;
}

/** Played backwards: the keys in reverse order, each taking the time its successor took. */
void reverse(std::vector<KeyPose>& keys, std::vector<Eigen::Isometry3f>& poses) {
  std::vector<KeyPose> r(keys.rbegin(), keys.rend());
  for (std::size_t j = 0; j < r.size(); ++j)
    r[j].duration = j == 0 ? 0.0 : keys[keys.size() - j].duration;
  keys = std::move(r);
  std::reverse(poses.begin(), poses.end());
}

} // namespace

Script raisedLift(const Rig& rig, std::mt19937& rng, const Timing& time,
                  const InteractionClipParameters& params, Raised what, bool pick_up) {
  const float c = params.hand_clearance;
  const bool is_box = what == Raised::BoxOnTable || what == Raised::BoxOnShelf;
  // A box as boxLift draws it.
  const Eigen::Vector3f half =
      is_box ? Eigen::Vector3f(uniform(rng, 0.125f, 0.2f), uniform(rng, 0.14f, 0.2f),
                               uniform(rng, 0.12f, 0.2f))
             : Eigen::Vector3f::Zero();
  const Liftable l = is_box                        ? box(half, c)
                     : what == Raised::BallOnTable ? liftable(1, rig, rng, c)
                                                   : bar(rng, c);
  Support sup;
  // The spine's bend at the reach: over a table, less at a rack, nearly upright at a shelf.
  float bend_min = 0.3f, bend_max = 0.8f;
  const char* variant = "box_table";
  switch (what) {
  case Raised::BoxOnTable:
  case Raised::BallOnTable:
    sup = makeSupport(SupportKind::Table, rng);
    sup.in_min = 0.02f;
    sup.in_max = 0.08f;
    variant = is_box ? "box_table" : "ball_table";
    break;
  case Raised::BoxOnShelf:
    sup = shelf(rng, 2.f * half.x());
    bend_min = 0.f;
    bend_max = 0.25f;
    variant = "box_shelf";
    break;
  case Raised::StickOnRack: {
    pcl::PointCloud<pcl::PointXYZ> v;
    pcl::fromPCLPointCloud2(l.object.object.mesh.cloud, v);
    float length = 0.f;
    for (const auto& p : v)
      length = std::max(length, 2.f * std::abs(p.y));
    sup = rack(rng, length); // its posts outside the hands
    sup.in_min = sup.in_max = sup.in_min - l.near;
    bend_min = 0.05f;
    bend_max = 0.4f;
    variant = "stick_rack";
    break;
  }
  }

  // The free hand hangs back and out, clear of the furniture in front of a bent trunk.
  const float down = -0.85f * rig.arm_reach;
  const std::array<WristAnchor, 2> free{{onShoulder(Eigen::Vector3f(-0.12f, 0.12f, down)),
                                         onShoulder(Eigen::Vector3f(-0.12f, -0.12f, down))}};
  const float toes = rig.hip[1].x() + rig.toe_tip[1].x();
  BoxLift b;
  b.half = half;
  b.grasp = l.grasp;
  b.holds = l.holds;
  float edge = 0.f;
  Eigen::Isometry3f support_pose;
  bool found = false;
  for (int t = 0; t < kTries && !found; ++t) {
    KeyPose k = standing(rig);
    k.root.x() += uniform(rng, -0.03f, 0.03f);
    k.root.z() -= uniform(rng, 0.f, 0.08f); // the knees a little bent
    k.bend = uniform(rng, bend_min, bend_max);
    // The toes up to 4 cm under the edge (a table's top, a shelf's board overhang them) or
    // 10 cm short of it.
    edge = toes + uniform(rng, -0.04f, 0.1f);
    const Eigen::Isometry3f on =
        placed(Eigen::Vector3f(edge + uniform(rng, sup.in_min, sup.in_max) + l.near,
                               l.lateral + uniform(rng, -0.03f, 0.03f), sup.top + l.rest_z));
    if (holdStretch(rig, k, l, on) > kArmReach)
      continue;
    k.wrist = holding(l, free);
    b.crouch = k;
    b.on_floor = on;
    // A table or shelf a little off the object's line; a rack's pegs either side of the stick.
    const float off = what == Raised::StickOnRack ? 0.f : uniform(rng, -0.05f, 0.05f);
    support_pose = placed(Eigen::Vector3f(edge - sup.edge, on.translation().y() + off, 0.f));
    found = true;
  }
  // The body is kept out of the support (requireClearOfSolids; lean's and walk past's tables,
  // made before that check, are not checked).
  sup.object.solid = sup.parts;
  if (!found)
    throw std::runtime_error(std::string("interaction clips: the arms do not reach a ") +
                             l.object.object.name + " on a " + sup.object.object.name);
  if (is_box)
    b.stand_hold = holdingBox(rig, rng, half, l.grasp, holdLow(rng, params), b.at_chest);
  else
    holdStanding(rig, rng, l, b);

  // Lifted off the support, then carried back over its edge by a step back with the trunk as it
  // reached (so the arms reach it all the way), and only then brought to the hold: neither the
  // object nor the body crosses the furniture.
  Eigen::Isometry3f lifted = b.on_floor;
  lifted.translation().z() += uniform(rng, 0.03f, 0.06f);
  const float rest_reach =
      lifted.translation().x() + reachX(l.object.object.mesh, Eigen::Matrix3f::Identity());
  const float held_reach =
      b.at_chest.translation().x() + reachX(l.object.object.mesh, b.at_chest.linear());
  // Far enough that the object, carried back, and its hold are 3 cm or more short of the edge.
  const float back = std::max(rest_reach, held_reach) - edge + 0.03f + uniform(rng, 0.02f, 0.06f);
  if (back > 0.55f)
    throw std::runtime_error("interaction clips: a step back of more than 55 cm from the " +
                             sup.object.object.name);
  KeyPose hold = b.stand_hold;
  hold.root.x() -= back;
  for (int side = 0; side < 2; ++side)
    hold.ankle[side].x() -= back;
  Eigen::Isometry3f held = b.at_chest;
  held.translation().x() -= back;
  // Half way from the carried-back reach to the hold (the arms' worst between two reached poses).
  KeyPose between = hold;
  between.root = 0.5f * (b.crouch.root + hold.root) - Eigen::Vector3f(0.5f * back, 0.f, 0.f);
  between.bend = 0.5f * (b.crouch.bend + hold.bend);
  Eigen::Isometry3f half_way = lerp(lifted, held, 0.5f);
  half_way.translation().x() -= 0.5f * back;
  if (holdStretch(rig, between, l, half_way) > kArmReach)
    throw std::runtime_error("interaction clips: the arms do not reach a " + l.object.object.name +
                             " brought from the " + sup.object.object.name);

  Script s;
  s.objects.push_back(l.object);
  sup.object.keys.push_back({0.0, support_pose});
  s.objects.push_back(sup.object);
  s.variant = variant;
  KeyPose near = b.crouch;
  near.wrist = grasp(0, b.grasp, l.approach);
  for (int side = 0; side < 2; ++side)
    if (!b.holds[side])
      near.wrist[side] = b.crouch.wrist[side];
  // Before that the hands come up in front of the edge (from hanging straight to the object they
  // would pass under a shelf's board), 8 cm short of it.
  KeyPose raise = near;
  const float inset = b.on_floor.translation().x() - edge;
  raise.wrist = grasp(0, b.grasp, l.approach - Eigen::Vector3f(inset + 0.08f, 0.f, 0.f));
  for (int side = 0; side < 2; ++side)
    if (!b.holds[side])
      raise.wrist[side] = b.crouch.wrist[side];
  s.keys = {standing(rig),
            after(raise, time(0.6)),
            after(near, time(0.5)),
            after(b.crouch, time(0.35)),
            after(b.crouch, time(0.25)),
            after(b.crouch, time(0.3))};
  std::vector<Eigen::Isometry3f> poses{b.on_floor, b.on_floor, b.on_floor,
                                       b.on_floor, b.on_floor, lifted};
  // The step back: one foot, then the other, each lifted at mid-step.
  const int first = static_cast<int>(rng() % 2);
  const float foot_lift = uniform(rng, 0.05f, 0.08f);
  for (int i = 1; i <= 4; ++i) {
    const float u = 0.25f * static_cast<float>(i);
    KeyPose k = b.crouch;
    k.root.x() -= u * back;
    for (int side = 0; side < 2; ++side) {
      const int step = side == first ? 1 : 3; // the key at which this foot is in the air
      k.ankle[side] = i < step ? b.crouch.ankle[side] : hold.ankle[side];
      if (i == step) {
        k.ankle[side].x() = 0.5f * (b.crouch.ankle[side].x() + hold.ankle[side].x());
        k.ankle[side].z() += foot_lift;
      }
    }
    Eigen::Isometry3f at = lifted;
    at.translation().x() -= u * back;
    s.keys.push_back(after(k, time(0.3)));
    poses.push_back(at);
  }
  s.keys.push_back(after(hold, time(0.9)));
  s.keys.push_back(after(hold, time(0.4)));
  poses.push_back(held);
  poses.push_back(held);
  if (!pick_up)
    reverse(s.keys, poses);
  keyObject(s.objects[0], s.keys, poses);
  return s;
}

} // namespace detail
} // namespace ibs
} // namespace pcl
