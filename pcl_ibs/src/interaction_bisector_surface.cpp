// Explicit instantiation for the labelled point types, so user builds do not compile the
// template (PCL's precompile pattern).
#include <pcl/ibs/impl/interaction_bisector_surface.hpp>
#include <pcl/point_types.h>

template class pcl::ibs::InteractionBisectorSurface<pcl::PointXYZL>;
template class pcl::ibs::InteractionBisectorSurface<pcl::PointXYZRGBL>;
