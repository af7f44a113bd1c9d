#include <pcl/ibs/features/ibs_histograms.h>

#include <pcl/common/point_tests.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <limits>

namespace pcl {
namespace ibs {

namespace {

int binOf(double value, double range, int bins) {
  const int k = static_cast<int>(std::floor(value / range * bins));
  return std::min(std::max(k, 0), bins - 1);
}

bool normalise(const std::vector<std::size_t>& counts, std::size_t used,
               std::vector<float>& histogram) {
  if (used == 0)
    return false;
  for (std::size_t k = 0; k < counts.size(); ++k)
    histogram[k] = static_cast<float>(static_cast<double>(counts[k]) / used);
  return true;
}

} // namespace

bool IBSDirectionEstimation::compute(std::vector<float>& histogram) {
  histogram.assign(bins_ > 0 ? bins_ : 0, std::numeric_limits<float>::quiet_NaN());
  if (bins_ < 1) {
    PCL_ERROR("[pcl::ibs::IBSDirectionEstimation::compute] Number of bins must be >= 1 (got "
              "%d).\n",
              bins_);
    return false;
  }
  const float up_norm = up_.norm();
  if (!std::isfinite(up_norm) || up_norm == 0.f) {
    PCL_ERROR("[pcl::ibs::IBSDirectionEstimation::compute] The up axis must be a finite non-zero "
              "vector.\n");
    return false;
  }
  if (!initCompute()) {
    PCL_ERROR("[pcl::ibs::IBSDirectionEstimation::compute] No input cloud (or bad indices).\n");
    return false;
  }
  const Eigen::Vector3d up = up_.cast<double>() / up_norm;
  std::vector<std::size_t> counts(bins_, 0);
  std::size_t used = 0;
  for (const auto idx : *indices_) {
    const IBSSample& s = (*input_)[idx];
    const Eigen::Vector3d n(s.normal_x, s.normal_y, s.normal_z);
    const double len = n.norm();
    if (!std::isfinite(len) || len == 0.0)
      continue;
    const double c = std::min(1.0, std::max(-1.0, n.dot(up) / len));
    ++counts[binOf(std::acos(c), M_PI, bins_)];
    ++used;
  }
  deinitCompute();
  if (!normalise(counts, used, histogram)) {
    PCL_ERROR("[pcl::ibs::IBSDirectionEstimation::compute] No sample with a usable normal.\n");
    return false;
  }
  return true;
}

bool IBSDistanceEstimation::compute(std::vector<float>& histogram) {
  histogram.assign(bins_ > 0 ? bins_ : 0, std::numeric_limits<float>::quiet_NaN());
  if (bins_ < 1) {
    PCL_ERROR("[pcl::ibs::IBSDistanceEstimation::compute] Number of bins must be >= 1 (got "
              "%d).\n",
              bins_);
    return false;
  }
  if (!(max_distance_ > 0.f) || !std::isfinite(max_distance_)) {
    PCL_ERROR("[pcl::ibs::IBSDistanceEstimation::compute] The distance range is not set: call "
              "setDiagonal with the diagonal of the two objects' bounding box.\n");
    return false;
  }
  if (!initCompute()) {
    PCL_ERROR("[pcl::ibs::IBSDistanceEstimation::compute] No input cloud (or bad indices).\n");
    return false;
  }
  std::vector<std::size_t> counts(bins_, 0);
  std::size_t used = 0;
  for (const auto idx : *indices_) {
    const float d = (*input_)[idx].distance;
    if (!std::isfinite(d) || d < 0.f)
      continue;
    ++counts[binOf(d, max_distance_, bins_)];
    ++used;
  }
  deinitCompute();
  if (!normalise(counts, used, histogram)) {
    PCL_ERROR("[pcl::ibs::IBSDistanceEstimation::compute] No sample with a finite, non-negative "
              "distance.\n");
    return false;
  }
  return true;
}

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
