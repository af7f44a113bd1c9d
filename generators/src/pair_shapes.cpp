#include "pair_shapes.h"

#include "mesh_placement.h"

#include <pcl/ibs/primitives.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace pcl {
namespace ibs {
namespace pair_generator {

namespace prim = pcl::ibs::primitives;

pcl::PolygonMesh box(const V3& lo, const V3& hi) {
  return prim::makeBox(lo, hi);
}

pcl::PolygonMesh boxCentred(float w, float d, float h) {
  return box(V3(-w / 2, -d / 2, 0), V3(w / 2, d / 2, h));
}

pcl::PolygonMesh cylinder(float r, float h, float z0) {
  return prim::makeCylinder(V3(0, 0, z0), V3::UnitZ(), r, h, kSeg, true);
}

pcl::PolygonMesh sphere(float r) {
  return prim::makeSphere(V3(0, 0, r), r, 2);
}

pcl::PolygonMesh torusFlat(float major, float minor) {
  return prim::makeTorus(V3(0, 0, minor), V3::UnitZ(), major, minor, 40, 16);
}

pcl::PolygonMesh tube(float ri, float ro, float h, float z0) {
  return prim::makeTube(V3(0, 0, z0), V3::UnitZ(), ri, ro, h, kSeg);
}

float inradius(float r) {
  return r * std::cos(kPi / kSeg);
}

namespace {

/** Open round cup: a tube wall on a disc bottom (the disc reaches half into the wall). */
Container cup(float ri, float wall, float h, float bottom) {
  Container c;
  c.mesh = prim::merge({tube(ri, ri + wall, h), cylinder(ri + wall / 2, bottom)});
  c.inner_radius = inradius(ri);
  c.floor_z = bottom;
  c.rim_z = h;
  return c;
}

/** Open square box (4 walls on a bottom plate). */
Container boxCup(float half, float wall, float h, float bottom) {
  const float o = half + wall;
  Container c;
  c.mesh =
      prim::merge({box(V3(-o, -o, 0), V3(o, o, bottom)), box(V3(-o, -o, 0), V3(o, -half, h)),
                   box(V3(-o, half, 0), V3(o, o, h)), box(V3(-o, -half, 0), V3(-half, half, h)),
                   box(V3(half, -half, 0), V3(o, half, h))});
  c.inner_radius = half;
  c.floor_z = bottom;
  c.rim_z = h;
  return c;
}

/** Seat on four legs with a back panel. */
pcl::PolygonMesh chair(Rng& r, float s) {
  const float w = 0.4f * s * r.uni(0.8f, 1.2f), hs = w * r.uni(0.8f, 1.2f);
  const float th = hs * 0.08f, leg = w * 0.1f, hb = hs * r.uni(0.6f, 1.2f);
  std::vector<pcl::PolygonMesh> parts = {
      box(V3(-w / 2, -w / 2, hs - th), V3(w / 2, w / 2, hs)),
      box(V3(-w / 2, w / 2 - th, hs), V3(w / 2, w / 2, hs + hb))};
  for (int sx : {-1, 1})
    for (int sy : {-1, 1}) {
      const V3 c(sx * (w / 2 - leg / 2), sy * (w / 2 - leg / 2), 0);
      parts.push_back(box(c - V3(leg / 2, leg / 2, 0), c + V3(leg / 2, leg / 2, hs - th)));
    }
  return prim::merge(parts);
}

/** A closed box shell of random size and wall. */
pcl::PolygonMesh boxShell(Rng& r, float s) {
  const V3 e(0.4f * s * r.uni(0.6f, 1.5f), 0.4f * s * r.uni(0.6f, 1.5f),
             0.4f * s * r.uni(0.6f, 1.5f));
  return prim::makeBoxShell(V3(-e.x() / 2, -e.y() / 2, 0), V3(e.x() / 2, e.y() / 2, e.z()),
                            e.minCoeff() * r.uni(0.05f, 0.12f));
}

/** A bar cage of random size, bars and gaps. */
pcl::PolygonMesh randomCage(Rng& r, float s) {
  const V3 e(0.4f * s * r.uni(0.6f, 1.5f), 0.4f * s * r.uni(0.6f, 1.5f),
             0.4f * s * r.uni(0.6f, 1.5f));
  const float bar = e.minCoeff() * r.uni(0.04f, 0.08f);
  return cage(V3(-e.x() / 2, -e.y() / 2, 0), V3(e.x() / 2, e.y() / 2, e.z()), bar,
              bar * r.uni(1.0f, 3.0f));
}

} // namespace

Container randomContainer(Rng& r, float s) {
  const float ri = 0.12f * s * r.uni(0.7f, 1.4f);
  const float wall = ri * r.uni(0.08f, 0.2f);
  const float h = ri * r.uni(1.5f, 4.0f);
  const float bottom = wall * r.uni(0.8f, 1.5f);
  return r.coin(0.6f) ? cup(ri, wall, h, bottom) : boxCup(ri, wall, h, bottom);
}

Table randomTable(Rng& r, float s) {
  Table t;
  const float w = 0.6f * s * r.uni(0.8f, 1.6f), d = w * r.uni(0.5f, 1.0f);
  const float h = 0.45f * s * r.uni(0.8f, 1.4f), th = h * r.uni(0.05f, 0.1f);
  const float leg = std::min(w, d) * r.uni(0.06f, 0.12f);
  std::vector<pcl::PolygonMesh> parts = {box(V3(-w / 2, -d / 2, h - th), V3(w / 2, d / 2, h))};
  if (r.coin(0.7f)) {
    for (int sx : {-1, 1})
      for (int sy : {-1, 1}) {
        const V3 c(sx * (w / 2 - leg / 2), sy * (d / 2 - leg / 2), 0);
        parts.push_back(box(c - V3(leg / 2, leg / 2, 0), c + V3(leg / 2, leg / 2, h - th)));
      }
  } else { // slabs at both ends along y: free between them in y, open along x
    parts.push_back(box(V3(-w / 2, -d / 2, 0), V3(w / 2, -d / 2 + leg, h - th)));
    parts.push_back(box(V3(-w / 2, d / 2 - leg, 0), V3(w / 2, d / 2, h - th)));
  }
  t.inner_half_y = d / 2 - leg;
  t.mesh = prim::merge(parts);
  t.underside = h - th;
  t.top = h;
  t.top_half = V3(w / 2, d / 2, 0);
  return t;
}

pcl::PolygonMesh cage(const V3& lo, const V3& hi, float bar, float gap) {
  std::vector<pcl::PolygonMesh> parts;
  const V3 e = hi - lo;
  // Bars spanning the whole box along one axis, evenly spaced across `across` (free gaps at
  // most `gap`), in the two wall slabs normal to `normal`.
  auto face = [&](int normal, int across) {
    const int m = 1 + std::max(1, static_cast<int>(std::ceil((e[across] - bar) / (bar + gap))));
    const float step = (e[across] - bar) / (m - 1);
    for (int side = 0; side < 2; ++side)
      for (int k = 0; k < m; ++k) {
        V3 a = lo, b = hi;
        const float c = lo[across] + bar / 2 + k * step;
        a[across] = c - bar / 2;
        b[across] = c + bar / 2;
        if (side == 0)
          b[normal] = lo[normal] + bar;
        else
          a[normal] = hi[normal] - bar;
        parts.push_back(box(a, b));
      }
  };
  face(0, 1); // +-x walls: vertical bars spaced along y
  face(1, 0); // +-y walls: vertical bars spaced along x
  face(2, 1); // floor and roof: bars along x spaced along y
  return prim::merge(parts);
}

pcl::PolygonMesh makeFamily(Rng& r, Family f, float s) {
  switch (f) {
  case Family::Box:
    return boxCentred(0.4f * s * r.uni(0.5f, 1.5f), 0.4f * s * r.uni(0.5f, 1.5f),
                      0.4f * s * r.uni(0.4f, 1.6f));
  case Family::Cylinder:
    return cylinder(0.15f * s * r.uni(0.5f, 1.5f), 0.4f * s * r.uni(0.4f, 1.8f));
  case Family::Sphere:
    return sphere(0.2f * s * r.uni(0.6f, 1.4f));
  case Family::Torus: {
    const float major = 0.2f * s * r.uni(0.7f, 1.3f);
    return torusFlat(major, major * r.uni(0.15f, 0.4f));
  }
  case Family::Tube: {
    const float ro = 0.15f * s * r.uni(0.6f, 1.4f);
    return tube(ro * r.uni(0.4f, 0.8f), ro, 0.4f * s * r.uni(0.4f, 1.5f));
  }
  case Family::Cup:
    return randomContainer(r, s).mesh;
  case Family::Table:
    return randomTable(r, s).mesh;
  case Family::Chair:
    return chair(r, s);
  case Family::BoxShell:
    return boxShell(r, s);
  case Family::Cage:
    return randomCage(r, s);
  }
  throw std::logic_error("unknown shape family");
}

Family pickFamily(Rng& r, const std::vector<Family>& from) {
  return from[r.pick(static_cast<int>(from.size()))];
}

pcl::PolygonMesh randomObject(Rng& r, const std::vector<Family>& from, float s) {
  const pcl::PolygonMesh m = makeFamily(r, pickFamily(r, from), s);
  return yawedAbout(m, V3::Zero(), r.angle());
}

const std::vector<Family> kAnyFamily = {
    Family::Box, Family::Cylinder, Family::Sphere, Family::Torus,    Family::Tube,
    Family::Cup, Family::Table,    Family::Chair,  Family::BoxShell, Family::Cage};

const std::vector<Family> kUpright = {Family::Box,   Family::Cylinder, Family::Sphere,
                                      Family::Tube,  Family::Cup,      Family::Table,
                                      Family::Chair, Family::BoxShell, Family::Cage};

Support randomSupport(Rng& r, float s) {
  Support sp;
  switch (r.pick(5)) {
  case 0: // box
    sp.mesh = makeFamily(r, Family::Box, s);
    break;
  case 1: { // wide cylinder (a round table or stool): the square inscribed in its top
    const float rad = 0.25f * s * r.uni(0.6f, 1.4f);
    sp.mesh = cylinder(rad, 0.4f * s * r.uni(0.3f, 1.3f));
    const float h = inradius(rad) / std::sqrt(2.0f);
    sp.top = bounds(sp.mesh).max().z();
    sp.half = V3(h, h, 0);
    return sp;
  }
  case 2: {
    const Table t = randomTable(r, s);
    sp.mesh = t.mesh;
    sp.top = t.top;
    sp.half = t.top_half;
    return sp;
  }
  case 3:
    sp.mesh = makeFamily(r, Family::BoxShell, s);
    break;
  default:
    sp.mesh = makeFamily(r, Family::Cage, s);
    break;
  }
  const Eigen::AlignedBox3f bb = bounds(sp.mesh);
  sp.top = bb.max().z();
  sp.half = V3(bb.sizes().x() / 2, bb.sizes().y() / 2, 0);
  return sp;
}

Enclosure randomEnclosure(Rng& r, float s) {
  Enclosure e;
  const V3 ext(0.5f * s * r.uni(0.7f, 1.4f), 0.5f * s * r.uni(0.7f, 1.4f),
               0.5f * s * r.uni(0.7f, 1.4f));
  switch (r.pick(4)) {
  case 0: { // closed box shell
    const float wall = ext.minCoeff() * r.uni(0.04f, 0.1f);
    e.mesh = prim::makeBoxShell(V3(-ext.x() / 2, -ext.y() / 2, 0),
                                V3(ext.x() / 2, ext.y() / 2, ext.z()), wall);
    e.centre = V3(0, 0, ext.z() / 2);
    e.radius = ext.minCoeff() / 2 - wall;
    break;
  }
  case 1: { // hollow ball
    const float R = ext.x() / 2, Ri = R * r.uni(0.85f, 0.93f);
    e.mesh = prim::merge({sphere(R), prim::flip(prim::makeSphere(V3(0, 0, R), Ri, 3))});
    e.centre = V3(0, 0, R);
    e.radius = 0.97f * Ri; // flat faces of the subdivided inner sphere lie inside Ri
    break;
  }
  case 2: { // closed can
    const float R = ext.x() / 2, H = ext.z(), w = R * r.uni(0.06f, 0.12f);
    e.mesh = prim::merge({cylinder(R, H), prim::flip(cylinder(R - w, H - 2 * w, w))});
    e.centre = V3(0, 0, H / 2);
    e.radius = std::min(inradius(R - w), H / 2 - w);
    break;
  }
  default: { // bar cage of bars ext.min * 0.05 thick
    e.cage = true;
    e.ext = ext;
    e.centre = V3(0, 0, ext.z() / 2);
    e.radius = ext.minCoeff() / 2 - ext.minCoeff() * 0.05f;
    break;
  }
  }
  return e;
}

} // namespace pair_generator
} // namespace ibs
} // namespace pcl
