// The honest generator's hard negatives: groups of pairs whose objects have the same bounding
// boxes but different relations (honest_pair_dataset.h). Each group is built axis-aligned; the
// caller turns it by a multiple of 90 degrees, which keeps the boxes equal.
#include "honest_relations.h"

#include "mesh_placement.h"
#include "pair_shapes.h"

#include <pcl/ibs/primitives.h>

#include <pcl/conversions.h>

#include <algorithm>
#include <cmath>

namespace pcl {
namespace ibs {
namespace pair_generator {
namespace {

namespace prim = pcl::ibs::primitives;

/** A procedural object that is no hard group's distinctive shape. */
const AnyObject kPlain = origin("primitive");

} // namespace

/** An object resting on (or just above) the floor of a closed box, and the same box without its
 * lid: 1 enclosed_by vs 15 partially_inside. */
HardGroup lidGroup(Rng& r, const RealMeshLibrary& lib) {
  const LidBox box = randomLidBox(r, r.scale());
  const V3 lo = box.lo, hi = box.hi, e = hi - lo;
  const float w = box.w;
  const pcl::PolygonMesh closed = prim::makeBoxShell(lo, hi, w);
  const pcl::PolygonMesh open = openBox(lo, hi, w);
  std::string source = "primitive";
  pcl::PolygonMesh a;
  if (r.coin(0.6f)) {
    const RealMesh& m = lib.pick(r, MeshRole::Item);
    a = placedReal(m, 1.f, r.angle());
    source = m.source();
  } else {
    a = r.coin() ? sphere(1.f)
                 : randomObject(r, {Family::Box, Family::Cylinder, Family::Torus}, 1.f);
  }
  a = centredOnAxis(a);
  // Fit into the cavity [lo + w, hi - w] with a clearance to the walls and the lid.
  const V3 cavity = e - V3::Constant(2 * w);
  const Eigen::AlignedBox3f ba = bounds(a);
  const float fit = (cavity.array() / ba.sizes().array()).minCoeff() * r.uni(0.4f, 0.85f);
  a = scaledAbout(a, V3::Zero(), fit);
  const Eigen::AlignedBox3f bs = bounds(a);
  const float gap = r.coin(0.3f) ? 0.f : (cavity.z() - bs.sizes().z()) * r.uni(0.f, 0.3f);
  a = restAt(a, w + gap);
  const float sx = (cavity.x() - bs.sizes().x()) / 2 * 0.9f,
              sy = (cavity.y() - bs.sizes().y()) / 2 * 0.9f;
  a = translated(a, V3(r.uni(-sx, sx), r.uni(-sy, sy), 0));
  require(bounds(a).max().z() < e.z() - w, "hard lid: object reaches the lid");
  return {"lid",
          {pairOf(a, closed, 1, origin(source), origin("primitive", kClosedBoxShape)),
           pairOf(a, open, 15, origin(source), origin("primitive", kOpenBoxShape))}};
}

/** A pole standing through a ring lying on the floor, and the same pole at the same place in
 * the same ring cut open towards it (cutTorus, its gap facing the pole), so that it can leave
 * through the gap: 3 encircled_by vs side by side (the pole is the higher). Both objects' boxes
 * are the same in the two pairs (the cut torus keeps the closed one's box). */
HardGroup ringGroup(Rng& r, const RealMeshLibrary&) {
  const float s = r.scale();
  const float R = 0.3f * s * r.uni(0.7f, 1.3f), m = R * r.uni(0.1f, 0.3f);
  const float hole = (R - m) * std::cos(kPi / kRingSegments) * 0.99f; // inner equator: a 40-gon
  const float rho = hole * r.uni(0.1f, 0.25f);
  const float length = 2 * m * r.uni(2.0f, 6.0f) + 2 * rho;
  // On the gap's middle line at `off` from the centre, the pole clears the gap's end caps (radial
  // planes 27 degrees either side of the line) when off sin 27 > rho, and the closed ring's hole
  // when off + rho < hole.
  const float lo = 1.15f * rho / std::sin(27.f * kPi / 180.f), hi = hole - 1.1f * rho;
  require(lo < hi, "hard ring: pole too thick for the gap");
  const pcl::PolygonMesh pole =
      translated(cylinder(rho, length), r.uni(lo, hi) * cutTorusGapDirection());
  const pcl::PolygonMesh cut = translated(cutTorus(R, m), V3(0, 0, m)); // as torusFlat
  return {"ring",
          {pairOf(pole, torusFlat(R, m), 3, kPlain, kPlain),
           pairOf(pole, cut, sideBySideClass(height(pole), height(cut)), kPlain,
                  origin("primitive", kCutTorusShape))}};
}

/** A flat ring and a standing ring through it, linked; and the same standing ring through the
 * gap of the flat ring cut open where the standing one passes (same boxes): 5 interlocked vs side
 * by side. */
HardGroup linkGroup(Rng& r, const RealMeshLibrary&) {
  const float s = r.scale();
  const float R1 = 0.25f * s * r.uni(0.8f, 1.2f), m1 = R1 * r.uni(0.1f, 0.25f);
  // The standing ring's tube passes the gap: (R1 - m1) sin 27 deg > m2 + clearance.
  const float m2 = R1 * r.uni(0.06f, 0.14f);
  require((R1 - m1) * std::sin(27.f * kPi / 180.f) > 1.2f * m2, "hard link: gap too narrow");
  // Its circle crosses the flat ring's plane at R1 -+ R2: both clear of the flat tube.
  const float R2 = r.uni(1.3f * (m1 + m2), 0.9f * R1);
  const V3 d = cutTorusGapDirection();
  const V3 axis = V3::UnitZ().cross(d); // the standing ring's plane holds d and z
  const pcl::PolygonMesh standing =
      prim::makeTorus(R1 * d, axis, R2, m2, kRingSegments, kTubeSegments);
  const pcl::PolygonMesh closed =
      prim::makeTorus(V3::Zero(), V3::UnitZ(), R1, m1, kRingSegments, kTubeSegments);
  const pcl::PolygonMesh cut = cutTorus(R1, m1);
  const float lift = R2 + m2;
  auto up = [&](const pcl::PolygonMesh& m) { return translated(m, V3(0, 0, lift)); };
  return {"link",
          {pairOf(up(closed), up(standing), 5, kPlain, kPlain),
           pairOf(up(cut), up(standing), sideBySideClass(height(cut), height(standing)),
                  origin("primitive", kCutTorusShape), kPlain)}};
}

/** A chair (real or procedural) wholly under a table's top, and the same chair under the same
 * table with a hole cut in its top above the chair (same boxes): 7 tucked_under vs side by
 * side. */
HardGroup cutoutGroup(Rng& r, const RealMeshLibrary& lib) {
  const TableSize z = randomTableSize(r, r.scale());
  const float W = z.W, D = z.D, top = z.top, under = z.under, leg = z.leg;
  std::string source = "primitive";
  pcl::PolygonMesh a;
  if (r.coin(0.6f)) {
    const RealMesh& m = lib.pick(r, MeshRole::Seat);
    a = placedReal(m, 1.f, r.coin() ? 0.f : kPi / 2);
    source = m.source();
  } else {
    a = randomObject(r, {Family::Chair, Family::Box, Family::Cylinder}, 1.f);
  }
  a = restAt(centredOnAxis(a), 0);
  const Eigen::AlignedBox3f ba = bounds(a);
  // Inside the legs with a clearance, and under the top with a gap (0: touching it).
  const float fit = std::min({under / ba.sizes().z(), 1.8f * (W - leg) / ba.sizes().x(),
                              1.8f * (D - leg) / ba.sizes().y()}) *
                    r.uni(0.6f, 1.0f);
  a = scaledAbout(a, V3::Zero(), fit);
  const Eigen::AlignedBox3f bs = bounds(a);
  const float hx = bs.sizes().x() / 2 + 0.5f * (W - leg - bs.sizes().x() / 2);
  const float hy = bs.sizes().y() / 2 + 0.5f * (D - leg - bs.sizes().y() / 2);
  const pcl::PolygonMesh plate = table(W, D, under, top, leg);
  const pcl::PolygonMesh frame = table(W, D, under, top, leg, hx, hy);
  require(bs.max().z() <= under && bs.max().x() < hx && bs.max().y() < hy,
          "hard cutout: chair not under the hole");
  return {"cutout",
          {pairOf(a, plate, 7, origin(source), kPlain),
           pairOf(a, frame, sideBySideClass(height(a), height(frame)), origin(source),
                  origin("primitive", kHoledTableShape))}};
}

} // namespace pair_generator
} // namespace ibs
} // namespace pcl
