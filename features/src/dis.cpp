#include <pcl/ibs/features/dis.h>

#include <pcl/common/point_tests.h>

#include <Eigen/Geometry>

#include <cmath>
#include <limits>

namespace pcl {
namespace ibs {

namespace {

/** Orthonormal (e1, e2, up) with e1 from the scene axis least aligned with up. */
Eigen::Matrix3f upFrame(const Eigen::Vector3f& up) {
  int axis = 0;
  for (int k = 1; k < 3; ++k)
    if (std::abs(up[k]) < std::abs(up[axis]))
      axis = k;
  Eigen::Vector3f e1 = Eigen::Vector3f::Unit(axis);
  e1 = (e1 - e1.dot(up) * up).normalized();
  const Eigen::Vector3f e2 = up.cross(e1);
  Eigen::Matrix3f rows;
  rows.row(0) = e1.transpose();
  rows.row(1) = e2.transpose();
  rows.row(2) = up.transpose();
  return rows; // maps scene coordinates to (e1, e2, up) coordinates
}

} // namespace

bool DISEstimation::referencePoint(const Cloud& cloud, Eigen::Vector3f& point) const {
  const float n = up_.norm();
  if (!std::isfinite(n) || n == 0.f)
    return false;
  const Eigen::Vector3f up = up_ / n;
  if (reference_ == DISReferencePoint::Centroid) {
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    std::size_t count = 0;
    for (const auto& p : cloud)
      if (pcl::isFinite(p)) {
        sum += p.getVector3fMap().cast<double>();
        ++count;
      }
    if (count == 0)
      return false;
    point = (sum / static_cast<double>(count)).cast<float>();
    return true;
  }
  const Eigen::Matrix3f frame = upFrame(up);
  Eigen::AlignedBox3f box;
  for (const auto& p : cloud)
    if (pcl::isFinite(p))
      box.extend(frame * p.getVector3fMap());
  if (box.isEmpty())
    return false;
  point = frame.transpose() * box.center();
  return true;
}

bool DISEstimation::compute(DISFeature& out) const {
  out.height_displacement = out.radial_separation = std::numeric_limits<float>::quiet_NaN();
  if (!a_ || !b_ || a_->empty() || b_->empty()) {
    PCL_ERROR("[pcl::ibs::DISEstimation::compute] Both objects must be given and non-empty.\n");
    return false;
  }
  const float n = up_.norm();
  if (!std::isfinite(n) || n == 0.f) {
    PCL_ERROR("[pcl::ibs::DISEstimation::compute] The up axis must be a finite non-zero "
              "vector.\n");
    return false;
  }
  Eigen::Vector3f ca, cb;
  if (!referencePoint(*a_, ca) || !referencePoint(*b_, cb)) {
    PCL_ERROR("[pcl::ibs::DISEstimation::compute] An object has no finite point.\n");
    return false;
  }
  const Eigen::Vector3f up = up_ / n;
  const Eigen::Vector3f d = ca - cb;
  const float h = d.dot(up);
  out.height_displacement = std::abs(h);
  out.radial_separation = (d - h * up).norm();
  return true;
}

bool DISEstimation::compute(std::vector<float>& out) const {
  DISFeature f;
  const bool ok = compute(f);
  out = {f.height_displacement, f.radial_separation};
  return ok;
}

} // namespace ibs
} // namespace pcl
