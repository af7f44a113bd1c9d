#include <pcl/ibs/filters/impl/touching_split.hpp>

// The common point types of scans; other types compile the template with PCL_NO_PRECOMPILE.
PCL_INSTANTIATE_TouchingSplit(pcl::PointXYZ);
PCL_INSTANTIATE_TouchingSplit(pcl::PointXYZRGB);
PCL_INSTANTIATE_TouchingSplit(pcl::PointXYZRGBA);
