#pragma once
/**
 * \file hashing_presets.h
 * Settings of GeometricHashingRegistration for inputs its defaults (appendix G's table, which
 * the synthesis uses) are not made for, and the scale range a user can derive from the clouds.
 */
#include <pcl/ibs/registration/geometric_hashing.h>

#include <cmath>
#include <utility>

namespace pcl {
namespace ibs {

/**
 * Registration of a partial scan against a model from features computed on each cloud itself
 * (e.g. pcl::FPFHEstimationOMP on each), both with normals (PointNormal): oriented-pair
 * recognition, the first point's twin among its 5 nearest target features, the second's by
 * distance; 1000 source pairs of a point and one of its 100-200th nearest; pair angles within
 * 0.2 in cosine, the target's normals' signs not trusted (setPairUnsignedNormals: chosen on the
 * chair at scale 0.5-2, seeds 100-119); verification by geometry alone (no feature gate) of the 12
 * best pairs ranked by the target points they reach, and of the 3 best fits half-turned about the
 * target's principal axes and composed with the target's 4 best near-symmetries
 * (setSymmetryTurns: chosen on seeds 7000-7019, all three shapes at both scales); the 12 verified
 * candidates distinct poses (setDistinctPoses) and the chosen fit polished by 10 rounds from the
 * target's points onto the scan's (setReverseRefinement), both chosen on the chair at scale 0.5-2,
 * seeds 7000-7019. Chosen on issue 22's problems (registration/README.md: seeds 6000-6007 of
 * bench_registration_real, the half turns on seeds 5000-5019; held out: seeds 9100-9119). The scale
 * range is the caller's (setScaleRange; see scaleRangeFromExtents).
 */
template <typename PointSource, typename PointTarget, typename Scalar>
void setUpForScanToModel(GeometricHashingRegistration<PointSource, PointTarget, Scalar>& reg) {
  reg.setFeatureNeighbours(5);
  reg.setSeededCandidates(5);
  reg.setOrientedPairs(true);
  reg.setPairPartnerByDistance(true);
  reg.setPairUnsignedNormals(true);
  reg.setPairCosineTolerance(0.2f);
  reg.setBasisNeighbours(200);
  reg.setMaximumIterations(1000);
  reg.setFeatureGatedVerification(false);
  reg.setCoverageScore(true);
  reg.setVerifiedCandidates(12);
  reg.setTurnedFits(3);
  reg.setSymmetryTurns(4);
  reg.setDistinctPoses(true);
  reg.setReverseRefinement(10);
}

/** RMS distance of the finite points of a cloud to their centroid (0 if none): an extent that,
 * unlike a bounding box's diagonal, does not change when the cloud is turned. */
template <typename PointT>
double rmsRadius(const pcl::PointCloud<PointT>& cloud) {
  Eigen::Vector3d c = Eigen::Vector3d::Zero();
  std::size_t n = 0;
  for (const auto& p : cloud)
    if (p.getVector3fMap().allFinite()) {
      c += p.getVector3fMap().template cast<double>();
      ++n;
    }
  if (n == 0)
    return 0.;
  c /= static_cast<double>(n);
  double sum = 0.;
  for (const auto& p : cloud)
    if (p.getVector3fMap().allFinite())
      sum += (p.getVector3fMap().template cast<double>() - c).squaredNorm();
  return std::sqrt(sum / static_cast<double>(n));
}

/**
 * The source -> target scales under which the source's RMS radius (rmsRadius), carried into the
 * target, is between `min_fraction` and `max_fraction` of the target's: what a user who knows
 * nothing of the scan's unit but that it shows much of the object can tell setScaleRange. The
 * defaults 0.7-1.2: a 60 % view of the bunny, the teapot and the chair with 1 % noise and 5 %
 * outliers has 0.80-1.09 of the model's RMS radius (60 problems, seeds 6000-6019); the factor of
 * 1.7 between the bounds replaces the factor of 16 of a blind range (0.25-4), in which a fit
 * that shrinks the scan onto part of the model wins. {0, 0} when either cloud has no finite point.
 */
template <typename PointSource, typename PointTarget>
std::pair<float, float> scaleRangeFromExtents(const pcl::PointCloud<PointSource>& source,
                                              const pcl::PointCloud<PointTarget>& target,
                                              float min_fraction = 0.7f,
                                              float max_fraction = 1.2f) {
  const double s = rmsRadius(source), t = rmsRadius(target);
  if (!(s > 0.) || !(t > 0.))
    return {0.f, 0.f};
  return {static_cast<float>(min_fraction * t / s), static_cast<float>(max_fraction * t / s)};
}

} // namespace ibs
} // namespace pcl
