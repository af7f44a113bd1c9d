#pragma once
#include <pcl/common/point_tests.h>
#include <pcl/ibs/camera_up.h>

#include <cstdint>

namespace pcl {
namespace ibs {

template <typename PointT>
std::optional<Eigen::Vector3f> cameraUpFromImage(const pcl::PointCloud<PointT>& cloud) {
  if (!cloud.isOrganized() || cloud.height < 2)
    return std::nullopt;
  const Eigen::Vector3f eye = cloud.sensor_origin_.template head<3>();
  const auto ray = [&](const PointT& p) -> std::optional<Eigen::Vector3f> {
    if (!pcl::isFinite(p))
      return std::nullopt;
    const Eigen::Vector3f d = p.getVector3fMap() - eye;
    const float n = d.norm();
    if (!(n > 0.f))
      return std::nullopt; // organized clouds may mark invalid pixels with (0,0,0)
    return Eigen::Vector3f(d / n);
  };
  // Every vertical neighbour pair adds its ray step; a pinhole camera's step is (0, 1/f, 0) in
  // its own frame whatever the depth, so the sum points down the image.
  Eigen::Vector3d down = Eigen::Vector3d::Zero();
  std::size_t pairs = 0;
  for (std::uint32_t r = 0; r + 1 < cloud.height; ++r)
    for (std::uint32_t c = 0; c < cloud.width; ++c) {
      const auto a = ray(cloud.at(c, r)), b = ray(cloud.at(c, r + 1));
      if (a && b) {
        down += (*b - *a).template cast<double>();
        ++pairs;
      }
    }
  if (pairs < 100 || !(down.norm() > 0.0))
    return std::nullopt;
  return Eigen::Vector3f((-down.normalized()).template cast<float>());
}

} // namespace ibs
} // namespace pcl

#define PCL_INSTANTIATE_cameraUpFromImage(T)                                                       \
  template std::optional<Eigen::Vector3f> pcl::ibs::cameraUpFromImage<T>(const pcl::PointCloud<T>&);
