#pragma once
// Objects that touch are one Euclidean cluster: a stack (a box on a box, a mug on a box) has no
// gap, nor have two objects standing side by side against each other. What a depth scan shows
// of both is a horizontal face inside the cluster, below its top, with more of the cluster rising
// above it: the lower object's top. On a stack what rises stands inside the footprint of what is
// under the face; beside a taller object it rises from one edge of the face, past which the
// taller object goes down to the support. A single object can show such a face too (a bowl's or
// a pot's inside bottom, a laptop's base under its screen, a chair's seat under its back): there
// what rises is a rim all round the face or on its border, or the part under the face is too
// thin to be an object, or what rises from one edge is a thin back. Used by TabletopSegmentation
// (setSplitTouching).
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/types.h>

#include <Eigen/Core>

#include <cstddef>
#include <vector>

namespace pcl {
namespace ibs {

/** \brief When a cluster is split into objects that touch; lengths in metres, angles in
 * degrees. */
struct TouchingSplitParameters {
  /** The rule looks at the cluster on a voxel grid of this leaf (pcl::VoxelGrid): a close
   * object holds tens of thousands of points, and a face's normal needs a few centimetres of it.
   * Point counts below are of its voxels; every point goes to the part of its nearest voxel. */
  double analysis_leaf = 0.005;
  /** Normals are estimated over this radius (PCL's NormalEstimation): a Kinect's depth steps
   * (6 mm at 1.5 m) make smaller neighbourhoods noisy. */
  double normal_radius = 0.02;
  /** A point is on a horizontal face when its normal is within this of the support's. */
  double max_normal_angle = 20.0;
  /** A horizontal face holds the face points within this of its height (either side). */
  double patch_half_width = 0.01;
  /** The face holds at least this many voxels (a few noisy normals are no face). */
  std::size_t min_patch_points = 20;
  /** A lower object is at least this tall (its top this far above the support): a bowl's or a
   * laptop's base is thinner. */
  double min_lower_height = 0.03;
  /** What rises above the face starts this far above it (the face's noise stays below). */
  double upper_clearance = 0.015;
  /** The base of what rises: its points within this of its lowest ones. */
  double base_band = 0.02;
  /** Stack: the base lies inside the footprint of the part under the face (its convex hull on
   * the support's plane), at least this far in from its border (a rim or a back is on it). */
  double inside_margin = 0.005;
  /** ... this share of the base at least. */
  double min_inside_fraction = 0.8;
  /** ... and the face with that base covers at least this share of the lower part's footprint
   * (convex hull areas): a box's top covers its box; the flat top of a rabbit's back or a
   * teapot's shoulder covers little of the body under it. */
  double min_top_cover = 0.6;
  /** ... and this share at least of the lower part's points under the face lie on walls
   * (normals within max_normal_angle of level): what a thing is stacked on is a box or a can,
   * and the flat-topped bumps of a cow's back or a rabbit's head have curved sides. */
  double min_wall_fraction = 0.5;
  /** ... and a step from what rises down to the face (stack and side by side alike): of each
   * part's lowest points (within upper_clearance of its lowest) that have a point of the face's
   * level (within patch_half_width / 2 of it) within edge_reach on the support's plane, at least
   * min_crease_fraction have one no farther than this. An object set on or against another rises
   * as a wall from the face's edge; the flat-topped bump of a mesh (a cow's hump, a rabbit's head
   * over its back) rises from it along a slope, its lowest points a slope's run away from the
   * face's level. Lowest points with no face beside them (hidden from the camera) do not count.
   * 0 turns the test off (the rule of branch stack38). */
  double max_crease_gap = 0.008;
  /** ... see max_crease_gap. */
  double min_crease_fraction = 0.6;
  /** Side by side (split_side_by_side): the face's edge is its points within this of the
   * base of what rises (on the support's plane); the cut is the vertical plane along that edge,
   * at the face's far side (its 99th percentile across the edge, plus inside_margin). */
  double edge_reach = 0.02;
  /** ... this share of the base lies beyond the cut (a rim all round the face fails). */
  double min_beyond_fraction = 0.9;
  /** ... and the part beyond is at least this deep across the cut (a chair's or a laptop's
   * back is thinner) and ... */
  double min_side_depth = 0.03;
  /** ... both parts reach down to this height over the support (they stand on it). */
  double max_foot_height = 0.02;
  /** Try the side-by-side cut where a face is no stack (default true). */
  bool split_side_by_side = true;
  /** What rises above the face is split into objects with this Euclidean tolerance. */
  double cluster_tolerance = 0.02;
  /** Each part has at least this many voxels. */
  std::size_t min_part_points = 30;
  /** A cluster is split into this many parts at most. */
  int max_parts = 4;
};

/** \brief Splits \a cluster (indices of \a cloud, one Euclidean cluster on a support) into the
 * objects that touch in it. Horizontal faces: windows of 2 x patch_half_width in height holding
 * at least min_patch_points points whose normals are within max_normal_angle of the support's,
 * at least min_lower_height over the support, most points first. For each face, the points more
 * than upper_clearance above it are clustered; a stack when every such part (min_part_points)
 * stands with min_inside_fraction of its base inside_margin inside the footprint of the rest
 * and the face and those bases cover min_top_cover of that footprint, min_wall_fraction of
 * the rest under the face is walls, and the parts' lowest points beside the face step down to its
 * level within max_crease_gap (min_crease_fraction of them; the side-by-side cut needs it too);
 * else, with split_side_by_side and one such part, side by side when the vertical plane along
 * the face's edge towards it has min_beyond_fraction of its base beyond, the part beyond is
 * min_side_depth deep and both parts have points below max_foot_height. The first face that
 * holds splits; the parts are split again (max_parts).
 * \param support the support's plane, unit normal towards the objects
 * \return the parts, the lowest first; \a cluster alone when nothing splits it */
template <typename PointT>
std::vector<pcl::Indices>
splitTouchingObjects(const typename pcl::PointCloud<PointT>::ConstPtr& cloud,
                     const pcl::Indices& cluster, const Eigen::Vector4f& support,
                     const TouchingSplitParameters& params);

} // namespace ibs
} // namespace pcl

#ifdef PCL_NO_PRECOMPILE
#include <pcl/ibs/filters/impl/touching_split.hpp>
#endif
