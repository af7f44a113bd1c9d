#pragma once
/**
 * \file ibs_shape.h
 * Geometric shape of an IBS (thesis 3.4.3, "Geometric Shape of the IBS"): for every IBS sample,
 * the histogram of PCL's pair features (Rusu's PFH angles) between it and EVERY other sample;
 * the IBS is then described by the per-bin mean and per-bin standard deviation of that set of
 * histograms [Alexandre 2012]: 2 x b^3 = 250 floats for the thesis's b = 5.
 *
 * Two classes, because there are two kinds of output:
 *  - IBSShapeHistogramEstimation is a pcl::Feature: one pcl::PFHSignature125 per input sample (a
 *    per-point output, like pcl::PFHEstimation), where the "neighbourhood" of a sample is the
 *    whole search surface instead of a k / radius neighbourhood. Use it to look at or save the
 *    per-sample histograms (pcl_viewer's histogram view).
 *  - IBSShapeEstimation<PointInT> gives the whole-set descriptor: a pcl::Feature that emits one
 *    IBSShapeSignature250 for the whole input (like pcl::VFHEstimation), so b is the thesis's 5.
 *    It only needs xyz and a normal: instantiated for IBSSample, pcl::PointNormal and
 *    pcl::PointXYZRGBNormal (other types: define PCL_NO_PRECOMPILE).
 *
 * Conventions, taken from PCL so that a bin here means what it means in pcl::PFHEstimation:
 *  - pair features: pcl::computePairFeatures(p_i, n_i, p_j, n_j, f1, f2, f3, f4), with the
 *    described sample i passed first; f1 is the angle theta in [-pi, pi], f2 = alpha = v . n_j
 *    and f3 = phi = u . d / |d| in [-1, 1]; f4, the distance, is not used (as in PFH).
 *  - binning (impl/pfh.hpp): k1 = floor(b * (f1 + pi) / (2 pi)), k2 = floor(b * (f2 + 1) / 2),
 *    k3 = floor(b * (f3 + 1) / 2), each clamped to [0, b-1]; bin = k1 + b k2 + b^2 k3.
 *  - a pair for which computePairFeatures fails (coincident samples, or the offset parallel to
 *    the normal) is skipped, as PFHEstimation skips it. This also skips the sample itself.
 * Normalisation differs from PCL on purpose: PFHEstimation's histogram sums to 100; here each
 * per-sample histogram sums to 1 (it is divided by the number of valid pairs of that sample), so
 * the mean lies in [0, 1] and the std in [0, 0.5], the range the thesis scales features to
 * (4.1.2) before concatenation.
 *
 * A sample with no valid pair (non-finite, or all others coincide with it) gets a NaN histogram
 * (is_dense = false) and is left out of the mean and std.
 *
 * The normals must point toward the reference object (IBSSample's convention; see
 * orientToReference in relation_descriptor.h): flipping every normal changes the sign of f1 and
 * f3, so the shape descriptor of a w.r.t. b differs from that of b w.r.t. a.
 *
 * Cost: N (N - 1) ordered pair features for N samples (1e6 at N = 1000). IBSShapeEstimation
 * computes each unordered pair once (see pairFeatureHistogramsSymmetric: same result, bit for
 * bit, half the calls). The work is split over samples on setNumberOfThreads threads (core's
 * parallelFor; 0 = all cores); the inner loop works on packed position/normal arrays and
 * allocates nothing.
 */
#include <pcl/ibs/features/signature_types.h>
#include <pcl/ibs/features/whole_set_feature.h>
#include <pcl/ibs/point_types.h>

#include <pcl/features/feature.h>
#include <pcl/pcl_base.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <Eigen/Core>
#include <Eigen/StdVector>

#include <cstddef>
#include <memory>
#include <string>
#include <vector>

namespace pcl {
namespace ibs {

/** Subdivisions per angle (thesis 3.4.3: b = 5), fixed by IBSShapeSignature250 = 2 b^3 floats;
 * the pair loop in detail:: takes any b. */
constexpr int kShapeSubdivisions = 5;

namespace detail {

/** \brief 4-float vectors, aligned for Eigen. */
using AlignedVector4fs = std::vector<Eigen::Vector4f, Eigen::aligned_allocator<Eigen::Vector4f>>;

/** Positions (w = 0) and normals (w = 0) packed for the pair loop. */
struct PackedSamples {
  AlignedVector4fs points;  ///< positions, w = 0
  AlignedVector4fs normals; ///< unit normals, w = 0
  std::vector<char> finite; ///< 0 when the point or its normal is not finite
};

/** Pack cloud[indices] (all points when indices is null); PointT needs xyz and normal_x/y/z. */
template <typename PointT>
void packSamples(const pcl::PointCloud<PointT>& cloud, const pcl::Indices* indices,
                 PackedSamples& out);

/**
 * The core loop: for every query q, the normalised b^3-bin histogram of
 * computePairFeatures(query q, surface s) over all surface samples s. histograms is resized to
 * queries x b^3 (row-major); valid[q] = number of valid pairs of query q (its row is NaN if 0).
 */
void pairFeatureHistograms(const PackedSamples& queries, const PackedSamples& surface, int b,
                           unsigned threads, std::vector<float>& histograms,
                           std::vector<std::size_t>& valid);

/**
 * Same result as pairFeatureHistograms(samples, samples, ...), bit for bit, with about half the
 * computePairFeatures calls. computePairFeatures(p, q) and (q, p) agree exactly unless the two
 * normals make (numerically) the same angle with the line pq: it then takes the first argument
 * as the source in both calls. So each unordered pair is computed once and counted for both
 * samples, except near such ties (|n_p . d| and |n_q . d| within 1e-5, or either within 1e-5 of
 * 1), where both ordered calls are made.
 */
void pairFeatureHistogramsSymmetric(const PackedSamples& samples, int b, unsigned threads,
                                    std::vector<float>& histograms,
                                    std::vector<std::size_t>& valid);

/** The PFH bin of one pair-feature triplet, exactly as pcl::PFHEstimation bins it. */
int pfhBin(float f1, float f2, float f3, int b);

} // namespace detail

/**
 * Per-sample shape histograms: a pcl::Feature whose output point i is the 125-bin histogram of
 * pair features between input sample i and every sample of the search surface (the input
 * itself unless setSearchSurface was called). No search method and no k / radius are needed:
 * the neighbourhood is the whole surface by definition.
 */
class IBSShapeHistogramEstimation : public pcl::Feature<IBSSample, pcl::PFHSignature125> {
public:
  using Ptr = std::shared_ptr<IBSShapeHistogramEstimation>; ///< shared pointer
  using ConstPtr = std::shared_ptr<const IBSShapeHistogramEstimation>; ///< shared pointer to const
  using PointCloudOut = pcl::Feature<IBSSample, pcl::PFHSignature125>::PointCloudOut; ///< the output cloud type

  IBSShapeHistogramEstimation();

  /** Threads for the pair loop; 0 (default) = std::thread::hardware_concurrency(). */
  void setNumberOfThreads(unsigned threads) { threads_ = threads; }
  /** \brief The value set by setNumberOfThreads. \return it */
  unsigned getNumberOfThreads() const { return threads_; }

protected:
  /** PCLBase's checks plus a non-empty input; no search structure is built. */
  bool initCompute() override;
  /** \brief Computes the signatures (pcl::Feature). \param output the signatures */
  void computeFeature(PointCloudOut& output) override;

private:
  unsigned threads_ = 0;
};

/**
 * Whole-set shape descriptor of a sample set: one IBSShapeSignature250 = [mean_0 .. mean_124,
 * std_0 .. std_124] of the per-sample histograms (population std, i.e. divided by the number of
 * described samples). setIndices restricts the set (both the described samples and the samples
 * they are paired with). A set of fewer than 2 samples, or one in which no sample has a valid
 * pair (all coincide or are not finite), cannot be described: NaN point, is_dense = false.
 */
template <typename PointInT>
class IBSShapeEstimation : public WholeSetFeature<PointInT, IBSShapeSignature250> {
public:
  using Ptr = std::shared_ptr<IBSShapeEstimation<PointInT>>; ///< shared pointer
  using ConstPtr = std::shared_ptr<const IBSShapeEstimation<PointInT>>; ///< shared pointer to const
  using PointCloudOut = typename WholeSetFeature<PointInT, IBSShapeSignature250>::PointCloudOut; ///< the output cloud type

  IBSShapeEstimation() { this->feature_name_ = "IBSShapeEstimation"; }

  /** Threads for the pair loop; 0 (default) = std::thread::hardware_concurrency(). */
  void setNumberOfThreads(unsigned threads) { threads_ = threads; }
  /** \brief The value set by setNumberOfThreads. \return it */
  unsigned getNumberOfThreads() const { return threads_; }

  /** The per-sample histograms of the last compute (row-major, samples x 125, in indices
   * order; NaN rows for samples without a valid pair). */
  const std::vector<float>& getSampleHistograms() const { return histograms_; }

protected:
  void computeSignature(IBSShapeSignature250& signature) override;

private:
  unsigned threads_ = 0;
  std::vector<float> histograms_;
  std::vector<std::size_t> valid_;
  detail::PackedSamples packed_;
};

/**
 * Mean and population std per bin of a set of histograms (row-major, rows x bins), skipping
 * rows whose valid[row] is 0. Returns the number of rows used; out = [means, stds].
 */
std::size_t histogramMeanAndStd(const std::vector<float>& histograms, std::size_t bins,
                                const std::vector<std::size_t>& valid, std::vector<float>& out);

} // namespace ibs
} // namespace pcl

#ifdef PCL_NO_PRECOMPILE
#include <pcl/ibs/features/impl/ibs_shape.hpp>
#endif
