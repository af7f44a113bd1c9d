// pcl::Registration keeps kd-trees of both its point types; PCL precompiles them only for its own
// types, so registrations of IBS samples need them here (pcl_ibs_features instantiates them too,
// but this library does not depend on it; explicit instantiations are weak symbols).
#include <pcl/ibs/point_types.h>
#include <pcl/impl/pcl_base.hpp>
#include <pcl/kdtree/impl/kdtree_flann.hpp>
#include <pcl/search/impl/kdtree.hpp>
#include <pcl/search/impl/search.hpp>

template class pcl::PCLBase<pcl::ibs::IBSSample>;
template class pcl::search::Search<pcl::ibs::IBSSample>;
template class pcl::search::KdTree<pcl::ibs::IBSSample>;
template class pcl::KdTreeFLANN<pcl::ibs::IBSSample>;
