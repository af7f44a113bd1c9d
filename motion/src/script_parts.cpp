// The parts the classes' scripts are made of (script_parts.h): anchors, standing and holding
// poses, lifting a box, walking.
#include "script_parts.h"

#include <pcl/ibs/primitives.h>

#include <pcl/conversions.h>
#include <pcl/point_types.h>

#include <cmath>
#include <stdexcept>

namespace pcl {
namespace ibs {
namespace detail {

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
                                 const Eigen::Vector3f& away) {
  return {{onObject(object, p[0] + Eigen::Vector3f(away.x(), away.y(), away.z())),
           onObject(object, p[1] + Eigen::Vector3f(away.x(), -away.y(), away.z()))}};
}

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

pcl::PolygonMesh boxesMesh(const std::vector<Eigen::AlignedBox3f>& boxes) {
  std::vector<pcl::PolygonMesh> parts;
  for (const Eigen::AlignedBox3f& b : boxes)
    parts.push_back(primitives::makeBox(b.min(), b.max()));
  return primitives::merge(parts);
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

namespace {

/** Whether joint \a j is \a ancestor or below it. */
bool within(const Skeleton& skeleton, int j, int ancestor) {
  for (; j >= 0; j = skeleton.joints[j].parent)
    if (j == ancestor)
      return true;
  return false;
}

} // namespace

void requireClearOfSolids(const Rig& rig, const JointFrames& frames,
                          const std::vector<ScriptObject>& objects,
                          const std::vector<Eigen::Isometry3f>& poses) {
  const Skeleton& skeleton = rig.skeleton();
  for (std::size_t i = 0; i < objects.size(); ++i) {
    if (objects[i].solid.empty())
      continue;
    const Eigen::Isometry3f object_from_world = poses.at(i).inverse();
    for (std::size_t j = 1; j < skeleton.joints.size(); ++j) {
      const int jj = static_cast<int>(j);
      // The segment ending at an upper arm, forearm or hand joint is an arm's bone; at a thigh,
      // shin or foot joint a leg's; the rest (pelvis, spine, collar bones, neck, head) trunk.
      float margin = 0.1f;
      for (int side = 0; side < 2; ++side) {
        if (within(skeleton, jj, rig.forearm[side]))
          margin = 0.f;
        else if (within(skeleton, jj, rig.leg[side]))
          margin = 0.05f;
      }
      const Eigen::Vector3f a = object_from_world * frames[skeleton.joints[j].parent].translation();
      const Eigen::Vector3f b = object_from_world * frames[j].translation();
      for (int k = 0; k <= 8; ++k) {
        const Eigen::Vector3f p = a + (b - a) * (static_cast<float>(k) / 8.f);
        for (const Eigen::AlignedBox3f& box : objects[i].solid)
          if (box.exteriorDistance(p) < margin || box.contains(p))
            throw std::runtime_error("interaction clips: the " + skeleton.joints[j].name +
                                     " bone passes through the " + objects[i].object.name);
      }
    }
    // Nor does a moved object (its vertices; one resting on it touches its top: 1 mm allowed).
    for (std::size_t m = 0; m < objects.size(); ++m) {
      if (objects[m].object.placement != GeneratedObject::Placement::Track)
        continue;
      pcl::PointCloud<pcl::PointXYZ> v;
      pcl::fromPCLPointCloud2(objects[m].object.mesh.cloud, v);
      const Eigen::Isometry3f to_solid = object_from_world * poses.at(m);
      for (const auto& p : v)
        for (const Eigen::AlignedBox3f& box : objects[i].solid) {
          const Eigen::AlignedBox3f shrunk(box.min().array() + 1e-3f, box.max().array() - 1e-3f);
          if (shrunk.contains(to_solid * p.getVector3fMap()))
            throw std::runtime_error("interaction clips: the " + objects[m].object.name +
                                     " passes through the " + objects[i].object.name);
        }
    }
  }
}

/** Distance in the floor plane from a point to a hoop's rim (a circle of \a radius). */
float toRim(const Eigen::Vector3f& p, const Eigen::Vector3f& centre, float radius) {
  return std::abs((p - centre).head<2>().norm() - radius);
}

} // namespace detail
} // namespace ibs
} // namespace pcl
