#pragma once
// Tabletop segmentation of an unlabelled scan into a supporting plane and the objects on it, the
// classic PCL pipeline (RANSAC plane, convex hull, polygonal prism, Euclidean clusters) so that a
// raw Kinect-style scan becomes a labelled scene the IBS can use.
#include <pcl/ModelCoefficients.h>
#include <pcl/PointIndices.h>
#include <pcl/ibs/filters/support_plane.h>
#include <pcl/ibs/filters/touching_split.h>
#include <pcl/pcl_base.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

namespace pcl {
namespace ibs {

/** A cluster too small to be an object at the scan's scale (TabletopSegmentation's relative
 * extent rule), and what became of it. */
struct SmallCluster {
  std::size_t points = 0; ///< its size
  /** Its extent (diagonal of its axis-aligned bounds) and that of the largest cluster, metres. */
  float extent = 0.f;
  float largest_extent = 0.f; ///< see extent
  /** Distance from its nearest point to the nearest object's, metres. */
  float gap = 0.f;
  /** The output label of the object it was merged into; 0 if it was dropped. */
  std::uint32_t merged_into = 0;
};

/** Segments a cloud into its support plane (label 1) and the clusters standing on it (labels 2,
 * 3, ... by decreasing size). Points that are neither are dropped, as are non-finite points.
 *
 * Which plane is the support. When the camera's up is known (setUpAxis, or an organized cloud's
 * pixel grid: cameraUpFromImage), the support is the highest plane seen from above whose normal
 * is near up and which covers a table's area (support_plane.h: extractHorizontalPlanes,
 * selectSupportPlane), not the largest plane: in a room the back wall or the floor under the
 * desk can be larger. The floor below it (every lower level) is background, as is everything
 * outside the prism over it (the walls behind). Without an up (an unorganized cloud, no axis
 * set) the support is the dominant plane (RANSAC), as before; so is it, with a warning, when the
 * grid's up finds no support (a camera looking down steeper than max_up_angle: the image up is
 * then far from the table's normal). An up given by setUpAxis is never replaced.
 *
 * The minimum cluster size in points is PCL's noise floor; whether a cluster is an object is
 * decided relative to the scene (a fixed point count would not do: a Kinect sees an object with
 * fewer points the farther it stands, and a fragment of a close object with many). A cluster
 * whose extent is below setMinRelativeExtent() x the largest cluster's is not an object: it is
 * merged into the nearest object if it lies within its own extent of it (a piece cut off by a
 * hole or a shadow, e.g. a handle), otherwise dropped (a speck of noise, the edge of something
 * out of view). getSmallClusters() says which and why.
 *
 * Objects that touch (a stack, two side by side) are one Euclidean cluster; with
 * setSplitTouching(true) each object cluster is split where the scan shows two objects
 * (touching_split.h: a horizontal face inside it, the lower object's top, with another object
 * standing on it or rising beside it), after the small-cluster rule, so an upper object smaller
 * than the rule's scale stays an object. Off by default: on the dev simulated scans it finds
 * more supports but the F1 of the relations claimed on the segments does not rise (the fragments
 * it adds cost precision; docs/scan_metrics.md, branch split39).
 *
 * The objects are taken on the side of the plane that faces the sensor (the cloud's
 * sensor_origin_) when the sensor is clearly off the plane; otherwise (synthetic clouds, sensor
 * origin on the plane) on the side where most non-plane points lie.
 */
template <typename PointT>
class TabletopSegmentation : public pcl::PCLBase<PointT> {
public:
  using Ptr = std::shared_ptr<TabletopSegmentation<PointT>>;            ///< shared pointer
  using ConstPtr = std::shared_ptr<const TabletopSegmentation<PointT>>; ///< shared pointer to const
  using PointCloud = pcl::PointCloud<PointT>;                           ///< the input cloud type

  TabletopSegmentation() = default;

  /** RANSAC inlier distance to the plane in metres (default 0.01). */
  void setDistanceThreshold(double threshold) { distance_threshold_ = threshold; }
  /** \brief The value set by setDistanceThreshold. \return it */
  double getDistanceThreshold() const { return distance_threshold_; }

  /** RANSAC iterations for the plane (default 1000; PCL's 50 misses tables in cluttered scans). */
  void setMaxIterations(int iterations) { max_iterations_ = iterations; }
  /** \brief The value set by setMaxIterations. \return it */
  int getMaxIterations() const { return max_iterations_; }

  /** Height band above the plane, in metres, in which object points are kept
   * (defaults 0.005 and 0.5). */
  void setHeightLimits(double min_height, double max_height) {
    min_height_ = min_height;
    max_height_ = max_height;
  }
  /** \brief Clusters start this high above the plane (metres). \param min_height the height */
  void setMinHeight(double min_height) { min_height_ = min_height; }
  /** \brief The value set by setMinHeight. \return it */
  double getMinHeight() const { return min_height_; }
  /** \brief Clusters end this high above the plane (metres). \param max_height the height */
  void setMaxHeight(double max_height) { max_height_ = max_height; }
  /** \brief The value set by setMaxHeight. \return it */
  double getMaxHeight() const { return max_height_; }

  /** Euclidean clustering distance in metres (default 0.02). */
  void setClusterTolerance(double tolerance) { cluster_tolerance_ = tolerance; }
  /** \brief The value set by setClusterTolerance. \return it */
  double getClusterTolerance() const { return cluster_tolerance_; }

  /** Cluster size limits in points (defaults 100 and 10^7). */
  void setMinClusterSize(int size) { min_cluster_size_ = size; }
  /** \brief The value set by setMinClusterSize. \return it */
  int getMinClusterSize() const { return min_cluster_size_; }
  /** \brief Largest cluster kept, in points. \param size the count */
  void setMaxClusterSize(int size) { max_cluster_size_ = size; }
  /** \brief The value set by setMaxClusterSize. \return it */
  int getMaxClusterSize() const { return max_cluster_size_; }

  /** A cluster whose extent is below this fraction of the largest cluster's is merged or
   * dropped (default 0.25; 0 keeps every cluster). */
  void setMinRelativeExtent(double fraction) { min_relative_extent_ = fraction; }
  /** \brief The value set by setMinRelativeExtent. \return it */
  double getMinRelativeExtent() const { return min_relative_extent_; }

  /** Split object clusters into the objects that touch in them (default false: the
   * Euclidean clusters as they are). */
  void setSplitTouching(bool split) { split_touching_ = split; }
  /** \brief The value set by setSplitTouching. \return it */
  bool getSplitTouching() const { return split_touching_; }
  /** When a cluster is split (touching_split.h). */
  void setTouchingSplitParameters(const TouchingSplitParameters& params) {
    touching_parameters_ = params;
  }
  /** \brief The values set by setTouchingSplitParameters. \return them */
  const TouchingSplitParameters& getTouchingSplitParameters() const { return touching_parameters_; }

  /** The camera's up in the cloud's frame, the prior the support is read against (overrides
   * the one an organized cloud's grid gives). */
  void setUpAxis(const Eigen::Vector3f& up) { up_axis_ = up.normalized(); }
  /** \brief Forget setUpAxis: organized clouds use their grid's up again. */
  void clearUpAxis() { up_axis_.reset(); }
  /** Read an organized cloud's up from its pixel grid when no axis is set (default true;
   * false: the dominant plane, the behaviour before the up prior). */
  void setUseCameraUp(bool use) { use_camera_up_ = use; }
  /** \brief The value set by setUseCameraUp. \return it */
  bool getUseCameraUp() const { return use_camera_up_; }
  /** How the support is chosen among the horizontal planes (distance threshold and iterations
   * are this class's own, setDistanceThreshold / setMaxIterations). */
  void setSupportParameters(const SupportPlaneParameters& params) { support_parameters_ = params; }
  /** \brief The values set by setSupportParameters. \return them */
  const SupportPlaneParameters& getSupportParameters() const { return support_parameters_; }

  /** Run the segmentation. \a out holds the plane inliers (label 1) and the clusters (labels
   * 2, 3, ... by decreasing size), unorganized. On failure (no plane, no clusters) \a out is empty
   * and PCL_ERROR says why. */
  void segment(pcl::PointCloud<pcl::PointXYZL>& out);

  /** Plane of the last segment() call, normal oriented towards the object side (empty if no
   * plane was found). */
  const pcl::ModelCoefficients& getPlaneCoefficients() const { return plane_coefficients_; }
  /** Input indices of the plane inliers of the last segment() call. */
  const pcl::PointIndices& getPlaneInliers() const { return plane_inliers_; }
  /** Input indices of each object cluster of the last segment() call (small clusters merged
   * in), largest first: cluster c has output label c + 2. */
  const std::vector<pcl::PointIndices>& getClusters() const { return clusters_; }
  /** The up prior of the last segment() call (none: the dominant plane was used). */
  const std::optional<Eigen::Vector3f>& getUpPrior() const { return up_prior_; }
  /** The horizontal planes of the last segment() call (empty without an up prior). */
  const std::vector<HorizontalPlane>& getHorizontalPlanes() const { return horizontal_planes_; }
  /** Input indices of the walls over the support (findWalls) that the last segment() call
   * left out of the objects. */
  const pcl::Indices& getWallPoints() const { return wall_points_; }
  /** The clusters of the last segment() call that were too small to be objects. */
  const std::vector<SmallCluster>& getSmallClusters() const { return small_clusters_; }

protected:
  using pcl::PCLBase<PointT>::input_;
  using pcl::PCLBase<PointT>::indices_;
  using pcl::PCLBase<PointT>::initCompute;
  using pcl::PCLBase<PointT>::deinitCompute;

  /** \brief The name PCL_ERROR messages give. \return "TabletopSegmentation" */
  std::string getClassName() const { return "TabletopSegmentation"; }

private:
  /** True when the side of the plane with positive signed distance is the object side. */
  bool positiveSideHoldsObjects(const pcl::Indices& candidates, const Eigen::Vector4f& plane) const;
  /** The dominant plane (no up prior): its inliers are plane_inliers_ and background. */
  bool fitDominantPlane(const pcl::IndicesPtr& finite, std::vector<bool>& background,
                        Eigen::Vector4f& plane);
  /** The support against up_prior_: its level's inliers are plane_inliers_; they and every
   * lower level are background; \a plane is oriented up. */
  bool fitSupportAgainstUp(const pcl::Indices& finite, std::vector<bool>& background,
                           Eigen::Vector4f& plane);
  /** support_parameters_ with this class's distance threshold and iterations. */
  SupportPlaneParameters planeParameters() const;
  /** Applies the relative extent rule to clusters_ (largest first), filling small_clusters_. */
  void mergeSmallClusters();
  /** Splits clusters_ into the objects that touch (largest first again, small_clusters_'s
   * merged_into following the part that holds each). */
  void splitTouching(const Eigen::Vector4f& plane);

  double distance_threshold_ = 0.01;
  int max_iterations_ = 1000;
  double min_height_ = 0.005;
  double max_height_ = 0.5;
  double cluster_tolerance_ = 0.02;
  int min_cluster_size_ = 100;
  int max_cluster_size_ = 10000000;
  double min_relative_extent_ = 0.25;
  std::optional<Eigen::Vector3f> up_axis_;
  bool use_camera_up_ = true;
  SupportPlaneParameters support_parameters_;
  bool split_touching_ = false;
  TouchingSplitParameters touching_parameters_;

  pcl::ModelCoefficients plane_coefficients_;
  pcl::PointIndices plane_inliers_;
  std::vector<pcl::PointIndices> clusters_;
  std::vector<SmallCluster> small_clusters_;
  /** A point of each small cluster merged into an object (-1: dropped), as small_clusters_. */
  std::vector<pcl::index_t> small_cluster_points_;
  std::optional<Eigen::Vector3f> up_prior_;
  std::vector<HorizontalPlane> horizontal_planes_;
  pcl::Indices wall_points_;
};

} // namespace ibs
} // namespace pcl

#ifdef PCL_NO_PRECOMPILE
#include <pcl/ibs/filters/impl/tabletop_segmentation.hpp>
#endif
