#include <pcl/ibs/motion/dynamic_time_warping.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>

namespace pcl {
namespace ibs {

DTWResult dynamicTimeWarping(const Eigen::MatrixXd& cost, const DTWParameters& params) {
  const Eigen::Index n = cost.rows(), m = cost.cols();
  if (n == 0 || m == 0)
    throw std::invalid_argument("DTW: empty sequence (cost matrix " + std::to_string(n) + " x " +
                                std::to_string(m) + ")");
  for (Eigen::Index i = 0; i < n; ++i)
    for (Eigen::Index j = 0; j < m; ++j)
      if (!std::isfinite(cost(i, j)) || cost(i, j) < 0.0)
        throw std::invalid_argument("DTW: cost (" + std::to_string(i) + ", " + std::to_string(j) +
                                    ") is " + std::to_string(cost(i, j)) +
                                    " (must be finite and not negative)");
  // Accumulated cost D and path length L; a path's (D, L) compared in that order, so equal costs
  // go to the shorter path. step: 0 diagonal, 1 from (i-1, j), 2 from (i, j-1).
  Eigen::MatrixXd D(n, m);
  Eigen::Matrix<std::int64_t, Eigen::Dynamic, Eigen::Dynamic> L(n, m);
  Eigen::Matrix<std::uint8_t, Eigen::Dynamic, Eigen::Dynamic> step(n, m);
  for (Eigen::Index i = 0; i < n; ++i)
    for (Eigen::Index j = 0; j < m; ++j) {
      if (i == 0 && j == 0) {
        D(0, 0) = cost(0, 0);
        L(0, 0) = 1;
        continue;
      }
      // Candidates in the order ties are broken: diagonal, then (i-1, j), then (i, j-1).
      const Eigen::Index from[3][2] = {{i - 1, j - 1}, {i - 1, j}, {i, j - 1}};
      int best = -1;
      for (int k = 0; k < 3; ++k) {
        const Eigen::Index a = from[k][0], b = from[k][1];
        if (a < 0 || b < 0)
          continue;
        if (best < 0) {
          best = k;
          continue;
        }
        const Eigen::Index p = from[best][0], q = from[best][1];
        if (D(a, b) < D(p, q) || (D(a, b) == D(p, q) && L(a, b) < L(p, q)))
          best = k;
      }
      const Eigen::Index p = from[best][0], q = from[best][1];
      D(i, j) = cost(i, j) + D(p, q);
      L(i, j) = L(p, q) + 1;
      step(i, j) = static_cast<std::uint8_t>(best);
    }
  DTWResult out;
  out.cost = D(n - 1, m - 1);
  out.distance = params.normalisation == DTWParameters::Normalisation::PathLength
                     ? out.cost / static_cast<double>(L(n - 1, m - 1))
                     : out.cost;
  Eigen::Index i = n - 1, j = m - 1;
  out.path.emplace_back(i, j);
  while (i > 0 || j > 0) {
    const int s = step(i, j);
    if (s != 2)
      --i;
    if (s != 1)
      --j;
    out.path.emplace_back(i, j);
  }
  std::reverse(out.path.begin(), out.path.end());
  return out;
}

} // namespace ibs
} // namespace pcl
