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
 * "Under it": the highest of the support's surface samples inside the object's plan-view
 * footprint (the horizontal cells, `cell` wide, that the object's samples occupy), wherever
 * the object is along up: a replaced support may be taller than the object was high (a cap
 * at the object's middle put a box 7 cm into a taller new bottom box). Not handled: a support
 * with a part above the object (a desk's hutch over a lamp on its top).
 */
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <Eigen/Core>

#include <cstddef>

namespace pcl {
namespace ibs {

/** Height along `up` (unit) of the highest sample of `support` (mapped by support_placement)
 * inside the plan-view footprint of `object` (mapped by object_placement); NaN when no sample
 * of the support is under it. */
float supportHeightUnder(const pcl::PointCloud<pcl::PointXYZ>& object,
                         const Eigen::Matrix4f& object_placement,
                         const pcl::PointCloud<pcl::PointXYZ>& support,
                         const Eigen::Matrix4f& support_placement, const Eigen::Vector3f& up,
                         float cell);

/** Samples of `holder` (mapped by holder_placement) inside the plan-view footprint of `object`
 * (mapped by object_placement) and higher than `above` along `up` (unit): what of a holder is
 * over part of an object (a rack's peg in a bag's handle). */
std::size_t samplesOverFootprint(const pcl::PointCloud<pcl::PointXYZ>& object,
                                 const Eigen::Matrix4f& object_placement,
                                 const pcl::PointCloud<pcl::PointXYZ>& holder,
                                 const Eigen::Matrix4f& holder_placement, const Eigen::Vector3f& up,
                                 float cell, float above);

/** Whether `object` (mapped by object_placement: already at its resting height) rests stably on
 * `support` (mapped by support_placement): its bottom (its samples within `band` of its lowest
 * point) is over at least `min_touching` samples of the support's level layer at that height
 * (the support's samples within `band` of it, in the bottom's plan-view cells, `cell` wide),
 * and its centre of mass (the mean of its area-uniform samples) projects inside the plan-view
 * convex hull of that layer (pcl::ConvexHull). A lamp beside a desk's top, its base over
 * nothing but its arm over the top's edge, is at the top's height yet rests on nothing: the
 * footprint alone (supportHeightUnder) cannot tell. */
bool restsStably(const pcl::PointCloud<pcl::PointXYZ>& object,
                 const Eigen::Matrix4f& object_placement,
                 const pcl::PointCloud<pcl::PointXYZ>& support,
                 const Eigen::Matrix4f& support_placement, const Eigen::Vector3f& up, float cell,
                 float band, std::size_t min_touching = 3);

/** Lowest height along `up` of the samples mapped by `placement`. */
float lowestSample(const pcl::PointCloud<pcl::PointXYZ>& samples, const Eigen::Matrix4f& placement,
                   const Eigen::Vector3f& up);

} // namespace ibs
} // namespace pcl
