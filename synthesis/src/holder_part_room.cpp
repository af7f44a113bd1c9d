#include <pcl/ibs/registration/similarity_scale.h>
#include <pcl/ibs/synthesis/holder_part_room.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace pcl {
namespace ibs {
namespace {

/** Points on each ring: a post's side blocks about half of them, a peg's none. */
constexpr int kRingPoints = 24;
/** How far, in loop thicknesses (gapAlongHolderPart's `slab`), the part must go on past a loop
 * each way: the loop's samples reach one thickness from its plane, so 2 leaves the part a
 * thickness beyond them. */
constexpr float kPastLoop = 2.f;

Eigen::Vector3f placedPoint(const Eigen::Matrix4f& placement, const pcl::PointXYZ& p) {
  return (placement * p.getVector3fMap().homogeneous()).head<3>();
}

/** The holder's samples (placed) within 2 part.radius of the part's segment: the part's own
 * samples (a part up to twice as thick as the segment says still shows all round). */
std::vector<Eigen::Vector3f> partSamples(const pcl::PointCloud<pcl::PointXYZ>& holder,
                                         const Eigen::Matrix4f& holder_placement,
                                         const PartSegment& part) {
  std::vector<Eigen::Vector3f> near;
  for (const auto& s : holder) {
    const Eigen::Vector3f p = placedPoint(holder_placement, s);
    const float along =
        std::clamp(part.axis.dot(p - part.centre), -part.half_length, part.half_length);
    if ((p - part.centre - along * part.axis).norm() <= 2.f * part.radius)
      near.push_back(p);
  }
  return near;
}

} // namespace

float medianDistanceFromLine(const pcl::PointCloud<pcl::PointXYZ>& points,
                             const Eigen::Vector3f& centre, const Eigen::Vector3f& axis) {
  if (points.empty())
    return 0.f;
  std::vector<float> d;
  d.reserve(points.size());
  for (const auto& p : points) {
    const Eigen::Vector3f r = p.getVector3fMap() - centre;
    d.push_back((r - axis.dot(r) * axis).norm());
  }
  std::nth_element(d.begin(), d.begin() + d.size() / 2, d.end());
  return d[d.size() / 2];
}

float freeShareRound(const ObjectSurface& surface, const Eigen::Matrix4f& to_surface,
                     const PartSegment& part, float ring, float clearance) {
  const Eigen::Vector3f e1 = part.axis.unitOrthogonal(), e2 = part.axis.cross(e1);
  // Scene distances are the surface frame's times this.
  const float scale = 1.f / similarityScale(to_surface);
  int free = 0, all = 0;
  for (const float along : {-part.half_length, 0.f, part.half_length})
    for (int k = 0; k < kRingPoints; ++k) {
      const float angle = 2.f * static_cast<float>(M_PI) * k / kRingPoints;
      const Eigen::Vector3f q =
          part.centre + along * part.axis + ring * (std::cos(angle) * e1 + std::sin(angle) * e2);
      const Eigen::Vector3f local = (to_surface * q.homogeneous()).head<3>();
      const SurfacePoint s = surface.nearest(local);
      ++all;
      // Outside by the outward normal (a merged rack's parts overlap: no one closed solid).
      const bool outside = !s.found || s.normal.isZero() || s.normal.dot(local - s.point) > 0.f;
      if (outside && (!s.found || s.distance * scale > clearance))
        ++free;
    }
  return static_cast<float>(free) / static_cast<float>(all);
}

float gapRoundHolderPart(const pcl::PointCloud<pcl::PointXYZ>& holder,
                         const Eigen::Matrix4f& holder_placement,
                         const pcl::PointCloud<pcl::PointXYZ>& hung,
                         const Eigen::Matrix4f& hung_placement, const PartSegment& part,
                         const Eigen::Vector3f& up, float slab, float over) {
  const std::vector<Eigen::Vector3f> own = partSamples(holder, holder_placement, part);
  if (own.size() < 3)
    return 360.f;
  Eigen::Vector3f centre = Eigen::Vector3f::Zero();
  for (const Eigen::Vector3f& p : own)
    centre += p;
  centre /= static_cast<float>(own.size());
  // The upright plane across the part there: a loop hangs in it. Seen along the sloping axis
  // instead, a body the axis runs into is all round it (a bag leaning on a post).
  const Eigen::Vector3f u = up.normalized();
  Eigen::Vector3f normal = part.axis - u.dot(part.axis) * u;
  normal = normal.norm() > 1e-3f ? normal.normalized() : part.axis;
  const Eigen::Vector3f e1 = (u - normal.dot(u) * normal).norm() > 1e-3f
                                 ? (u - normal.dot(u) * normal).normalized()
                                 : normal.unitOrthogonal();
  const Eigen::Vector3f e2 = normal.cross(e1);
  std::vector<float> angles;
  bool above = !(over > 0.f);
  for (const auto& s : hung) {
    const Eigen::Vector3f d = placedPoint(hung_placement, s) - centre;
    if (std::abs(normal.dot(d)) > slab)
      continue;
    const Eigen::Vector2f flat(e1.dot(d), e2.dot(d));
    // The hole round the part must be free of the hung object: a body over the part there (a
    // bag's side against a post, parallel to this plane) is beside it, not round it.
    if (flat.norm() < part.radius)
      return 360.f;
    angles.push_back(std::atan2(flat.y(), flat.x()));
    // What hangs from the part lies on it: something of the object straight over it.
    above = above || (flat.x() > 0.f && std::abs(flat.y()) <= over);
  }
  if (angles.size() < 3 || !above)
    return 360.f;
  std::sort(angles.begin(), angles.end());
  float gap = angles.front() + 2.f * static_cast<float>(M_PI) - angles.back();
  for (std::size_t i = 1; i < angles.size(); ++i)
    gap = std::max(gap, angles[i] - angles[i - 1]);
  return gap * 180.f / static_cast<float>(M_PI);
}

float gapAlongHolderPart(const pcl::PointCloud<pcl::PointXYZ>& holder,
                         const Eigen::Matrix4f& holder_placement,
                         const pcl::PointCloud<pcl::PointXYZ>& hung,
                         const Eigen::Matrix4f& hung_placement, const PartSegment& part,
                         const Eigen::Vector3f& up, float slab, float reach, float over) {
  float gap = 360.f;
  if (!(slab > 0.f))
    return gap;
  const int steps = static_cast<int>(std::ceil(std::max(0.f, reach) / slab));
  // Where along the part the holder is (its samples within 2 radii of the axis line): a loop
  // holds only where the part goes on past it both ways, as a peg runs on through a handle to its
  // root one way and its tip the other. Hung over a peg's end cap (the generated seeds 61-62: the
  // handle's plane 0.4-1 cm past the tip, its hole off the peg) a loop passes the gap test there
  // and slides off.
  // Measured across the upright planes (along their normal, the part's axis seen from above),
  // as the loop's samples are taken within `slab` of a plane: along a sloping axis a loop's
  // thick tube reached planes the part's end did not pass (seed 61, a 45-degree peg).
  const Eigen::Vector3f u = up.normalized();
  Eigen::Vector3f across = part.axis - u.dot(part.axis) * u;
  across = across.norm() > 1e-3f ? across.normalized() : part.axis;
  const float per_step = across.dot(part.axis); // plane offset across per slab along the axis
  std::vector<float> along;
  for (const auto& s : holder) {
    const Eigen::Vector3f r = placedPoint(holder_placement, s) - part.centre;
    if ((r - part.axis.dot(r) * part.axis).norm() <= 2.f * part.radius)
      along.push_back(across.dot(r));
  }
  std::sort(along.begin(), along.end());
  const auto holderBetween = [&](float from, float to) {
    const auto it = std::lower_bound(along.begin(), along.end(), from);
    return it != along.end() && *it <= to;
  };
  // The loop itself, not only a plane 2 thicknesses inside the part's end, must have the part
  // go on past it: the hung object's samples nearest the axis line (within a loop's thickness
  // of the nearest, or of the part's surface) span some width across; the holder must go on
  // past that span both ways. A loop hooked over a peg's end cap (dev seeds 61-65: its core
  // 0.5-1.3 cm past the tip) reaches past the tip; the planes' test passed it, since the loop's
  // tube still reached a plane 2 thicknesses inside.
  std::vector<std::pair<float, float>> off_axis; // (distance from the axis line, across)
  float nearest = std::numeric_limits<float>::max();
  for (const auto& s : hung) {
    const Eigen::Vector3f r = placedPoint(hung_placement, s) - part.centre;
    off_axis.emplace_back((r - part.axis.dot(r) * part.axis).norm(), across.dot(r));
    nearest = std::min(nearest, off_axis.back().first);
  }
  const float band = std::max(part.radius, nearest) + slab;
  float lo = std::numeric_limits<float>::max(), hi = -lo;
  for (const auto& [distance, x] : off_axis)
    if (distance <= band) {
      lo = std::min(lo, x);
      hi = std::max(hi, x);
    }
  if (lo > hi || !holderBetween(hi, hi + slab) || !holderBetween(lo - slab, lo))
    return gap;
  PartSegment there = part;
  there.half_length = slab;
  for (int k = -steps; k <= steps && gap > 0.f; ++k) {
    const float o = k * slab * per_step;
    if (!holderBetween(o + kPastLoop * slab, o + (kPastLoop + 1.f) * slab) ||
        !holderBetween(o - (kPastLoop + 1.f) * slab, o - kPastLoop * slab))
      continue;
    there.centre = part.centre + (k * slab) * part.axis;
    gap = std::min(gap, gapRoundHolderPart(holder, holder_placement, hung, hung_placement, there,
                                           up, slab, over));
  }
  return gap;
}

float partRadiusOn(const pcl::PointCloud<pcl::PointXYZ>& holder,
                   const Eigen::Matrix4f& holder_placement, const PartSegment& part,
                   float fallback) {
  const std::vector<Eigen::Vector3f> own = partSamples(holder, holder_placement, part);
  if (own.size() < 3)
    return fallback;
  pcl::PointCloud<pcl::PointXYZ> cloud;
  for (const Eigen::Vector3f& p : own)
    cloud.push_back(pcl::PointXYZ(p.x(), p.y(), p.z()));
  return medianDistanceFromLine(cloud, part.centre, part.axis);
}

} // namespace ibs
} // namespace pcl
