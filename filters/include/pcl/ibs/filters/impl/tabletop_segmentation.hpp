#pragma once
#include <pcl/common/common.h>
#include <pcl/common/point_tests.h>
#include <pcl/filters/project_inliers.h>
#include <pcl/ibs/filters/impl/support_plane.hpp>
#include <pcl/ibs/filters/impl/touching_split.hpp>
#include <pcl/ibs/filters/tabletop_segmentation.h>
#include <pcl/sample_consensus/method_types.h>
#include <pcl/sample_consensus/model_types.h>
#include <pcl/search/kdtree.h>
#include <pcl/segmentation/extract_clusters.h>
#include <pcl/segmentation/extract_polygonal_prism_data.h>
#include <pcl/segmentation/sac_segmentation.h>
#include <pcl/surface/convex_hull.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>
#include <utility>

namespace pcl {
namespace ibs {

template <typename PointT>
bool TabletopSegmentation<PointT>::positiveSideHoldsObjects(const pcl::Indices& candidates,
                                                            const Eigen::Vector4f& plane) const {
  // A single-view scan sees the table top from the sensor, and whatever stands on the table lies
  // between the two; below the table there is often more (floor, legs, chairs) than on it, so a
  // majority vote would pick the wrong side on real scans. Use the sensor side when the sensor is
  // clearly off the plane; synthetic clouds often leave sensor_origin_ at 0, on or near the plane,
  // and there the majority of the non-plane points is the best remaining guess.
  const Eigen::Vector4f sensor(input_->sensor_origin_[0], input_->sensor_origin_[1],
                               input_->sensor_origin_[2], 1.0f);
  const float sensor_distance = plane.dot(sensor);
  if (std::abs(sensor_distance) > 2 * distance_threshold_)
    return sensor_distance > 0;

  std::size_t positive = 0, negative = 0;
  for (const auto i : candidates) {
    const float d = plane.dot((*input_)[i].getVector4fMap().template head<3>().homogeneous());
    if (d > min_height_)
      ++positive;
    else if (d < -min_height_)
      ++negative;
  }
  return positive >= negative;
}

template <typename PointT>
void TabletopSegmentation<PointT>::mergeSmallClusters() {
  if (clusters_.empty() || min_relative_extent_ <= 0)
    return;
  const auto extentOf = [&](const pcl::PointIndices& cluster) {
    Eigen::Vector4f lo, hi;
    pcl::getMinMax3D(*input_, cluster.indices, lo, hi);
    return (hi - lo).head<3>().norm();
  };
  std::vector<float> extent(clusters_.size());
  for (std::size_t c = 0; c < clusters_.size(); ++c)
    extent[c] = extentOf(clusters_[c]);
  // The largest by points (clusters_[0]) need not be the widest; the scale is the widest.
  const float largest = *std::max_element(extent.begin(), extent.end());
  std::vector<std::size_t> objects, small;
  for (std::size_t c = 0; c < clusters_.size(); ++c)
    (extent[c] < min_relative_extent_ * largest ? small : objects).push_back(c);
  if (small.empty())
    return;

  // One search over the objects' points, each point knowing its object.
  auto object_points = std::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
  std::vector<std::size_t> owner;
  for (std::size_t objects_index = 0; objects_index < objects.size(); ++objects_index)
    for (const auto i : clusters_[objects[objects_index]].indices) {
      object_points->push_back(pcl::PointXYZ((*input_)[i].x, (*input_)[i].y, (*input_)[i].z));
      owner.push_back(objects_index);
    }
  pcl::search::KdTree<pcl::PointXYZ> tree;
  tree.setInputCloud(object_points);
  // Per object (index into objects): its points and those merged into it.
  std::vector<pcl::PointIndices> kept;
  for (const auto c : objects)
    kept.push_back(clusters_[c]);
  std::vector<std::pair<std::size_t, std::size_t>> merged; // (small_clusters_ index, kept index)
  for (const auto c : small) {
    SmallCluster record;
    record.points = clusters_[c].indices.size();
    record.extent = extent[c];
    record.largest_extent = largest;
    record.gap = std::numeric_limits<float>::infinity();
    std::size_t nearest = 0;
    pcl::Indices k(1);
    std::vector<float> d2(1);
    for (const auto i : clusters_[c].indices) {
      const pcl::PointXYZ q((*input_)[i].x, (*input_)[i].y, (*input_)[i].z);
      if (tree.nearestKSearch(q, 1, k, d2) == 1 && std::sqrt(d2[0]) < record.gap) {
        record.gap = std::sqrt(d2[0]);
        nearest = owner[k[0]];
      }
    }
    const bool merge = record.gap <= record.extent;
    if (merge) {
      auto& into = kept[nearest].indices;
      into.insert(into.end(), clusters_[c].indices.begin(), clusters_[c].indices.end());
      merged.emplace_back(small_clusters_.size(), nearest);
    }
    small_clusters_.push_back(record);
    small_cluster_points_.push_back(merge ? clusters_[c].indices.front() : -1);
  }
  // Largest first again; an object's output label is its rank + 2.
  std::vector<std::size_t> order(kept.size()), rank(kept.size());
  for (std::size_t o = 0; o < order.size(); ++o)
    order[o] = o;
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return kept[a].indices.size() > kept[b].indices.size();
  });
  clusters_.clear();
  for (std::size_t r = 0; r < order.size(); ++r) {
    rank[order[r]] = r;
    clusters_.push_back(std::move(kept[order[r]]));
  }
  for (const auto& [record, object] : merged)
    small_clusters_[record].merged_into = static_cast<std::uint32_t>(rank[object] + 2);
}

template <typename PointT>
void TabletopSegmentation<PointT>::splitTouching(const Eigen::Vector4f& plane) {
  std::vector<pcl::PointIndices> parts;
  for (const auto& cluster : clusters_)
    for (auto& part :
         splitTouchingObjects<PointT>(input_, cluster.indices, plane, touching_parameters_)) {
      parts.emplace_back();
      parts.back().header = cluster.header;
      parts.back().indices = std::move(part);
    }
  if (parts.size() == clusters_.size())
    return;
  std::stable_sort(parts.begin(), parts.end(),
                   [](const pcl::PointIndices& a, const pcl::PointIndices& b) {
                     return a.indices.size() > b.indices.size();
                   });
  clusters_ = std::move(parts);
  // A merged small cluster is in the part that holds its point.
  for (std::size_t s = 0; s < small_clusters_.size(); ++s) {
    if (small_cluster_points_[s] < 0)
      continue;
    for (std::size_t c = 0; c < clusters_.size(); ++c) {
      const auto& indices = clusters_[c].indices;
      if (std::find(indices.begin(), indices.end(), small_cluster_points_[s]) != indices.end())
        small_clusters_[s].merged_into = static_cast<std::uint32_t>(c + 2);
    }
  }
}

template <typename PointT>
bool TabletopSegmentation<PointT>::fitDominantPlane(const pcl::IndicesPtr& finite,
                                                    std::vector<bool>& background,
                                                    Eigen::Vector4f& plane) {
  pcl::SACSegmentation<PointT> sac;
  sac.setOptimizeCoefficients(true);
  sac.setModelType(pcl::SACMODEL_PLANE);
  sac.setMethodType(pcl::SAC_RANSAC);
  sac.setDistanceThreshold(distance_threshold_);
  sac.setMaxIterations(max_iterations_);
  sac.setInputCloud(input_);
  sac.setIndices(finite);
  pcl::ModelCoefficients coefficients;
  sac.segment(plane_inliers_, coefficients);
  if (plane_inliers_.indices.size() < 3 || coefficients.values.size() != 4) {
    PCL_ERROR("[pcl::ibs::%s::segment] No plane found (distance threshold %g m).\n",
              getClassName().c_str(), distance_threshold_);
    return false;
  }
  for (const auto i : plane_inliers_.indices)
    background[i] = true;
  plane = Eigen::Vector4f(coefficients.values[0], coefficients.values[1], coefficients.values[2],
                          coefficients.values[3]);
  plane /= plane.head<3>().norm();
  return true;
}

template <typename PointT>
SupportPlaneParameters TabletopSegmentation<PointT>::planeParameters() const {
  SupportPlaneParameters params = support_parameters_;
  params.distance_threshold = distance_threshold_;
  params.max_iterations = max_iterations_;
  return params;
}

template <typename PointT>
bool TabletopSegmentation<PointT>::fitSupportAgainstUp(const pcl::Indices& finite,
                                                       std::vector<bool>& background,
                                                       Eigen::Vector4f& plane) {
  const SupportPlaneParameters params = planeParameters();
  horizontal_planes_ = extractHorizontalPlanes<PointT>(input_, finite, *up_prior_, params);
  const auto support = selectSupportPlane(horizontal_planes_, params);
  if (!support) {
    PCL_ERROR("[pcl::ibs::%s::segment] No plane seen from above with its normal within %g "
              "degrees of the camera's up covers %g m^2 (%zu smaller found).\n",
              getClassName().c_str(), params.max_up_angle, params.min_area,
              horizontal_planes_.size());
    return false;
  }
  // The support's level is the support; every level under it (the floor below a table) is
  // background, as is everything outside the prism over the support (walls behind it). Planes
  // above it (a box's top) stay: they are objects' faces.
  const HorizontalPlane& chosen = horizontal_planes_[*support];
  for (const auto& h : horizontal_planes_) {
    const bool on_support = h.level == *support;
    if (on_support)
      plane_inliers_.indices.insert(plane_inliers_.indices.end(), h.inliers.begin(),
                                    h.inliers.end());
    if (on_support || horizontal_planes_[h.level].sensor_height > chosen.sensor_height)
      for (const auto i : h.inliers)
        background[i] = true;
  }
  plane = chosen.coefficients;
  return true;
}

template <typename PointT>
void TabletopSegmentation<PointT>::segment(pcl::PointCloud<pcl::PointXYZL>& out) {
  out.clear();
  plane_coefficients_ = pcl::ModelCoefficients();
  plane_inliers_ = pcl::PointIndices();
  clusters_.clear();
  small_clusters_.clear();
  small_cluster_points_.clear();
  horizontal_planes_.clear();
  wall_points_.clear();
  up_prior_.reset();
  if (!initCompute())
    return;
  out.header = input_->header;
  up_prior_ = up_axis_ ? up_axis_ : (use_camera_up_ ? cameraUpFromImage(*input_) : std::nullopt);

  // Organized scans hold NaNs; none of the stages below may see them.
  auto finite = std::make_shared<pcl::Indices>();
  finite->reserve(indices_->size());
  for (const auto i : *indices_)
    if (pcl::isFinite((*input_)[i]))
      finite->push_back(i);
  if (finite->size() < 3) {
    PCL_ERROR("[pcl::ibs::%s::segment] Input has %zu finite points; no plane can be fitted.\n",
              getClassName().c_str(), finite->size());
    deinitCompute();
    return;
  }

  // The object side: up when the camera's up is known (the support is seen from above),
  // else the sensor's side of the dominant plane (positiveSideHoldsObjects).
  std::vector<bool> background(input_->size(), false);
  Eigen::Vector4f plane;
  bool fitted = up_prior_ ? fitSupportAgainstUp(*finite, background, plane) : false;
  // The grid's up is the camera's image up: a camera looking down steeper than max_up_angle
  // (an overhead tabletop camera) sees the table's normal beyond it. Such a scan is segmented
  // by its dominant plane, as before the camera's up was read; an up the caller set is kept.
  if (!fitted && (!up_prior_ || !up_axis_)) {
    if (up_prior_)
      PCL_WARN("[pcl::ibs::%s::segment] No support against the camera's up: the dominant "
               "plane is the support.\n",
               getClassName().c_str());
    up_prior_.reset();
    std::fill(background.begin(), background.end(), false);
    fitted = fitDominantPlane(finite, background, plane);
  }
  if (!fitted) {
    plane_inliers_ = pcl::PointIndices();
    deinitCompute();
    return;
  }
  auto candidates = std::make_shared<pcl::Indices>();
  for (const auto i : *finite)
    if (!background[i])
      candidates->push_back(i);
  if (!up_prior_ && !positiveSideHoldsObjects(*candidates, plane))
    plane = -plane;
  plane_coefficients_.header = input_->header;
  plane_coefficients_.values = {plane[0], plane[1], plane[2], plane[3]};

  if (!candidates->empty()) {
    // The table's footprint: convex hull of the inliers projected onto the plane.
    auto plane_model = std::make_shared<pcl::ModelCoefficients>(plane_coefficients_);
    auto projected = std::make_shared<PointCloud>();
    pcl::ProjectInliers<PointT> project;
    project.setModelType(pcl::SACMODEL_PLANE);
    project.setInputCloud(input_);
    project.setIndices(std::make_shared<pcl::PointIndices>(plane_inliers_));
    project.setModelCoefficients(plane_model);
    project.filter(*projected);

    auto hull = std::make_shared<PointCloud>();
    pcl::ConvexHull<PointT> hull_builder;
    hull_builder.setDimension(2);
    hull_builder.setInputCloud(projected);
    hull_builder.reconstruct(*hull);

    pcl::PointIndices above;
    if (hull->size() >= 3) {
      pcl::ExtractPolygonalPrismData<PointT> prism;
      prism.setInputCloud(input_);
      prism.setIndices(candidates);
      prism.setInputPlanarHull(hull);
      prism.setHeightLimits(min_height_, max_height_);
      // The prism orients its own plane towards the viewpoint: put one on the object side.
      const Eigen::Vector3f vp = (*hull)[0].getVector3fMap() + plane.head<3>();
      prism.setViewPoint(vp[0], vp[1], vp[2]);
      prism.segment(above);
    }
    if (up_prior_) {
      // A point within one depth step of the support (the sensor's depth quantisation at its
      // range, support_plane.h) cannot be told from it: a far floor warped 1-4 cm off its plane
      // at 3 m is no object. Near the sensor the step is under min_height and nothing changes.
      const Eigen::Vector3f eye = input_->sensor_origin_.template head<3>();
      pcl::Indices kept;
      for (const auto i : above.indices) {
        const Eigen::Vector3f p = (*input_)[i].getVector3fMap();
        const float range = (p - eye).norm();
        if (plane.head<3>().dot(p) + plane[3] >=
            support_parameters_.depth_step_per_m2 * range * range)
          kept.push_back(i);
      }
      above.indices = std::move(kept);
    }

    // A wall over the support (behind boxes on a floor) would be one large object beside
    // which the boxes are small clusters and dropped (mergeSmallClusters): it is background.
    wall_points_ =
        findWalls<PointT>(input_, above.indices, plane, plane_inliers_.indices, planeParameters());
    if (!wall_points_.empty()) {
      const std::set<pcl::index_t> wall(wall_points_.begin(), wall_points_.end());
      pcl::Indices kept;
      for (const auto i : above.indices)
        if (!wall.count(i))
          kept.push_back(i);
      above.indices = std::move(kept);
    }

    if (!above.indices.empty()) {
      auto tree = std::make_shared<pcl::search::KdTree<PointT>>();
      tree->setInputCloud(input_, std::make_shared<pcl::Indices>(above.indices));
      pcl::EuclideanClusterExtraction<PointT> clustering;
      clustering.setClusterTolerance(cluster_tolerance_);
      clustering.setMinClusterSize(min_cluster_size_);
      clustering.setMaxClusterSize(max_cluster_size_);
      clustering.setSearchMethod(tree);
      clustering.setInputCloud(input_);
      clustering.setIndices(std::make_shared<pcl::PointIndices>(above));
      clustering.extract(clusters_);
      std::stable_sort(clusters_.begin(), clusters_.end(),
                       [](const pcl::PointIndices& a, const pcl::PointIndices& b) {
                         return a.indices.size() > b.indices.size();
                       });
      mergeSmallClusters();
      if (split_touching_)
        splitTouching(plane);
    }
  }

  if (clusters_.empty()) {
    PCL_ERROR("[pcl::ibs::%s::segment] Found a plane (%zu points) but no clusters of at least %d "
              "points %g-%g m above it.\n",
              getClassName().c_str(), plane_inliers_.indices.size(), min_cluster_size_, min_height_,
              max_height_);
    deinitCompute();
    return;
  }

  const auto append = [&](const pcl::Indices& indices, std::uint32_t label) {
    for (const auto i : indices) {
      pcl::PointXYZL p;
      p.getVector3fMap() = (*input_)[i].getVector3fMap();
      p.label = label;
      out.push_back(p);
    }
  };
  append(plane_inliers_.indices, 1);
  for (std::size_t c = 0; c < clusters_.size(); ++c)
    append(clusters_[c].indices, static_cast<std::uint32_t>(c + 2));
  out.is_dense = true;
  deinitCompute();
}

} // namespace ibs
} // namespace pcl

#define PCL_INSTANTIATE_TabletopSegmentation(T) template class pcl::ibs::TabletopSegmentation<T>;
