// The complex relations of the pair generator: enclosure, encircling and interlocking, whose IBS
// has a cavity (b2) or a handle (b1) by construction.
#include "mesh_placement.h"
#include "pair_relations.h"
#include "pair_shapes.h"

#include <pcl/ibs/primitives.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>
#include <vector>

namespace pcl {
namespace ibs {
namespace pair_generator {
namespace {

namespace prim = pcl::ibs::primitives;

/** Random rotation: yaw, then a tilt of up to max_tilt about a random horizontal axis. */
Eigen::Matrix3f randomRotation(Rng& r, float max_tilt) {
  const float dir = r.angle();
  const V3 axis(std::cos(dir), std::sin(dir), 0);
  return (Eigen::AngleAxisf(r.uni(-max_tilt, max_tilt), axis) *
          Eigen::AngleAxisf(r.angle(), V3::UnitZ()))
      .toRotationMatrix();
}

/** A ring around the z axis, centred at height 0, and the free radius of its hole. */
struct Ring {
  pcl::PolygonMesh mesh;
  float hole = 0;
  float height = 0;
};

/** A torus, a tube or a square frame of four bars. */
Ring randomRing(Rng& r, float s) {
  Ring ring;
  switch (r.pick(3)) {
  case 0: {
    const float R = 0.3f * s * r.uni(0.7f, 1.3f), minor = R * r.uni(0.1f, 0.35f);
    ring.mesh = translated(torusFlat(R, minor), V3(0, 0, -minor));
    // The inner equator is a 40-gon: its edges come closer than R - minor.
    ring.hole = (R - minor) * std::cos(kPi / 40) * 0.99f;
    ring.height = 2 * minor;
    break;
  }
  case 1: {
    const float ri = 0.25f * s * r.uni(0.7f, 1.3f), ro = ri * r.uni(1.1f, 1.5f);
    ring.height = ri * r.uni(0.2f, 1.0f);
    ring.mesh = tube(ri, ro, ring.height, -ring.height / 2);
    ring.hole = inradius(ri);
    break;
  }
  default: { // square frame / fence of four bars
    const float h = 0.25f * s * r.uni(0.7f, 1.3f), t = h * r.uni(0.1f, 0.25f);
    ring.height = h * r.uni(0.2f, 1.2f);
    const float o = h + t, z0 = -ring.height / 2, z1 = ring.height / 2;
    ring.mesh = prim::merge({box(V3(-o, -o, z0), V3(o, -h, z1)), box(V3(-o, h, z0), V3(o, o, z1)),
                             box(V3(-o, -h, z0), V3(-h, h, z1)), box(V3(h, -h, z0), V3(o, h, z1))});
    ring.mesh = yawedAbout(ring.mesh, V3::Zero(), r.angle());
    ring.hole = h;
    break;
  }
  }
  return ring;
}

/** A vertical pole of circumradius rho about the z axis, standing at z = 0: a cylinder, a
 * square bar or a tube. */
pcl::PolygonMesh randomPole(Rng& r, float rho, float length) {
  switch (r.pick(3)) {
  case 0:
    return cylinder(rho, length);
  case 1: {
    const float h = rho / std::sqrt(2.0f);
    return yawedAbout(boxCentred(2 * h * r.uni(0.6f, 1.0f), 2 * h, length), V3::Zero(), r.angle());
  }
  default:
    return tube(rho * r.uni(0.5f, 0.85f), rho, length);
  }
}

/** Smallest distance between two sampled circles (centre, unit normal, radius). */
float circleDistance(const V3& c1, const V3& n1, float r1, const V3& c2, const V3& n2, float r2) {
  auto basis = [](const V3& n) {
    const V3 u = n.unitOrthogonal();
    return std::make_pair(u, n.cross(u));
  };
  const auto [u1, v1] = basis(n1);
  const auto [u2, v2] = basis(n2);
  constexpr int kN = 180;
  std::vector<V3> p2(kN);
  for (int j = 0; j < kN; ++j) {
    const float t = 2 * kPi * j / kN;
    p2[j] = c2 + r2 * (std::cos(t) * u2 + std::sin(t) * v2);
  }
  float best = std::numeric_limits<float>::max();
  for (int i = 0; i < kN; ++i) {
    const float t = 2 * kPi * i / kN;
    const V3 p = c1 + r1 * (std::cos(t) * u1 + std::sin(t) * v1);
    for (const auto& q : p2)
      best = std::min(best, (p - q).norm());
  }
  // Sampling error: points are at most r * (2 pi / kN) / 2 apart from the true nearest ones.
  return best - (r1 + r2) * kPi / kN;
}

} // namespace

Pair enclosedBy(Rng& r) {
  const float s = r.scale();
  Enclosure e = randomEnclosure(r, s);
  const std::vector<Family> inner = {Family::Box, Family::Sphere, Family::Cylinder, Family::Torus,
                                     Family::Cup, Family::Table,  Family::Chair,    Family::Tube};
  pcl::PolygonMesh a = makeFamily(r, pickFamily(r, inner), r.scale());
  const V3 ca = bounds(a).center();
  a = translated(a, -ca);
  a = prim::transform(a, Eigen::Affine3f(randomRotation(r, kPi)));
  const float ra = radius3(a, V3::Zero());
  const float u = r.uni(0.4f, 0.75f);
  a = scaledAbout(a, V3::Zero(), u * e.radius / ra);
  const float rho = u * e.radius;
  const float clearance_min = 0.5f * (e.radius - rho);
  if (e.cage) { // gaps narrower than the clearance keep the cavity closed for the IBS
    const V3& ext = e.ext;
    e.mesh = cage(V3(-ext.x() / 2, -ext.y() / 2, 0), V3(ext.x() / 2, ext.y() / 2, ext.z()),
                  ext.minCoeff() * 0.05f, clearance_min * r.uni(0.4f, 0.9f));
  }
  // Offset inside the ball of free play, uniformly in direction.
  V3 off(r.uni(-1, 1), r.uni(-1, 1), r.uni(-1, 1));
  if (off.norm() > 1)
    off.normalize();
  a = translated(a, e.centre + off * clearance_min);
  for (const auto& p : verticesOf(a))
    require((p.getVector3fMap() - e.centre).norm() < e.radius - 0.99f * clearance_min + 1e-5f,
            "enclosed_by: object outside the cavity ball");
  return {a, e.mesh};
}

Pair encircledBy(Rng& r) {
  const float s = r.scale();
  const Ring ring = randomRing(r, s);
  const float rho = ring.hole * r.uni(0.3f, 0.75f);
  const float length = ring.height * r.uni(2.5f, 6.0f) + 2 * rho;
  pcl::PolygonMesh a = randomPole(r, rho, length);
  const float below = (length - ring.height) * r.uni(0.25f, 0.75f);
  const float off = 0.5f * (ring.hole - rho) * r.uni(0, 1), dir = r.angle();
  a = translated(a, V3(off * std::cos(dir), off * std::sin(dir), -ring.height / 2 - below));
  for (const auto& p : verticesOf(a))
    require(p.getVector3fMap().head<2>().norm() < ring.hole, "encircled_by: pole touches the ring");
  // Lift the pair so the pole stands on the floor.
  const float lift = -bounds(a).min().z();
  return {translated(a, V3(0, 0, lift)), translated(ring.mesh, V3(0, 0, lift))};
}

Pair interlocked(Rng& r) {
  const float s = r.scale();
  const float R1 = 0.25f * s * r.uni(0.8f, 1.2f), R2 = R1 * r.uni(0.6f, 1.3f);
  const float c = R1 + r.uni(-0.25f, 0.25f) * R2;
  const float tilt = r.uni(-0.35f, 0.35f);
  const V3 n2 = Eigen::AngleAxisf(tilt, V3::UnitX()) * V3::UnitY();
  const V3 c2(c, 0, 0);
  const float d = circleDistance(V3::Zero(), V3::UnitZ(), R1, c2, n2, R2);
  require(d > 0, "interlocked: core circles touch");
  // Tube radii well under the distance of the core circles: the tori cannot touch.
  const float u1 = r.uni(0.15f, 0.4f), u2 = r.uni(0.15f, 0.4f);
  const float m1 = std::min(d * u1, 0.45f * R1), m2 = std::min(d * u2, 0.45f * R2);
  pcl::PolygonMesh a = prim::makeTorus(V3::Zero(), V3::UnitZ(), R1, m1, 40, 16);
  pcl::PolygonMesh b = prim::makeTorus(c2, n2, R2, m2, 40, 16);
  const Eigen::Affine3f t(randomRotation(r, 0.5f));
  a = prim::transform(a, t);
  b = prim::transform(b, t);
  const float lift = -std::min(bounds(a).min().z(), bounds(b).min().z());
  a = translated(a, V3(0, 0, lift));
  b = translated(b, V3(0, 0, lift));
  if (r.coin())
    std::swap(a, b);
  return {a, b};
}

} // namespace pair_generator
} // namespace ibs
} // namespace pcl
