#pragma once
#include <pcl/common/common.h>
#include <pcl/common/copy_point.h>
#include <pcl/common/point_tests.h>
#include <pcl/ibs/filters/cloud_thinning.h>
#include <pcl/kdtree/kdtree_flann.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <vector>

namespace pcl {
namespace ibs {
namespace detail {

/** The xyz of the given points, each labelled with its index into `cloud`. UniformSampling
 * returns copies, not indices: the label carries every kept copy back to the input point it
 * came from, so the output can be that point with all of its fields. */
template <typename PointT>
pcl::PointCloud<pcl::PointXYZL>::Ptr indexCarriers(const pcl::PointCloud<PointT>& cloud,
                                                   const pcl::Indices& indices) {
  pcl::PointCloud<pcl::PointXYZL>::Ptr out(new pcl::PointCloud<pcl::PointXYZL>);
  out->reserve(indices.size());
  for (const auto i : indices) {
    pcl::PointXYZL q;
    q.x = cloud[i].x;
    q.y = cloud[i].y;
    q.z = cloud[i].z;
    q.label = static_cast<std::uint32_t>(i);
    out->push_back(q);
  }
  out->header = cloud.header;
  out->is_dense = true;
  return out;
}

/** The indices of the finite points among `indices`, in their order. */
template <typename PointT>
pcl::Indices finiteIndices(const pcl::PointCloud<PointT>& cloud, const pcl::Indices& indices) {
  pcl::Indices out;
  out.reserve(indices.size());
  for (const auto i : indices)
    if (pcl::isXYZFinite(cloud[i]))
      out.push_back(i);
  return out;
}

/** UniformSampling packs voxel coordinates into an int; a leaf too small for the extent
 * [min, max] overflows it and silently merges distant voxels: false for such leaves. */
PCL_EXPORTS bool leafFits(const Eigen::Vector4f& min, const Eigen::Vector4f& max, double leaf);

/** One thinning pass at `leaf` over `carriers` (see indexCarriers): the input indices kept, in
 * output order. Not a template: it sees only xyz and the carried index. */
PCL_EXPORTS void thinCarriers(const pcl::PointCloud<pcl::PointXYZL>::ConstPtr& carriers, float leaf,
                              float min_separation_ratio, pcl::Indices& kept);

} // namespace detail

template <typename PointT>
bool CloudThinning<PointT>::thinIndices(const pcl::Indices& finite, pcl::Indices& kept) {
  kept.clear();
  const auto carriers = detail::indexCarriers(*input_, finite);
  Eigen::Vector4f min, max;
  pcl::getMinMax3D(*carriers, min, max);

  if (use_spacing_) {
    if (!detail::leafFits(min, max, spacing_)) {
      PCL_ERROR("[pcl::ibs::%s::applyFilter] Spacing %g is not positive or too small for the "
                "cloud's extent.\n",
                getClassName().c_str(), spacing_);
      return false;
    }
    detail::thinCarriers(carriers, spacing_, min_separation_ratio_, kept);
    effective_spacing_ = spacing_;
    return true;
  }

  if (target_samples_ == 0) {
    PCL_ERROR("[pcl::ibs::%s::applyFilter] Target sample count must be non-zero.\n",
              getClassName().c_str());
    return false;
  }
  if (finite.size() <= target_samples_) {
    kept = finite;
    return true;
  }

  // The count falls (almost monotonically) as the leaf grows: bracket the target between a
  // leaf giving too many points and one giving too few, then bisect the log of the leaf.
  const double target = static_cast<double>(target_samples_);
  const double tolerance = 0.05 * target;
  const double diag = std::max(static_cast<double>((max - min).head<3>().norm()), 1e-6);
  pcl::Indices trial;
  double best_error = std::numeric_limits<double>::infinity();
  float best_leaf = 0.f;
  auto count_at = [&](double leaf) {
    detail::thinCarriers(carriers, static_cast<float>(leaf), min_separation_ratio_, trial);
    const double n = static_cast<double>(trial.size());
    const double error = std::abs(n - target);
    if (error < best_error) {
      best_error = error;
      kept = trial;
      best_leaf = static_cast<float>(leaf);
    }
    return n;
  };

  // A surface of extent diag holds about (diag / leaf)^2 voxels: start there.
  double lo = 0.0, hi = 0.0;
  double leaf = diag / std::sqrt(target);
  while (!detail::leafFits(min, max, leaf))
    leaf *= 2.0;
  const int max_passes = 24;
  int passes = 0;
  for (; passes < max_passes && best_error > tolerance; ++passes) {
    if (lo > 0.0 && hi > 0.0)
      leaf = std::sqrt(lo * hi); // bisection of log(leaf)
    const double n = count_at(leaf);
    if (std::abs(n - target) <= tolerance)
      break;
    if (n > target) {
      lo = leaf; // too many points: grow the leaf
      if (hi == 0.0)
        leaf *= 2.0;
    } else {
      hi = leaf;
      if (lo == 0.0) {
        if (!detail::leafFits(min, max, leaf / 2.0))
          break; // cannot get finer without overflowing voxel indices
        leaf /= 2.0;
      }
    }
    if (lo > 0.0 && hi > 0.0 && hi / lo < 1.0 + 1e-6)
      break;
  }
  if (best_error > tolerance)
    PCL_WARN("[pcl::ibs::%s::applyFilter] Got %zu points for a target of %zu after %d passes.\n",
             getClassName().c_str(), kept.size(), target_samples_, passes);
  effective_spacing_ = best_leaf;
  return !kept.empty();
}

template <typename PointT>
void CloudThinning<PointT>::applyFilter(pcl::Indices& indices) {
  indices.clear();
  removed_indices_->clear();
  effective_spacing_ = 0.f;
  pcl::Indices kept;
  bool ok = false;
  if (indices_->empty()) {
    PCL_ERROR("[pcl::ibs::%s::applyFilter] Input cloud (or its indices) is empty.\n",
              getClassName().c_str());
  } else if (!std::isfinite(min_separation_ratio_) || min_separation_ratio_ < 0.f ||
             min_separation_ratio_ > 1.f) {
    PCL_ERROR("[pcl::ibs::%s::applyFilter] Min separation ratio must be in [0, 1].\n",
              getClassName().c_str());
  } else {
    const pcl::Indices finite = detail::finiteIndices(*input_, *indices_);
    if (finite.empty())
      PCL_ERROR("[pcl::ibs::%s::applyFilter] Input cloud has no finite point.\n",
                getClassName().c_str());
    else
      ok = thinIndices(finite, kept);
  }
  if (!ok) {
    effective_spacing_ = 0.f;
    kept.clear();
  }

  // Non-finite points leave in both modes, as in pcl::PassThrough.
  std::vector<char> is_kept(input_->size(), 0);
  for (const auto i : kept)
    is_kept[i] = 1;
  if (negative_) {
    if (ok)
      for (const auto i : *indices_)
        if (!is_kept[i] && pcl::isXYZFinite((*input_)[i]))
          indices.push_back(i);
  } else {
    indices = kept;
  }
  if (extract_removed_indices_) {
    std::vector<char> in_output(input_->size(), 0);
    for (const auto i : indices)
      in_output[i] = 1;
    for (const auto i : *indices_)
      if (!in_output[i])
        removed_indices_->push_back(i);
  }
}

template <typename PointT>
void CloudThinning<PointT>::applyFilter(PointCloud& output) {
  if (keep_organized_) {
    // pcl::FilterIndices' own rule: the input, removed points' xyz set to the user value.
    extract_removed_indices_ = true;
    pcl::Indices indices;
    applyFilter(indices);
    output = *input_;
    const pcl::PointXYZ value(user_filter_value_, user_filter_value_, user_filter_value_);
    for (const auto i : *removed_indices_)
      pcl::copyPoint(value, output[i]);
    if (!std::isfinite(user_filter_value_) && !removed_indices_->empty())
      output.is_dense = false;
    return;
  }
  // Not pcl::copyPointCloud(input, indices, output): it copies the whole input, ignoring the
  // order, when every point is selected, and takes is_dense from the input.
  pcl::Indices indices;
  applyFilter(indices);
  output.clear();
  output.reserve(indices.size());
  for (const auto i : indices)
    output.push_back((*input_)[i]);
  output.width = static_cast<std::uint32_t>(output.size());
  output.height = 1;
  output.is_dense = true;
}

template <typename PointT>
float CloudThinning<PointT>::estimateSpacing(const PointCloud& cloud) {
  pcl::Indices all(cloud.size());
  std::iota(all.begin(), all.end(), 0);
  pcl::PointCloud<pcl::PointXYZ>::Ptr finite(new pcl::PointCloud<pcl::PointXYZ>);
  pcl::copyPointCloud(*detail::indexCarriers(cloud, detail::finiteIndices(cloud, all)), *finite);
  if (finite->size() < 2) {
    PCL_ERROR("[pcl::ibs::CloudThinning::estimateSpacing] Need at least two finite points.\n");
    return std::numeric_limits<float>::quiet_NaN();
  }
  pcl::KdTreeFLANN<pcl::PointXYZ> tree;
  tree.setInputCloud(finite);
  std::vector<float> nearest(finite->size());
  pcl::Indices nn(2);
  std::vector<float> nn_sq(2);
  for (std::size_t i = 0; i < finite->size(); ++i) {
    // The first neighbour is the point itself (or an exact duplicate, distance 0 either way).
    tree.nearestKSearch((*finite)[i], 2, nn, nn_sq);
    nearest[i] = nn_sq.size() > 1 ? std::sqrt(nn_sq[1]) : 0.f;
  }
  const auto mid = nearest.begin() + nearest.size() / 2;
  std::nth_element(nearest.begin(), mid, nearest.end());
  return *mid;
}

} // namespace ibs
} // namespace pcl

#define PCL_INSTANTIATE_CloudThinning(T) template class pcl::ibs::CloudThinning<T>;
