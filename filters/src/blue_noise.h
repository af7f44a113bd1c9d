#pragma once
// Blue-noise subsets of a dense pool of candidate points (the open-space sampler's two ways to
// spread points evenly over a region it can only test point by point).
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <cstddef>
#include <vector>

namespace pcl {
namespace ibs {
namespace blue_noise {

/** Poisson-disk dart throwing over the pool in its order (random for a uniform random pool):
 * a point is kept unless a kept point lies within `radius`. Indices into pool, ascending. */
std::vector<std::size_t> dartThrowing(const pcl::PointCloud<pcl::PointXYZ>::ConstPtr& pool,
                                      float radius);

/** Weighted sample elimination (Yuksel, "Sample Elimination for Generating Poisson Disk Sample
 * Sets", Eurographics 2015): exactly `count` points of the pool (count <= pool size), removing
 * one at a time the point most crowded by its neighbours within 2 r_max, weight
 * (1 - d / 2 r_max)^8, where r_max = cbrt(volume / (4 sqrt(2) count)) is the radius of the
 * densest packing of `count` points in `volume` (the region the pool covers). Deterministic
 * (ties go to the higher index), whatever the threads. Indices into pool,
 * ascending. */
std::vector<std::size_t> eliminateToCount(const pcl::PointCloud<pcl::PointXYZ>::ConstPtr& pool,
                                          std::size_t count, double volume, unsigned threads);

/** The r_max of eliminateToCount. */
double packingRadius(double volume, std::size_t count);

} // namespace blue_noise
} // namespace ibs
} // namespace pcl
