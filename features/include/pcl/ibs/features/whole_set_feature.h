#pragma once
/**
 * \file whole_set_feature.h
 * The pcl::Feature frame shared by the descriptors of a whole sample set (one IBS(a, b)): like
 * pcl::VFHEstimation they emit ONE point describing input[indices] (setIndices restricts the
 * set), and need no search method or k / radius (the "neighbourhood" is the whole set). The
 * search surface is not used.
 *
 * Two kinds of failure, as in PCL:
 *  - bad input (no cloud, an empty cloud or empty indices, an invalid parameter): PCL_ERROR,
 *    the output is empty (width = height = 0);
 *  - a valid input that cannot be described (e.g. every sample coincides): the output is one
 *    point filled with NaN and is_dense = false.
 * Either way getFailureReason() says why; it is empty after a successful compute. is_dense is
 * true exactly when the output point is finite.
 */
#include <pcl/features/feature.h>
#include <pcl/point_cloud.h>

#include <string>

namespace pcl {
namespace ibs {

/** \brief A pcl::Feature that describes its whole input (indices) as one output point, as
 * pcl::VFHEstimation does. \tparam PointInT input type \tparam PointOutT signature type */
template <typename PointInT, typename PointOutT>
class WholeSetFeature : public pcl::Feature<PointInT, PointOutT> {
public:
  using PointCloudOut = typename pcl::Feature<PointInT, PointOutT>::PointCloudOut; ///< the output cloud type

  /** One point describing input[indices] (or empty output on bad input; see the file comment).
   * Hides pcl::Feature::compute, as VFHEstimation::compute does, so that the output is not first
   * resized to one point per input index. */
  void compute(PointCloudOut& output);

  /** Why the last compute gave an empty or NaN output; empty if it succeeded. */
  const std::string& getFailureReason() const { return failure_reason_; }

protected:
  using pcl::Feature<PointInT, PointOutT>::input_;
  using pcl::Feature<PointInT, PointOutT>::indices_;
  using pcl::Feature<PointInT, PointOutT>::getClassName;

  /** PCLBase's checks (input, indices) plus a non-empty set; no search structure is built.
   * Derived classes add their parameter checks and call reject() on failure. */
  bool initCompute() override;

  /** Frames the output as one point and calls computeSignature on it. */
  void computeFeature(PointCloudOut& output) final;

  /** Fill `signature` (preset to NaN). Report a set that cannot be described with reject() and
   * leave the signature (or the parts that could not be computed) NaN. */
  virtual void computeSignature(PointOutT& signature) = 0;

  /** PCL_ERROR "[pcl::ibs::<class>::compute] <why>" and addFailureReason(why). */
  void reject(const std::string& why);
  /** Append `why` to getFailureReason() without printing (for a failure already reported by
   * the component that found it). */
  void addFailureReason(const std::string& why);

private:
  std::string failure_reason_;
};

} // namespace ibs
} // namespace pcl

#ifdef PCL_NO_PRECOMPILE
#include <pcl/ibs/features/impl/whole_set_feature.hpp>
#endif
