// The body's capsules along a captured motion, their rests and their clearances to rods: what
// ladder_bar_scene.cpp and punching_bag_scene.cpp place their props by.
#include "contact_geometry.h"

#include <pcl/ibs/primitives.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace pcl {
namespace ibs {
namespace detail {

PosedBody poseBody(const Motion& motion, const PoseParameters& pose, const BodyModel& body) {
  PosedBody out;
  out.frame_time = motion.frame_time;
  const auto& capsules = body.capsules();
  for (const Capsule& c : capsules) {
    out.region.push_back(body.parameters().regions.at(c.table_row).bone);
    out.joint.push_back(c.joint);
  }
  out.frames.resize(motion.frameCount());
  out.rotations.resize(motion.frameCount());
  JointFrames frames;
  for (std::size_t f = 0; f < motion.frameCount(); ++f) {
    jointFrames(motion, f, pose, frames);
    for (const Capsule& c : capsules)
      out.frames[f].push_back({frames[c.joint] * c.a, frames[c.joint] * c.b, c.radius});
    for (const Eigen::Isometry3f& t : frames)
      out.rotations[f].push_back(t.linear());
  }
  return out;
}

std::vector<std::size_t> capsulesOf(const PosedBody& body, const std::string& region) {
  std::vector<std::size_t> out;
  for (std::size_t c = 0; c < body.region.size(); ++c)
    if (body.region[c] == region)
      out.push_back(c);
  if (out.empty())
    throw std::runtime_error("the body has no region '" + region + "'");
  return out;
}

float segmentDistance(const Eigen::Vector3f& p0, const Eigen::Vector3f& p1,
                      const Eigen::Vector3f& q0, const Eigen::Vector3f& q1) {
  // Closest points of two segments (Ericson, Real-Time Collision Detection, 5.1.9).
  const Eigen::Vector3f d1 = p1 - p0, d2 = q1 - q0, r = p0 - q0;
  const float a = d1.squaredNorm(), e = d2.squaredNorm(), f = d2.dot(r);
  constexpr float eps = 1e-12f;
  float s = 0.f, t = 0.f;
  if (a <= eps && e <= eps)
    return r.norm();
  if (a <= eps) {
    t = std::clamp(f / e, 0.f, 1.f);
  } else {
    const float c = d1.dot(r);
    if (e <= eps) {
      s = std::clamp(-c / a, 0.f, 1.f);
    } else {
      const float b = d1.dot(d2), denom = a * e - b * b;
      s = denom > eps ? std::clamp((b * f - c * e) / denom, 0.f, 1.f) : 0.f;
      t = (b * s + f) / e;
      if (t < 0.f) {
        t = 0.f;
        s = std::clamp(-c / a, 0.f, 1.f);
      } else if (t > 1.f) {
        t = 1.f;
        s = std::clamp((b - c) / a, 0.f, 1.f);
      }
    }
  }
  return ((p0 + d1 * s) - (q0 + d2 * t)).norm();
}

float clearance(const Rod& r, const Rod& s) {
  return segmentDistance(r.a, r.b, s.a, s.b) - r.radius - s.radius;
}

float clearance(const PosedBody& body, std::size_t f, const std::vector<std::size_t>& capsules,
                const std::vector<Rod>& parts) {
  float best = std::numeric_limits<float>::infinity();
  for (std::size_t c : capsules)
    for (const Rod& part : parts)
      best = std::min(best, clearance(body.frames[f][c], part));
  return best;
}

Eigen::Vector3f lowestPoint(const PosedBody& body, std::size_t f,
                            const std::vector<std::size_t>& capsules) {
  Eigen::Vector3f best = Eigen::Vector3f::Constant(std::numeric_limits<float>::infinity());
  for (std::size_t c : capsules) {
    const Rod& r = body.frames[f][c];
    for (const Eigen::Vector3f& end : {r.a, r.b})
      if (end.z() - r.radius < best.z())
        best = end - Eigen::Vector3f::UnitZ() * r.radius;
  }
  return best;
}

Eigen::Vector3f midPoint(const PosedBody& body, std::size_t f,
                         const std::vector<std::size_t>& capsules) {
  Eigen::Vector3f sum = Eigen::Vector3f::Zero();
  for (std::size_t c : capsules)
    sum += 0.5f * (body.frames[f][c].a + body.frames[f][c].b);
  return sum / static_cast<float>(capsules.size());
}

std::vector<Rest> rests(const std::vector<Eigen::Vector3f>& track, double frame_time,
                        const ContactSceneParameters& params) {
  std::vector<Rest> out;
  if (track.size() < 2 || !(frame_time > 0.0))
    return out;
  const std::size_t n = track.size();
  const auto half = std::max<std::size_t>(
      1, static_cast<std::size_t>(std::lround(0.5 * params.speed_span / frame_time)));
  const auto min_frames =
      std::max<std::size_t>(2, static_cast<std::size_t>(std::ceil(params.min_rest / frame_time)));
  std::size_t start = n; // start of the current still stretch, n if none
  for (std::size_t f = 0; f <= n; ++f) {
    bool still = false;
    if (f < n) {
      const std::size_t lo = f >= half ? f - half : 0, hi = std::min(n - 1, f + half);
      const double speed = (track[hi] - track[lo]).norm() / ((hi - lo) * frame_time);
      still = speed < params.rest_speed;
    }
    if (still && start == n)
      start = f;
    if (!still && start != n) {
      if (f - start >= min_frames)
        out.push_back({start, f - 1});
      start = n;
    }
  }
  return out;
}

float floorHeight(const PosedBody& body) {
  const auto left = capsulesOf(body, "left foot"), right = capsulesOf(body, "right foot");
  std::vector<float> lowest;
  for (std::size_t f = 0; f < body.frames.size(); ++f)
    lowest.push_back(std::min(lowestPoint(body, f, left).z(), lowestPoint(body, f, right).z()));
  if (lowest.empty())
    throw std::runtime_error("the motion has no frames");
  auto at = lowest.begin() + static_cast<std::ptrdiff_t>(lowest.size() / 100);
  std::nth_element(lowest.begin(), at, lowest.end());
  return *at;
}

std::vector<Rod> partsAt(const std::vector<Rod>& parts, const Offsets& offsets, std::size_t f) {
  if (offsets.empty())
    return parts;
  std::vector<Rod> out = parts;
  for (Rod& r : out) {
    r.a += offsets.at(f);
    r.b += offsets.at(f);
  }
  return out;
}

std::size_t penetratedFrames(const PosedBody& body, const std::vector<Rod>& parts, float depth,
                             const Offsets& offsets, std::size_t first, std::size_t last) {
  if (last < first || body.frames.empty())
    return 0;
  if (first == 0 && last == 0)
    last = body.frames.size() - 1;
  std::size_t count = 0;
  for (std::size_t f = first; f <= last; ++f) {
    const std::vector<Rod> at = partsAt(parts, offsets, f);
    bool in = false;
    for (const Rod& c : body.frames[f]) {
      for (const Rod& part : at)
        in = in || clearance(c, part) < -depth;
      if (in)
        break;
    }
    count += in ? 1 : 0;
  }
  return count;
}

Rod placeRod(const PosedBody& body, const Rod& rod, const Eigen::Vector3f& u,
             const Eigen::Vector3f& v, const std::vector<Touch>& touches,
             const ContactSceneParameters& params) {
  const int steps = static_cast<int>(std::floor(params.shift_range / params.shift_step + 1e-4f));
  Rod best = rod;
  long best_score = std::numeric_limits<long>::min();
  for (int i = -steps; i <= steps; ++i)
    for (int j = -steps; j <= steps; ++j) {
      const Eigen::Vector3f shift =
          (u * static_cast<float>(i) + v * static_cast<float>(j)) * params.shift_step;
      const Rod moved{rod.a + shift, rod.b + shift, rod.radius};
      long score = 0;
      for (const Touch& t : touches)
        for (std::size_t f = t.first; f <= t.last; f += 2)
          score += std::abs(clearance(body, f, t.capsules, {moved})) <= params.contact_tolerance;
      for (std::size_t f = 0; f < body.frames.size(); f += 2)
        for (const Rod& c : body.frames[f])
          if (clearance(c, moved) < -params.penetration) {
            score -= params.penetration_weight;
            break;
          }
      // Ties go to the smallest shift (i, j visited from -steps: compare the shift's length).
      if (score > best_score ||
          (score == best_score && shift.norm() < ((best.a - rod.a).norm() - 1e-6f))) {
        best_score = score;
        best = moved;
      }
    }
  return best;
}

Eigen::Vector3f median(std::vector<Eigen::Vector3f> points) {
  if (points.empty())
    throw std::invalid_argument("median of no points");
  Eigen::Vector3f out;
  std::vector<float> v(points.size());
  for (int k = 0; k < 3; ++k) {
    for (std::size_t i = 0; i < points.size(); ++i)
      v[i] = points[i][k];
    auto mid = v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2);
    std::nth_element(v.begin(), mid, v.end());
    out[k] = *mid;
  }
  return out;
}

pcl::PolygonMesh rodsMesh(const std::vector<Rod>& rods) {
  std::vector<pcl::PolygonMesh> parts;
  for (const Rod& r : rods)
    parts.push_back(
        primitives::makeCylinder(r.a, r.b - r.a, r.radius, (r.b - r.a).norm(), 32, true));
  return primitives::merge(parts);
}

void measureScene(const PosedBody& body, const std::vector<std::vector<Rod>>& parts,
                  const ContactSceneParameters& params, ContactScene& scene,
                  const std::vector<Offsets>& offsets) {
  const auto offsetsOf = [&](std::size_t o) -> const Offsets& {
    static const Offsets none;
    return o < offsets.size() ? offsets[o] : none;
  };
  for (SceneContact& c : scene.contacts) {
    const auto capsules = capsulesOf(body, c.effector);
    c.clearance = std::numeric_limits<float>::infinity();
    for (std::size_t f = c.first; f <= c.last; ++f)
      c.clearance =
          std::min(c.clearance, clearance(body, f, capsules,
                                          partsAt(parts.at(c.object), offsetsOf(c.object), f)));
  }
  scene.parts = parts;
  scene.penetrated_frames.clear();
  for (std::size_t o = 0; o < parts.size(); ++o)
    scene.penetrated_frames.push_back(
        penetratedFrames(body, parts[o], params.penetration, offsetsOf(o)));
}

} // namespace detail
} // namespace ibs
} // namespace pcl
