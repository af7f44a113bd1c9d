#pragma once
// Tabletop segmentation of an unlabelled scan into a supporting plane and the objects on it, the
// classic PCL pipeline (RANSAC plane, convex hull, polygonal prism, Euclidean clusters) so that a
// raw Kinect-style scan becomes a labelled scene the IBS can use.
#include <pcl/ModelCoefficients.h>
#include <pcl/PointIndices.h>
#include <pcl/pcl_base.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <vector>

namespace pcl {
namespace ibs {

/** Segments a cloud into its dominant plane (label 1) and the clusters standing on it (labels 2,
 * 3, ... by decreasing size). Points that are neither are dropped, as are non-finite points.
 *
 * The objects are taken on the side of the plane that faces the sensor (the cloud's
 * sensor_origin_) when the sensor is clearly off the plane; otherwise (synthetic clouds, sensor
 * origin on the plane) on the side where most non-plane points lie.
 */
template <typename PointT>
class TabletopSegmentation : public pcl::PCLBase<PointT> {
public:
  using Ptr = std::shared_ptr<TabletopSegmentation<PointT>>;
  using ConstPtr = std::shared_ptr<const TabletopSegmentation<PointT>>;
  using PointCloud = pcl::PointCloud<PointT>;

  TabletopSegmentation() = default;

  /** RANSAC inlier distance to the plane in metres (default 0.01). */
  void setDistanceThreshold(double threshold) { distance_threshold_ = threshold; }
  double getDistanceThreshold() const { return distance_threshold_; }

  /** RANSAC iterations for the plane (default 1000; PCL's 50 misses tables in cluttered scans). */
  void setMaxIterations(int iterations) { max_iterations_ = iterations; }
  int getMaxIterations() const { return max_iterations_; }

  /** Height band above the plane, in metres, in which object points are kept
   * (defaults 0.005 and 0.5). */
  void setHeightLimits(double min_height, double max_height) {
    min_height_ = min_height;
    max_height_ = max_height;
  }
  void setMinHeight(double min_height) { min_height_ = min_height; }
  double getMinHeight() const { return min_height_; }
  void setMaxHeight(double max_height) { max_height_ = max_height; }
  double getMaxHeight() const { return max_height_; }

  /** Euclidean clustering distance in metres (default 0.02). */
  void setClusterTolerance(double tolerance) { cluster_tolerance_ = tolerance; }
  double getClusterTolerance() const { return cluster_tolerance_; }

  /** Cluster size limits in points (defaults 100 and 10^7). */
  void setMinClusterSize(int size) { min_cluster_size_ = size; }
  int getMinClusterSize() const { return min_cluster_size_; }
  void setMaxClusterSize(int size) { max_cluster_size_ = size; }
  int getMaxClusterSize() const { return max_cluster_size_; }

  /** Run the segmentation. \a out holds the plane inliers (label 1) and the clusters (labels
   * 2, 3, ... by decreasing size), unorganized. On failure (no plane, no clusters) \a out is empty
   * and PCL_ERROR says why. */
  void segment(pcl::PointCloud<pcl::PointXYZL>& out);

  /** Plane of the last segment() call, normal oriented towards the object side (empty if no
   * plane was found). */
  const pcl::ModelCoefficients& getPlaneCoefficients() const { return plane_coefficients_; }
  /** Input indices of the plane inliers of the last segment() call. */
  const pcl::PointIndices& getPlaneInliers() const { return plane_inliers_; }
  /** Input indices of each cluster of the last segment() call, largest first. */
  const std::vector<pcl::PointIndices>& getClusters() const { return clusters_; }

protected:
  using pcl::PCLBase<PointT>::input_;
  using pcl::PCLBase<PointT>::indices_;
  using pcl::PCLBase<PointT>::initCompute;
  using pcl::PCLBase<PointT>::deinitCompute;

  std::string getClassName() const { return "TabletopSegmentation"; }

private:
  /** True when the side of the plane with positive signed distance is the object side. */
  bool positiveSideHoldsObjects(const pcl::Indices& candidates, const Eigen::Vector4f& plane) const;

  double distance_threshold_ = 0.01;
  int max_iterations_ = 1000;
  double min_height_ = 0.005;
  double max_height_ = 0.5;
  double cluster_tolerance_ = 0.02;
  int min_cluster_size_ = 100;
  int max_cluster_size_ = 10000000;

  pcl::ModelCoefficients plane_coefficients_;
  pcl::PointIndices plane_inliers_;
  std::vector<pcl::PointIndices> clusters_;
};

} // namespace ibs
} // namespace pcl

#ifdef PCL_NO_PRECOMPILE
#include <pcl/ibs/filters/impl/tabletop_segmentation.hpp>
#endif
