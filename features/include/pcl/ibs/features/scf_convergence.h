#pragma once
/**
 * \file scf_convergence.h
 * How the shape coverage feature converges with its ray grid's bandwidth (thesis fig. 6.12):
 * the SCF of query points at bandwidths B = min, min + step, ... up to a benchmark bandwidth,
 * and per dimension the mean |SCF_B - SCF_benchmark| over the points, to choose B with the
 * figures in hand.
 */
#include <pcl/ibs/features/shape_coverage.h>
#include <pcl/ibs/progress.h>

#include <Eigen/Core>

#include <vector>

namespace pcl {
namespace ibs {

/** \brief The bandwidths compared. */
struct SCFConvergenceParameters {
  int max_bands = 40; ///< the benchmark bandwidth (the thesis's 40)
  int min_bands = 4;  ///< the first bandwidth compared (no smaller than the degrees)
  int step = 2;       ///< between bandwidths
};

/** \brief The differences per bandwidth. */
struct SCFConvergence {
  std::vector<int> bands; ///< the bandwidths compared, ascending, the benchmark last
  /** Per bandwidth, per signature dimension, the mean |SCF_B - SCF_benchmark| over the points
   * that have a signature at both (zero for the benchmark itself). */
  std::vector<Eigen::VectorXd> mean_difference;
  /** The largest value of any dimension at the benchmark: the thesis's "feature value range". */
  double value_range = 0.0;
};

/** \brief Computes the SCF at every bandwidth and compares it with the benchmark's.
 * \param[in,out] engine the SCF with its objects set (setObjects); its parameters are replaced
 * \param[in] points the query points
 * \param[in] scf the SCF parameters but the bandwidth (degrees, variant, pole, threads)
 * \param[in] params the bandwidths
 * \param[in] progress called with (bandwidths done, bandwidths in all); 1 after the benchmark
 * \return the differences.
 * \throws std::runtime_error with the engine's reason if a bandwidth cannot be computed, or on
 * bandwidths out of order. */
SCFConvergence scfBandConvergence(ShapeCoverage& engine, const ShapeCoverage::Points& points,
                                  SCFParameters scf, const SCFConvergenceParameters& params = {},
                                  const ProgressCallback& progress = {});

} // namespace ibs
} // namespace pcl
