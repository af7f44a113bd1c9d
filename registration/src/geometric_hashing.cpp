// Explicit instantiations for PCL's common point types and IBS samples; other types: define
// PCL_NO_PRECOMPILE. Source and target types are the same on purpose: PCL 1.13's
// Registration::initCompute does not compile for two different types (correspondence_estimation.h
// declares KdTreeReciprocalPtr as the target's kd-tree), so align() could not be called on them.
#include <pcl/ibs/point_types.h>
#include <pcl/ibs/registration/impl/geometric_hashing.hpp>

template class pcl::ibs::GeometricHashingRegistration<pcl::PointXYZ, pcl::PointXYZ>;
template class pcl::ibs::GeometricHashingRegistration<pcl::PointNormal, pcl::PointNormal>;
template class pcl::ibs::GeometricHashingRegistration<pcl::ibs::IBSSample, pcl::ibs::IBSSample>;
