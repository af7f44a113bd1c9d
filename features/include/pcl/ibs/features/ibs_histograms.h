#pragma once
/**
 * \file ibs_histograms.h
 * The two scalar-per-sample features of an IBS sample set (thesis 3.4.3): the direction of the
 * IBS normals with respect to the scene's up axis, and the distance between the IBS and the
 * objects. Each is one normalised histogram per object pair, so the estimators are whole-set
 * pcl::Features that emit one signature point (see whole_set_feature.h; setIndices restricts
 * the set).
 *
 * Point types: the direction needs only a normal, so it is instantiated for IBSSample,
 * pcl::PointNormal and pcl::PointXYZRGBNormal. The distance needs a per-sample distance to the
 * objects, which no PCL point type carries (it comes from the IBS construction, thesis 3.4.2):
 * it reads a field named `distance` and is instantiated for IBSSample only; a user type with
 * such a member works with PCL_NO_PRECOMPILE.
 *
 * Samples are counted, not weighted: the importance sampling (eq. 3.1-3.3) has already put more
 * samples where the IBS matters, which is how the thesis uses the weights.
 */
#include <pcl/ibs/features/signature_types.h>
#include <pcl/ibs/features/whole_set_feature.h>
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
constexpr int kDirectionBins = IBSDirectionSignature10::descriptorSize();
/** \brief Bins of the distance histogram (thesis 3.4.3). */
constexpr int kDistanceBins = IBSDistanceSignature10::descriptorSize();

namespace detail {
/** Bin of value in [0, range) split into `bins`, clamped to [0, bins - 1]. */
int histogramBin(double value, double range, int bins);
/** histogram[k] = counts[k] / used; false (histogram untouched) if used == 0. */
bool normaliseCounts(const std::vector<std::size_t>& counts, std::size_t used, float* histogram);
} // namespace detail

/**
 * Direction histogram: bins over [0, pi] of theta = angle(normal, up), normalised by the number
 * of samples counted (the sum is 1). The normals must point toward the reference object (the
 * IBSSample convention), so bin 0 means "the reference object is above" (normal = up) and the
 * last bin "the reference object is below". Swapping reference and other object flips every
 * normal: theta -> pi - theta, i.e. bin i <-> bin (bins - 1 - i) away from bin edges.
 * Bin k holds theta in [k pi / bins, (k + 1) pi / bins); theta = pi goes to the last bin.
 * Normals need not be unit length; samples with a zero or non-finite normal are skipped.
 */
template <typename PointInT>
class IBSDirectionEstimation : public WholeSetFeature<PointInT, IBSDirectionSignature10> {
public:
  using Ptr = std::shared_ptr<IBSDirectionEstimation<PointInT>>; ///< shared pointer
  using ConstPtr = std::shared_ptr<const IBSDirectionEstimation<PointInT>>; ///< shared pointer to const
  using PointCloudOut = typename WholeSetFeature<PointInT, IBSDirectionSignature10>::PointCloudOut; ///< the output cloud type

  IBSDirectionEstimation() { this->feature_name_ = "IBSDirectionEstimation"; }

  /** Scene up axis (default +z, as the thesis assumes); normalised on use. A zero or non-finite
   * axis is bad input (empty output). */
  void setUpAxis(const Eigen::Vector3f& up) { up_ = up; }
  /** \brief The value set by setUpAxis. \return it */
  const Eigen::Vector3f& getUpAxis() const { return up_; }

protected:
  /** \brief Checks the inputs before computing (pcl::Feature). \return false, with a reason, when they cannot be described */
  bool initCompute() override;
  /** NaN if no sample has a usable normal. */
  void computeSignature(IBSDirectionSignature10& signature) override;

private:
  Eigen::Vector3f up_ = Eigen::Vector3f::UnitZ();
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
template <typename PointInT>
class IBSDistanceEstimation : public WholeSetFeature<PointInT, IBSDistanceSignature10> {
public:
  using Ptr = std::shared_ptr<IBSDistanceEstimation<PointInT>>; ///< shared pointer
  using ConstPtr = std::shared_ptr<const IBSDistanceEstimation<PointInT>>; ///< shared pointer to const
  using PointCloudOut = typename WholeSetFeature<PointInT, IBSDistanceSignature10>::PointCloudOut; ///< the output cloud type

  IBSDistanceEstimation() { this->feature_name_ = "IBSDistanceEstimation"; }

  /** Diagonal d of the two objects' bounding box; the range becomes [0, 0.5 d). */
  void setDiagonal(float diagonal) { max_distance_ = 0.5f * diagonal; }
  /** The range's upper end directly. Unset, zero or non-finite is bad input (empty output). */
  void setMaxDistance(float max_distance) { max_distance_ = max_distance; }
  /** \brief The value set by setMaxDistance. \return it */
  float getMaxDistance() const { return max_distance_; }

protected:
  /** \brief Checks the inputs before computing (pcl::Feature). \return false, with a reason, when they cannot be described */
  bool initCompute() override;
  /** NaN if no sample has a finite, non-negative distance. */
  void computeSignature(IBSDistanceSignature10& signature) override;

private:
  float max_distance_ = 0.f; ///< unset: the caller must give the objects' diagonal
};

/** Diagonal of the axis-aligned bounding box of the finite points of both clouds (0 if none):
 * the d of the distance range 0.5 d. Instantiated for pcl::PointXYZ, PointXYZL, PointNormal. */
template <typename PointT>
float boundingBoxDiagonal(const pcl::PointCloud<PointT>& a, const pcl::PointCloud<PointT>& b);

} // namespace ibs
} // namespace pcl

#ifdef PCL_NO_PRECOMPILE
#include <pcl/ibs/features/impl/ibs_histograms.hpp>
#endif
