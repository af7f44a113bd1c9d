#pragma once

#include <pcl/ibs/features/ibs_histograms.h>
#include <pcl/ibs/features/impl/whole_set_feature.hpp>

#include <algorithm>
#include <cmath>

template <typename PointInT>
bool pcl::ibs::IBSDirectionEstimation<PointInT>::initCompute() {
  const float up_norm = up_.norm();
  if (!std::isfinite(up_norm) || up_norm == 0.f) {
    this->reject("The up axis must be a finite non-zero vector.");
    return false;
  }
  return WholeSetFeature<PointInT, IBSDirectionSignature10>::initCompute();
}

template <typename PointInT>
void pcl::ibs::IBSDirectionEstimation<PointInT>::computeSignature(
    IBSDirectionSignature10& signature) {
  const Eigen::Vector3d up = up_.cast<double>() / up_.norm();
  std::vector<std::size_t> counts(kDirectionBins, 0);
  std::size_t used = 0;
  for (const auto idx : *this->indices_) {
    const PointInT& s = (*this->input_)[idx];
    const Eigen::Vector3d n(s.normal_x, s.normal_y, s.normal_z);
    const double len = n.norm();
    if (!std::isfinite(len) || len == 0.0)
      continue;
    const double c = std::min(1.0, std::max(-1.0, n.dot(up) / len));
    ++counts[detail::histogramBin(std::acos(c), M_PI, kDirectionBins)];
    ++used;
  }
  if (!detail::normaliseCounts(counts, used, signature.histogram))
    this->reject("No sample with a usable normal.");
}

template <typename PointInT>
bool pcl::ibs::IBSDistanceEstimation<PointInT>::initCompute() {
  if (!(max_distance_ > 0.f) || !std::isfinite(max_distance_)) {
    this->reject("The distance range is not set: call setDiagonal with the diagonal of the two "
                 "objects' bounding box.");
    return false;
  }
  return WholeSetFeature<PointInT, IBSDistanceSignature10>::initCompute();
}

template <typename PointInT>
void pcl::ibs::IBSDistanceEstimation<PointInT>::computeSignature(
    IBSDistanceSignature10& signature) {
  std::vector<std::size_t> counts(kDistanceBins, 0);
  std::size_t used = 0;
  for (const auto idx : *this->indices_) {
    const float d = (*this->input_)[idx].distance;
    if (!std::isfinite(d) || d < 0.f)
      continue;
    ++counts[detail::histogramBin(d, max_distance_, kDistanceBins)];
    ++used;
  }
  if (!detail::normaliseCounts(counts, used, signature.histogram))
    this->reject("No sample with a finite, non-negative distance.");
}
