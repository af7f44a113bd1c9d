#include "query_points.h"

#include <cmath>

namespace pcl_ibs_test {

QueryPoints shellAround(const Eigen::Vector3f& lo, const Eigen::Vector3f& hi, std::size_t n) {
  QueryPoints points;
  const Eigen::Vector3f c = 0.5f * (lo + hi), h = 0.5f * (hi - lo);
  for (std::size_t i = 0; i < n; ++i) {
    const double u = (i + 0.5) / n, a = 2.399963229728653 * i; // golden angle
    const double r = std::sqrt(1 - (2 * u - 1) * (2 * u - 1));
    const Eigen::Vector3f d(static_cast<float>(r * std::cos(a)),
                            static_cast<float>(r * std::sin(a)), static_cast<float>(2 * u - 1));
    // Scaled to the box's surface along d (max-norm 1), then 10-40 % beyond it.
    const float reach = 1.1f + 0.3f * static_cast<float>((i * 7) % 10) / 10.f;
    points.push_back(c + reach * d.cwiseProduct(h) / d.cwiseAbs().maxCoeff());
  }
  return points;
}

} // namespace pcl_ibs_test
