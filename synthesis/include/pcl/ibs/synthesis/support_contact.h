#pragma once
/**
 * \file support_contact.h
 * Where one object rests on another (thesis 6.5 judges results by eye; an object resting on
 * another in the example should rest on it in the result). The IBS fixes a new object's height
 * over its support only as well as the distance error can tell it, and a support replaced by
 * a taller or flatter one moves its top: a box fitted where the example's top box was sinks
 * 2 cm into a taller new bottom box or floats over a flatter one. The example says which object
 * rests on which (its lowest point at the other's surface under it); synthesis then puts the
 * replacement's lowest point on the replaced support's surface under it.
 *
 * "Under it": the support's surface samples inside the object's plan-view footprint (the
 * horizontal cells, `cell` wide, that the object's samples occupy), below the object's middle
 * height (a shelf above it does not hold it).
 */
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <Eigen/Core>

namespace pcl {
namespace ibs {

/** Height along `up` (unit) of the highest sample of `support` (mapped by support_placement)
 * inside the plan-view footprint of `object` (mapped by object_placement) and below its middle
 * height; NaN when no sample of the support is under it. */
float supportHeightUnder(const pcl::PointCloud<pcl::PointXYZ>& object,
                         const Eigen::Matrix4f& object_placement,
                         const pcl::PointCloud<pcl::PointXYZ>& support,
                         const Eigen::Matrix4f& support_placement, const Eigen::Vector3f& up,
                         float cell);

/** Lowest height along `up` of the samples mapped by `placement`. */
float lowestSample(const pcl::PointCloud<pcl::PointXYZ>& samples, const Eigen::Matrix4f& placement,
                   const Eigen::Vector3f& up);

} // namespace ibs
} // namespace pcl
