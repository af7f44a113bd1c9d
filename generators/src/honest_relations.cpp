// The plain constructions of the honest pair generator: parameters drawn across the class
// boundaries, labels by the rules of kHonestBoundaries, real meshes beside procedural shapes.
#include "honest_relations.h"

#include "mesh_placement.h"
#include "pair_shapes.h"

#include <pcl/ibs/generators/honest_pair_dataset.h>
#include <pcl/ibs/primitives.h>

#include <algorithm>
#include <cmath>

namespace pcl {
namespace ibs {
namespace pair_generator {
namespace {

namespace prim = pcl::ibs::primitives;

/** A drawn resting gap as a share of the pair's size: exactly 0 (contact) with probability
 * 0.15, else uniform in [-max_interpenetration, hi]. */
float restingGap(Rng& r, float hi) {
  if (r.coin(0.15f))
    return 0.f;
  return r.uni(-kHonestBoundaries.max_interpenetration, hi);
}

float diagonal(const pcl::PolygonMesh& m) {
  return bounds(m).sizes().norm();
}

// ---- enclosed_by (1) ----------------------------------------------------------------------

HonestPair enclosedProcedural(Rng& r, const RealMeshLibrary&) {
  return {enclosedBy(r), 1};
}

/** A real or procedural object anywhere in the free ball of a closed box, hollow ball or can,
 * from nearly filling it to small. */
HonestPair enclosedAny(Rng& r, const RealMeshLibrary& lib) {
  const float s = r.scale();
  Enclosure e = randomEnclosure(r, s);
  while (e.cage) // a cage's bars are sized by the clearance; the thesis builder does that
    e = randomEnclosure(r, s);
  const std::vector<Family> inner = {Family::Box, Family::Sphere, Family::Cylinder, Family::Torus,
                                     Family::Cup, Family::Chair,  Family::Tube};
  AnyObject a = anyObject(r, lib, MeshRole::Item, inner, r.scale(), 0.7f);
  a.mesh = translated(a.mesh, -bounds(a.mesh).center());
  const float u = r.uni(0.4f, 0.95f);
  a.mesh = scaledAbout(a.mesh, V3::Zero(), u * e.radius / radius3(a.mesh, V3::Zero()));
  V3 off(r.uni(-1, 1), r.uni(-1, 1), r.uni(-1, 1));
  if (off.norm() > 1)
    off.normalize();
  a.mesh = translated(a.mesh, e.centre + off * (0.9f * (1 - u) * e.radius));
  for (const auto& p : verticesOf(a.mesh))
    require((p.getVector3fMap() - e.centre).norm() < e.radius,
            "honest enclosed_by: object outside the cavity ball");
  return {{a.mesh, e.mesh}, 1, a.source};
}

// ---- encircled_by (3) ---------------------------------------------------------------------

HonestPair encircledFloating(Rng& r, const RealMeshLibrary&) {
  return {encircledBy(r), 3};
}

/** Ring toss: a torus lying on the floor around a pole standing on the floor. */
HonestPair encircledToss(Rng& r, const RealMeshLibrary&) {
  const float s = r.scale();
  const float R = 0.3f * s * r.uni(0.7f, 1.3f), m = R * r.uni(0.1f, 0.35f);
  const pcl::PolygonMesh ring = torusFlat(R, m);
  const float hole = (R - m) * std::cos(kPi / 40) * 0.99f; // inner equator is a 40-gon
  const float rho = hole * r.uni(0.2f, 0.7f);
  const float length = 2 * m * r.uni(1.5f, 8.0f) + 2 * rho;
  pcl::PolygonMesh pole =
      r.coin() ? cylinder(rho, length)
               : yawedAbout(boxCentred(rho * std::sqrt(2.0f), rho * std::sqrt(2.0f), length),
                            V3::Zero(), r.angle());
  const float off = (hole - rho) * r.uni(0.f, 0.9f), dir = r.angle();
  pole = translated(pole, V3(off * std::cos(dir), off * std::sin(dir), 0));
  for (const auto& p : verticesOf(pole))
    require(p.getVector3fMap().head<2>().norm() < hole, "honest ring toss: pole touches the ring");
  return {{pole, ring}, 3};
}

/** A ring floating around the stem of a real coat rack. */
HonestPair encircledRealPole(Rng& r, const RealMeshLibrary& lib) {
  const RealMesh& rack = lib.pick(r, MeshRole::Pole);
  const float H = r.scale() * r.uni(0.8f, 1.4f);
  const pcl::PolygonMesh pole = centredOnAxis(placedReal(rack, H, r.angle()));
  const float zc = H * r.uni(0.35f, 0.65f);
  const float stem_guess = 0.05f * H;
  const float m = stem_guess * r.uni(0.5f, 1.5f);
  // The widest vertex of any polygon reaching into the ring's band (conservative for the
  // polygons' inner points, which lie in their vertices' convex hull).
  const auto vertices = verticesOf(pole);
  float stem = 0;
  for (const auto& poly : pole.polygons) {
    float lo = 1e30f, hi = -1e30f, rad = 0;
    for (auto v : poly.vertices) {
      const auto& p = vertices[v];
      lo = std::min(lo, p.z);
      hi = std::max(hi, p.z);
      rad = std::max(rad, p.getVector3fMap().head<2>().norm());
    }
    if (hi >= zc - 1.5f * m && lo <= zc + 1.5f * m)
      stem = std::max(stem, rad);
  }
  const float hole = stem * r.uni(1.15f, 2.5f) + 0.01f * H;
  const float R = hole / (std::cos(kPi / 40) * 0.99f) + m;
  const pcl::PolygonMesh ring = translated(torusFlat(R, m), V3(0, 0, zc - m));
  return {{pole, ring}, 3, "primitive", rack.source()};
}

// ---- interlocked (5) ----------------------------------------------------------------------

HonestPair interlockedTori(Rng& r, const RealMeshLibrary&) {
  return {interlocked(r), 5};
}

/** A flat torus through the opening of a square frame standing across its tube. */
HonestPair interlockedFrame(Rng& r, const RealMeshLibrary&) {
  const float s = r.scale();
  const float R1 = 0.25f * s * r.uni(0.8f, 1.2f), m1 = R1 * r.uni(0.12f, 0.3f);
  const float h = r.uni(1.3f * m1, 0.8f * R1), t = h * r.uni(0.1f, 0.3f);
  // The frame in the xz plane around the tube at x = R1: its bars lie beyond |x - R1| >= h or
  // |z| >= h > m1, so they clear the tube; its inner bar x >= R1 - h - t > -(R1 - m1) clears the
  // far side.
  require(R1 - h - t > -(R1 - m1), "honest interlocked frame: frame reaches the far side");
  const float o = h + t, ty = t / 2;
  pcl::PolygonMesh frame = prim::merge(
      {box(V3(R1 - o, -ty, -o), V3(R1 + o, ty, -h)), box(V3(R1 - o, -ty, h), V3(R1 + o, ty, o)),
       box(V3(R1 - o, -ty, -h), V3(R1 - h, ty, h)), box(V3(R1 + h, -ty, -h), V3(R1 + o, ty, h))});
  pcl::PolygonMesh ring = prim::makeTorus(V3::Zero(), V3::UnitZ(), R1, m1, 40, 16);
  const Eigen::Affine3f tilt(Eigen::AngleAxisf(r.uni(-0.5f, 0.5f), V3::UnitX()));
  frame = prim::transform(frame, tilt);
  ring = prim::transform(ring, tilt);
  const float lift = -std::min(bounds(frame).min().z(), bounds(ring).min().z());
  frame = translated(frame, V3(0, 0, lift));
  ring = translated(ring, V3(0, 0, lift));
  if (r.coin())
    return {{frame, ring}, 5};
  return {{ring, frame}, 5};
}

// ---- side by side (6, 9, 10) --------------------------------------------------------------

MeshRole anyRole(Rng& r) {
  const MeshRole roles[] = {MeshRole::Item, MeshRole::Item, MeshRole::Seat, MeshRole::Support};
  return roles[r.pick(4)];
}

HonestPair sideBySideAny(Rng& r, const RealMeshLibrary& lib) {
  const AnyObject a = anyObject(r, lib, anyRole(r), kUpright, r.scale());
  return sideBySide(r, a, anyObject(r, lib, anyRole(r), kUpright, r.scale()));
}

// ---- above (11, 13) -----------------------------------------------------------------------

/** A real or procedural object over a real or procedural support's top. */
HonestPair overTop(Rng& r, const RealMeshLibrary& lib) {
  const float s = r.scale();
  Support sp;
  AnyObject support;
  if (r.coin()) {
    const RealMesh& m = lib.pick(r, MeshRole::Support);
    sp.mesh = centredOnAxis(placedReal(m, 0.6f * s * r.uni(0.8f, 1.6f), 0.f));
    const Eigen::AlignedBox3f bb = bounds(sp.mesh);
    sp.top = bb.max().z();
    sp.half = V3(0.4f * bb.sizes().x(), 0.4f * bb.sizes().y(), 0); // round tops, rims
    support.source = m.source();
  } else {
    sp = randomSupport(r, s);
  }
  const std::vector<Family> load = {Family::Box,      Family::Cylinder, Family::Sphere,
                                    Family::Torus,    Family::Tube,     Family::Cup,
                                    Family::BoxShell, Family::Chair};
  return overSupport(r, anyObject(r, lib, MeshRole::Item, load, r.scale()), sp, support);
}

// ---- tucked under (7) ---------------------------------------------------------------------

HonestPair underTable(Rng& r, const RealMeshLibrary& lib) {
  const Table t = randomTable(r, r.scale());
  const std::vector<Family> under = {Family::Box,    Family::Chair, Family::Cylinder,
                                     Family::Sphere, Family::Cup,   Family::Tube};
  return underTableOf(r, anyObject(r, lib, MeshRole::Seat, under, r.scale(), 0.6f), t, {});
}

// ---- partially inside (15) ----------------------------------------------------------------

HonestPair partialStick(Rng& r, const RealMeshLibrary&) {
  return {partiallyInside(r), 15};
}

HonestPair partialAny(Rng& r, const RealMeshLibrary& lib) {
  const Container c = randomContainer(r, r.scale());
  const std::vector<Family> inner = {Family::Box,  Family::Cylinder, Family::Sphere,
                                     Family::Tube, Family::Cup,      Family::Chair};
  return partiallyIn(r, anyObject(r, lib, MeshRole::Item, inner, r.scale()), c, {});
}

/** The area of the intersection of two horizontal rectangles (empty: 0). */
float overlapArea(const Eigen::AlignedBox2f& x, const Eigen::AlignedBox2f& y) {
  const Eigen::AlignedBox2f i = x.intersection(y);
  return i.isEmpty() ? 0.f : i.volume();
}

} // namespace

AnyObject anyObject(Rng& r, const RealMeshLibrary& lib, MeshRole role,
                    const std::vector<Family>& families, float s, float real) {
  if (r.coin(real)) {
    const RealMesh& m = lib.pick(r, role);
    return {placedReal(m, 0.4f * s * r.uni(0.7f, 1.5f), r.angle()), m.source(), ""};
  }
  return {randomObject(r, families, s), "primitive", ""};
}

HonestPair pairOf(const pcl::PolygonMesh& a, const pcl::PolygonMesh& b, int cls,
                  const AnyObject& from_a, const AnyObject& from_b) {
  return {{a, b}, cls, from_a.source, from_b.source, from_a.shape, from_b.shape};
}

HonestPair sideBySide(Rng& r, const AnyObject& a, AnyObject b) {
  const float ratio = std::exp(r.uni(-std::log(2.5f), std::log(2.5f)));
  b.mesh = withHeight(b.mesh, height(a.mesh) / ratio);
  const float size = std::max(diagonal(a.mesh), diagonal(b.mesh));
  const Pair p = besideEachOther(r, a.mesh, b.mesh, size * restingGap(r, 0.4f));
  return pairOf(p.a, p.b, sideBySideClass(height(p.a), height(p.b)), a, b);
}

HonestPair overSupport(Rng& r, AnyObject a, const Support& sp, const AnyObject& support) {
  Eigen::AlignedBox3f ba = bounds(a.mesh);
  const float fit = std::min(0.9f * sp.half.x() / (ba.sizes().x() / 2),
                             0.9f * sp.half.y() / (ba.sizes().y() / 2));
  if (fit < 1)
    a.mesh = scaledAbout(a.mesh, ba.center(), fit * r.uni(0.5f, 1.0f));
  ba = bounds(a.mesh);
  const float gap = restingGap(r, 0.35f); // as a share of a's height
  a.mesh = restAt(a.mesh, sp.top + gap * ba.sizes().z());
  ba = bounds(a.mesh);
  const float sx = std::max(0.0f, sp.half.x() - ba.sizes().x() / 2);
  const float sy = std::max(0.0f, sp.half.y() - ba.sizes().y() / 2);
  a.mesh =
      translated(a.mesh, V3(r.uni(-sx, sx) - ba.center().x(), r.uni(-sy, sy) - ba.center().y(), 0));
  const int cls = gap <= kHonestBoundaries.on_top_gap ? 13 : 11;
  return pairOf(a.mesh, sp.mesh, cls, a, support);
}

HonestPair underTableOf(Rng& r, AnyObject a, const Table& t, const AnyObject& table, float hole_x,
                        float hole_y) {
  a.mesh = restAt(a.mesh, 0);
  Eigen::AlignedBox3f ba = bounds(a.mesh);
  const float gap = r.coin(0.15f) ? 0.f : t.underside * r.uni(0.0f, 0.15f);
  const float clear = t.inner_half_y * 0.05f;
  const float fit = std::min((t.underside - gap) / ba.sizes().z(),
                             (t.inner_half_y - clear) / (ba.sizes().y() / 2));
  a.mesh = scaledAbout(a.mesh, V3(ba.center().x(), ba.center().y(), 0),
                       std::min(fit, fit * r.uni(0.6f, 1.05f)));
  ba = bounds(a.mesh);
  const float wa = ba.sizes().x();
  const float share = r.uni(0.f, 1.f);
  const float x0 = t.top_half.x() - share * wa; // a's low x edge: share of a under the top
  const float y_slack = std::max(0.0f, t.inner_half_y - clear - ba.sizes().y() / 2);
  a.mesh = translated(a.mesh, V3(x0 - ba.min().x(), r.uni(-y_slack, y_slack) - ba.center().y(), 0));
  ba = bounds(a.mesh);
  require(ba.max().z() <= t.underside + 1e-5f, "honest tucked_under: object above the underside");
  // The share of a's footprint under the top's material (the top less its hole); a lies within
  // the top along y, so without a hole this is the share of a's width under the top along x.
  using Box2 = Eigen::AlignedBox2f;
  const Box2 foot(ba.min().head<2>(), ba.max().head<2>());
  const float top = overlapArea(foot, Box2(-t.top_half.head<2>(), t.top_half.head<2>()));
  const float hole = hole_x > 0 ? overlapArea(foot, Box2(Eigen::Vector2f(-hole_x, -hole_y),
                                                         Eigen::Vector2f(hole_x, hole_y)))
                                : 0.f;
  const int cls = (top - hole) / foot.volume() >= kHonestBoundaries.tucked_share
                      ? 7
                      : sideBySideClass(height(a.mesh), height(t.mesh));
  return pairOf(a.mesh, t.mesh, cls, a, table);
}

HonestPair partiallyIn(Rng& r, AnyObject a, const Container& c, const AnyObject& container) {
  const float ri = c.inner_radius, depth = c.rim_z - c.floor_z;
  a.mesh = restAt(centredOnAxis(a.mesh), 0);
  a.mesh = scaledAbout(a.mesh, V3::Zero(),
                       ri * r.uni(0.3f, 0.85f) / horizontalRadius(a.mesh, V3::Zero()));
  const float rho = horizontalRadius(a.mesh, V3::Zero()), h = height(a.mesh);
  const float below = r.uni(kHonestBoundaries.partial_depth_min, 1.f);
  float z = c.rim_z - below * h;
  if (z < c.floor_z) // rests on the container's floor
    z = c.floor_z + (r.coin(0.3f) ? 0.f : depth * r.uni(0.f, 0.02f));
  a.mesh = restAt(a.mesh, z);
  const float off = (ri - rho) * 0.8f * r.uni(0.f, 1.f), dir = r.angle();
  a.mesh = translated(a.mesh, V3(off * std::cos(dir), off * std::sin(dir), 0));
  for (const auto& p : verticesOf(a.mesh))
    if (p.z <= c.rim_z)
      require(p.getVector3fMap().head<2>().norm() < ri,
              "honest partially_inside: touches the wall");
  require(bounds(a.mesh).min().z() < c.rim_z, "honest partially_inside: not below the rim");
  return pairOf(a.mesh, c.mesh, 15, a, container);
}

int sideBySideClass(float height_a, float height_b) {
  const float ratio = height_a / height_b;
  if (ratio >= kHonestBoundaries.higher_ratio)
    return 9;
  if (ratio <= 1.f / kHonestBoundaries.higher_ratio)
    return 10;
  return 6;
}

std::string sourceFamily(const std::string& source) {
  return source.substr(0, source.find('/'));
}

std::string pairFamily(const HonestPair& p) {
  return sourceFamily(p.source_a != "primitive" ? p.source_a : p.source_b);
}

const std::vector<ConstructionEntry>& honestConstructions() {
  static const std::vector<ConstructionEntry> list = {
      {"enclosed_procedural", enclosedProcedural, 0.5f},
      {"enclosed_any", enclosedAny, 0.5f},
      {"encircled_floating", encircledFloating, 0.35f},
      {"encircled_toss", encircledToss, 0.35f},
      {"encircled_real_pole", encircledRealPole, 0.3f},
      {"interlocked_tori", interlockedTori, 0.25f},
      {"interlocked_frame", interlockedFrame, 0.25f},
      {"side_by_side", sideBySideAny, 1.6f},
      {"over_top", overTop, 2.6f},
      {"under_table", underTable, 1.2f},
      {"partial_stick", partialStick, 0.4f},
      {"partial_any", partialAny, 0.6f},
      {"hard_shapes_plain", hardShapesPlain, 1.6f}};
  return list;
}

} // namespace pair_generator
} // namespace ibs
} // namespace pcl
