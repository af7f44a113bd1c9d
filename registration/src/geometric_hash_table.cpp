#include <pcl/ibs/registration/geometric_hash_table.h>

#include <algorithm>
#include <cmath>

namespace pcl {
namespace ibs {

namespace {
constexpr std::int64_t kKeyOffset = 1 << 20; // 21 bits per axis, signed cells shifted to >= 0
}

bool GeometricHashTable::key(const Eigen::Vector3f& c, std::uint64_t& key) const {
  if (!(c.squaredNorm() <= quantisation_.radius * quantisation_.radius))
    return false;
  key = 0;
  for (int axis = 0; axis < 3; ++axis) {
    const auto cell = static_cast<std::int64_t>(std::floor(c[axis] / quantisation_.bin_size));
    key = (key << 21) | static_cast<std::uint64_t>(cell + kKeyOffset);
  }
  return true;
}

void GeometricHashTable::build(const std::vector<Eigen::Vector3f>& points,
                               std::vector<SimilarityBasis> bases,
                               const HashQuantisation& quantisation) {
  bases_ = std::move(bases);
  quantisation_ = quantisation;
  entries_.clear();
  bins_.clear();
  std::vector<std::pair<std::uint64_t, Entry>> keyed;
  for (std::size_t b = 0; b < bases_.size(); ++b)
    for (std::size_t p = 0; p < points.size(); ++p) {
      // A basis's own vertices sit at fixed frame coordinates: they would vote for every basis
      // of the same shape and tell nothing.
      const auto& v = bases_[b].vertices;
      if (static_cast<int>(p) == v[0] || static_cast<int>(p) == v[1] || static_cast<int>(p) == v[2])
        continue;
      std::uint64_t k;
      if (points[p].allFinite() && key(bases_[b].toFrame(points[p]), k))
        keyed.push_back({k, Entry{static_cast<std::uint32_t>(b), static_cast<std::uint32_t>(p)}});
    }
  std::sort(keyed.begin(), keyed.end(),
            [](const auto& a, const auto& b) { return a.first < b.first; });
  entries_.reserve(keyed.size());
  for (std::size_t begin = 0; begin < keyed.size();) {
    std::size_t end = begin;
    while (end < keyed.size() && keyed[end].first == keyed[begin].first)
      entries_.push_back(keyed[end++].second);
    bins_[keyed[begin].first] = {static_cast<std::uint32_t>(begin),
                                 static_cast<std::uint32_t>(end)};
    begin = end;
  }
}

std::pair<const GeometricHashTable::Entry*, const GeometricHashTable::Entry*>
GeometricHashTable::bin(std::uint64_t key) const {
  const auto it = bins_.find(key);
  if (it == bins_.end())
    return {nullptr, nullptr};
  return {entries_.data() + it->second.first, entries_.data() + it->second.second};
}

} // namespace ibs
} // namespace pcl
