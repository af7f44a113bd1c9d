// Explicit instantiations: IBS samples (their `distance` is d_original) or plain points against
// an object given as points or a mesh; other types: define PCL_NO_PRECOMPILE.
#include <pcl/ibs/point_types.h>
#include <pcl/ibs/registration/impl/distance_field_icp.hpp>

template class pcl::ibs::DistanceFieldICP<pcl::PointXYZ, pcl::PointXYZ>;
template class pcl::ibs::DistanceFieldICP<pcl::ibs::IBSSample, pcl::PointXYZ>;
template class pcl::ibs::DistanceFieldICP<pcl::PointNormal, pcl::PointNormal>;
