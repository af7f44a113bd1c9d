#include <pcl/ibs/filters/impl/tabletop_segmentation.hpp>

// The common point types of scans; other types compile the template with PCL_NO_PRECOMPILE.
template class pcl::ibs::TabletopSegmentation<pcl::PointXYZ>;
template class pcl::ibs::TabletopSegmentation<pcl::PointXYZRGB>;
template class pcl::ibs::TabletopSegmentation<pcl::PointXYZRGBA>;
