#include "mesh_triangles.h"

#include <pcl/conversions.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <algorithm>
#include <limits>

namespace pcl_ibs_test {

Triangles::Triangles(const pcl::PolygonMesh& mesh, const Eigen::Isometry3f& pose) {
  pcl::PointCloud<pcl::PointXYZ> v;
  pcl::fromPCLPointCloud2(mesh.cloud, v);
  for (const auto& poly : mesh.polygons)
    for (std::size_t k = 1; k + 1 < poly.vertices.size(); ++k)
      t.push_back({pose * v[poly.vertices[0]].getVector3fMap(),
                   pose * v[poly.vertices[k]].getVector3fMap(),
                   pose * v[poly.vertices[k + 1]].getVector3fMap()});
}

std::vector<float> Triangles::hits(const Eigen::Vector3f& from, const Eigen::Vector3f& dir) const {
  std::vector<float> out;
  for (const auto& [a, b, c] : t) {
    const Eigen::Vector3f e1 = b - a, e2 = c - a, p = dir.cross(e2);
    const float det = e1.dot(p);
    if (std::abs(det) < 1e-12f)
      continue;
    const Eigen::Vector3f s = from - a;
    const float u = s.dot(p) / det;
    const Eigen::Vector3f q = s.cross(e1);
    const float v = dir.dot(q) / det, h = e2.dot(q) / det;
    if (u >= 0.f && v >= 0.f && u + v <= 1.f && h > 0.f)
      out.push_back(h);
  }
  return out;
}

bool Triangles::inside(const Eigen::Vector3f& p) const {
  return hits(p, Eigen::Vector3f(0.123f, 0.377f, 1.f).normalized()).size() % 2 == 1;
}

float Triangles::below(const Eigen::Vector3f& p) const {
  const auto h = hits(p, -Eigen::Vector3f::UnitZ());
  return h.empty() ? std::numeric_limits<float>::infinity() : *std::min_element(h.begin(), h.end());
}

namespace {

// Closest point of a triangle to p (Ericson, Real-Time Collision Detection, 5.1.5).
Eigen::Vector3f closest(const Eigen::Vector3f& p, const Eigen::Vector3f& a,
                        const Eigen::Vector3f& b, const Eigen::Vector3f& c) {
  const Eigen::Vector3f ab = b - a, ac = c - a, ap = p - a;
  const float d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0.f && d2 <= 0.f)
    return a;
  const Eigen::Vector3f bp = p - b;
  const float d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0.f && d4 <= d3)
    return b;
  const float vc = d1 * d4 - d3 * d2;
  if (vc <= 0.f && d1 >= 0.f && d3 <= 0.f)
    return a + ab * (d1 / (d1 - d3));
  const Eigen::Vector3f cp = p - c;
  const float d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0.f && d5 <= d6)
    return c;
  const float vb = d5 * d2 - d1 * d6;
  if (vb <= 0.f && d2 >= 0.f && d6 <= 0.f)
    return a + ac * (d2 / (d2 - d6));
  const float va = d3 * d6 - d5 * d4;
  if (va <= 0.f && (d4 - d3) >= 0.f && (d5 - d6) >= 0.f)
    return b + (c - b) * ((d4 - d3) / ((d4 - d3) + (d5 - d6)));
  const float denom = 1.f / (va + vb + vc);
  return a + ab * (vb * denom) + ac * (vc * denom);
}

} // namespace

float Triangles::distance(const Eigen::Vector3f& p) const {
  float best = std::numeric_limits<float>::infinity();
  for (const auto& [a, b, c] : t)
    best = std::min(best, (closest(p, a, b, c) - p).norm());
  return best;
}

Eigen::AlignedBox3f Triangles::bounds() const {
  Eigen::AlignedBox3f box;
  for (const auto& tri : t)
    for (const Eigen::Vector3f& v : tri)
      box.extend(v);
  return box;
}

} // namespace pcl_ibs_test
