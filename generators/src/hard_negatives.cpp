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

constexpr int kMajor = 40, kMinor = 16;
/** Rings of cutTorus left out: azimuths 27..63 degrees (rings 3..7 of 40); the quads of rings
 * 2..7 go, so the gap spans 18..72 degrees and the extreme rings (0, 90, ...) stay. */
constexpr int kFirstCut = 3, kLastCut = 7;

/** An open-topped box: a bottom plate and four walls of the full height, the outer box [lo, hi]
 * as makeBoxShell's. */
pcl::PolygonMesh openBox(const V3& lo, const V3& hi, float w) {
  return prim::merge({box(lo, V3(hi.x(), hi.y(), lo.z() + w)),
                      box(V3(lo.x(), lo.y(), lo.z() + w), V3(hi.x(), lo.y() + w, hi.z())),
                      box(V3(lo.x(), hi.y() - w, lo.z() + w), V3(hi.x(), hi.y(), hi.z())),
                      box(V3(lo.x(), lo.y() + w, lo.z() + w), V3(lo.x() + w, hi.y() - w, hi.z())),
                      box(V3(hi.x() - w, lo.y() + w, lo.z() + w), V3(hi.x(), hi.y() - w, hi.z()))});
}

/** A table: a top [-W, W] x [-D, D] x [under, top] on four corner legs of width leg, the top
 * either a plate or a frame around the hole [-hx, hx] x [-hy, hy]. */
pcl::PolygonMesh table(float W, float D, float under, float top, float leg, float hx = 0,
                       float hy = 0) {
  std::vector<pcl::PolygonMesh> parts;
  if (hx <= 0) {
    parts.push_back(box(V3(-W, -D, under), V3(W, D, top)));
  } else {
    parts.push_back(box(V3(-W, -D, under), V3(W, -hy, top)));
    parts.push_back(box(V3(-W, hy, under), V3(W, D, top)));
    parts.push_back(box(V3(-W, -hy, under), V3(-hx, hy, top)));
    parts.push_back(box(V3(hx, -hy, under), V3(W, hy, top)));
  }
  for (int sx : {-1, 1})
    for (int sy : {-1, 1}) {
      const V3 c(sx * (W - leg / 2), sy * (D - leg / 2), 0);
      parts.push_back(box(c - V3(leg / 2, leg / 2, 0), c + V3(leg / 2, leg / 2, under)));
    }
  return prim::merge(parts);
}

/** b is procedural in every hard group; a may be a real mesh (source_a). */
HonestPair pairOf(const pcl::PolygonMesh& a, const pcl::PolygonMesh& b, int cls,
                  const std::string& source_a = "primitive") {
  return {{a, b}, cls, source_a};
}

} // namespace

pcl::PolygonMesh cutTorus(float major, float minor) {
  const pcl::PolygonMesh full =
      prim::makeTorus(V3::Zero(), V3::UnitZ(), major, minor, kMajor, kMinor);
  const auto cloud = verticesOf(full);
  auto kept_ring = [](int i) { return i < kFirstCut || i > kLastCut; };
  // Rings kept, in order from the gap's far end (ring 8) round to its near end (ring 2).
  std::vector<int> rings;
  for (int k = 0; k < kMajor; ++k) {
    const int i = (kLastCut + 1 + k) % kMajor;
    if (kept_ring(i))
      rings.push_back(i);
  }
  pcl::PointCloud<pcl::PointXYZ> out;
  for (int i : rings)
    for (int j = 0; j < kMinor; ++j)
      out.push_back(cloud[i * kMinor + j]);
  pcl::PolygonMesh mesh;
  auto id = [](std::size_t ring, int j) {
    return static_cast<pcl::index_t>(ring * kMinor + (j % kMinor)); // pcl::Vertices holds index_t
  };
  // The same quads as makeTorus ((i, j) -> (i+1, j) -> (i+1, j+1) -> (i, j+1) winds outward).
  for (std::size_t k = 0; k + 1 < rings.size(); ++k)
    for (int j = 0; j < kMinor; ++j) {
      pcl::Vertices q;
      q.vertices = {id(k, j), id(k + 1, j), id(k + 1, j + 1), id(k, j + 1)};
      mesh.polygons.push_back(q);
    }
  // Caps: at the far end (ring 8, facing back along the sweep) and the near end (ring 2).
  pcl::Vertices first, last;
  for (int j = 0; j < kMinor; ++j) {
    first.vertices.push_back(id(0, j));
    last.vertices.push_back(id(rings.size() - 1, kMinor - 1 - j));
  }
  mesh.polygons.push_back(first);
  mesh.polygons.push_back(last);
  pcl::toPCLPointCloud2(out, mesh.cloud);
  return mesh;
}

V3 cutTorusGapDirection() {
  // makeTorus about +z starts at u = z.unitOrthogonal() = -y and turns towards v = z x u = +x.
  const float t = kPi / 4;
  return V3(std::sin(t), -std::cos(t), 0);
}

/** An object resting on (or just above) the floor of a closed box, and the same box without its
 * lid: 1 enclosed_by vs 15 partially_inside. */
HardGroup lidGroup(Rng& r, const RealMeshLibrary& lib) {
  const float s = r.scale();
  const V3 e(0.5f * s * r.uni(0.7f, 1.4f), 0.5f * s * r.uni(0.7f, 1.4f),
             0.5f * s * r.uni(0.7f, 1.4f));
  const float w = e.minCoeff() * r.uni(0.04f, 0.1f);
  const V3 lo(-e.x() / 2, -e.y() / 2, 0), hi(e.x() / 2, e.y() / 2, e.z());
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
  return {"lid", {pairOf(a, closed, 1, source), pairOf(a, open, 15, source)}};
}

/** A pole standing through a ring lying on the floor, and the same pole standing beside the
 * ring in a corner of the ring's bounding box: 3 encircled_by vs side by side (the pole is the
 * higher). The poles' boxes have the same size, not the same place. */
HardGroup ringGroup(Rng& r, const RealMeshLibrary&) {
  const float s = r.scale();
  const float R = 0.3f * s * r.uni(0.7f, 1.3f), m = R * r.uni(0.1f, 0.3f);
  const pcl::PolygonMesh ring = torusFlat(R, m);
  const float outer = R + m;
  // A corner of the box [-outer, outer]^2 holds a disc of radius rho outside the torus when
  // sqrt(2) (outer - rho) >= outer + rho + clearance: rho <= 0.17 outer less the clearance.
  const float rho = outer * r.uni(0.05f, 0.12f);
  const float length = 2 * m * r.uni(2.0f, 6.0f) + 2 * rho;
  const pcl::PolygonMesh pole = cylinder(rho, length);
  const float hole = (R - m) * std::cos(kPi / 40) * 0.99f;
  const float in_off = (hole - rho) * r.uni(0.f, 0.8f), dir = r.angle();
  const pcl::PolygonMesh through =
      translated(pole, V3(in_off * std::cos(dir), in_off * std::sin(dir), 0));
  const float c = outer - rho * 1.01f; // the pole's box touches the ring box's corner from inside
  require(std::sqrt(2.f) * c - rho > outer, "hard ring: corner too small for the pole");
  const int sx = r.coin() ? 1 : -1, sy = r.coin() ? 1 : -1;
  const pcl::PolygonMesh beside = translated(pole, V3(sx * c, sy * c, 0));
  return {"ring",
          {pairOf(through, ring, 3),
           pairOf(beside, ring, sideBySideClass(height(beside), height(ring)))}};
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
  const pcl::PolygonMesh standing = prim::makeTorus(R1 * d, axis, R2, m2, kMajor, kMinor);
  const pcl::PolygonMesh closed = prim::makeTorus(V3::Zero(), V3::UnitZ(), R1, m1, kMajor, kMinor);
  const pcl::PolygonMesh cut = cutTorus(R1, m1);
  const float lift = R2 + m2;
  auto up = [&](const pcl::PolygonMesh& m) { return translated(m, V3(0, 0, lift)); };
  return {"link",
          {pairOf(up(closed), up(standing), 5),
           pairOf(up(cut), up(standing), sideBySideClass(height(cut), height(standing)))}};
}

/** A chair (real or procedural) wholly under a table's top, and the same chair under the same
 * table with a hole cut in its top above the chair (same boxes): 7 tucked_under vs side by
 * side. */
HardGroup cutoutGroup(Rng& r, const RealMeshLibrary& lib) {
  const float s = r.scale();
  const float W = 0.3f * s * r.uni(0.8f, 1.6f), D = W * r.uni(0.6f, 1.0f);
  const float top = 0.45f * s * r.uni(0.9f, 1.4f), under = top * (1 - r.uni(0.05f, 0.1f));
  const float leg = std::min(W, D) * r.uni(0.08f, 0.15f);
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
          {pairOf(a, plate, 7, source),
           pairOf(a, frame, sideBySideClass(height(a), height(frame)), source)}};
}

} // namespace pair_generator
} // namespace ibs
} // namespace pcl
