#pragma once
/**
 * \file dynamic_time_warping.h
 * Dynamic time warping (thesis 5.4.2, after [Müller 2007], ch. 4) of two sequences given their
 * cost matrix: the warping path from (0, 0) to (n-1, m-1) with steps (1, 0), (0, 1), (1, 1) of
 * least total cost, by the recurrence D(i, j) = C(i, j) + min(D(i-1, j), D(i, j-1),
 * D(i-1, j-1)).
 *
 * The thesis takes "a similarity measure" from DTW and says nothing of normalising it; Müller's
 * DTW distance is the path's total cost, and that is the default. Normalising by the path's
 * length (the mean cost along it) is an option, because keyframe sequences differ in length
 * and a total favours short ones; which one retrieves better is for the retrieval evaluation to
 * say. Among paths of equal total cost the shortest is taken, so the length (and the normalised
 * distance) is a function of the costs alone: DTW of (X, Y) equals DTW of (Y, X) either way.
 */
#include <Eigen/Core>

#include <utility>
#include <vector>

namespace pcl {
namespace ibs {

struct DTWParameters {
  enum class Normalisation {
    None,      ///< the warping path's total cost (Müller's DTW distance)
    PathLength ///< the total divided by the number of cells on the path
  };
  Normalisation normalisation = Normalisation::None;
};

struct DTWResult {
  /** The total cost, or the mean per path cell (DTWParameters::normalisation). */
  double distance = 0.0;
  /** The total cost of the path. */
  double cost = 0.0;
  /** The path's cells (i, j), from (0, 0) to (n-1, m-1), each step (1, 0), (0, 1) or (1, 1). */
  std::vector<std::pair<std::size_t, std::size_t>> path;
};

/** DTW on an n x m cost matrix.
 * \throws std::invalid_argument for an empty matrix, or a cost that is negative or not finite
 * (naming the cell). */
DTWResult dynamicTimeWarping(const Eigen::MatrixXd& cost, const DTWParameters& params = {});

} // namespace ibs
} // namespace pcl
