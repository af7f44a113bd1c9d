// The simple relations of the pair generator: objects beside, above, on, under or partly in each
// other, whose IBS is a sheet without cavities or handles.
#include "mesh_placement.h"
#include "pair_relations.h"
#include "pair_shapes.h"

#include <pcl/ibs/primitives.h>

#include <algorithm>
#include <cmath>
#include <vector>

namespace pcl {
namespace ibs {
namespace pair_generator {
namespace {

namespace prim = pcl::ibs::primitives;

/** a beside b, a's height over b's drawn from [ratio_lo, ratio_hi]. */
Pair sideBySide(Rng& r, float ratio_lo, float ratio_hi) {
  const pcl::PolygonMesh a = randomObject(r, kUpright, r.scale());
  pcl::PolygonMesh b = randomObject(r, kUpright, r.scale());
  b = withHeight(b, height(a) / r.uni(ratio_lo, ratio_hi));
  const float size = std::max(bounds(a).sizes().maxCoeff(), bounds(b).sizes().maxCoeff());
  return besideEachOther(r, a, b, size * r.uni(0.05f, 0.6f));
}

/** Small tilt about a random horizontal axis through the centroid. */
pcl::PolygonMesh tilted(const pcl::PolygonMesh& m, float max_angle, Rng& r) {
  const float dir = r.angle();
  const V3 axis(std::cos(dir), std::sin(dir), 0);
  const V3 c = centroid(m);
  return prim::transform(m, Eigen::Translation3f(c) *
                                Eigen::AngleAxisf(r.uni(-max_angle, max_angle), axis) *
                                Eigen::Translation3f(-c));
}

/** What stands in a container: a round or square stick, flowers (a stick with a ball head) or
 * a tall box, all about the z axis from z = 0. */
struct Stick {
  pcl::PolygonMesh mesh;
  float head = 0; ///< radius of the flower head; 0 for the other sticks
};

Stick randomStick(Rng& r, float ri, float depth, float rho, float length) {
  Stick stick;
  switch (r.pick(4)) {
  case 0: // round stick
    stick.mesh = cylinder(rho, length);
    break;
  case 1: { // square stick, turned
    const float h = rho / std::sqrt(2.0f);
    stick.mesh = yawedAbout(boxCentred(2 * h, 2 * h, length), V3::Zero(), r.angle());
    break;
  }
  case 2: { // flowers: a stick with a head well above the rim
    stick.head = ri * r.uni(0.5f, 1.5f);
    const float stem = depth + stick.head + depth * r.uni(0.3f, 1.0f);
    stick.mesh = prim::merge(
        {cylinder(rho, stem), translated(sphere(stick.head), V3(0, 0, stem - stick.head))});
    break;
  }
  default: { // a tall box standing in it
    const float h = ri * r.uni(0.4f, 0.65f);
    stick.mesh = yawedAbout(boxCentred(h * r.uni(0.8f, 1.2f), h, length), V3::Zero(), r.angle());
    break;
  }
  }
  return stick;
}

} // namespace

Pair sideBySideSimilar(Rng& r) {
  return sideBySide(r, 0.88f, 1.12f);
}

Pair sideBySideHigher(Rng& r) {
  return sideBySide(r, 1.7f, 3.0f);
}

Pair looselyAbove(Rng& r) {
  const std::vector<Family> above = {Family::Box,   Family::Cylinder, Family::Sphere,
                                     Family::Torus, Family::Tube,     Family::Cup,
                                     Family::Table, Family::BoxShell, Family::Cage};
  const pcl::PolygonMesh b = restAt(randomObject(r, kAnyFamily, r.scale()), 0);
  pcl::PolygonMesh a = randomObject(r, above, r.scale());
  if (r.coin(0.5f))
    a = tilted(a, 15.0f * kPi / 180.0f, r);
  const float size = std::max(bounds(a).sizes().maxCoeff(), bounds(b).sizes().maxCoeff());
  a = restAt(a, bounds(b).max().z() + size * r.uni(0.25f, 0.8f));
  // Horizontally over b, possibly off-centre.
  const V3 ca = centroid(a), cb = centroid(b);
  const float off = horizontalRadius(b, cb) * r.uni(0.0f, 0.5f), dir = r.angle();
  a = translated(
      a, V3(cb.x() + off * std::cos(dir) - ca.x(), cb.y() + off * std::sin(dir) - ca.y(), 0));
  return {a, b};
}

Pair onTopOf(Rng& r) {
  const std::vector<Family> load = {Family::Box,      Family::Cylinder, Family::Sphere,
                                    Family::Torus,    Family::Tube,     Family::Cup,
                                    Family::BoxShell, Family::Cage,     Family::Chair};
  const Support sp = randomSupport(r, r.scale());
  pcl::PolygonMesh a = randomObject(r, load, r.scale());
  // Shrink a until its footprint fits 90 % of the top.
  Eigen::AlignedBox3f ba = bounds(a);
  const float fit = std::min(0.9f * sp.half.x() / (ba.sizes().x() / 2),
                             0.9f * sp.half.y() / (ba.sizes().y() / 2));
  if (fit < 1)
    a = scaledAbout(a, ba.center(), fit * r.uni(0.5f, 1.0f));
  ba = bounds(a);
  const float gap = ba.sizes().maxCoeff() * r.uni(0.005f, 0.02f);
  a = restAt(a, sp.top + gap);
  ba = bounds(a);
  const float sx = std::max(0.0f, sp.half.x() - ba.sizes().x() / 2);
  const float sy = std::max(0.0f, sp.half.y() - ba.sizes().y() / 2);
  a = translated(a, V3(r.uni(-sx, sx) - ba.center().x(), r.uni(-sy, sy) - ba.center().y(), 0));
  const Eigen::AlignedBox3f bt = bounds(a);
  require(bt.min().x() >= -sp.half.x() - 1e-5f && bt.max().x() <= sp.half.x() + 1e-5f &&
              bt.min().y() >= -sp.half.y() - 1e-5f && bt.max().y() <= sp.half.y() + 1e-5f,
          "on_top_of: footprint outside the support's top");
  return {a, sp.mesh};
}

Pair tuckedUnder(Rng& r) {
  const Table t = randomTable(r, r.scale());
  const std::vector<Family> under = {Family::Box,    Family::Chair,   Family::Cylinder,
                                     Family::Sphere, Family::Table,   Family::Cup,
                                     Family::Tube,   Family::BoxShell};
  pcl::PolygonMesh a = randomObject(r, under, r.scale());
  a = restAt(a, 0);
  Eigen::AlignedBox3f ba = bounds(a);
  // Fit under the top with a gap, and between the legs (y) with a clearance.
  const float gap = t.underside * r.uni(0.02f, 0.15f);
  const float clear = t.inner_half_y * 0.05f;
  const float fit = std::min((t.underside - gap) / ba.sizes().z(),
                             (t.inner_half_y - clear) / (ba.sizes().y() / 2));
  a = scaledAbout(a, V3(ba.center().x(), ba.center().y(), 0), fit * r.uni(0.6f, 1.0f));
  ba = bounds(a);
  // Along x: anywhere from fully under to sticking out by up to 40 % of a's depth.
  const float half_x = ba.sizes().x() / 2;
  const float x =
      r.uni(-std::max(0.0f, t.top_half.x() - half_x), t.top_half.x() - half_x + 0.8f * half_x);
  const float y_slack = std::max(0.0f, t.inner_half_y - clear - ba.sizes().y() / 2);
  a = translated(a, V3(x - ba.center().x(), r.uni(-y_slack, y_slack) - ba.center().y(), 0));
  ba = bounds(a);
  require(ba.max().z() < t.underside && std::abs(ba.min().y()) <= t.inner_half_y &&
              std::abs(ba.max().y()) <= t.inner_half_y,
          "tucked_under: object does not fit under the top between the legs");
  require(ba.min().x() < t.top_half.x() && ba.max().x() > -t.top_half.x(),
          "tucked_under: not under");
  return {a, t.mesh};
}

Pair partiallyInside(Rng& r) {
  const Container c = randomContainer(r, r.scale());
  const float depth = c.rim_z - c.floor_z;
  const float ri = c.inner_radius;
  const float rho = ri * r.uni(0.1f, 0.4f);
  const float length = depth * r.uni(1.3f, 3.0f);
  const float gap = length * r.uni(0.005f, 0.02f);
  const Stick stick = randomStick(r, ri, depth, rho, length);
  pcl::PolygonMesh a = stick.mesh;
  // The part inside the container is a prism about the z axis with circumradius <= rho_in.
  float rho_in = 0;
  for (const auto& p : verticesOf(a))
    if (p.z <= depth + 1e-6f)
      rho_in = std::max(rho_in, p.getVector3fMap().head<2>().norm());
  const float slack = ri - rho_in;
  require(slack > 0, "partially_inside: stick wider than the opening");
  // Lean: tilt about a horizontal axis through the stick's foot, keeping the inside part clear.
  float lean = 0;
  const float max_lean = std::atan(0.4f * slack / depth);
  if (stick.head == 0 && r.coin(0.5f))
    lean = r.uni(0, max_lean);
  const float dir = r.angle();
  const V3 axis(-std::sin(dir), std::cos(dir), 0);
  a = prim::transform(a, Eigen::Affine3f(Eigen::AngleAxisf(lean, axis)));
  // A point (rho_in, z <= depth) of the inside part moves out to rho_in cos + z sin.
  const float reach = rho_in + depth * std::tan(lean);
  const float room = std::max(0.0f, ri - reach) * 0.8f;
  const float off = r.uni(-room, room) * 0.5f;
  a = restAt(a, c.floor_z + gap);
  a = translated(a, V3(off * std::cos(dir), off * std::sin(dir), 0));
  // Check: every vertex of a below the rim stays within the opening.
  for (const auto& p : verticesOf(a))
    if (p.z <= c.rim_z)
      require(p.getVector3fMap().head<2>().norm() < ri, "partially_inside: stick touches the wall");
  require(bounds(a).max().z() > c.rim_z, "partially_inside: stick does not stick out");
  if (stick.head > 0)
    require(bounds(a).max().z() - 2 * stick.head > c.rim_z,
            "partially_inside: flower head too low");
  return {a, c.mesh};
}

} // namespace pair_generator
} // namespace ibs
} // namespace pcl
