// Explicit instantiations for the point types the synthesis pairs (open-space samples, IBS feature
// points) and PCL's common ones; other types: define PCL_NO_PRECOMPILE.
#include <pcl/ibs/point_types.h>
#include <pcl/ibs/registration/impl/geometric_hashing.hpp>

template class pcl::ibs::GeometricHashingRegistration<pcl::PointXYZ, pcl::PointXYZ>;
template class pcl::ibs::GeometricHashingRegistration<pcl::PointNormal, pcl::PointNormal>;
template class pcl::ibs::GeometricHashingRegistration<pcl::PointXYZ, pcl::ibs::IBSSample>;
template class pcl::ibs::GeometricHashingRegistration<pcl::ibs::IBSSample, pcl::PointXYZ>;
