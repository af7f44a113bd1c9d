#pragma once
/**
 * \file ibs_histograms.h
 * The two scalar-per-sample features of an IBS sample set (thesis 3.4.3): the direction of the
 * IBS normals with respect to the scene's up axis, and the distance between the IBS and the
 * objects. Each is one normalised histogram per object pair, so the estimators are small
 * PCLBase<IBSSample> classes (setInputCloud / setIndices, compute(std::vector<float>&)) rather
 * than per-point pcl::Feature subclasses: the per-sample value is a single number that
 * IBSSample already carries (distance) or that one dot product gives (direction).
 *
 * Samples are counted, not weighted: the importance sampling (eq. 3.1-3.3) has already put more
 * samples where the IBS matters, which is how the thesis uses the weights.
 */
#include <pcl/ibs/point_types.h>

#include <pcl/pcl_base.h>
#include <pcl/point_cloud.h>

#include <Eigen/Core>

#include <cstddef>
#include <memory>
#include <vector>

namespace pcl {
namespace ibs {

/** Thesis 3.4.3: 10 bins for both the direction and the distance histogram. */
constexpr int kDirectionBins = 10;
constexpr int kDistanceBins = 10;

/**
 * Direction histogram: bins over [0, pi] of theta = angle(normal, up), normalised by the number
 * of samples counted (the sum is 1). The normals must point toward the reference object (the
 * IBSSample convention), so bin 0 means "the reference object is above" (normal = up) and the
 * last bin "the reference object is below". Swapping reference and other object flips every
 * normal: theta -> pi - theta, i.e. bin i <-> bin (bins - 1 - i) away from bin edges.
 * Bin k holds theta in [k pi / bins, (k + 1) pi / bins); theta = pi goes to the last bin.
 * Normals need not be unit length; samples with a zero or non-finite normal are skipped.
 */
class IBSDirectionEstimation : public pcl::PCLBase<IBSSample> {
public:
  using Ptr = std::shared_ptr<IBSDirectionEstimation>;
  using ConstPtr = std::shared_ptr<const IBSDirectionEstimation>;

  /** Scene up axis (default +z, as the thesis assumes); normalised when set. */
  void setUpAxis(const Eigen::Vector3f& up) { up_ = up; }
  const Eigen::Vector3f& getUpAxis() const { return up_; }

  void setNumberOfBins(int bins) { bins_ = bins; }
  int getNumberOfBins() const { return bins_; }

  /** On bad input (no cloud, bins < 1, zero/non-finite up axis, no usable sample) PCL_ERROR is
   * printed, histogram is NaN-filled (empty if bins < 1) and false returned. */
  bool compute(std::vector<float>& histogram);

private:
  Eigen::Vector3f up_ = Eigen::Vector3f::UnitZ();
  int bins_ = kDirectionBins;
};

/**
 * Distance histogram: bins over [0, max_distance) of the samples' `distance` field, normalised
 * by the number of samples counted (the sum is 1). The thesis sets max_distance = 0.5 x the
 * diagonal of the bounding box of the two objects: the caller sets that diagonal with
 * setDiagonal (see boundingBoxDiagonal below), or the range directly with setMaxDistance.
 * Bin k holds d in [k r / bins, (k + 1) r / bins). Values at or beyond the range are clamped
 * into the last bin (they are far-away IBS samples; dropping them would renormalise the rest
 * and hide that the pair is loosely related). Negative or non-finite distances are skipped.
 */
class IBSDistanceEstimation : public pcl::PCLBase<IBSSample> {
public:
  using Ptr = std::shared_ptr<IBSDistanceEstimation>;
  using ConstPtr = std::shared_ptr<const IBSDistanceEstimation>;

  /** Diagonal d of the two objects' bounding box; the range becomes [0, 0.5 d). */
  void setDiagonal(float diagonal) { max_distance_ = 0.5f * diagonal; }
  /** The range's upper end directly. */
  void setMaxDistance(float max_distance) { max_distance_ = max_distance; }
  float getMaxDistance() const { return max_distance_; }

  void setNumberOfBins(int bins) { bins_ = bins; }
  int getNumberOfBins() const { return bins_; }

  /** On bad input (no cloud, bins < 1, range not set or <= 0, no usable sample) PCL_ERROR is
   * printed, histogram is NaN-filled (empty if bins < 1) and false returned. */
  bool compute(std::vector<float>& histogram);

private:
  float max_distance_ = 0.f; ///< unset: the caller must give the objects' diagonal
  int bins_ = kDistanceBins;
};

/** Diagonal of the axis-aligned bounding box of the finite points of both clouds (0 if none):
 * the d of the distance range 0.5 d. Instantiated for pcl::PointXYZ, PointXYZL, PointNormal. */
template <typename PointT>
float boundingBoxDiagonal(const pcl::PointCloud<PointT>& a, const pcl::PointCloud<PointT>& b);

} // namespace ibs
} // namespace pcl
