// Explicit instantiations: plain points or IBS samples (their `distance` is d_original) against
// an object given as points or a mesh; other types: define PCL_NO_PRECOMPILE. One type for both
// sides, as in geometric_hashing.cpp: PCL 1.13's Registration::initCompute does not compile for
// two different types.
#include <pcl/ibs/point_types.h>
#include <pcl/ibs/registration/impl/distance_field_icp.hpp>

template class pcl::ibs::DistanceFieldICP<pcl::PointXYZ, pcl::PointXYZ>;
template class pcl::ibs::DistanceFieldICP<pcl::ibs::IBSSample, pcl::ibs::IBSSample>;
template class pcl::ibs::DistanceFieldICP<pcl::PointNormal, pcl::PointNormal>;
