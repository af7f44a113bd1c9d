#include <pcl/ibs/features/signature_types.h>

#include <pcl/kdtree/impl/kdtree_flann.hpp>

// Users search databases of descriptors with pcl::KdTreeFLANN<Signature> without compiling the
// FLANN templates themselves (PCL precompiles them only for its own point types).
template class pcl::KdTreeFLANN<pcl::ibs::IBSShapeSignature250>;
template class pcl::KdTreeFLANN<pcl::ibs::IBSDirectionSignature10>;
template class pcl::KdTreeFLANN<pcl::ibs::IBSDistanceSignature10>;
template class pcl::KdTreeFLANN<pcl::ibs::DISSignature2>;
template class pcl::KdTreeFLANN<pcl::ibs::SCFSignature>;
template class pcl::KdTreeFLANN<pcl::ibs::RelationSignature274>;

namespace pcl {
namespace ibs {

namespace {

/** "(v0, v1, ...)", as PCL prints its histogram signatures. */
template <typename Signature>
std::ostream& printHistogram(std::ostream& os, const Signature& p) {
  os << "(";
  for (int i = 0; i < Signature::descriptorSize(); ++i)
    os << (i ? ", " : "") << p.histogram[i];
  return os << ")";
}

} // namespace

std::ostream& operator<<(std::ostream& os, const IBSShapeSignature250& p) {
  return printHistogram(os, p);
}
std::ostream& operator<<(std::ostream& os, const IBSDirectionSignature10& p) {
  return printHistogram(os, p);
}
std::ostream& operator<<(std::ostream& os, const IBSDistanceSignature10& p) {
  return printHistogram(os, p);
}
std::ostream& operator<<(std::ostream& os, const DISSignature2& p) {
  return printHistogram(os, p);
}
std::ostream& operator<<(std::ostream& os, const SCFSignature& p) {
  return printHistogram(os, p);
}
std::ostream& operator<<(std::ostream& os, const RelationSignature274& p) {
  return printHistogram(os, p);
}

} // namespace ibs
} // namespace pcl
