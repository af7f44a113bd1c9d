#include <pcl/common/io.h>
#include <pcl/conversions.h>
#include <pcl/ibs/primitives.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <unordered_map>

namespace pcl {
namespace ibs {
namespace primitives {
namespace {

constexpr double kPi = 3.14159265358979323846;

/** Shared-vertex triangle list; turned into a PolygonMesh at the end. */
struct MeshBuilder {
  std::vector<Eigen::Vector3f> vertices;
  std::vector<std::array<std::uint32_t, 3>> triangles;

  std::uint32_t vertex(const Eigen::Vector3f& p) {
    vertices.push_back(p);
    return static_cast<std::uint32_t>(vertices.size() - 1);
  }
  void triangle(std::uint32_t a, std::uint32_t b, std::uint32_t c) {
    triangles.push_back({a, b, c});
  }
  /** Quad a-b-c-d wound counter-clockwise as seen from the side its normal points to. */
  void quad(std::uint32_t a, std::uint32_t b, std::uint32_t c, std::uint32_t d) {
    triangle(a, b, c);
    triangle(a, c, d);
  }

  pcl::PolygonMesh toMesh() const {
    pcl::PointCloud<pcl::PointXYZ> cloud;
    cloud.reserve(vertices.size());
    for (const auto& p : vertices)
      cloud.push_back(pcl::PointXYZ(p.x(), p.y(), p.z()));
    pcl::PolygonMesh mesh;
    pcl::toPCLPointCloud2(cloud, mesh.cloud);
    mesh.polygons.reserve(triangles.size());
    for (const auto& t : triangles) {
      pcl::Vertices v;
      v.vertices = {static_cast<pcl::index_t>(t[0]), static_cast<pcl::index_t>(t[1]),
                    static_cast<pcl::index_t>(t[2])};
      mesh.polygons.push_back(std::move(v));
    }
    return mesh;
  }
};

bool finite(const Eigen::Vector3f& v) {
  return v.allFinite();
}
bool positive(float x) {
  return std::isfinite(x) && x > 0.f;
}

/** Right-handed orthonormal frame (u, v, axis): u x v = axis, so angles grow counter-clockwise
 * seen from the tip of the axis. */
bool frame(const Eigen::Vector3f& axis, Eigen::Vector3f& u, Eigen::Vector3f& v,
           Eigen::Vector3f& a) {
  if (!finite(axis) || axis.norm() < 1e-12f)
    return false;
  a = axis.normalized();
  u = a.unitOrthogonal();
  v = a.cross(u);
  return true;
}

/** The 8 corners and 12 outward triangles of [lo, hi]; inward (reversed) for a cavity wall. */
void addBox(MeshBuilder& b, const Eigen::Vector3f& lo, const Eigen::Vector3f& hi, bool inward) {
  std::uint32_t c[8];
  // Corner i has bit 0 set for max x, bit 1 for max y, bit 2 for max z.
  for (int i = 0; i < 8; ++i)
    c[i] = b.vertex(Eigen::Vector3f((i & 1) ? hi.x() : lo.x(), (i & 2) ? hi.y() : lo.y(),
                                    (i & 4) ? hi.z() : lo.z()));
  // Each face counter-clockwise seen from outside the box.
  static const int faces[6][4] = {{0, 4, 6, 2}, {1, 3, 7, 5}, {0, 1, 5, 4},
                                  {2, 6, 7, 3}, {0, 2, 3, 1}, {4, 5, 7, 6}};
  for (const auto& f : faces) {
    if (inward)
      b.quad(c[f[3]], c[f[2]], c[f[1]], c[f[0]]);
    else
      b.quad(c[f[0]], c[f[1]], c[f[2]], c[f[3]]);
  }
}

/** Ring of n points around centre in the (u, v) plane. */
std::vector<std::uint32_t> addRing(MeshBuilder& b, const Eigen::Vector3f& centre,
                                   const Eigen::Vector3f& u, const Eigen::Vector3f& v, float radius,
                                   int n) {
  std::vector<std::uint32_t> ring(n);
  for (int i = 0; i < n; ++i) {
    const double phi = 2.0 * kPi * i / n;
    ring[i] = b.vertex(centre + radius * (static_cast<float>(std::cos(phi)) * u +
                                          static_cast<float>(std::sin(phi)) * v));
  }
  return ring;
}

/** Side wall between two rings; normals point away from the axis unless inward. */
void addWall(MeshBuilder& b, const std::vector<std::uint32_t>& bottom,
             const std::vector<std::uint32_t>& top, bool inward) {
  const std::size_t n = bottom.size();
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t j = (i + 1) % n;
    if (inward)
      b.quad(bottom[i], top[i], top[j], bottom[j]);
    else
      b.quad(bottom[i], bottom[j], top[j], top[i]);
  }
}

/** Annulus between an outer and an inner ring; normal along +axis if up, else -axis. */
void addAnnulus(MeshBuilder& b, const std::vector<std::uint32_t>& outer,
                const std::vector<std::uint32_t>& inner, bool up) {
  const std::size_t n = outer.size();
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t j = (i + 1) % n;
    if (up)
      b.quad(outer[i], outer[j], inner[j], inner[i]);
    else
      b.quad(outer[i], inner[i], inner[j], outer[j]);
  }
}

/** Fan from a centre vertex to a ring; normal along +axis if up, else -axis. */
void addCap(MeshBuilder& b, std::uint32_t centre, const std::vector<std::uint32_t>& ring, bool up) {
  const std::size_t n = ring.size();
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t j = (i + 1) % n;
    if (up)
      b.triangle(centre, ring[i], ring[j]);
    else
      b.triangle(centre, ring[j], ring[i]);
  }
}

pcl::PointCloud<pcl::PointXYZ> xyzOf(const pcl::PolygonMesh& mesh) {
  pcl::PointCloud<pcl::PointXYZ> cloud;
  if (mesh.cloud.width * mesh.cloud.height > 0)
    pcl::fromPCLPointCloud2(mesh.cloud, cloud);
  return cloud;
}

} // namespace

pcl::PolygonMesh makeBox(const Eigen::Vector3f& min, const Eigen::Vector3f& max) {
  if (!finite(min) || !finite(max) || !(max.array() > min.array()).all()) {
    PCL_ERROR("[pcl::ibs::primitives::makeBox] max must exceed min on every axis.\n");
    return {};
  }
  MeshBuilder b;
  addBox(b, min, max, false);
  return b.toMesh();
}

pcl::PolygonMesh makeBoxShell(const Eigen::Vector3f& min, const Eigen::Vector3f& max, float wall) {
  if (!finite(min) || !finite(max) || !positive(wall) ||
      !((max - min).array() > 2.f * wall).all()) {
    PCL_ERROR("[pcl::ibs::primitives::makeBoxShell] need wall > 0 and max - min > 2 * wall on "
              "every axis.\n");
    return {};
  }
  MeshBuilder b;
  addBox(b, min, max, false);
  const Eigen::Vector3f w = Eigen::Vector3f::Constant(wall);
  addBox(b, min + w, max - w, true);
  return b.toMesh();
}

pcl::PolygonMesh makeSphere(const Eigen::Vector3f& centre, float radius, int subdivisions) {
  // 8 levels is 1.3 M triangles; more is a typo, not a request.
  if (!finite(centre) || !positive(radius) || subdivisions < 0 || subdivisions > 8) {
    PCL_ERROR("[pcl::ibs::primitives::makeSphere] need radius > 0 and 0 <= subdivisions <= 8.\n");
    return {};
  }
  const float t = static_cast<float>((1.0 + std::sqrt(5.0)) / 2.0);
  std::vector<Eigen::Vector3f> unit = {{-1, t, 0}, {1, t, 0}, {-1, -t, 0}, {1, -t, 0},
                                       {0, -1, t}, {0, 1, t}, {0, -1, -t}, {0, 1, -t},
                                       {t, 0, -1}, {t, 0, 1}, {-t, 0, -1}, {-t, 0, 1}};
  for (auto& p : unit)
    p.normalize();
  // The classic icosahedron face list, counter-clockwise seen from outside.
  std::vector<std::array<std::uint32_t, 3>> faces = {
      {0, 11, 5},  {0, 5, 1},  {0, 1, 7},  {0, 7, 10}, {0, 10, 11}, {1, 5, 9}, {5, 11, 4},
      {11, 10, 2}, {10, 7, 6}, {7, 1, 8},  {3, 9, 4},  {3, 4, 2},   {3, 2, 6}, {3, 6, 8},
      {3, 8, 9},   {4, 9, 5},  {2, 4, 11}, {6, 2, 10}, {8, 6, 7},   {9, 8, 1}};

  for (int level = 0; level < subdivisions; ++level) {
    // One midpoint per undirected edge, so neighbouring faces share it (no cracks, no soup).
    std::unordered_map<std::uint64_t, std::uint32_t> midpoint;
    auto mid = [&](std::uint32_t a, std::uint32_t b) {
      const std::uint64_t key = (static_cast<std::uint64_t>(std::min(a, b)) << 32) | std::max(a, b);
      const auto it = midpoint.find(key);
      if (it != midpoint.end())
        return it->second;
      unit.push_back((unit[a] + unit[b]).normalized());
      const auto idx = static_cast<std::uint32_t>(unit.size() - 1);
      midpoint.emplace(key, idx);
      return idx;
    };
    std::vector<std::array<std::uint32_t, 3>> next;
    next.reserve(faces.size() * 4);
    for (const auto& f : faces) {
      const auto ab = mid(f[0], f[1]), bc = mid(f[1], f[2]), ca = mid(f[2], f[0]);
      next.push_back({f[0], ab, ca});
      next.push_back({f[1], bc, ab});
      next.push_back({f[2], ca, bc});
      next.push_back({ab, bc, ca});
    }
    faces.swap(next);
  }

  MeshBuilder b;
  b.vertices.reserve(unit.size());
  for (const auto& p : unit)
    b.vertex(centre + radius * p);
  b.triangles = std::move(faces);
  return b.toMesh();
}

pcl::PolygonMesh makeCylinder(const Eigen::Vector3f& base_centre, const Eigen::Vector3f& axis,
                              float radius, float height, int segments, bool capped) {
  Eigen::Vector3f u, v, a;
  if (!finite(base_centre) || !frame(axis, u, v, a) || !positive(radius) || !positive(height) ||
      segments < 3) {
    PCL_ERROR("[pcl::ibs::primitives::makeCylinder] need a non-zero axis, radius > 0, height > 0 "
              "and segments >= 3.\n");
    return {};
  }
  MeshBuilder b;
  const Eigen::Vector3f top_centre = base_centre + height * a;
  const auto bottom = addRing(b, base_centre, u, v, radius, segments);
  const auto top = addRing(b, top_centre, u, v, radius, segments);
  addWall(b, bottom, top, false);
  if (capped) {
    addCap(b, b.vertex(base_centre), bottom, false);
    addCap(b, b.vertex(top_centre), top, true);
  }
  return b.toMesh();
}

pcl::PolygonMesh makeTube(const Eigen::Vector3f& base_centre, const Eigen::Vector3f& axis,
                          float inner_radius, float outer_radius, float height, int segments) {
  Eigen::Vector3f u, v, a;
  if (!finite(base_centre) || !frame(axis, u, v, a) || !positive(inner_radius) ||
      !positive(outer_radius) || !(inner_radius < outer_radius) || !positive(height) ||
      segments < 3) {
    PCL_ERROR("[pcl::ibs::primitives::makeTube] need a non-zero axis, 0 < inner_radius < "
              "outer_radius, height > 0 and segments >= 3.\n");
    return {};
  }
  MeshBuilder b;
  const Eigen::Vector3f top_centre = base_centre + height * a;
  const auto outer_bottom = addRing(b, base_centre, u, v, outer_radius, segments);
  const auto outer_top = addRing(b, top_centre, u, v, outer_radius, segments);
  const auto inner_bottom = addRing(b, base_centre, u, v, inner_radius, segments);
  const auto inner_top = addRing(b, top_centre, u, v, inner_radius, segments);
  addWall(b, outer_bottom, outer_top, false);
  // The inner wall faces the hole: out of the solid is toward the axis.
  addWall(b, inner_bottom, inner_top, true);
  addAnnulus(b, outer_bottom, inner_bottom, false);
  addAnnulus(b, outer_top, inner_top, true);
  return b.toMesh();
}

pcl::PolygonMesh makeTorus(const Eigen::Vector3f& centre, const Eigen::Vector3f& axis,
                           float major_radius, float minor_radius, int major_segments,
                           int minor_segments) {
  Eigen::Vector3f u, v, a;
  // minor >= major would make the surface pass through itself at the axis.
  if (!finite(centre) || !frame(axis, u, v, a) || !positive(minor_radius) ||
      !positive(major_radius) || !(minor_radius < major_radius) || major_segments < 3 ||
      minor_segments < 3) {
    PCL_ERROR("[pcl::ibs::primitives::makeTorus] need a non-zero axis, 0 < minor_radius < "
              "major_radius and at least 3 segments each way.\n");
    return {};
  }
  MeshBuilder b;
  const int n = major_segments, m = minor_segments;
  for (int i = 0; i < n; ++i) {
    const double theta = 2.0 * kPi * i / n;
    const Eigen::Vector3f radial =
        static_cast<float>(std::cos(theta)) * u + static_cast<float>(std::sin(theta)) * v;
    for (int j = 0; j < m; ++j) {
      const double phi = 2.0 * kPi * j / m;
      b.vertex(centre + (major_radius + minor_radius * static_cast<float>(std::cos(phi))) * radial +
               minor_radius * static_cast<float>(std::sin(phi)) * a);
    }
  }
  auto id = [m, n](int i, int j) { return static_cast<std::uint32_t>((i % n) * m + (j % m)); };
  // d/dtheta x d/dphi points out of the tube, so (i, j) -> (i+1, j) -> (i+1, j+1) winds outward.
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < m; ++j)
      b.quad(id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j + 1));
  return b.toMesh();
}

pcl::PolygonMesh merge(const std::vector<pcl::PolygonMesh>& parts) {
  pcl::PointCloud<pcl::PointXYZ> all;
  pcl::PolygonMesh out;
  for (const auto& part : parts) {
    const auto offset = static_cast<std::uint32_t>(all.size());
    const auto cloud = xyzOf(part);
    all += cloud;
    for (const auto& poly : part.polygons) {
      pcl::Vertices shifted;
      shifted.vertices.reserve(poly.vertices.size());
      for (const auto idx : poly.vertices)
        shifted.vertices.push_back(idx + static_cast<pcl::index_t>(offset));
      out.polygons.push_back(std::move(shifted));
    }
  }
  pcl::toPCLPointCloud2(all, out.cloud);
  return out;
}

pcl::PolygonMesh flip(const pcl::PolygonMesh& mesh) {
  pcl::PolygonMesh out = mesh;
  for (auto& poly : out.polygons)
    if (poly.vertices.size() > 2)
      std::reverse(poly.vertices.begin() + 1, poly.vertices.end());
  return out;
}

pcl::PolygonMesh transform(const pcl::PolygonMesh& mesh, const Eigen::Affine3f& t) {
  // Eigen's product, not pcl::transformPointCloud: its SSE path sums the terms in another order,
  // and the pair data set (generators/), whose vertices the README's classifier figures rest on,
  // was generated with this one. The same transform must give the same bits.
  pcl::PointCloud<pcl::PointXYZ> moved = xyzOf(mesh);
  for (auto& p : moved) {
    const Eigen::Vector3f q = t * Eigen::Vector3f(p.getVector3fMap());
    p.getVector3fMap() = q;
  }
  pcl::PolygonMesh out;
  out.header = mesh.header;
  pcl::toPCLPointCloud2(moved, out.cloud);
  out.polygons = mesh.polygons;
  return t.linear().determinant() < 0.f ? flip(out) : out;
}

double surfaceArea(const pcl::PolygonMesh& mesh) {
  const auto cloud = xyzOf(mesh);
  double total = 0.0;
  for (const auto& poly : mesh.polygons) {
    const auto& idx = poly.vertices;
    if (idx.size() < 3 || std::any_of(idx.begin(), idx.end(), [&](pcl::index_t i) {
          return i < 0 || static_cast<std::size_t>(i) >= cloud.size();
        }))
      continue;
    const Eigen::Vector3d p0 = cloud[idx[0]].getVector3fMap().cast<double>();
    for (std::size_t k = 1; k + 1 < idx.size(); ++k) {
      const Eigen::Vector3d p1 = cloud[idx[k]].getVector3fMap().cast<double>();
      const Eigen::Vector3d p2 = cloud[idx[k + 1]].getVector3fMap().cast<double>();
      const double a = 0.5 * (p1 - p0).cross(p2 - p0).norm();
      if (std::isfinite(a))
        total += a;
    }
  }
  return total;
}

} // namespace primitives
} // namespace ibs
} // namespace pcl
