#include <pcl/ibs/generators/pair_dataset.h>

#include <pcl/conversions.h>
#include <pcl/ibs/primitives.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <nlohmann/json.hpp>

#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <random>
#include <stdexcept>

namespace pcl {
namespace ibs {

namespace {

namespace prim = pcl::ibs::primitives;
namespace fs = std::filesystem;
using V3 = Eigen::Vector3f;
constexpr float kPi = 3.14159265358979323846f;
constexpr const char* kGeneratorTag = "pcl_ibs pair_dataset";

// ---------------------------------------------------------------------------------------------
// A light triangle mesh for construction; converted to pcl::PolygonMesh once at the end.

struct Mesh {
  std::vector<V3> v;
  std::vector<std::array<std::uint32_t, 3>> f;
};

Mesh fromPcl(const pcl::PolygonMesh& m) {
  pcl::PointCloud<pcl::PointXYZ> cloud;
  pcl::fromPCLPointCloud2(m.cloud, cloud);
  Mesh out;
  out.v.reserve(cloud.size());
  for (const auto& p : cloud)
    out.v.push_back(p.getVector3fMap());
  for (const auto& poly : m.polygons)
    for (std::size_t k = 2; k < poly.vertices.size(); ++k)
      out.f.push_back({static_cast<std::uint32_t>(poly.vertices[0]),
                       static_cast<std::uint32_t>(poly.vertices[k - 1]),
                       static_cast<std::uint32_t>(poly.vertices[k])});
  return out;
}

pcl::PolygonMesh toPcl(const Mesh& m) {
  pcl::PointCloud<pcl::PointXYZ> cloud;
  cloud.reserve(m.v.size());
  for (const auto& p : m.v)
    cloud.push_back(pcl::PointXYZ(p.x(), p.y(), p.z()));
  pcl::PolygonMesh out;
  pcl::toPCLPointCloud2(cloud, out.cloud);
  out.polygons.reserve(m.f.size());
  for (const auto& t : m.f) {
    pcl::Vertices poly;
    for (auto i : t)
      poly.vertices.push_back(static_cast<pcl::index_t>(i));
    out.polygons.push_back(poly);
  }
  return out;
}

void append(Mesh& dst, const Mesh& src) {
  const auto base = static_cast<std::uint32_t>(dst.v.size());
  dst.v.insert(dst.v.end(), src.v.begin(), src.v.end());
  for (const auto& t : src.f)
    dst.f.push_back({t[0] + base, t[1] + base, t[2] + base});
}

Mesh merged(const std::vector<Mesh>& parts) {
  Mesh out;
  for (const auto& p : parts)
    append(out, p);
  return out;
}

/** Faces turned inside out: the inner surface of a hollow solid. */
Mesh reversed(Mesh m) {
  for (auto& t : m.f)
    std::swap(t[1], t[2]);
  return m;
}

Mesh transformed(Mesh m, const Eigen::Affine3f& t) {
  for (auto& p : m.v)
    p = t * p;
  return m;
}

Mesh translated(Mesh m, const V3& d) {
  for (auto& p : m.v)
    p += d;
  return m;
}

Mesh scaledAbout(Mesh m, const V3& c, float s) {
  for (auto& p : m.v)
    p = c + s * (p - c);
  return m;
}

Eigen::AlignedBox3f bounds(const Mesh& m) {
  Eigen::AlignedBox3f b;
  for (const auto& p : m.v)
    b.extend(p);
  return b;
}

V3 centroid(const Mesh& m) {
  Eigen::Vector3d c = Eigen::Vector3d::Zero();
  for (const auto& p : m.v)
    c += p.cast<double>();
  return (c / static_cast<double>(std::max<std::size_t>(1, m.v.size()))).cast<float>();
}

/** Largest horizontal (xy) distance of a vertex from c: rotation about z does not change it. */
float horizontalRadius(const Mesh& m, const V3& c) {
  float r = 0;
  for (const auto& p : m.v)
    r = std::max(r, (p - c).head<2>().norm());
  return r;
}

float radius3(const Mesh& m, const V3& c) {
  float r = 0;
  for (const auto& p : m.v)
    r = std::max(r, (p - c).norm());
  return r;
}

Eigen::Affine3f yaw(float angle) {
  return Eigen::Affine3f(Eigen::AngleAxisf(angle, V3::UnitZ()));
}

/** Rotation about the vertical line through c (keeps the mesh's heights). */
Mesh yawedAbout(const Mesh& m, const V3& c, float angle) {
  Eigen::Affine3f t = Eigen::Translation3f(c) * yaw(angle) * Eigen::Translation3f(-c);
  return transformed(m, t);
}

/** Put the mesh's lowest point at height z. */
Mesh restAt(const Mesh& m, float z) {
  return translated(m, V3(0, 0, z - bounds(m).min().z()));
}

// ---------------------------------------------------------------------------------------------
// Randomness: raw mt19937 output only, so a seed means the same numbers everywhere.

class Rng {
public:
  explicit Rng(unsigned seed) : g_(seed) {}
  float uni(float lo, float hi) {
    const double u = static_cast<double>(g_() >> 8) / static_cast<double>(1u << 24);
    return static_cast<float>(lo + (hi - lo) * u);
  }
  int pick(int n) { return static_cast<int>(g_() % static_cast<std::uint32_t>(n)); }
  bool coin(float p = 0.5f) { return uni(0, 1) < p; }
  float angle() { return uni(0, 2 * kPi); }
  /** Size factor x0.5 .. x2, log-uniform. */
  float scale() { return std::exp(uni(std::log(0.5f), std::log(2.0f))); }

private:
  std::mt19937 g_;
};

// ---------------------------------------------------------------------------------------------
// Shape families. Every builder puts the object with its base at z = 0, centred on the z axis.

constexpr int kSeg = 32;

Mesh box(const V3& lo, const V3& hi) {
  return fromPcl(prim::makeBox(lo, hi));
}

Mesh boxCentred(float w, float d, float h) {
  return box(V3(-w / 2, -d / 2, 0), V3(w / 2, d / 2, h));
}

Mesh cylinder(float r, float h, float z0 = 0) {
  return fromPcl(prim::makeCylinder(V3(0, 0, z0), V3::UnitZ(), r, h, kSeg, true));
}

Mesh sphere(float r) {
  return fromPcl(prim::makeSphere(V3(0, 0, r), r, 2));
}

Mesh torusFlat(float major, float minor) {
  return fromPcl(prim::makeTorus(V3(0, 0, minor), V3::UnitZ(), major, minor, 40, 16));
}

Mesh tube(float ri, float ro, float h, float z0 = 0) {
  return fromPcl(prim::makeTube(V3(0, 0, z0), V3::UnitZ(), ri, ro, h, kSeg));
}

/** Inradius of the regular kSeg-gon with circumradius r (the narrowest part of a prism). */
float inradius(float r) {
  return r * std::cos(kPi / kSeg);
}

struct Container {
  Mesh mesh;
  float inner_radius = 0; // radius of the largest vertical cylinder fitting the opening
  float floor_z = 0;      // top of the bottom
  float rim_z = 0;        // top of the wall
};

/** Open round cup: a tube wall on a disc bottom (the disc reaches half into the wall). */
Container cup(float ri, float wall, float h, float bottom) {
  Container c;
  c.mesh = merged({tube(ri, ri + wall, h), cylinder(ri + wall / 2, bottom)});
  c.inner_radius = inradius(ri);
  c.floor_z = bottom;
  c.rim_z = h;
  return c;
}

/** Open square box (4 walls on a bottom plate). */
Container boxCup(float half, float wall, float h, float bottom) {
  const float o = half + wall;
  Container c;
  c.mesh = merged({box(V3(-o, -o, 0), V3(o, o, bottom)), box(V3(-o, -o, 0), V3(o, -half, h)),
                   box(V3(-o, half, 0), V3(o, o, h)), box(V3(-o, -half, 0), V3(-half, half, h)),
                   box(V3(half, -half, 0), V3(o, half, h))});
  c.inner_radius = half;
  c.floor_z = bottom;
  c.rim_z = h;
  return c;
}

Container randomContainer(Rng& r, float s) {
  const float ri = 0.12f * s * r.uni(0.7f, 1.4f);
  const float wall = ri * r.uni(0.08f, 0.2f);
  const float h = ri * r.uni(1.5f, 4.0f);
  const float bottom = wall * r.uni(0.8f, 1.5f);
  return r.coin(0.6f) ? cup(ri, wall, h, bottom) : boxCup(ri, wall, h, bottom);
}

struct Table {
  Mesh mesh;
  float underside = 0;    // z of the bottom of the top plate
  float top = 0;          // z of the top surface
  V3 top_half;            // half extents of the top plate (x, y)
  float inner_half_y = 0; // free half width between the legs along y
};

/** Top plate on four corner legs or on two side slabs (a desk). */
Table table(Rng& r, float s) {
  Table t;
  const float w = 0.6f * s * r.uni(0.8f, 1.6f), d = w * r.uni(0.5f, 1.0f);
  const float h = 0.45f * s * r.uni(0.8f, 1.4f), th = h * r.uni(0.05f, 0.1f);
  const float leg = std::min(w, d) * r.uni(0.06f, 0.12f);
  std::vector<Mesh> parts = {box(V3(-w / 2, -d / 2, h - th), V3(w / 2, d / 2, h))};
  if (r.coin(0.7f)) {
    for (int sx : {-1, 1})
      for (int sy : {-1, 1}) {
        const V3 c(sx * (w / 2 - leg / 2), sy * (d / 2 - leg / 2), 0);
        parts.push_back(box(c - V3(leg / 2, leg / 2, 0), c + V3(leg / 2, leg / 2, h - th)));
      }
    t.inner_half_y = d / 2 - leg;
  } else { // slabs at both ends along y: free between them in y, open along x
    parts.push_back(box(V3(-w / 2, -d / 2, 0), V3(w / 2, -d / 2 + leg, h - th)));
    parts.push_back(box(V3(-w / 2, d / 2 - leg, 0), V3(w / 2, d / 2, h - th)));
    t.inner_half_y = d / 2 - leg;
  }
  t.mesh = merged(parts);
  t.underside = h - th;
  t.top = h;
  t.top_half = V3(w / 2, d / 2, 0);
  return t;
}

/** Seat on four legs with a back panel. */
Mesh chair(Rng& r, float s) {
  const float w = 0.4f * s * r.uni(0.8f, 1.2f), hs = w * r.uni(0.8f, 1.2f);
  const float th = hs * 0.08f, leg = w * 0.1f, hb = hs * r.uni(0.6f, 1.2f);
  std::vector<Mesh> parts = {box(V3(-w / 2, -w / 2, hs - th), V3(w / 2, w / 2, hs)),
                             box(V3(-w / 2, w / 2 - th, hs), V3(w / 2, w / 2, hs + hb))};
  for (int sx : {-1, 1})
    for (int sy : {-1, 1}) {
      const V3 c(sx * (w / 2 - leg / 2), sy * (w / 2 - leg / 2), 0);
      parts.push_back(box(c - V3(leg / 2, leg / 2, 0), c + V3(leg / 2, leg / 2, hs - th)));
    }
  return merged(parts);
}

/** Box cage: the 12 frame edges plus parallel bars on every face with free gaps of `gap`. */
Mesh cage(const V3& lo, const V3& hi, float bar, float gap) {
  std::vector<Mesh> parts;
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
  return merged(parts);
}

enum class Family { Box, Cylinder, Sphere, Torus, Tube, Cup, Table, Chair, BoxShell, Cage };

Mesh makeFamily(Rng& r, Family f, float s) {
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
    return table(r, s).mesh;
  case Family::Chair:
    return chair(r, s);
  case Family::BoxShell: {
    const V3 e(0.4f * s * r.uni(0.6f, 1.5f), 0.4f * s * r.uni(0.6f, 1.5f),
               0.4f * s * r.uni(0.6f, 1.5f));
    return fromPcl(prim::makeBoxShell(V3(-e.x() / 2, -e.y() / 2, 0),
                                      V3(e.x() / 2, e.y() / 2, e.z()),
                                      e.minCoeff() * r.uni(0.05f, 0.12f)));
  }
  case Family::Cage: {
    const V3 e(0.4f * s * r.uni(0.6f, 1.5f), 0.4f * s * r.uni(0.6f, 1.5f),
               0.4f * s * r.uni(0.6f, 1.5f));
    const float bar = e.minCoeff() * r.uni(0.04f, 0.08f);
    return cage(V3(-e.x() / 2, -e.y() / 2, 0), V3(e.x() / 2, e.y() / 2, e.z()), bar,
                bar * r.uni(1.0f, 3.0f));
  }
  }
  throw std::logic_error("unknown shape family");
}

Family pickFamily(Rng& r, const std::vector<Family>& from) {
  return from[r.pick(static_cast<int>(from.size()))];
}

/** A family member, turned about its vertical axis by a random angle. */
Mesh randomObject(Rng& r, const std::vector<Family>& from, float s) {
  Mesh m = makeFamily(r, pickFamily(r, from), s);
  return yawedAbout(m, V3::Zero(), r.angle());
}

const std::vector<Family> kAnyFamily = {
    Family::Box, Family::Cylinder, Family::Sphere, Family::Torus,    Family::Tube,
    Family::Cup, Family::Table,    Family::Chair,  Family::BoxShell, Family::Cage};

// ---------------------------------------------------------------------------------------------
// One builder per directed relation: returns (a, b) for the odd class (or 5, 6).

struct Pair {
  Mesh a, b;
};

void require(bool ok, const char* what) {
  if (!ok)
    throw std::logic_error(std::string("[pcl::ibs::generatePairDataset] construction invariant "
                                       "violated: ") +
                           what);
}

/** Place b beside a at horizontal clearance `gap` in a random direction, both on the floor. */
Pair besideEachOther(Rng& r, Mesh a, Mesh b, float gap) {
  a = restAt(a, 0);
  b = restAt(b, 0);
  const V3 ca = centroid(a), cb = centroid(b);
  const float ra = horizontalRadius(a, ca), rb = horizontalRadius(b, cb);
  const float dir = r.angle();
  const V3 target = ca + (ra + rb + gap) * V3(std::cos(dir), std::sin(dir), 0);
  b = translated(b, V3(target.x() - cb.x(), target.y() - cb.y(), 0));
  return {a, b};
}

float height(const Mesh& m) {
  return bounds(m).sizes().z();
}

/** Uniformly rescale b (about its base centre) to the given height. */
Mesh withHeight(const Mesh& b, float h) {
  const Eigen::AlignedBox3f bb = bounds(b);
  const V3 base(bb.center().x(), bb.center().y(), bb.min().z());
  return scaledAbout(b, base, h / std::max(1e-6f, bb.sizes().z()));
}

/** Families whose height is not tiny against their width (a torus lying flat is excluded from
 * the height-matching classes: matching its height would make it huge). */
const std::vector<Family> kUpright = {Family::Box,   Family::Cylinder, Family::Sphere,
                                      Family::Tube,  Family::Cup,      Family::Table,
                                      Family::Chair, Family::BoxShell, Family::Cage};

Pair sideBySide(Rng& r, float ratio_lo, float ratio_hi) {
  Mesh a = randomObject(r, kUpright, r.scale());
  Mesh b = randomObject(r, kUpright, r.scale());
  b = withHeight(b, height(a) / r.uni(ratio_lo, ratio_hi));
  const float size = std::max(bounds(a).sizes().maxCoeff(), bounds(b).sizes().maxCoeff());
  return besideEachOther(r, a, b, size * r.uni(0.05f, 0.6f));
}

Pair sideBySideSimilar(Rng& r) {
  return sideBySide(r, 0.88f, 1.12f);
}
Pair sideBySideHigher(Rng& r) {
  return sideBySide(r, 1.7f, 3.0f);
}

/** Small tilt about a random horizontal axis through the centroid. */
Mesh tilted(const Mesh& m, float max_angle, Rng& r) {
  const float dir = r.angle();
  const V3 axis(std::cos(dir), std::sin(dir), 0);
  const V3 c = centroid(m);
  return transformed(m, Eigen::Translation3f(c) *
                            Eigen::AngleAxisf(r.uni(-max_angle, max_angle), axis) *
                            Eigen::Translation3f(-c));
}

Pair looselyAbove(Rng& r) {
  const std::vector<Family> above = {Family::Box,   Family::Cylinder, Family::Sphere,
                                     Family::Torus, Family::Tube,     Family::Cup,
                                     Family::Table, Family::BoxShell, Family::Cage};
  Mesh b = restAt(randomObject(r, kAnyFamily, r.scale()), 0);
  Mesh a = randomObject(r, above, r.scale());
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

/** A support with a flat top: mesh (base at 0, axis-aligned) and its top rectangle. */
struct Support {
  Mesh mesh;
  float top = 0;
  V3 half; // half extents of the flat top that can carry something
};

Support randomSupport(Rng& r, float s) {
  Support sp;
  switch (r.pick(5)) {
  case 0: { // box
    sp.mesh = makeFamily(r, Family::Box, s);
    break;
  }
  case 1: { // wide cylinder (a round table or stool)
    const float rad = 0.25f * s * r.uni(0.6f, 1.4f);
    sp.mesh = cylinder(rad, 0.4f * s * r.uni(0.3f, 1.3f));
    const float h = inradius(rad) / std::sqrt(2.0f);
    sp.top = bounds(sp.mesh).max().z();
    sp.half = V3(h, h, 0);
    return sp;
  }
  case 2: {
    const Table t = table(r, s);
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

Pair onTopOf(Rng& r) {
  const std::vector<Family> load = {Family::Box,      Family::Cylinder, Family::Sphere,
                                    Family::Torus,    Family::Tube,     Family::Cup,
                                    Family::BoxShell, Family::Cage,     Family::Chair};
  const Support sp = randomSupport(r, r.scale());
  Mesh a = randomObject(r, load, r.scale());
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
  const Table t = table(r, r.scale());
  const std::vector<Family> under = {Family::Box,    Family::Chair,   Family::Cylinder,
                                     Family::Sphere, Family::Table,   Family::Cup,
                                     Family::Tube,   Family::BoxShell};
  Mesh a = randomObject(r, under, r.scale());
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
  Mesh a;
  float head = 0;
  switch (r.pick(4)) {
  case 0: // round stick
    a = cylinder(rho, length);
    break;
  case 1: { // square stick, turned
    const float h = rho / std::sqrt(2.0f);
    a = yawedAbout(boxCentred(2 * h, 2 * h, length), V3::Zero(), r.angle());
    break;
  }
  case 2: { // flowers: a stick with a head well above the rim
    head = ri * r.uni(0.5f, 1.5f);
    const float stem = depth + head + depth * r.uni(0.3f, 1.0f);
    a = merged({cylinder(rho, stem), translated(sphere(head), V3(0, 0, stem - head))});
    break;
  }
  default: { // a tall box standing in it
    const float h = ri * r.uni(0.4f, 0.65f);
    a = yawedAbout(boxCentred(h * r.uni(0.8f, 1.2f), h, length), V3::Zero(), r.angle());
    break;
  }
  }
  // The part inside the container is a prism about the z axis with circumradius <= rho_in.
  float rho_in = 0; // circumradius of the part that goes inside
  for (const auto& p : a.v)
    if (p.z() <= depth + 1e-6f)
      rho_in = std::max(rho_in, p.head<2>().norm());
  const float slack = ri - rho_in;
  require(slack > 0, "partially_inside: stick wider than the opening");
  // Lean: tilt about a horizontal axis through the stick's foot, keeping the inside part clear.
  float lean = 0;
  const float max_lean = std::atan(0.4f * slack / depth);
  if (head == 0 && r.coin(0.5f))
    lean = r.uni(0, max_lean);
  const float dir = r.angle();
  const V3 axis(-std::sin(dir), std::cos(dir), 0);
  a = transformed(a, Eigen::Affine3f(Eigen::AngleAxisf(lean, axis)));
  // A point (rho_in, z <= depth) of the inside part moves out to rho_in cos + z sin.
  const float reach = rho_in + depth * std::tan(lean);
  const float room = std::max(0.0f, ri - reach) * 0.8f;
  const float off = r.uni(-room, room) * 0.5f;
  a = restAt(a, c.floor_z + gap);
  a = translated(a, V3(off * std::cos(dir), off * std::sin(dir), 0));
  // Check: every vertex of a below the rim stays within the opening.
  for (const auto& p : a.v)
    if (p.z() <= c.rim_z)
      require(p.head<2>().norm() < ri, "partially_inside: stick touches the wall");
  require(bounds(a).max().z() > c.rim_z, "partially_inside: stick does not stick out");
  if (head > 0)
    require(bounds(a).max().z() - 2 * head > c.rim_z, "partially_inside: flower head too low");
  return {a, c.mesh};
}

/** A closed container with a cavity ball (centre, radius) that anything of smaller circumradius
 * placed inside cannot touch. */
struct Enclosure {
  Mesh mesh;
  V3 centre;
  float radius = 0;
  bool cage = false; // built by the caller, whose clearance fixes the bar gaps
  V3 ext = V3::Zero();
};

Enclosure randomEnclosure(Rng& r, float s) {
  Enclosure e;
  const V3 ext(0.5f * s * r.uni(0.7f, 1.4f), 0.5f * s * r.uni(0.7f, 1.4f),
               0.5f * s * r.uni(0.7f, 1.4f));
  switch (r.pick(4)) {
  case 0: { // closed box shell
    const float wall = ext.minCoeff() * r.uni(0.04f, 0.1f);
    e.mesh = fromPcl(prim::makeBoxShell(V3(-ext.x() / 2, -ext.y() / 2, 0),
                                        V3(ext.x() / 2, ext.y() / 2, ext.z()), wall));
    e.centre = V3(0, 0, ext.z() / 2);
    e.radius = ext.minCoeff() / 2 - wall;
    break;
  }
  case 1: { // hollow ball
    const float R = ext.x() / 2, Ri = R * r.uni(0.85f, 0.93f);
    e.mesh = merged({sphere(R), reversed(fromPcl(prim::makeSphere(V3(0, 0, R), Ri, 3)))});
    e.centre = V3(0, 0, R);
    e.radius = 0.97f * Ri; // flat faces of the subdivided inner sphere lie inside Ri
    break;
  }
  case 2: { // closed can
    const float R = ext.x() / 2, H = ext.z(), w = R * r.uni(0.06f, 0.12f);
    e.mesh = merged({cylinder(R, H), reversed(cylinder(R - w, H - 2 * w, w))});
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

/** Random rotation: yaw, then a tilt of up to max_tilt about a random horizontal axis. */
Eigen::Matrix3f randomRotation(Rng& r, float max_tilt) {
  const float dir = r.angle();
  const V3 axis(std::cos(dir), std::sin(dir), 0);
  return (Eigen::AngleAxisf(r.uni(-max_tilt, max_tilt), axis) *
          Eigen::AngleAxisf(r.angle(), V3::UnitZ()))
      .toRotationMatrix();
}

Pair enclosedBy(Rng& r) {
  const float s = r.scale();
  Enclosure e = randomEnclosure(r, s);
  const std::vector<Family> inner = {Family::Box, Family::Sphere, Family::Cylinder, Family::Torus,
                                     Family::Cup, Family::Table,  Family::Chair,    Family::Tube};
  Mesh a = makeFamily(r, pickFamily(r, inner), r.scale());
  const V3 ca = bounds(a).center();
  a = translated(a, -ca);
  a = transformed(a, Eigen::Affine3f(randomRotation(r, kPi)));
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
  for (const auto& p : a.v)
    require((p - e.centre).norm() < e.radius - 0.99f * clearance_min + 1e-5f,
            "enclosed_by: object outside the cavity ball");
  return {a, e.mesh};
}

Pair encircledBy(Rng& r) {
  const float s = r.scale();
  // The ring b around the z axis, centred at height 0; hole = free radius.
  Mesh b;
  float hole = 0, ring_h = 0;
  switch (r.pick(3)) {
  case 0: {
    const float R = 0.3f * s * r.uni(0.7f, 1.3f), minor = R * r.uni(0.1f, 0.35f);
    b = translated(torusFlat(R, minor), V3(0, 0, -minor));
    hole = (R - minor) * std::cos(kPi / 40) * 0.99f;
    ring_h = 2 * minor;
    break;
  }
  case 1: {
    const float ri = 0.25f * s * r.uni(0.7f, 1.3f), ro = ri * r.uni(1.1f, 1.5f);
    ring_h = ri * r.uni(0.2f, 1.0f);
    b = tube(ri, ro, ring_h, -ring_h / 2);
    hole = inradius(ri);
    break;
  }
  default: { // square frame / fence of four bars
    const float h = 0.25f * s * r.uni(0.7f, 1.3f), t = h * r.uni(0.1f, 0.25f);
    ring_h = h * r.uni(0.2f, 1.2f);
    const float o = h + t, z0 = -ring_h / 2, z1 = ring_h / 2;
    b = merged({box(V3(-o, -o, z0), V3(o, -h, z1)), box(V3(-o, h, z0), V3(o, o, z1)),
                box(V3(-o, -h, z0), V3(-h, h, z1)), box(V3(h, -h, z0), V3(o, h, z1))});
    b = yawedAbout(b, V3::Zero(), r.angle());
    hole = h;
    break;
  }
  }
  // The pole a: vertical, circumradius rho about its axis.
  const float rho = hole * r.uni(0.3f, 0.75f);
  const float length = ring_h * r.uni(2.5f, 6.0f) + 2 * rho;
  Mesh a;
  switch (r.pick(3)) {
  case 0:
    a = cylinder(rho, length);
    break;
  case 1: {
    const float h = rho / std::sqrt(2.0f);
    a = yawedAbout(boxCentred(2 * h * r.uni(0.6f, 1.0f), 2 * h, length), V3::Zero(), r.angle());
    break;
  }
  default:
    a = tube(rho * r.uni(0.5f, 0.85f), rho, length);
    break;
  }
  const float below = (length - ring_h) * r.uni(0.25f, 0.75f);
  const float off = 0.5f * (hole - rho) * r.uni(0, 1), dir = r.angle();
  a = translated(a, V3(off * std::cos(dir), off * std::sin(dir), -ring_h / 2 - below));
  for (const auto& p : a.v)
    require(p.head<2>().norm() < hole, "encircled_by: pole touches the ring");
  // Lift the pair so the pole stands on the floor.
  const float lift = -bounds(a).min().z();
  return {translated(a, V3(0, 0, lift)), translated(b, V3(0, 0, lift))};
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

Pair interlocked(Rng& r) {
  const float s = r.scale();
  const float R1 = 0.25f * s * r.uni(0.8f, 1.2f), R2 = R1 * r.uni(0.6f, 1.3f);
  const float c = R1 + r.uni(-0.25f, 0.25f) * R2;
  const float tilt = r.uni(-0.35f, 0.35f);
  const V3 n2 = Eigen::AngleAxisf(tilt, V3::UnitX()) * V3::UnitY();
  const V3 c2(c, 0, 0);
  const float d = circleDistance(V3::Zero(), V3::UnitZ(), R1, c2, n2, R2);
  require(d > 0, "interlocked: core circles touch");
  const float u1 = r.uni(0.15f, 0.4f), u2 = r.uni(0.15f, 0.4f);
  const float m1 = std::min(d * u1, 0.45f * R1), m2 = std::min(d * u2, 0.45f * R2);
  Mesh a = fromPcl(prim::makeTorus(V3::Zero(), V3::UnitZ(), R1, m1, 40, 16));
  Mesh b = fromPcl(prim::makeTorus(c2, n2, R2, m2, 40, 16));
  const Eigen::Affine3f t(randomRotation(r, 0.5f));
  a = transformed(a, t);
  b = transformed(b, t);
  const float lift = -std::min(bounds(a).min().z(), bounds(b).min().z());
  a = translated(a, V3(0, 0, lift));
  b = translated(b, V3(0, 0, lift));
  if (r.coin())
    std::swap(a, b);
  return {a, b};
}

// ---------------------------------------------------------------------------------------------

Scene makeScene(const Mesh& a, const Mesh& b) {
  Scene s;
  s.objects.resize(2);
  s.objects[0].name = "a";
  s.objects[0].label = 1;
  s.objects[0].mesh.reset(new pcl::PolygonMesh(toPcl(a)));
  s.objects[1].name = "b";
  s.objects[1].label = 2;
  s.objects[1].mesh.reset(new pcl::PolygonMesh(toPcl(b)));
  return s;
}

Scene swapped(const Scene& in) {
  Scene s = in;
  std::swap(s.objects[0].mesh, s.objects[1].mesh);
  return s;
}

void writeObj(const pcl::PolygonMesh& mesh, const fs::path& path) {
  pcl::PointCloud<pcl::PointXYZ> cloud;
  pcl::fromPCLPointCloud2(mesh.cloud, cloud);
  std::FILE* f = std::fopen(path.string().c_str(), "w");
  if (!f)
    throw std::runtime_error("[pcl::ibs::writePairDataset] cannot write '" + path.string() + "'");
  std::fprintf(f, "# pcl_ibs pair dataset mesh\n");
  for (const auto& p : cloud)
    std::fprintf(f, "v %.9g %.9g %.9g\n", p.x, p.y, p.z);
  for (const auto& poly : mesh.polygons) {
    std::fputc('f', f);
    for (auto i : poly.vertices)
      std::fprintf(f, " %lld", static_cast<long long>(i) + 1);
    std::fputc('\n', f);
  }
  const bool ok = std::ferror(f) == 0;
  if (std::fclose(f) != 0 || !ok)
    throw std::runtime_error("[pcl::ibs::writePairDataset] cannot write '" + path.string() + "'");
}

bool isPreviousDataset(const fs::path& dir) {
  const fs::path index = dir / "index.json";
  if (!fs::is_regular_file(index))
    return false;
  std::ifstream in(index);
  const nlohmann::json j = nlohmann::json::parse(in, nullptr, false);
  return j.is_object() && j.contains("generator") && j["generator"] == kGeneratorTag;
}

bool isPairFile(const fs::path& p) {
  const std::string name = p.filename().string();
  const std::string ext = p.extension().string();
  return name.rfind("pair_", 0) == 0 && (ext == ".json" || ext == ".obj");
}

} // namespace

const std::vector<std::string>& relationClassNames() {
  static const std::vector<std::string> names = {
      "enclosed_by",        "encloses",         "encircled_by",
      "encircles",          "interlocked",      "side_by_side_similar",
      "tucked_under",       "has_tucked_under", "side_by_side_higher",
      "side_by_side_lower", "loosely_above",    "loosely_below",
      "on_top_of",          "supports",         "partially_inside",
      "partially_contains"};
  return names;
}

std::vector<PairSample> generatePairDataset(std::size_t count, unsigned seed,
                                            std::size_t min_complex) {
  // Pairs per class: the complex classes share min_complex, the simple ones the rest.
  const std::size_t per_complex = std::max<std::size_t>(1, (min_complex + 4) / 5);
  const std::size_t rest = count > 5 * per_complex ? count - 5 * per_complex : 0;
  const std::size_t per_simple = std::max<std::size_t>(1, (rest + 10) / 11);

  using Builder = std::function<Pair(Rng&)>;
  struct Relation {
    int class_id; // the odd (or symmetric) class
    bool mirrored;
    Builder build;
  };
  const std::vector<Relation> relations = {
      {1, true, enclosedBy},         {3, true, encircledBy}, {5, false, interlocked},
      {6, false, sideBySideSimilar}, {7, true, tuckedUnder}, {9, true, sideBySideHigher},
      {11, true, looselyAbove},      {13, true, onTopOf},    {15, true, partiallyInside}};

  Rng rng(seed);
  const auto& names = relationClassNames();
  std::vector<PairSample> out;
  auto push = [&](int class_id, Scene scene) {
    PairSample s;
    char id[32];
    std::snprintf(id, sizeof id, "pair_%05zu", out.size());
    s.id = id;
    s.class_id = class_id;
    s.class_name = names[class_id - 1];
    s.scene = std::move(scene);
    s.complex = class_id <= 5;
    s.seed = seed;
    out.push_back(std::move(s));
  };
  for (const auto& rel : relations) {
    const bool complex = rel.class_id <= 5;
    // Symmetric classes get their own quota; a mirrored pair of classes gets one each.
    const std::size_t n = complex ? per_complex : per_simple;
    for (std::size_t i = 0; i < n; ++i) {
      const Pair p = rel.build(rng);
      // The whole pair turned about the vertical axis: no relation depends on the heading.
      const Eigen::Affine3f heading = yaw(rng.angle());
      Scene scene = makeScene(transformed(p.a, heading), transformed(p.b, heading));
      if (rel.mirrored) {
        Scene mirror = swapped(scene);
        push(rel.class_id, std::move(scene));
        push(rel.class_id + 1, std::move(mirror));
      } else {
        push(rel.class_id, std::move(scene));
      }
    }
  }
  return out;
}

void writePairDataset(const std::vector<PairSample>& samples, const std::string& dir,
                      const ProgressCallback& progress) {
  const fs::path root(dir);
  std::error_code ec;
  if (fs::exists(root, ec)) {
    if (!fs::is_directory(root))
      throw std::runtime_error("[pcl::ibs::writePairDataset] '" + dir + "' is not a folder");
    if (!fs::is_empty(root)) {
      if (!isPreviousDataset(root))
        throw std::runtime_error("[pcl::ibs::writePairDataset] refusing to write into non-empty "
                                 "folder '" +
                                 dir + "': it is not a pair dataset (no index.json of ours)");
      for (const auto& entry : fs::directory_iterator(root))
        if (entry.is_regular_file() &&
            (isPairFile(entry.path()) || entry.path().filename() == kFeatureCacheFile))
          fs::remove(entry.path());
    }
  } else if (!fs::create_directories(root, ec)) {
    throw std::runtime_error("[pcl::ibs::writePairDataset] cannot create folder '" + dir +
                             "': " + ec.message());
  }

  nlohmann::json index;
  index["generator"] = kGeneratorTag;
  index["classes"] = relationClassNames();
  if (!samples.empty())
    index["seed"] = samples.front().seed;
  index["pairs"] = nlohmann::json::object();
  const std::vector<double> identity = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
  for (const auto& s : samples) {
    nlohmann::json scene;
    scene["up"] = {0, 0, 1};
    scene["unit"] = 1.0;
    scene["objects"] = nlohmann::json::array();
    for (const auto& o : s.scene.objects) {
      if (!o.mesh)
        throw std::runtime_error("[pcl::ibs::writePairDataset] sample '" + s.id + "' object '" +
                                 o.name + "' has no mesh");
      const std::string mesh_file = s.id + "_" + o.name + ".obj";
      writeObj(*o.mesh, root / mesh_file);
      scene["objects"].push_back({{"name", o.name}, {"mesh", mesh_file}, {"transform", identity}});
    }
    const std::string scene_file = s.id + ".json";
    std::ofstream f(root / scene_file);
    f << scene.dump(2) << "\n";
    if (!f)
      throw std::runtime_error("[pcl::ibs::writePairDataset] cannot write '" +
                               (root / scene_file).string() + "'");
    index["pairs"][scene_file] = {{"id", s.id},
                                  {"class_id", s.class_id},
                                  {"class_name", s.class_name},
                                  {"complex", s.complex}};
    if (progress)
      progress(index["pairs"].size(), samples.size());
  }
  std::ofstream f(root / "index.json");
  f << index.dump(2) << "\n";
  if (!f)
    throw std::runtime_error("[pcl::ibs::writePairDataset] cannot write '" +
                             (root / "index.json").string() + "'");
}

} // namespace ibs
} // namespace pcl
