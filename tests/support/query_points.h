#pragma once
// Query points in open space around a box, for the SCF tests and benchmark: a deterministic
// golden-angle spiral of directions, each point 10-40 % of the box's half-size outside it.
#include <Eigen/Core>
#include <Eigen/StdVector>

#include <cstddef>
#include <vector>

namespace pcl_ibs_test {

using QueryPoints = std::vector<Eigen::Vector3f, Eigen::aligned_allocator<Eigen::Vector3f>>;

/** n points on a shell around the box [lo, hi], all outside it. */
QueryPoints shellAround(const Eigen::Vector3f& lo, const Eigen::Vector3f& hi, std::size_t n);

} // namespace pcl_ibs_test
