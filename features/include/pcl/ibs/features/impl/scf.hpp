#pragma once

#include <pcl/ibs/features/scf.h>

#include <pcl/impl/pcl_base.hpp>

#include <algorithm>
#include <memory>

template <typename PointInT, typename PointOutT>
bool pcl::ibs::SCFEstimation<PointInT, PointOutT>::setSurfaceMesh(const pcl::PolygonMesh& mesh) {
  auto caster = std::make_shared<RayCaster>();
  casters_.clear();
  if (!caster->setMesh(mesh)) {
    failure_reason_ = caster->getLastError();
    return false;
  }
  casters_.push_back(caster);
  return true;
}

template <typename PointInT, typename PointOutT>
bool pcl::ibs::SCFEstimation<PointInT, PointOutT>::setSurfaceCloud(
    const pcl::PointCloud<pcl::PointXYZ>& cloud, float radius) {
  auto caster = std::make_shared<RayCaster>();
  casters_.clear();
  if (!caster->setPoints(cloud, radius)) {
    failure_reason_ = caster->getLastError();
    return false;
  }
  casters_.push_back(caster);
  return true;
}

template <typename PointInT, typename PointOutT>
bool pcl::ibs::SCFEstimation<PointInT, PointOutT>::reject(const std::string& why) {
  PCL_ERROR("[pcl::ibs::%s::compute] %s\n", getClassName().c_str(), why.c_str());
  failure_reason_ = why;
  return false;
}

template <typename PointInT, typename PointOutT>
bool pcl::ibs::SCFEstimation<PointInT, PointOutT>::initCompute() {
  failure_reason_.clear();
  status_.clear();
  if (!pcl::PCLBase<PointInT>::initCompute())
    return reject("No input cloud, or invalid indices.");
  if (casters_.empty())
    return reject("No object to cast rays at: call setSurfaceMesh, setSurfaceCloud or "
                  "setRayCaster first.");
  if (!engine_.setParameters(parameters_))
    return reject(engine_.getLastError());
  constexpr int capacity = sizeof(PointOutT::histogram) / sizeof(float);
  if (engine_.signatureSize() != capacity)
    return reject("The output point type holds " + std::to_string(capacity) +
                  " values but the signature has " + std::to_string(engine_.signatureSize()) +
                  " (check setDegrees and setVariant).");
  engine_.setObjects(casters_);
  return true;
}

template <typename PointInT, typename PointOutT>
void pcl::ibs::SCFEstimation<PointInT, PointOutT>::computeFeature(PointCloudOut& output) {
  ShapeCoverage::Points points;
  points.reserve(indices_->size());
  for (const auto i : *indices_)
    points.push_back((*input_)[i].getVector3fMap());
  Eigen::MatrixXf signatures;
  if (!engine_.compute(points, signatures, &status_)) {
    reject(engine_.getLastError());
    output.width = output.height = 0;
    output.clear();
    return;
  }
  const Eigen::Index size = signatures.rows();
  for (std::size_t i = 0; i < points.size(); ++i)
    std::copy_n(signatures.col(static_cast<Eigen::Index>(i)).data(), size, output[i].histogram);
  const auto invalid = std::count_if(status_.begin(), status_.end(), [](SCFPointStatus s) {
    return s == SCFPointStatus::OnSurface || s == SCFPointStatus::NotFinite;
  });
  output.is_dense = invalid == 0;
  if (invalid)
    failure_reason_ = std::to_string(invalid) + " of " + std::to_string(points.size()) +
                      " query points have no SCF (not finite, or on a surface): NaN.";
}
