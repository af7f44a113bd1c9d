#pragma once
/**
 * \file upright_box.h
 * An object's upright bounding box (its horizontal principal axes, then up), and what hanging
 * needs of it: standing an object upright about its box's centre, and carrying a point from the
 * same place on one object's box to another's (the example bag's handle to a new bag's).
 */
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <Eigen/Core>

namespace pcl {
namespace ibs {

/** A box round placed samples, upright: its axes (columns) the samples' horizontal principal
 * axes, then up; its centre and half extents along them. */
struct UprightBox {
  Eigen::Vector3f centre; ///< the box's centre, in the scene's frame
  Eigen::Vector3f half;   ///< half extents along the three axes
  Eigen::Matrix3f axes;   ///< columns: the two horizontal principal axes, then up
};

/** \brief The upright box of `samples` placed by `placement` about the unit up `u`. */
UprightBox uprightBox(const pcl::PointCloud<pcl::PointXYZ>& samples,
                      const Eigen::Matrix4f& placement, const Eigen::Vector3f& u);

/** \brief `placement` turned about its samples' box centre so that the object's own up
 * (`object_up`, its own frame) is the scene's `u`: it hangs straight. */
Eigen::Matrix4f stoodUpright(const Eigen::Matrix4f& placement, const Eigen::Vector3f& object_up,
                             const pcl::PointCloud<pcl::PointXYZ>& samples,
                             const Eigen::Vector3f& u);

/** \brief `p` (a point near the `from` box) carried to the same place on the `to` box: the same
 * share of each half extent along the same axis; `side` -1 takes it the other way round along
 * the horizontal axes (a bag's front and back look alike). */
Eigen::Vector3f carriedBetween(const UprightBox& from, const UprightBox& to,
                               const Eigen::Vector3f& p, float side = 1.f);

} // namespace ibs
} // namespace pcl
