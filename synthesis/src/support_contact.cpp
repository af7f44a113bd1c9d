#include <pcl/ibs/synthesis/support_contact.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>
#include <utility>
#include <vector>

namespace pcl {
namespace ibs {

float supportHeightUnder(const pcl::PointCloud<pcl::PointXYZ>& object,
                         const Eigen::Matrix4f& object_placement,
                         const pcl::PointCloud<pcl::PointXYZ>& support,
                         const Eigen::Matrix4f& support_placement, const Eigen::Vector3f& up,
                         float cell) {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  if (object.empty() || support.empty() || !(cell > 0.f))
    return nan;
  const Eigen::Vector3f e1 = up.unitOrthogonal(), e2 = up.cross(e1);
  auto cellOf = [&](const Eigen::Vector3f& p) {
    return std::make_pair(static_cast<long>(std::floor(e1.dot(p) / cell)),
                          static_cast<long>(std::floor(e2.dot(p) / cell)));
  };
  std::set<std::pair<long, long>> footprint;
  for (const auto& s : object)
    footprint.insert(cellOf((object_placement * s.getVector3fMap().homogeneous()).head<3>()));
  float under = -std::numeric_limits<float>::infinity();
  for (const auto& s : support) {
    const Eigen::Vector3f p = (support_placement * s.getVector3fMap().homogeneous()).head<3>();
    const float h = up.dot(p);
    if (h > under && footprint.count(cellOf(p)))
      under = h;
  }
  return std::isfinite(under) ? under : nan;
}

float lowestSample(const pcl::PointCloud<pcl::PointXYZ>& samples, const Eigen::Matrix4f& placement,
                   const Eigen::Vector3f& up) {
  float low = std::numeric_limits<float>::infinity();
  for (const auto& s : samples)
    low = std::min(low, up.dot((placement * s.getVector3fMap().homogeneous()).head<3>()));
  return low;
}

} // namespace ibs
} // namespace pcl
