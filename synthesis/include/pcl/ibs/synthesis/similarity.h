#pragma once
/** \file similarity.h The uniform scale of a similarity transform (rotation x scale + shift). */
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
