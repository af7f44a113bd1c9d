#include <pcl/conversions.h>
#include <pcl/ibs/ibs_mesh.h>

#include <algorithm>
#include <numeric>

namespace pcl {
namespace ibs {

std::vector<std::pair<std::uint32_t, std::uint32_t>> IBSMesh::pairs() const {
  std::set<std::pair<std::uint32_t, std::uint32_t>> found;
  for (const auto& p : info)
    found.emplace(p.label_a, p.label_b);
  return {found.begin(), found.end()};
}

std::vector<std::size_t> IBSMesh::polygonsOfPair(std::uint32_t i, std::uint32_t j) const {
  return polygonsBetween({i}, {j});
}

std::vector<std::size_t> IBSMesh::polygonsBetween(const std::set<std::uint32_t>& group_x,
                                                  const std::set<std::uint32_t>& group_y) const {
  std::vector<std::size_t> out;
  for (std::size_t k = 0; k < info.size(); ++k) {
    const auto a = info[k].label_a, b = info[k].label_b;
    if ((group_x.count(a) && group_y.count(b)) || (group_x.count(b) && group_y.count(a)))
      out.push_back(k);
  }
  return out;
}

double IBSMesh::area(const std::vector<std::size_t>& polygon_subset) const {
  double total = 0.0;
  for (const auto k : polygon_subset)
    total += info[k].area;
  return total;
}

std::vector<std::size_t> IBSMesh::allPolygons() const {
  std::vector<std::size_t> all(polygons.size());
  std::iota(all.begin(), all.end(), std::size_t{0});
  return all;
}

pcl::PolygonMesh IBSMesh::toPolygonMesh(const std::vector<std::size_t>& polygon_subset) const {
  std::vector<int> remap(vertices.size(), -1);
  pcl::PointCloud<pcl::PointXYZ> used;
  pcl::PolygonMesh mesh;
  mesh.polygons.reserve(polygon_subset.size());
  for (const auto k : polygon_subset) {
    pcl::Vertices poly;
    poly.vertices.reserve(polygons[k].vertices.size());
    for (const auto v : polygons[k].vertices) {
      if (remap[v] < 0) {
        remap[v] = static_cast<int>(used.size());
        used.push_back(vertices[v]);
      }
      poly.vertices.push_back(static_cast<std::uint32_t>(remap[v]));
    }
    mesh.polygons.push_back(std::move(poly));
  }
  pcl::toPCLPointCloud2(used, mesh.cloud);
  return mesh;
}

pcl::PolygonMesh IBSMesh::toPolygonMesh() const {
  // The vertices as they are numbered here (every one is used by some polygon), so the mesh is
  // the one reconstruct(points, polygons) gives, vertex for vertex.
  pcl::PolygonMesh mesh;
  pcl::toPCLPointCloud2(vertices, mesh.cloud);
  mesh.polygons = polygons;
  return mesh;
}

Eigen::Vector3f IBSMesh::normal(std::size_t polygon) const {
  const auto& idx = polygons[polygon].vertices;
  const Eigen::Vector3f c = centroid(polygon); // about the centroid: no cancellation far away
  Eigen::Vector3f n = Eigen::Vector3f::Zero();
  for (std::size_t i = 0; i < idx.size(); ++i) {
    const Eigen::Vector3f p = vertices[idx[i]].getVector3fMap() - c;
    const Eigen::Vector3f q = vertices[idx[(i + 1) % idx.size()]].getVector3fMap() - c;
    n += p.cross(q);
  }
  const float len = n.norm();
  return len > 0.f ? Eigen::Vector3f(n / len) : n;
}

Eigen::Vector3f IBSMesh::centroid(std::size_t polygon) const {
  Eigen::Vector3f c = Eigen::Vector3f::Zero();
  const auto& idx = polygons[polygon].vertices;
  for (const auto v : idx)
    c += vertices[v].getVector3fMap();
  return c / static_cast<float>(std::max<std::size_t>(1, idx.size()));
}

} // namespace ibs
} // namespace pcl
