#include <pcl/ibs/filters/triangle_sampling.h>

#include <algorithm>
#include <cmath>

namespace pcl {
namespace ibs {
namespace triangle_sampling {

bool verticesInRange(const pcl::Vertices& polygon, std::size_t vertex_count) {
  return std::all_of(polygon.vertices.begin(), polygon.vertices.end(), [&](pcl::index_t i) {
    return i >= 0 && static_cast<std::size_t>(i) < vertex_count;
  });
}

SystematicAllocation::SystematicAllocation(std::mt19937& rng, Offsets offsets)
    : rng_(rng), offsets_(offsets), offset_(unit_(rng_)), next_slot_(offset_) {}

std::uint64_t SystematicAllocation::next(double cumulative, std::uint64_t capacity) {
  std::uint64_t count = carry_;
  while (next_slot_ < cumulative) {
    ++count;
    if (offsets_ == Offsets::kPerSlot)
      offset_ = unit_(rng_);
    next_slot_ = static_cast<double>(++slot_) + offset_;
  }
  carry_ = count > capacity ? count - capacity : 0;
  return count - carry_;
}

Eigen::Vector3d uniformPointInTriangle(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                                       const Eigen::Vector3d& c, double u1, double u2) {
  const double r = std::sqrt(u1);
  return (1.0 - r) * a + r * (1.0 - u2) * b + r * u2 * c;
}

// Grid point (i, j) is a + i/k (b - a) + j/k (c - a). Row j (0 <= j < k) is the strip between
// grid lines j and j+1: k - j "up" triangles (i,j),(i+1,j),(i,j+1) interleaved with k - j - 1
// "down" triangles (i+1,j),(i+1,j+1),(i,j+1), 2(k - j) - 1 in all, so row j starts at
// j (2k - j). Consecutive indices are neighbours, which is what makes systematic selection
// spread evenly.
Eigen::Vector3d subTriangleCentroid(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                                    const Eigen::Vector3d& c, std::uint64_t k, std::uint64_t idx) {
  const auto start = [k](std::uint64_t j) { return j * (2 * k - j); };
  auto j = static_cast<std::uint64_t>(
      std::floor(static_cast<double>(k) - std::sqrt(static_cast<double>(k * k - idx))));
  j = std::min(j, k - 1);
  // The square root may be off by one for large k; settle it in integers.
  while (j > 0 && start(j) > idx)
    --j;
  while (j + 1 < k && start(j + 1) <= idx)
    ++j;
  const std::uint64_t q = idx - start(j);
  const std::uint64_t i = q / 2;
  const double off = (q % 2 == 0) ? 1.0 / 3.0 : 2.0 / 3.0; // up : down triangle
  const double s = (static_cast<double>(i) + off) / static_cast<double>(k);
  const double r = (static_cast<double>(j) + off) / static_cast<double>(k);
  return a + s * (b - a) + r * (c - a);
}

} // namespace triangle_sampling
} // namespace ibs
} // namespace pcl
