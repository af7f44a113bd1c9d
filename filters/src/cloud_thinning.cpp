#include <pcl/common/common.h>
#include <pcl/filters/uniform_sampling.h>
#include <pcl/ibs/filters/cloud_thinning.h>
#include <pcl/kdtree/kdtree_flann.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <vector>

namespace pcl {
namespace ibs {
namespace {

using Cloud = CloudThinning::Cloud;

Cloud::Ptr finitePoints(const Cloud& in) {
  Cloud::Ptr out(new Cloud);
  out->reserve(in.size());
  for (const auto& p : in)
    if (std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z))
      out->push_back(p);
  out->header = in.header;
  out->width = static_cast<std::uint32_t>(out->size());
  out->height = 1;
  out->is_dense = true;
  return out;
}

/** UniformSampling packs voxel coordinates into an int; a leaf too small for the cloud's extent
 * overflows it and silently merges distant voxels, so such leaves are refused up front. */
bool leafFits(const Eigen::Vector4f& min, const Eigen::Vector4f& max, double leaf) {
  if (!(leaf > 0.0) || !std::isfinite(leaf))
    return false;
  double cells = 1.0;
  for (int d = 0; d < 3; ++d)
    cells *= std::floor(max[d] / leaf) - std::floor(min[d] / leaf) + 1.0;
  return cells < static_cast<double>(std::numeric_limits<int>::max());
}

} // namespace

void CloudThinning::thin(const Cloud::ConstPtr& finite, float leaf, Cloud& out) const {
  Cloud voxel_kept;
  pcl::UniformSampling<pcl::PointXYZ> us;
  us.setInputCloud(finite);
  us.setRadiusSearch(leaf);
  us.filter(voxel_kept);

  out.clear();
  out.header = finite->header;
  const float min_sep = min_separation_ratio_ * leaf;
  if (!(min_sep > 0.f) || voxel_kept.size() < 2) {
    out = voxel_kept;
  } else {
    // Visit points nearest their voxel centre first, so the ones dropped are those that only
    // represent a corner of their voxel and crowd a neighbour.
    std::vector<float> off_centre(voxel_kept.size());
    const float inverse_leaf = 1.f / leaf; // UniformSampling's own voxel arithmetic
    for (std::size_t i = 0; i < voxel_kept.size(); ++i) {
      const Eigen::Vector3f p = voxel_kept[i].getVector3fMap();
      const Eigen::Vector3f centre = ((p * inverse_leaf).array().floor() + 0.5f).matrix() * leaf;
      off_centre[i] = (p - centre).squaredNorm();
    }
    std::vector<std::size_t> order(voxel_kept.size());
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(),
                     [&](std::size_t a, std::size_t b) { return off_centre[a] < off_centre[b]; });

    Cloud::Ptr candidates(new Cloud(voxel_kept));
    pcl::KdTreeFLANN<pcl::PointXYZ> tree;
    tree.setInputCloud(candidates);
    std::vector<char> removed(candidates->size(), 0);
    pcl::Indices nn;
    std::vector<float> nn_sq;
    out.reserve(candidates->size());
    for (const auto i : order) {
      if (removed[i])
        continue;
      out.push_back((*candidates)[i]);
      tree.radiusSearch((*candidates)[i], min_sep, nn, nn_sq);
      for (const auto j : nn)
        removed[j] = 1;
    }
  }
  out.width = static_cast<std::uint32_t>(out.size());
  out.height = 1;
  out.is_dense = true;
}

bool CloudThinning::filter(Cloud& out) {
  out.clear();
  effective_spacing_ = 0.f;
  if (!input_ || input_->empty()) {
    PCL_ERROR("[pcl::ibs::CloudThinning::filter] Input cloud is missing or empty.\n");
    return false;
  }
  if (!std::isfinite(min_separation_ratio_) || min_separation_ratio_ < 0.f ||
      min_separation_ratio_ > 1.f) {
    PCL_ERROR("[pcl::ibs::CloudThinning::filter] Min separation ratio must be in [0, 1].\n");
    return false;
  }
  const Cloud::Ptr finite = finitePoints(*input_);
  if (finite->empty()) {
    PCL_ERROR("[pcl::ibs::CloudThinning::filter] Input cloud has no finite point.\n");
    return false;
  }
  Eigen::Vector4f min, max;
  pcl::getMinMax3D(*finite, min, max);

  if (use_spacing_) {
    if (!leafFits(min, max, spacing_)) {
      PCL_ERROR("[pcl::ibs::CloudThinning::filter] Spacing %g is not positive or too small for "
                "the cloud's extent.\n",
                spacing_);
      return false;
    }
    thin(finite, spacing_, out);
    effective_spacing_ = spacing_;
    return true;
  }

  if (target_samples_ == 0) {
    PCL_ERROR("[pcl::ibs::CloudThinning::filter] Target sample count must be non-zero.\n");
    return false;
  }
  if (finite->size() <= target_samples_) {
    out = *finite;
    return true;
  }

  // The count falls (almost monotonically) as the leaf grows: bracket the target between a
  // leaf giving too many points and one giving too few, then bisect the log of the leaf.
  const double target = static_cast<double>(target_samples_);
  const double tolerance = 0.05 * target;
  const double diag = std::max(static_cast<double>((max - min).head<3>().norm()), 1e-6);
  Cloud trial, best;
  double best_error = std::numeric_limits<double>::infinity();
  float best_leaf = 0.f;
  auto count_at = [&](double leaf) {
    thin(finite, static_cast<float>(leaf), trial);
    const double n = static_cast<double>(trial.size());
    const double error = std::abs(n - target);
    if (error < best_error) {
      best_error = error;
      best = trial;
      best_leaf = static_cast<float>(leaf);
    }
    return n;
  };

  // A surface of extent diag holds about (diag / leaf)^2 voxels: start there.
  double lo = 0.0, hi = 0.0;
  double leaf = diag / std::sqrt(target);
  while (!leafFits(min, max, leaf))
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
        if (!leafFits(min, max, leaf / 2.0))
          break; // cannot get finer without overflowing voxel indices
        leaf /= 2.0;
      }
    }
    if (lo > 0.0 && hi > 0.0 && hi / lo < 1.0 + 1e-6)
      break;
  }
  if (best_error > tolerance)
    PCL_WARN("[pcl::ibs::CloudThinning::filter] Got %zu points for a target of %zu after %d "
             "passes.\n",
             best.size(), target_samples_, passes);
  out = best;
  effective_spacing_ = best_leaf;
  return !out.empty();
}

float CloudThinning::estimateSpacing(const Cloud& cloud) {
  const Cloud::Ptr finite = finitePoints(cloud);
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
