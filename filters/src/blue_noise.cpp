#include "blue_noise.h"

#include <pcl/ibs/parallel_for.h>
#include <pcl/kdtree/kdtree_flann.h>

#include <cmath>
#include <queue>
#include <utility>

namespace pcl {
namespace ibs {
namespace blue_noise {

std::vector<std::size_t> dartThrowing(const pcl::PointCloud<pcl::PointXYZ>::ConstPtr& pool,
                                      float radius) {
  pcl::KdTreeFLANN<pcl::PointXYZ> tree;
  tree.setInputCloud(pool);
  std::vector<bool> blocked(pool->size(), false);
  std::vector<std::size_t> kept;
  pcl::Indices near;
  std::vector<float> d2;
  for (std::size_t i = 0; i < pool->size(); ++i) {
    if (blocked[i])
      continue;
    kept.push_back(i);
    tree.radiusSearch((*pool)[i], radius, near, d2);
    for (const auto j : near)
      blocked[j] = true;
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
  pcl::KdTreeFLANN<pcl::PointXYZ> tree;
  tree.setInputCloud(pool);
  std::vector<pcl::Indices> neighbours(n);
  std::vector<std::vector<double>> weights(n);
  std::vector<double> crowding(n, 0.0);
  parallelFor(n, threads, [&](std::size_t i) { // the tree is read-only: safe to share
    std::vector<float> d2;
    tree.radiusSearch((*pool)[i], static_cast<float>(reach), neighbours[i], d2);
    weights[i].resize(neighbours[i].size());
    for (std::size_t k = 0; k < neighbours[i].size(); ++k) {
      const double w = std::pow(1.0 - std::min(std::sqrt(d2[k]) / reach, 1.0), 8);
      weights[i][k] = neighbours[i][k] == static_cast<int>(i) ? 0.0 : w;
      crowding[i] += weights[i][k];
    }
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
    for (std::size_t k = 0; k < neighbours[i].size(); ++k) {
      const auto j = static_cast<std::size_t>(neighbours[i][k]);
      if (removed[j] || weights[i][k] == 0.0)
        continue;
      crowding[j] -= weights[i][k];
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
