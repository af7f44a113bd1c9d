#pragma once
/**
 * \file point_signatures.h
 * The SCF of a set of points with respect to one object, as synthesis uses it on both sides: the
 * example's IBS feature points and a new object's open space. One function, so both sides are
 * described with the same rays, degrees and pole convention.
 */
#include <pcl/ibs/features/shape_coverage.h>
#include <pcl/ibs/features/signature_types.h>
#include <pcl/ibs/ray_caster.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <Eigen/Core>

#include <vector>

namespace pcl {
namespace ibs {

/** \brief The SCF of a set of points with respect to one object, with which are usable. */
struct PointSignatures {
  /** Signature per input point (NaN where invalid). */
  pcl::PointCloud<SCFSignature>::Ptr signatures{new pcl::PointCloud<SCFSignature>};
  /** Per input point: the signature is usable (the point sees the object and is not on it). */
  std::vector<bool> valid;
  double ms = 0.0; ///< milliseconds
};

/**
 * SCF (params with its pole replaced by `pole`) of `points` with respect to `object`.
 * \throws std::runtime_error (one line) if the parameters are invalid or do not give the 10
 * values of SCFSignature.
 */
PointSignatures signaturesAround(const RayCaster::ConstPtr& object,
                                 const pcl::PointCloud<pcl::PointXYZ>& points,
                                 const Eigen::Vector3f& pole, SCFParameters params);

} // namespace ibs
} // namespace pcl
