#pragma once

#include <pcl/ibs/features/whole_set_feature.h>

#include <pcl/impl/pcl_base.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

template <typename PointInT, typename PointOutT>
void pcl::ibs::WholeSetFeature<PointInT, PointOutT>::compute(PointCloudOut& output) {
  failure_reason_.clear();
  if (!initCompute()) {
    output.width = output.height = 0;
    output.clear();
    return;
  }
  output.header = input_->header;
  computeFeature(output);
  this->deinitCompute();
}

template <typename PointInT, typename PointOutT>
bool pcl::ibs::WholeSetFeature<PointInT, PointOutT>::initCompute() {
  if (!pcl::PCLBase<PointInT>::initCompute()) {
    reject("No input cloud, or invalid indices.");
    return false;
  }
  if (input_->empty() || indices_->empty()) {
    reject(input_->empty() ? "The input cloud is empty." : "The indices are empty.");
    this->deinitCompute();
    return false;
  }
  return true;
}

template <typename PointInT, typename PointOutT>
void pcl::ibs::WholeSetFeature<PointInT, PointOutT>::computeFeature(PointCloudOut& output) {
  output.resize(1);
  output.width = output.height = 1;
  PointOutT& signature = output[0];
  std::fill(signature.histogram, signature.histogram + PointOutT::descriptorSize(),
            std::numeric_limits<float>::quiet_NaN());
  computeSignature(signature);
  output.is_dense =
      std::all_of(signature.histogram, signature.histogram + PointOutT::descriptorSize(),
                  [](float v) { return std::isfinite(v); });
}

template <typename PointInT, typename PointOutT>
void pcl::ibs::WholeSetFeature<PointInT, PointOutT>::reject(const std::string& why) {
  PCL_ERROR("[pcl::ibs::%s::compute] %s\n", getClassName().c_str(), why.c_str());
  addFailureReason(why);
}

template <typename PointInT, typename PointOutT>
void pcl::ibs::WholeSetFeature<PointInT, PointOutT>::addFailureReason(const std::string& why) {
  if (!failure_reason_.empty())
    failure_reason_ += " ";
  failure_reason_ += why;
}
