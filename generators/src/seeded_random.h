#pragma once
// The pair generator's random numbers: raw std::mt19937 output only (no std distributions, whose
// algorithms the standard leaves to the library), so a seed gives the same data everywhere.
#include <cmath>
#include <cstdint>
#include <random>

namespace pcl {
namespace ibs {
namespace pair_generator {

constexpr float kPi = 3.14159265358979323846f;

class Rng {
public:
  explicit Rng(unsigned seed) : g_(seed) {}
  /** Uniform in [lo, hi) from the top 24 bits of one draw (a float's mantissa). */
  float uni(float lo, float hi) {
    const double u = static_cast<double>(g_() >> 8) / static_cast<double>(1u << 24);
    return static_cast<float>(lo + (hi - lo) * u);
  }
  /** 0 .. n-1. */
  int pick(int n) { return static_cast<int>(g_() % static_cast<std::uint32_t>(n)); }
  bool coin(float p = 0.5f) { return uni(0, 1) < p; }
  float angle() { return uni(0, 2 * kPi); }
  /** Size factor x0.5 .. x2, log-uniform. */
  float scale() { return std::exp(uni(std::log(0.5f), std::log(2.0f))); }

private:
  std::mt19937 g_;
};

} // namespace pair_generator
} // namespace ibs
} // namespace pcl
