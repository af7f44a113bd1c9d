#pragma once

#include <pcl/ibs/features/ibs_shape.h>
#include <pcl/ibs/features/impl/whole_set_feature.hpp>

#include <algorithm>
#include <string>

template <typename PointT>
void pcl::ibs::detail::packSamples(const pcl::PointCloud<PointT>& cloud,
                                   const pcl::Indices* indices, PackedSamples& out) {
  const std::size_t n = indices ? indices->size() : cloud.size();
  out.points.resize(n);
  out.normals.resize(n);
  out.finite.resize(n);
  for (std::size_t k = 0; k < n; ++k) {
    const PointT& s = cloud[indices ? static_cast<std::size_t>((*indices)[k]) : k];
    out.points[k] = Eigen::Vector4f(s.x, s.y, s.z, 0.f);
    out.normals[k] = Eigen::Vector4f(s.normal_x, s.normal_y, s.normal_z, 0.f);
    out.finite[k] = out.points[k].allFinite() && out.normals[k].allFinite() &&
                    out.normals[k].squaredNorm() > 0.f;
  }
}

template <typename PointInT>
void pcl::ibs::IBSShapeEstimation<PointInT>::computeSignature(IBSShapeSignature250& signature) {
  histograms_.clear();
  valid_.clear();
  if (this->indices_->size() < 2) {
    this->reject("Need at least 2 samples (got " + std::to_string(this->indices_->size()) + ").");
    return;
  }
  detail::packSamples(*this->input_, this->indices_.get(), packed_);
  detail::pairFeatureHistogramsSymmetric(packed_, kShapeSubdivisions, threads_, histograms_,
                                         valid_);
  constexpr std::size_t bins = kShapeSubdivisions * kShapeSubdivisions * kShapeSubdivisions;
  static_assert(2 * bins == IBSShapeSignature250::descriptorSize(), "mean and std per bin");
  std::vector<float> mean_and_std;
  if (histogramMeanAndStd(histograms_, bins, valid_, mean_and_std) == 0) {
    this->reject("No sample has a valid pair (all samples coincide or are not finite).");
    return;
  }
  std::copy(mean_and_std.begin(), mean_and_std.end(), signature.histogram);
}
