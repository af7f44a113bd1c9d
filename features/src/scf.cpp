#include <pcl/ibs/features/impl/scf.hpp>

#include <pcl/impl/instantiate.hpp>
#include <pcl/point_types.h>

// Query points of every PCL type with x, y, z; the output is the registered SCFSignature.
#define PCL_INSTANTIATE_SCFEstimation(T)                                                           \
  template class pcl::ibs::SCFEstimation<T, pcl::ibs::SCFSignature>;
PCL_INSTANTIATE(SCFEstimation, PCL_XYZ_POINT_TYPES)
