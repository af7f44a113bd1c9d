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

} // namespace pcl_ibs_test
