#include "blue_noise.h"

#include <pcl/ibs/parallel_for.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <queue>
#include <utility>

namespace pcl {
namespace ibs {
namespace blue_noise {
namespace {

/** The pool's points bucketed into cubic cells `radius` wide, so the points within `radius` of
 * any point are among those of its 27 surrounding cells. A pool is dense and even, so a cell
 * holds a few points and a search costs a few dozen distances (a kd-tree search costs more). */
class CellGrid {
public:
  CellGrid(const pcl::PointCloud<pcl::PointXYZ>& pool, float radius)
      : pool_(pool), radius_(radius) {
    for (const auto& p : pool)
      bounds_.extend(p.getVector3fMap());
    const Eigen::Array3f extent = bounds_.sizes().array() / radius + 1.f;
    cells_ = extent.floor().cast<std::int64_t>() + 1;
    sorted_.reserve(pool.size());
    for (std::size_t i = 0; i < pool.size(); ++i)
      sorted_.emplace_back(key(cell(pool[i].getVector3fMap())), i);
    std::sort(sorted_.begin(), sorted_.end()); // by cell, then by index
  }

  /** f(j, squared distance) for every pool point j within the radius of p (p's own index too,
   * if p is a pool point). */
  template <typename Function>
  void forEachNear(const Eigen::Vector3f& p, Function&& f) const {
    const Eigen::Array3i c = cell(p);
    const float r2 = radius_ * radius_;
    for (int dx = -1; dx <= 1; ++dx)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dz = -1; dz <= 1; ++dz) {
          const Eigen::Array3i n = c + Eigen::Array3i(dx, dy, dz);
          if ((n < 0).any() || (n.cast<std::int64_t>() >= cells_).any())
            continue;
          const std::int64_t k = key(n);
          auto it =
              std::lower_bound(sorted_.begin(), sorted_.end(), std::make_pair(k, std::size_t{0}));
          for (; it != sorted_.end() && it->first == k; ++it) {
            const float d2 = (pool_[it->second].getVector3fMap() - p).squaredNorm();
            if (d2 < r2)
              f(it->second, d2);
          }
        }
  }

private:
  Eigen::Array3i cell(const Eigen::Vector3f& p) const {
    return ((p - bounds_.min()).array() / radius_).floor().cast<int>();
  }
  std::int64_t key(const Eigen::Array3i& c) const {
    return (c.x() * cells_.y() + c.y()) * cells_.z() + c.z();
  }

  const pcl::PointCloud<pcl::PointXYZ>& pool_;
  float radius_;
  Eigen::AlignedBox3f bounds_;
  Eigen::Array<std::int64_t, 3, 1> cells_;
  std::vector<std::pair<std::int64_t, std::size_t>> sorted_;
};

} // namespace

std::vector<std::size_t> dartThrowing(const pcl::PointCloud<pcl::PointXYZ>::ConstPtr& pool,
                                      float radius) {
  const CellGrid grid(*pool, radius);
  std::vector<bool> blocked(pool->size(), false);
  std::vector<std::size_t> kept;
  for (std::size_t i = 0; i < pool->size(); ++i) {
    if (blocked[i])
      continue;
    kept.push_back(i);
    grid.forEachNear((*pool)[i].getVector3fMap(), [&](std::size_t j, float) { blocked[j] = true; });
  }
  return kept;
}

double packingRadius(double volume, std::size_t count) {
  return std::cbrt(volume / (4.0 * std::sqrt(2.0) * static_cast<double>(count)));
}

std::vector<std::size_t> eliminateToCount(const pcl::PointCloud<pcl::PointXYZ>::ConstPtr& pool,
                                          std::size_t count, double volume, unsigned threads) {
  const std::size_t n = pool->size();
  const double reach = 2.0 * packingRadius(volume, count);
  const CellGrid grid(*pool, static_cast<float>(reach));
  struct Neighbour {
    std::size_t index;
    double weight;
  };
  std::vector<std::vector<Neighbour>> neighbours(n);
  std::vector<double> crowding(n, 0.0);
  // Blocks of consecutive points per job: threads writing neighbouring entries of crowding
  // would share cache lines.
  const std::size_t block = 256;
  parallelFor((n + block - 1) / block, threads, [&](std::size_t b) { // the grid is read-only
    for (std::size_t i = b * block; i < std::min(n, (b + 1) * block); ++i)
      grid.forEachNear((*pool)[i].getVector3fMap(), [&](std::size_t j, float d2) {
        if (j == i)
          return;
        const double t = 1.0 - std::min(std::sqrt(d2) / reach, 1.0);
        const double t2 = t * t, t4 = t2 * t2, w = t4 * t4; // t^8 without std::pow's cost
        neighbours[i].push_back({j, w});
        crowding[i] += w;
      });
  });
  // A max-heap with lazy updates: a point's entry is current while its weight matches.
  std::priority_queue<std::pair<double, std::size_t>> heap;
  for (std::size_t i = 0; i < n; ++i)
    heap.emplace(crowding[i], i);
  std::vector<bool> removed(n, false);
  for (std::size_t left = n; left > count && !heap.empty();) {
    const auto [w, i] = heap.top();
    heap.pop();
    if (removed[i] || w != crowding[i])
      continue;
    removed[i] = true;
    --left;
    for (const auto& [j, weight] : neighbours[i]) {
      if (removed[j])
        continue;
      crowding[j] -= weight;
      heap.emplace(crowding[j], j);
    }
  }
  std::vector<std::size_t> kept;
  kept.reserve(count);
  for (std::size_t i = 0; i < n; ++i)
    if (!removed[i])
      kept.push_back(i);
  return kept;
}

} // namespace blue_noise
} // namespace ibs
} // namespace pcl
