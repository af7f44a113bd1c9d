#include <pcl/common/point_tests.h>
#include <pcl/conversions.h>
#include <pcl/ibs/filters/mesh_closure.h>
#include <pcl/ibs/filters/triangle_sampling.h>
#include <pcl/kdtree/kdtree_flann.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <cstdint>
#include <limits>
#include <memory>
#include <unordered_map>
#include <vector>

namespace pcl {
namespace ibs {
namespace {

/** For each vertex, the first vertex (in index order) within `radius` of it; non-finite ones
 * map to themselves. Not transitive: a chain of near vertices is not merged end to end. */
std::vector<std::uint32_t> weld(const pcl::PointCloud<pcl::PointXYZ>::ConstPtr& vertices,
                                float radius) {
  const std::uint32_t unset = std::numeric_limits<std::uint32_t>::max();
  std::vector<std::uint32_t> representative(vertices->size(), unset);
  pcl::KdTreeFLANN<pcl::PointXYZ> tree;
  tree.setInputCloud(vertices);
  pcl::Indices near;
  std::vector<float> d2;
  for (std::uint32_t i = 0; i < vertices->size(); ++i) {
    if (representative[i] != unset)
      continue;
    representative[i] = i;
    if (!pcl::isFinite((*vertices)[i]) || !(radius > 0.f))
      continue;
    tree.radiusSearch((*vertices)[i], radius, near, d2);
    for (const auto j : near)
      if (representative[j] == unset)
        representative[j] = i;
  }
  return representative;
}

/** Uses of one undirected edge: how many triangles, and the sum of their directions along it
 * (+1 from the lower to the higher vertex index, -1 back), 0 when wound consistently. */
struct EdgeUse {
  int count = 0;
  int direction = 0;
};

} // namespace

WeldedTriangles weldTriangles(const pcl::PolygonMesh& mesh, double weld_tolerance) {
  WeldedTriangles out;
  if (mesh.polygons.empty() || mesh.cloud.width * mesh.cloud.height == 0)
    return out;
  auto vertices = std::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
  pcl::fromPCLPointCloud2(mesh.cloud, *vertices);
  Eigen::AlignedBox3f bounds;
  for (const auto& p : *vertices)
    if (pcl::isFinite(p))
      bounds.extend(p.getVector3fMap());
  if (bounds.isEmpty())
    return out;
  const float radius = static_cast<float>(weld_tolerance * bounds.diagonal().norm());
  const std::vector<std::uint32_t> id = weld(vertices, radius);
  for (const auto& polygon : mesh.polygons) {
    if (!triangle_sampling::verticesInRange(polygon, vertices->size()))
      continue;
    const auto& v = polygon.vertices;
    bool finite = true;
    for (const auto i : v)
      finite = finite && pcl::isFinite((*vertices)[i]);
    if (!finite)
      continue;
    for (std::size_t k = 1; k + 1 < v.size(); ++k) {
      const std::array<std::uint32_t, 3> t = {id[v[0]], id[v[k]], id[v[k + 1]]};
      if (t[0] != t[1] && t[1] != t[2] && t[2] != t[0]) // else collapsed: it bounds nothing
        out.triangles.push_back(t);
    }
  }
  out.vertices = std::move(*vertices);
  return out;
}

MeshClosure analyseClosure(const pcl::PolygonMesh& mesh, double weld_tolerance) {
  MeshClosure closure;
  const WeldedTriangles welded = weldTriangles(mesh, weld_tolerance);
  std::unordered_map<std::uint64_t, EdgeUse> edges;
  std::vector<bool> used(welded.vertices.size(), false);
  for (const auto& t : welded.triangles) {
    ++closure.triangles;
    for (int e = 0; e < 3; ++e) {
      const std::uint32_t a = t[e], b = t[(e + 1) % 3];
      EdgeUse& use = edges[std::uint64_t(std::min(a, b)) << 32 | std::max(a, b)];
      ++use.count;
      use.direction += a < b ? 1 : -1;
      used[a] = true;
    }
  }
  for (const bool u : used)
    closure.vertices += u;
  for (const auto& [key, use] : edges) {
    closure.boundary_edges += use.count == 1;
    closure.nonmanifold_edges += use.count > 2;
    closure.misoriented_edges += use.count == 2 && use.direction != 0;
  }
  return closure;
}

} // namespace ibs
} // namespace pcl
