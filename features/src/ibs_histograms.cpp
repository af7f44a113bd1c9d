#include <pcl/ibs/features/impl/ibs_histograms.hpp>

#include <pcl/features/impl/feature.hpp>

#include <pcl/common/point_tests.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <limits>

namespace pcl {
namespace ibs {

namespace detail {

int histogramBin(double value, double range, int bins) {
  const int k = static_cast<int>(std::floor(value / range * bins));
  return std::min(std::max(k, 0), bins - 1);
}

bool normaliseCounts(const std::vector<std::size_t>& counts, std::size_t used, float* histogram) {
  if (used == 0)
    return false;
  for (std::size_t k = 0; k < counts.size(); ++k)
    histogram[k] = static_cast<float>(static_cast<double>(counts[k]) / used);
  return true;
}

} // namespace detail

template <typename PointT>
float boundingBoxDiagonal(const pcl::PointCloud<PointT>& a, const pcl::PointCloud<PointT>& b) {
  Eigen::AlignedBox3f box;
  for (const auto* cloud : {&a, &b})
    for (const auto& p : *cloud)
      if (pcl::isFinite(p))
        box.extend(p.getVector3fMap());
  return box.isEmpty() ? 0.f : box.diagonal().norm();
}

template float boundingBoxDiagonal<pcl::PointXYZ>(const pcl::PointCloud<pcl::PointXYZ>&,
                                                  const pcl::PointCloud<pcl::PointXYZ>&);
template float boundingBoxDiagonal<pcl::PointNormal>(const pcl::PointCloud<pcl::PointNormal>&,
                                                     const pcl::PointCloud<pcl::PointNormal>&);
template float boundingBoxDiagonal<pcl::PointXYZL>(const pcl::PointCloud<pcl::PointXYZL>&,
                                                   const pcl::PointCloud<pcl::PointXYZL>&);

} // namespace ibs
} // namespace pcl

// The direction needs a normal only; the distance reads IBSSample's `distance` field.
#define PCL_IBS_INSTANTIATE_DIRECTION(T)                                                           \
  template class pcl::Feature<T, pcl::ibs::IBSDirectionSignature10>;                               \
  template class pcl::ibs::WholeSetFeature<T, pcl::ibs::IBSDirectionSignature10>;                  \
  template class pcl::ibs::IBSDirectionEstimation<T>;
PCL_IBS_INSTANTIATE_DIRECTION(pcl::ibs::IBSSample)
PCL_IBS_INSTANTIATE_DIRECTION(pcl::PointNormal)
PCL_IBS_INSTANTIATE_DIRECTION(pcl::PointXYZRGBNormal)

template class pcl::Feature<pcl::ibs::IBSSample, pcl::ibs::IBSDistanceSignature10>;
template class pcl::ibs::WholeSetFeature<pcl::ibs::IBSSample, pcl::ibs::IBSDistanceSignature10>;
template class pcl::ibs::IBSDistanceEstimation<pcl::ibs::IBSSample>;
