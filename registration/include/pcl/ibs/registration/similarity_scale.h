#pragma once
/** \file similarity_scale.h The uniform scale of a similarity transform (rotation x scale +
 * shift): what DF-ICP keeps of a guess, what hashing bounds, what synthesis reports. */
#include <Eigen/Core>
#include <Eigen/LU>

#include <cmath>

namespace pcl {
namespace ibs {

inline float similarityScale(const Eigen::Matrix4f& similarity) {
  return std::cbrt(std::abs(similarity.topLeftCorner<3, 3>().determinant()));
}

} // namespace ibs
} // namespace pcl
