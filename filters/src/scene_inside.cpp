#include <pcl/ibs/filters/mesh_inside_test.h>
#include <pcl/ibs/filters/scene_inside.h>
#include <pcl/ibs/parallel_for.h>

namespace pcl {
namespace ibs {

std::vector<std::uint8_t> insideClosedMeshes(
    const Scene& scene,
    const std::vector<Eigen::Vector3f, Eigen::aligned_allocator<Eigen::Vector3f>>& points) {
  std::vector<std::uint8_t> inside(points.size(), 0);
  for (const auto& o : scene.objects) {
    MeshInsideTest test;
    if (!o.mesh || !test.setMesh(*o.mesh) || !test.isClosed())
      continue;
    parallelFor(points.size(), 0, [&](std::size_t i) {
      if (test.isInside(points[i]))
        inside[i] = 1;
    });
  }
  return inside;
}

} // namespace ibs
} // namespace pcl
