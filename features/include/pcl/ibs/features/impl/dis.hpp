#pragma once

#include <pcl/ibs/features/dis.h>
#include <pcl/ibs/features/impl/whole_set_feature.hpp>

#include <pcl/common/point_tests.h>

#include <Eigen/Geometry>

#include <cmath>

template <typename PointInT>
bool pcl::ibs::DISEstimation<PointInT>::initCompute() {
  if (!other_ || other_->empty()) {
    this->reject("Both objects must be given and non-empty (setInputCloud: a, setOtherObject: b).");
    return false;
  }
  const float n = up_.norm();
  if (!std::isfinite(n) || n == 0.f) {
    this->reject("The up axis must be a finite non-zero vector.");
    return false;
  }
  return WholeSetFeature<PointInT, DISSignature2>::initCompute();
}

template <typename PointInT>
bool pcl::ibs::DISEstimation<PointInT>::referencePoint(const Cloud& cloud,
                                                       const pcl::Indices* indices,
                                                       const Eigen::Vector3f& up,
                                                       Eigen::Vector3f& point) const {
  const std::size_t count = indices ? indices->size() : cloud.size();
  auto at = [&](std::size_t k) -> const PointInT& {
    return cloud[indices ? static_cast<std::size_t>((*indices)[k]) : k];
  };
  if (reference_ == DISReferencePoint::Centroid) {
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    std::size_t finite = 0;
    for (std::size_t k = 0; k < count; ++k)
      if (pcl::isFinite(at(k))) {
        sum += at(k).getVector3fMap().template cast<double>();
        ++finite;
      }
    if (finite == 0)
      return false;
    point = (sum / static_cast<double>(finite)).cast<float>();
    return true;
  }
  const Eigen::Matrix3f frame = detail::upAlignedFrame(up);
  Eigen::AlignedBox3f box;
  for (std::size_t k = 0; k < count; ++k)
    if (pcl::isFinite(at(k)))
      box.extend(frame * at(k).getVector3fMap());
  if (box.isEmpty())
    return false;
  point = frame.transpose() * box.center();
  return true;
}

template <typename PointInT>
void pcl::ibs::DISEstimation<PointInT>::computeSignature(DISSignature2& signature) {
  const Eigen::Vector3f up = up_ / up_.norm();
  Eigen::Vector3f ca, cb;
  if (!referencePoint(*this->input_, this->indices_.get(), up, ca) ||
      !referencePoint(*other_, nullptr, up, cb)) {
    this->reject("An object has no finite point.");
    return;
  }
  const Eigen::Vector3f d = ca - cb;
  const float h = d.dot(up);
  signature.histogram[0] = std::abs(h);
  signature.histogram[1] = (d - h * up).norm();
}
