#include "bisector_assembly.h"

#include <algorithm>

namespace pcl {
namespace ibs {
namespace detail {

void appendRidgePolygon(std::size_t sa, std::size_t sb, std::uint32_t la, std::uint32_t lb,
                        const Eigen::Vector3d& site_a, const Eigen::Vector3d& site_b,
                        const std::vector<std::uint32_t>& corners, IBSMesh& out) {
  out.polygons.emplace_back();
  out.info.emplace_back();
  makeRidgePolygon(sa, sb, la, lb, site_a, site_b, corners, out.vertices, out.polygons.back(),
                   out.info.back());
}

void makeRidgePolygon(std::size_t sa, std::size_t sb, std::uint32_t la, std::uint32_t lb,
                      const Eigen::Vector3d& site_a, const Eigen::Vector3d& site_b,
                      const std::vector<std::uint32_t>& corners,
                      const pcl::PointCloud<pcl::PointXYZ>& vertices, pcl::Vertices& poly,
                      IBSPolygon& info) {
  Eigen::Vector3d from = site_a, to = site_b;
  if (la > lb) {
    std::swap(sa, sb);
    std::swap(la, lb);
    std::swap(from, to);
  }
  poly.vertices.assign(corners.begin(), corners.end());
  const std::size_t n = poly.vertices.size();
  auto at = [&](std::size_t i) -> Eigen::Vector3d {
    return vertices[poly.vertices[i]].getVector3fMap().cast<double>();
  };
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < n; ++i)
    centroid += at(i);
  centroid /= static_cast<double>(n);
  // Newell's method about the centroid (double precision): twice the vector area. The engines
  // give the corners in the order of the Delaunay cells around the edge, so neighbouring faces
  // agree on their shared edges; only the orientation is ours to choose: from a toward b.
  Eigen::Vector3d twice_area = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < n; ++i)
    twice_area += (at(i) - centroid).cross(at((i + 1) % n) - centroid);
  if (twice_area.dot(to - from) < 0.0)
    std::reverse(poly.vertices.begin(), poly.vertices.end());
  info.label_a = la;
  info.label_b = lb;
  info.sample_a = static_cast<std::uint32_t>(sa);
  info.sample_b = static_cast<std::uint32_t>(sb);
  info.distance = static_cast<float>((centroid - from).norm());
  info.area = static_cast<float>(0.5 * twice_area.norm());
}

void numberRegions(UnionFind& regions, std::uint32_t outside, const std::vector<char>& is_site,
                   std::size_t object_sites, IBSMesh& out) {
  std::vector<int> region_of_root(regions.size(), -1);
  int count = 0;
  auto regionOf = [&](std::uint32_t node) {
    int& r = region_of_root[regions.find(node)];
    if (r < 0)
      r = count++;
    return r;
  };
  regionOf(outside);
  out.sample_region.assign(is_site.size(), -1);
  for (std::size_t i = 0; i < is_site.size(); ++i)
    if (is_site[i])
      out.sample_region[i] = regionOf(static_cast<std::uint32_t>(i));
  out.sample_region.resize(object_sites); // regions of non-object sites are not needed later
  out.num_regions = count;
}

} // namespace detail
} // namespace ibs
} // namespace pcl
