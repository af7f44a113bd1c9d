#pragma once
/**
 * \file band_curves.h
 * The picture of the SCF's convergence with its bandwidth (thesis fig. 6.12): per signature
 * dimension, the mean difference from the benchmark bandwidth's SCF over the bandwidths.
 */
#include <Eigen/Core>

#include <string>
#include <vector>

namespace pcl {
namespace ibs {

/** \brief Draws one curve per dimension over the bandwidths into a PNG (900 x 560).
 * \param[in] bands the bandwidths, ascending (SCFConvergence::bands)
 * \param[in] diff per bandwidth, per dimension, the difference (SCFConvergence::mean_difference)
 * \param[in] title over the plot
 * \param[in] png the file
 * \throws std::runtime_error (one line) if it cannot be written. */
void writeBandCurves(const std::vector<int>& bands, const std::vector<Eigen::VectorXd>& diff,
                     const std::string& title, const std::string& png);

} // namespace ibs
} // namespace pcl
