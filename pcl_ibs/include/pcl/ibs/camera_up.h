#pragma once
// The camera's up read from an organized scan's pixel grid: the prior a scan's support plane is
// found against (filters/support_plane.h), and what loadScene records for an unlabelled
// organized scan (Scene::camera_up).
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <Eigen/Core>

#include <optional>

namespace pcl {
namespace ibs {

/** \brief The camera's up in the cloud's frame, from an organized cloud's pixel grid: the rays
 * of vertically adjacent pixels (from sensor_origin_) step down the image, so their mean step is
 * the camera's -up (for a pinhole camera (0, 1/f, 0) in its own frame, whatever the depth). The
 * file's VIEWPOINT orientation is not used: PCL's office1 and mug scans carry a 180-degree turn
 * about x there while their rows grow with y, as a camera's do.
 * \return none if the cloud is not organized or has fewer than 100 valid vertical neighbours. */
template <typename PointT>
std::optional<Eigen::Vector3f> cameraUpFromImage(const pcl::PointCloud<PointT>& cloud);

} // namespace ibs
} // namespace pcl

#ifdef PCL_NO_PRECOMPILE
#include <pcl/ibs/impl/camera_up.hpp>
#endif
