#pragma once
// Which plane of a single-view scan the objects stand on, read against the camera's gravity
// prior. The largest plane is not it: a wall 5 m away or the floor under a desk can hold more
// points than the desk top (PCL's office1: the back wall), and a floor that a far Kinect sees
// warped comes out as several planes a few centimetres apart (milk_cartoon_all_small_clorox).
// A camera that looks at a table looks at it from above with its image upright, so the support
// is a plane seen from above whose normal is near the camera's up (-y of its optical frame);
// the table a scene's objects are on stands on the floor, so of such planes the support is the
// highest large one. Used by TabletopSegmentation.
#include <pcl/ibs/camera_up.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/types.h>

#include <Eigen/Core>

#include <cstddef>
#include <optional>
#include <vector>

namespace pcl {
namespace ibs {

/** \brief A plane of a scan whose upper side the sensor sees, its normal near the up prior. */
struct HorizontalPlane {
  Eigen::Vector4f coefficients = Eigen::Vector4f::Zero(); ///< unit normal (up side), offset
  pcl::Indices inliers;      ///< its largest connected patch of RANSAC inliers
  float area = 0.f;          ///< m^2 the patch covers (occupied cells in the plane)
  float sensor_height = 0.f; ///< the sensor's height above the plane, metres
  float up_angle = 0.f;      ///< angle of the normal from the up prior, degrees
  std::size_t level = 0;     ///< index of the plane whose level this is (itself if a level's own)
};

/** \brief How the support is found among a scan's horizontal planes. */
struct SupportPlaneParameters {
  double distance_threshold = 0.01; ///< RANSAC inlier distance, metres
  int max_iterations = 1000;        ///< RANSAC iterations per plane
  /** A plane is horizontal when its normal is within this of the up prior (degrees). The
   * floor and a table are at the camera's pitch from its -y (mOSD 41 degrees, PCL's mug scan
   * 33); a wall facing the camera is 90 degrees + the pitch, a side wall 90. */
  double max_up_angle = 60.0;
  std::size_t max_planes = 8; ///< horizontal planes extracted at most (largest first)
  /** Fewer inliers than this ends the extraction (RANSAC's slices of clutter). */
  std::size_t min_plane_points = 500;
  /** A support covers at least this (m^2): a box's top (mOSD's largest about 0.05) is none. */
  double min_area = 0.1;
  /** A plane is the same surface as (on the level of) an earlier one when it is parallel to it
   * (within level_max_angle degrees), its patch touches the earlier one's, and its centroid is
   * within level_depth_steps depth steps of the earlier plane (at least distance_threshold): a
   * floor that a Kinect sees at 2-3 m comes out warped 2-6 cm off its near part, far more than
   * the RANSAC band. A depth step is the sensor's depth quantisation at the centroid's range,
   * depth_step_per_m2 x range^2 (Kinect v1: about 2.85e-3 / m, 2.6 cm at 3 m, 1.8 mm at 0.8 m,
   * so a box's top 5 cm over a table never joins it). */
  double level_max_angle = 5.0;
  double level_depth_steps = 2.0;     ///< see level_max_angle
  double depth_step_per_m2 = 2.85e-3; ///< see level_max_angle
  double area_cell = 0.02;            ///< cell of the area count, metres
  /** A plane is vertical (a wall's candidate, findWalls) when its normal is within this of
   * level (degrees). */
  double wall_max_angle = 10.0;
  /** A vertical plane bounds the support (findWalls) when at most this share of the support's
   * points lies behind it: a far floor's warp and the RANSAC band leave a few. */
  double wall_max_support_behind = 0.01;
};

/** \brief The horizontal planes of \a indices (finite points of \a cloud), largest first:
 * SACSegmentation with SACMODEL_PERPENDICULAR_PLANE (normal within max_up_angle of \a up, either
 * sign), each plane's largest connected patch of inliers taken out before the next (the rest
 * of its inliers, slices of other things at its height, stay); a plane whose upper side faces away
 * from the sensor (a ceiling, a shelf's underside) or whose oriented normal is beyond
 * max_up_angle is dropped with its inliers. Each plane's level is assigned (level_max_angle). */
template <typename PointT>
std::vector<HorizontalPlane>
extractHorizontalPlanes(const typename pcl::PointCloud<PointT>::ConstPtr& cloud,
                        const pcl::Indices& indices, const Eigen::Vector3f& up,
                        const SupportPlaneParameters& params);

/** \brief The support among \a planes (extractHorizontalPlanes): the highest level holding a
 * plane whose patch covers at least min_area.
 * \return the index of the level's own plane, or none. */
std::optional<std::size_t> selectSupportPlane(const std::vector<HorizontalPlane>& planes,
                                              const SupportPlaneParameters& params);

/** \brief The walls among \a indices (the points over a support that TabletopSegmentation
 * clusters): vertical planes (SACMODEL_PARALLEL_PLANE to the support's normal, within
 * wall_max_angle), each its largest connected patch, that cover at least min_area and bound
 * the support: at most wall_max_support_behind of \a support_points lie behind the plane (seen
 * from the sensor) by more than twice distance_threshold. A wall behind boxes on a floor, or a
 * cabinet's side at the table's edge; an object's face has the support going on behind it.
 * Up to max_planes vertical planes are looked at, largest first.
 * \param support the support's plane, unit normal towards the objects
 * \param support_points the support's points (its plane's inliers)
 * \return the walls' points */
template <typename PointT>
pcl::Indices findWalls(const typename pcl::PointCloud<PointT>::ConstPtr& cloud,
                       const pcl::Indices& indices, const Eigen::Vector4f& support,
                       const pcl::Indices& support_points, const SupportPlaneParameters& params);

} // namespace ibs
} // namespace pcl

#ifdef PCL_NO_PRECOMPILE
#include <pcl/ibs/filters/impl/support_plane.hpp>
#endif
