#include <pcl/ibs/union_find.h>

#include <pcl/ibs/betti_numbers.h>

#include <algorithm>
#include <cstdint>

namespace pcl {
namespace ibs {

long eulerCharacteristic(const IBSMesh& ibs, const std::vector<std::size_t>& polygon_subset) {
  std::vector<char> used(ibs.vertices.size(), 0);
  std::vector<std::uint64_t> edges;
  for (const auto k : polygon_subset) {
    const auto& v = ibs.polygons[k].vertices;
    for (std::size_t i = 0; i < v.size(); ++i) {
      const std::uint64_t a = v[i], b = v[(i + 1) % v.size()];
      used[a] = 1;
      edges.push_back(std::min(a, b) << 32 | std::max(a, b));
    }
  }
  std::sort(edges.begin(), edges.end());
  const auto num_edges = std::unique(edges.begin(), edges.end()) - edges.begin();
  const auto num_vertices = std::count(used.begin(), used.end(), 1);
  return static_cast<long>(num_vertices) - static_cast<long>(num_edges) +
         static_cast<long>(polygon_subset.size());
}

int connectedComponents(const IBSMesh& ibs, const std::vector<std::size_t>& polygon_subset) {
  detail::UnionFind uf(ibs.vertices.size());
  std::vector<char> used(ibs.vertices.size(), 0);
  for (const auto k : polygon_subset) {
    const auto& v = ibs.polygons[k].vertices;
    for (std::size_t i = 0; i < v.size(); ++i) {
      used[v[i]] = 1;
      uf.unite(v[i], v[(i + 1) % v.size()]);
    }
  }
  int components = 0;
  for (std::uint32_t i = 0; i < used.size(); ++i)
    components += used[i] && uf.find(i) == i;
  return components;
}

BettiNumbers computeBettiNumbers(const IBSMesh& ibs,
                                 const std::vector<std::size_t>& polygon_subset) {
  BettiNumbers b;
  if (polygon_subset.empty())
    return b;
  // Complement regions of the subset: start from those of the whole IBS and open every face
  // that is not in the subset.
  std::vector<char> in_subset(ibs.size(), 0);
  for (const auto k : polygon_subset)
    in_subset[k] = 1;
  detail::UnionFind regions(static_cast<std::size_t>(ibs.num_regions));
  int merged = 0;
  for (std::size_t k = 0; k < ibs.size(); ++k) {
    if (in_subset[k])
      continue;
    const int ra = ibs.sample_region[ibs.info[k].sample_a];
    const int rb = ibs.sample_region[ibs.info[k].sample_b];
    if (ra >= 0 && rb >= 0)
      merged += regions.unite(static_cast<std::uint32_t>(ra), static_cast<std::uint32_t>(rb));
  }
  b.b2 = ibs.num_regions - merged - 1;
  b.b0 = connectedComponents(ibs, polygon_subset);
  b.b1 = static_cast<int>(b.b0 + b.b2 - eulerCharacteristic(ibs, polygon_subset));
  return b;
}

BettiNumbers computeBettiNumbers(const IBSMesh& ibs) {
  return computeBettiNumbers(ibs, ibs.allPolygons());
}

} // namespace ibs
} // namespace pcl
