// The hard groups' distinctive shapes (cut torus, holed table, open and closed box) and the plain
// construction that puts them in plain relations (honest_relations.h): with them only in their
// groups, a classifier could learn "cut torus: side by side" from the object, not the relation.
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

constexpr int kMajor = kRingSegments, kMinor = kTubeSegments;
/** Rings of cutTorus left out: azimuths 27..63 degrees (rings 3..7 of 40); the quads of rings
 * 2..7 go, so the gap spans 18..72 degrees and the extreme rings (0, 90, ...) stay. */
constexpr int kFirstCut = 3, kLastCut = 7;

/** A cut torus lying on the floor, of the ring group's sizes, turned about z at random. */
AnyObject cutRing(Rng& r, float s) {
  const float R = 0.3f * s * r.uni(0.7f, 1.3f), m = R * r.uni(0.1f, 0.3f);
  return {yawedAbout(translated(cutTorus(R, m), V3(0, 0, m)), V3::Zero(), r.angle()), "primitive",
          kCutTorusShape};
}

/** Objects of any family but the flat torus, real with probability 0.5. */
AnyObject uprightObject(Rng& r, const RealMeshLibrary& lib) {
  const MeshRole roles[] = {MeshRole::Item, MeshRole::Seat, MeshRole::Support};
  return anyObject(r, lib, roles[r.pick(3)], kUpright, r.scale());
}

/** A small object for a container or a top. */
AnyObject smallObject(Rng& r, const RealMeshLibrary& lib) {
  const std::vector<Family> small = {Family::Box,  Family::Cylinder, Family::Sphere,
                                     Family::Tube, Family::Cup,      Family::Chair};
  return anyObject(r, lib, MeshRole::Item, small, r.scale());
}

/** The holed table beside an object, or an object under it (tucked under its frame, or under
 * the hole and so beside it). */
HonestPair holedTablePlain(Rng& r, const RealMeshLibrary& lib, float s) {
  const TableSize z = randomTableSize(r, s);
  const float hx = z.W * r.uni(0.3f, 0.8f), hy = z.D * r.uni(0.3f, 0.8f);
  Table t;
  t.mesh = table(z.W, z.D, z.under, z.top, z.leg, hx, hy);
  t.underside = z.under;
  t.top = z.top;
  t.top_half = V3(z.W, z.D, 0);
  t.inner_half_y = z.D - z.leg;
  const AnyObject holed{t.mesh, "primitive", kHoledTableShape};
  if (r.coin(0.3f))
    return sideBySide(r, uprightObject(r, lib), holed);
  const std::vector<Family> under = {Family::Box,    Family::Chair, Family::Cylinder,
                                     Family::Sphere, Family::Cup,   Family::Tube};
  return underTableOf(r, anyObject(r, lib, MeshRole::Seat, under, r.scale(), 0.6f), t, holed, hx,
                      hy);
}

/** The lid group's open box with an object partly in it, or the box beside an object or over
 * a top. */
HonestPair openBoxPlain(Rng& r, const RealMeshLibrary& lib, float s) {
  const LidBox b = randomLidBox(r, s);
  const AnyObject open{openBox(b.lo, b.hi, b.w), "primitive", kOpenBoxShape};
  switch (r.pick(3)) {
  case 0: {
    Container c;
    c.mesh = open.mesh;
    c.inner_radius = std::min(b.hi.x(), b.hi.y()) - b.w; // the box is centred on z
    c.floor_z = b.w;
    c.rim_z = b.hi.z();
    return partiallyIn(r, smallObject(r, lib), c, open);
  }
  case 1:
    return sideBySide(r, uprightObject(r, lib), open);
  default:
    return overSupport(r, open, randomSupport(r, r.scale()), {});
  }
}

/** The lid group's closed box carrying an object on its lid, beside an object, or over a
 * top. */
HonestPair closedBoxPlain(Rng& r, const RealMeshLibrary& lib, float s) {
  const LidBox b = randomLidBox(r, s);
  const AnyObject closed{prim::makeBoxShell(b.lo, b.hi, b.w), "primitive", kClosedBoxShape};
  switch (r.pick(3)) {
  case 0: {
    Support sp;
    sp.mesh = closed.mesh;
    sp.top = b.hi.z();
    sp.half = V3(b.hi.x(), b.hi.y(), 0);
    return overSupport(r, smallObject(r, lib), sp, closed);
  }
  case 1:
    return sideBySide(r, uprightObject(r, lib), closed);
  default:
    return overSupport(r, closed, randomSupport(r, r.scale()), {});
  }
}

} // namespace

pcl::PolygonMesh openBox(const V3& lo, const V3& hi, float w) {
  return prim::merge({box(lo, V3(hi.x(), hi.y(), lo.z() + w)),
                      box(V3(lo.x(), lo.y(), lo.z() + w), V3(hi.x(), lo.y() + w, hi.z())),
                      box(V3(lo.x(), hi.y() - w, lo.z() + w), V3(hi.x(), hi.y(), hi.z())),
                      box(V3(lo.x(), lo.y() + w, lo.z() + w), V3(lo.x() + w, hi.y() - w, hi.z())),
                      box(V3(hi.x() - w, lo.y() + w, lo.z() + w), V3(hi.x(), hi.y() - w, hi.z()))});
}

pcl::PolygonMesh table(float W, float D, float under, float top, float leg, float hx, float hy) {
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

LidBox randomLidBox(Rng& r, float s) {
  const V3 e(0.5f * s * r.uni(0.7f, 1.4f), 0.5f * s * r.uni(0.7f, 1.4f),
             0.5f * s * r.uni(0.7f, 1.4f));
  LidBox b;
  b.w = e.minCoeff() * r.uni(0.04f, 0.1f);
  b.lo = V3(-e.x() / 2, -e.y() / 2, 0);
  b.hi = V3(e.x() / 2, e.y() / 2, e.z());
  return b;
}

TableSize randomTableSize(Rng& r, float s) {
  TableSize z;
  z.W = 0.3f * s * r.uni(0.8f, 1.6f);
  z.D = z.W * r.uni(0.6f, 1.0f);
  z.top = 0.45f * s * r.uni(0.9f, 1.4f);
  z.under = z.top * (1 - r.uni(0.05f, 0.1f));
  z.leg = std::min(z.W, z.D) * r.uni(0.08f, 0.15f);
  return z;
}

HonestPair hardShapesPlain(Rng& r, const RealMeshLibrary& lib) {
  const float s = r.scale();
  switch (r.pick(4)) {
  case 0: { // the cut ring beside an object or over a top (locals fix the order of the draws)
    const AnyObject ring = cutRing(r, s);
    if (r.coin())
      return sideBySide(r, ring, uprightObject(r, lib));
    return overSupport(r, ring, randomSupport(r, r.scale()), {});
  }
  case 1:
    return holedTablePlain(r, lib, s);
  case 2:
    return openBoxPlain(r, lib, s);
  default:
    return closedBoxPlain(r, lib, s);
  }
}

} // namespace pair_generator
} // namespace ibs
} // namespace pcl
