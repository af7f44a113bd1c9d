#include <pcl/ibs/impl/camera_up.hpp>

// The common point types of scans; other types compile the template with PCL_NO_PRECOMPILE.
PCL_INSTANTIATE_cameraUpFromImage(pcl::PointXYZ);
PCL_INSTANTIATE_cameraUpFromImage(pcl::PointXYZRGB);
PCL_INSTANTIATE_cameraUpFromImage(pcl::PointXYZRGBA);
