#pragma once
/**
 * \file transformation_change.h
 * PCL's test of a converged iteration (pcl::registration::DefaultConvergenceCriteria as
 * IterativeClosestPoint configures it from transformation_epsilon_ and
 * transformation_rotation_epsilon_), for the loops of DistanceFieldICP and of geometric
 * hashing's refinement.
 */
#include <Eigen/Core>

#include <cmath>

namespace pcl {
namespace ibs {

/** Whether `delta`, the change between two consecutive transformations (T_k T_{k-1}^-1), is
 * small in PCL's sense: its squared translation at most `translation_epsilon` and the cosine of
 * its rotation angle at least `rotation_epsilon` (0: PCL's default 0.99999). The rotation part
 * is divided by its uniform scale first (similarities). translation_epsilon <= 0, PCL's default,
 * turns the test off. */
inline bool smallTransformationChange(const Eigen::Matrix4f& delta, double translation_epsilon,
                                      double rotation_epsilon) {
  if (!(translation_epsilon > 0.0))
    return false;
  const double scale = std::cbrt(std::abs(delta.topLeftCorner<3, 3>().determinant()));
  if (!(scale > 0.0))
    return false;
  const double cosine = 0.5 * (delta.topLeftCorner<3, 3>().trace() / scale - 1.0);
  const double translation_sqr = delta.topRightCorner<3, 1>().cast<double>().squaredNorm();
  return translation_sqr <= translation_epsilon &&
         cosine >= (rotation_epsilon > 0.0 ? rotation_epsilon : 0.99999);
}

} // namespace ibs
} // namespace pcl
