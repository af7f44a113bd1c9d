#pragma once
// The aligned output of a registration: Registration::align has copied the source points into
// `output`; move them by the final transformation, normals too (renormalised, as a similarity
// scales them).
#include <pcl/common/transforms.h>
#include <pcl/point_types.h>

#include <cmath>

namespace pcl {
namespace ibs {

template <typename PointT, typename Scalar>
void transformRegisteredOutput(pcl::PointCloud<PointT>& output,
                               const Eigen::Matrix<Scalar, 4, 4>& transform) {
  if constexpr (pcl::traits::has_normal_v<PointT>) {
    pcl::transformPointCloudWithNormals(output, output, transform, true);
    for (auto& p : output) {
      const float n = p.getNormalVector3fMap().norm();
      if (n > 0.f && std::isfinite(n))
        p.getNormalVector3fMap() /= n;
    }
  } else {
    pcl::transformPointCloud(output, output, transform, true);
  }
}

} // namespace ibs
} // namespace pcl
