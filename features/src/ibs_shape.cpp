#include <pcl/ibs/features/impl/ibs_shape.hpp>
#include <pcl/ibs/parallel_for.h>

#include <pcl/features/pfh_tools.h>

// Feature<IBSSample, ...> and PCLBase<IBSSample> are instantiated here for the custom point type
// (PCL precompiles them only for its own types). Feature's default initCompute (which
// pcl/features/feature.h defines inline, so every user TU instantiates it) creates a kd-tree or
// an organized search: their classes are instantiated here too, so users link without them.
#include <pcl/features/impl/feature.hpp>
#include <pcl/impl/pcl_base.hpp>
#include <pcl/kdtree/impl/kdtree_flann.hpp>
#include <pcl/search/impl/kdtree.hpp>
#include <pcl/search/impl/organized.hpp>
#include <pcl/search/impl/search.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

template class pcl::PCLBase<pcl::ibs::IBSSample>;
template class pcl::search::Search<pcl::ibs::IBSSample>;
template class pcl::search::KdTree<pcl::ibs::IBSSample>;
template class pcl::search::OrganizedNeighbor<pcl::ibs::IBSSample>;
template class pcl::KdTreeFLANN<pcl::ibs::IBSSample>;
template class pcl::Feature<pcl::ibs::IBSSample, pcl::PFHSignature125>;

// The whole-set shape descriptor needs xyz + normal only.
#define PCL_IBS_INSTANTIATE_SHAPE(T)                                                               \
  template void pcl::ibs::detail::packSamples<T>(const pcl::PointCloud<T>&, const pcl::Indices*,   \
                                                 pcl::ibs::detail::PackedSamples&);                \
  template class pcl::Feature<T, pcl::ibs::IBSShapeSignature250>;                                  \
  template class pcl::ibs::WholeSetFeature<T, pcl::ibs::IBSShapeSignature250>;                     \
  template class pcl::ibs::IBSShapeEstimation<T>;
PCL_IBS_INSTANTIATE_SHAPE(pcl::ibs::IBSSample)
PCL_IBS_INSTANTIATE_SHAPE(pcl::PointNormal)
PCL_IBS_INSTANTIATE_SHAPE(pcl::PointXYZRGBNormal)

namespace pcl {
namespace ibs {
namespace detail {

int pfhBin(float f1, float f2, float f3, int b) {
  // Same arithmetic as pcl::PFHEstimation::computePointPFHSignature (impl/pfh.hpp).
  static const float d_pi = 1.0f / (2.0f * static_cast<float>(M_PI));
  // Clamped before the cast to int (PCL clamps after), which gives the same bins for finite
  // features and keeps a NaN feature (non-unit normals can make acos fail) defined: bin 0.
  const double x[3] = {std::floor(b * ((f1 + M_PI) * d_pi)), std::floor(b * ((f2 + 1.0) * 0.5)),
                       std::floor(b * ((f3 + 1.0) * 0.5))};
  int h = 0;
  int p = 1;
  for (double v : x) {
    const int d = v >= 0.0 ? (v <= b - 1 ? static_cast<int>(v) : b - 1) : 0;
    h += p * d;
    p *= b;
  }
  return h;
}

namespace {

/** Runs work(t) for t = 0 .. stripes - 1 on `stripes` threads (stripe t handles items t, t +
 * stripes, ...: interleaving balances the load, since every item costs about the same, and each
 * stripe owns its buffers). */
template <typename Work>
void runStripes(unsigned stripes, const Work& work) {
  parallelFor(stripes, stripes, [&work](std::size_t t) { work(static_cast<unsigned>(t)); });
}

/** Stripes for `work_items` items: the requested threads (0 = all cores), at most one per item. */
unsigned stripesFor(unsigned threads, std::size_t work_items) {
  return static_cast<unsigned>(
      std::max<std::size_t>(1, std::min<std::size_t>(effectiveThreads(threads), work_items)));
}

/** |n . d| / |d| in double, as the tie test of pairFeatureHistogramsSymmetric needs it. */
inline double lineCosine(const Eigen::Vector4f& n, const Eigen::Vector4f& d, double inv_len) {
  return std::abs((static_cast<double>(n[0]) * d[0] + static_cast<double>(n[1]) * d[1] +
                   static_cast<double>(n[2]) * d[2]) *
                  inv_len);
}

} // namespace

void pairFeatureHistograms(const PackedSamples& queries, const PackedSamples& surface, int b,
                           unsigned threads, std::vector<float>& histograms,
                           std::vector<std::size_t>& valid) {
  const std::size_t nq = queries.points.size();
  const std::size_t ns = surface.points.size();
  const std::size_t bins = static_cast<std::size_t>(b) * b * b;
  histograms.assign(nq * bins, 0.f);
  valid.assign(nq, 0);
  if (nq == 0)
    return;

  threads = stripesFor(threads, nq);

  auto work = [&](unsigned t) {
    std::vector<std::size_t> counts(bins); // one allocation per thread, reused for every query
    for (std::size_t q = t; q < nq; q += threads) {
      float* row = &histograms[q * bins];
      if (!queries.finite[q]) {
        std::fill(row, row + bins, std::numeric_limits<float>::quiet_NaN());
        continue;
      }
      std::fill(counts.begin(), counts.end(), 0);
      const Eigen::Vector4f& p1 = queries.points[q];
      const Eigen::Vector4f& n1 = queries.normals[q];
      std::size_t n_valid = 0;
      float f1, f2, f3, f4;
      for (std::size_t s = 0; s < ns; ++s) {
        if (!surface.finite[s])
          continue;
        if (!pcl::computePairFeatures(p1, n1, surface.points[s], surface.normals[s], f1, f2, f3,
                                      f4))
          continue; // coincident (this includes the sample itself) or degenerate frame
        ++counts[pfhBin(f1, f2, f3, b)];
        ++n_valid;
      }
      valid[q] = n_valid;
      if (n_valid == 0) {
        std::fill(row, row + bins, std::numeric_limits<float>::quiet_NaN());
        continue;
      }
      const double inv = 1.0 / static_cast<double>(n_valid);
      for (std::size_t k = 0; k < bins; ++k)
        row[k] = static_cast<float>(static_cast<double>(counts[k]) * inv);
    }
  };

  runStripes(threads, work);
}

void pairFeatureHistogramsSymmetric(const PackedSamples& samples, int b, unsigned threads,
                                    std::vector<float>& histograms,
                                    std::vector<std::size_t>& valid) {
  const std::size_t n = samples.points.size();
  const std::size_t bins = static_cast<std::size_t>(b) * b * b;
  histograms.assign(n * bins, 0.f);
  valid.assign(n, 0);
  if (n == 0)
    return;
  threads = stripesFor(threads, n);
  // Each thread owns rows i = t, t + threads, ... and pairs (i, j > i); it counts into its own
  // n x bins matrix (pair (i, j) touches row j too), the matrices are summed afterwards.
  std::vector<std::vector<std::uint32_t>> counts(threads);
  std::vector<std::vector<std::uint32_t>> pairs(threads);
  constexpr double kTie = 1e-5;
  auto work = [&](unsigned t) {
    auto& c = counts[t];
    auto& v = pairs[t];
    c.assign(n * bins, 0);
    v.assign(n, 0);
    float f1, f2, f3, f4;
    for (std::size_t i = t; i < n; i += threads) {
      if (!samples.finite[i])
        continue;
      const Eigen::Vector4f& pi = samples.points[i];
      const Eigen::Vector4f& ni = samples.normals[i];
      std::uint32_t* ci = &c[i * bins];
      for (std::size_t j = i + 1; j < n; ++j) {
        if (!samples.finite[j])
          continue;
        const Eigen::Vector4f& pj = samples.points[j];
        const Eigen::Vector4f& nj = samples.normals[j];
        const Eigen::Vector4f d = pj - pi;
        const double len2 = static_cast<double>(d[0]) * d[0] + static_cast<double>(d[1]) * d[1] +
                            static_cast<double>(d[2]) * d[2];
        if (len2 == 0.0)
          continue; // coincident: computePairFeatures fails in both orders
        const double inv_len = 1.0 / std::sqrt(len2);
        const double ai = lineCosine(ni, d, inv_len), aj = lineCosine(nj, d, inv_len);
        const bool tie = std::abs(ai - aj) <= kTie || ai >= 1.0 - kTie || aj >= 1.0 - kTie;
        if (pcl::computePairFeatures(pi, ni, pj, nj, f1, f2, f3, f4)) {
          const int h = pfhBin(f1, f2, f3, b);
          ++ci[h];
          ++v[i];
          if (!tie) {
            ++c[j * bins + h];
            ++v[j];
          }
        }
        if (tie && pcl::computePairFeatures(pj, nj, pi, ni, f1, f2, f3, f4)) {
          ++c[j * bins + pfhBin(f1, f2, f3, b)];
          ++v[j];
        }
      }
    }
  };
  runStripes(threads, work);

  // Sum the per-thread counts and normalise, rows split over the threads again.
  auto reduce = [&](unsigned t) {
    for (std::size_t i = t; i < n; i += threads) {
      std::size_t total = 0;
      for (unsigned k = 0; k < counts.size(); ++k)
        total += pairs[k][i];
      valid[i] = total;
      float* row = &histograms[i * bins];
      if (total == 0) {
        std::fill(row, row + bins, std::numeric_limits<float>::quiet_NaN());
        continue;
      }
      const double inv = 1.0 / static_cast<double>(total);
      for (std::size_t h = 0; h < bins; ++h) {
        std::size_t sum = 0;
        for (unsigned k = 0; k < counts.size(); ++k)
          sum += counts[k][i * bins + h];
        row[h] = static_cast<float>(static_cast<double>(sum) * inv);
      }
    }
  };
  runStripes(threads, reduce);
}

} // namespace detail

std::size_t histogramMeanAndStd(const std::vector<float>& histograms, std::size_t bins,
                                const std::vector<std::size_t>& valid, std::vector<float>& out) {
  out.assign(2 * bins, std::numeric_limits<float>::quiet_NaN());
  const std::size_t rows = bins ? histograms.size() / bins : 0;
  std::vector<double> mean(bins, 0.0), var(bins, 0.0);
  std::size_t used = 0;
  for (std::size_t r = 0; r < rows; ++r) {
    if (r < valid.size() && valid[r] == 0)
      continue;
    ++used;
    for (std::size_t k = 0; k < bins; ++k)
      mean[k] += histograms[r * bins + k];
  }
  if (used == 0)
    return 0;
  for (auto& m : mean)
    m /= static_cast<double>(used);
  // Two passes: the std of identical histograms is exactly 0.
  for (std::size_t r = 0; r < rows; ++r) {
    if (r < valid.size() && valid[r] == 0)
      continue;
    for (std::size_t k = 0; k < bins; ++k) {
      const double d = histograms[r * bins + k] - mean[k];
      var[k] += d * d;
    }
  }
  for (std::size_t k = 0; k < bins; ++k) {
    out[k] = static_cast<float>(mean[k]);
    out[bins + k] = static_cast<float>(std::sqrt(var[k] / static_cast<double>(used)));
  }
  return used;
}

//////////////////////////////////////////////////////////////////////////////////////////////

IBSShapeHistogramEstimation::IBSShapeHistogramEstimation() {
  feature_name_ = "IBSShapeHistogramEstimation";
}

bool IBSShapeHistogramEstimation::initCompute() {
  if (!pcl::PCLBase<IBSSample>::initCompute()) {
    PCL_ERROR("[pcl::ibs::%s::initCompute] Init failed.\n", getClassName().c_str());
    return false;
  }
  if (input_->empty()) {
    PCL_ERROR("[pcl::ibs::%s::compute] input_ is empty!\n", getClassName().c_str());
    deinitCompute();
    return false;
  }
  if (!surface_) {
    fake_surface_ = true;
    surface_ = input_;
  }
  return true;
}

void IBSShapeHistogramEstimation::computeFeature(PointCloudOut& output) {
  detail::PackedSamples queries, surface;
  detail::packSamples(*input_, indices_.get(), queries);
  detail::packSamples(*surface_, nullptr, surface);
  std::vector<float> histograms;
  std::vector<std::size_t> valid;
  detail::pairFeatureHistograms(queries, surface, kShapeSubdivisions, threads_, histograms, valid);
  output.is_dense = true;
  for (std::size_t q = 0; q < queries.points.size(); ++q) {
    std::copy(histograms.begin() + q * 125, histograms.begin() + (q + 1) * 125,
              output[q].histogram);
    if (valid[q] == 0)
      output.is_dense = false;
  }
}

} // namespace ibs
} // namespace pcl
