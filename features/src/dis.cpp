#include <pcl/ibs/features/impl/dis.hpp>

#include <pcl/features/impl/feature.hpp>

#include <cmath>

namespace pcl {
namespace ibs {
namespace detail {

Eigen::Matrix3f upAlignedFrame(const Eigen::Vector3f& up) {
  // e1 from the scene axis least aligned with up, projected onto the horizontal plane.
  int axis = 0;
  for (int k = 1; k < 3; ++k)
    if (std::abs(up[k]) < std::abs(up[axis]))
      axis = k;
  Eigen::Vector3f e1 = Eigen::Vector3f::Unit(axis);
  e1 = (e1 - e1.dot(up) * up).normalized();
  const Eigen::Vector3f e2 = up.cross(e1);
  Eigen::Matrix3f rows;
  rows.row(0) = e1.transpose();
  rows.row(1) = e2.transpose();
  rows.row(2) = up.transpose();
  return rows;
}

} // namespace detail
} // namespace ibs
} // namespace pcl

// DIS needs xyz only.
#define PCL_IBS_INSTANTIATE_DIS(T)                                                                 \
  template class pcl::Feature<T, pcl::ibs::DISSignature2>;                                         \
  template class pcl::ibs::WholeSetFeature<T, pcl::ibs::DISSignature2>;                            \
  template class pcl::ibs::DISEstimation<T>;
PCL_IBS_INSTANTIATE_DIS(pcl::PointXYZ)
PCL_IBS_INSTANTIATE_DIS(pcl::PointXYZL)
PCL_IBS_INSTANTIATE_DIS(pcl::PointXYZRGB)
PCL_IBS_INSTANTIATE_DIS(pcl::PointNormal)
