#pragma once
// A hash of exact coordinates, for sets of places compared with ==: core's parallel relabel of
// CGAL vertices (double) and the refinement's carried-over Voronoi vertices (float). Private to
// core.
#include <array>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <type_traits>

namespace pcl {
namespace ibs {
namespace detail {

/**
 * Hashes an array of N floating-point coordinates by their bits. -0.0 and 0.0 compare equal, so
 * they must hash alike (an unordered container requires it): adding 0.0 turns -0.0 into 0.0.
 */
template <typename Scalar, std::size_t N>
struct ExactPlaceHash {
  static_assert(std::is_floating_point<Scalar>::value, "a place has floating-point coordinates");
  using Bits = std::conditional_t<sizeof(Scalar) == 8, std::uint64_t, std::uint32_t>;
  static_assert(sizeof(Bits) == sizeof(Scalar), "float or double coordinates");

  std::size_t operator()(const std::array<Scalar, N>& p) const {
    std::size_t h = 0;
    for (const Scalar c : p) {
      const Scalar folded = c + Scalar(0);
      Bits bits;
      std::memcpy(&bits, &folded, sizeof bits);
      h = h * 0x9E3779B97F4A7C15ull + static_cast<std::size_t>(bits);
    }
    return h ^ (h >> 29);
  }
};

} // namespace detail
} // namespace ibs
} // namespace pcl
