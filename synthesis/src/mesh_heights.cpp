#include <pcl/conversions.h>
#include <pcl/ibs/synthesis/mesh_heights.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace pcl {
namespace ibs {

float lowestHeight(const pcl::PolygonMesh& mesh, const Eigen::Vector3f& up,
                   const Eigen::Matrix4f& placement) {
  float low = std::numeric_limits<float>::infinity();
  if (mesh.cloud.data.empty()) // PCL's converter takes &data[0]
    return low;
  pcl::PointCloud<pcl::PointXYZ> vertices;
  pcl::fromPCLPointCloud2(mesh.cloud, vertices);
  // up . (R p + t) = (R^T up) . p + up . t: one dot product a vertex.
  const Eigen::Vector3f along = placement.topLeftCorner<3, 3>().transpose() * up;
  const float offset = up.dot(placement.topRightCorner<3, 1>());
  for (const auto& p : vertices)
    if (p.getVector3fMap().allFinite())
      low = std::min(low, along.dot(p.getVector3fMap()) + offset);
  return low;
}

float heightAlong(const pcl::PolygonMesh& mesh, const Eigen::Vector3f& up) {
  const float low = lowestHeight(mesh, up), high = -lowestHeight(mesh, -up);
  return std::isfinite(low) && std::isfinite(high) ? high - low : 0.f;
}

} // namespace ibs
} // namespace pcl
