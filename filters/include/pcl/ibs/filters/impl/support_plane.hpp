#pragma once
#include <pcl/common/point_tests.h>
#include <pcl/ibs/filters/support_plane.h>
#include <pcl/sample_consensus/method_types.h>
#include <pcl/sample_consensus/model_types.h>
#include <pcl/segmentation/sac_segmentation.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <memory>
#include <set>
#include <utility>

namespace pcl {
namespace ibs {

/** The cell (of area_cell, in the plane) of each of \a indices. */
template <typename PointT>
std::map<std::pair<long, long>, std::vector<pcl::index_t>>
patchCells(const pcl::PointCloud<PointT>& cloud, const std::vector<pcl::index_t>& indices,
           const Eigen::Vector4f& plane, const SupportPlaneParameters& params) {
  const Eigen::Vector3f n = plane.template head<3>();
  const Eigen::Vector3f u = n.unitOrthogonal(), v = n.cross(u);
  std::map<std::pair<long, long>, std::vector<pcl::index_t>> cells;
  for (const auto i : indices) {
    const Eigen::Vector3f p = cloud[i].getVector3fMap();
    cells[{static_cast<long>(std::floor(p.dot(u) / params.area_cell)),
           static_cast<long>(std::floor(p.dot(v) / params.area_cell))}]
        .push_back(i);
  }
  return cells;
}

/** The points of the largest group of \a indices' cells connected across gaps of a cell. */
template <typename PointT>
std::vector<pcl::index_t>
largestPatch(const pcl::PointCloud<PointT>& cloud, const std::vector<pcl::index_t>& indices,
             const Eigen::Vector4f& plane, const SupportPlaneParameters& params) {
  const auto cells = patchCells(cloud, indices, plane, params);
  std::map<std::pair<long, long>, int> component;
  std::vector<std::size_t> size;
  for (const auto& [start, points] : cells) {
    if (component.count(start))
      continue;
    const int id = static_cast<int>(size.size());
    size.push_back(0);
    std::vector<std::pair<long, long>> stack{start};
    component[start] = id;
    while (!stack.empty()) {
      const auto c = stack.back();
      stack.pop_back();
      size[id] += cells.at(c).size();
      for (long du = -2; du <= 2; ++du)
        for (long dv = -2; dv <= 2; ++dv) {
          const std::pair<long, long> d{c.first + du, c.second + dv};
          if (cells.count(d) && !component.count(d)) {
            component[d] = id;
            stack.push_back(d);
          }
        }
    }
  }
  const int best = static_cast<int>(std::max_element(size.begin(), size.end()) - size.begin());
  std::vector<pcl::index_t> patch;
  for (const auto& [cell, points] : cells)
    if (component.at(cell) == best)
      patch.insert(patch.end(), points.begin(), points.end());
  return patch;
}

/** One round of a plane extraction: RANSAC (\a model, constrained by \a axis within
 * \a eps_degrees) on \a rest, the plane oriented by \a orient (its unit normal flipped when
 * orient(plane) is negative), and its largest connected patch taken out of \a rest (the rest
 * of its inliers, slices of other things in its plane, stay in the pool).
 * \return false when no plane of min_plane_points is left or nothing was taken. */
template <typename PointT, typename Orient>
bool takeNextPlane(const typename pcl::PointCloud<PointT>::ConstPtr& input,
                   std::shared_ptr<pcl::Indices>& rest, pcl::SacModel model,
                   const Eigen::Vector3f& axis, double eps_degrees,
                   const SupportPlaneParameters& params, Orient orient, Eigen::Vector4f& plane,
                   std::vector<pcl::index_t>& patch) {
  constexpr double kPi = 3.14159265358979323846;
  if (rest->size() < params.min_plane_points)
    return false;
  pcl::SACSegmentation<PointT> sac;
  sac.setOptimizeCoefficients(true);
  sac.setModelType(model);
  sac.setAxis(axis);
  sac.setEpsAngle(eps_degrees * kPi / 180.0);
  sac.setMethodType(pcl::SAC_RANSAC);
  sac.setDistanceThreshold(params.distance_threshold);
  sac.setMaxIterations(params.max_iterations);
  sac.setInputCloud(input);
  sac.setIndices(rest);
  pcl::PointIndices inliers;
  pcl::ModelCoefficients coefficients;
  sac.segment(inliers, coefficients);
  if (inliers.indices.size() < params.min_plane_points || coefficients.values.size() != 4)
    return false;
  plane = Eigen::Vector4f(coefficients.values[0], coefficients.values[1], coefficients.values[2],
                          coefficients.values[3]);
  plane /= plane.template head<3>().norm();
  if (orient(plane) < 0.f)
    plane = -plane;
  // The plane is its largest connected patch (cells of area_cell, gaps of a cell bridged, as
  // a far Kinect's depth steps leave): RANSAC's inliers of a plane at table height also hold
  // slices of whatever else crosses that height (a wall, a chair, a box's rim), which are no
  // part of the table and go back to the pool.
  patch = largestPatch(*input, inliers.indices, plane, params);
  const std::set<pcl::index_t> taken(patch.begin(), patch.end());
  auto next = std::make_shared<pcl::Indices>();
  for (const auto i : *rest)
    if (!taken.count(i))
      next->push_back(i);
  if (next->size() == rest->size())
    return false;
  rest = next;
  return true;
}

template <typename PointT>
std::vector<HorizontalPlane>
extractHorizontalPlanes(const typename pcl::PointCloud<PointT>::ConstPtr& input,
                        const pcl::Indices& indices, const Eigen::Vector3f& up,
                        const SupportPlaneParameters& params) {
  constexpr double kPi = 3.14159265358979323846;
  const Eigen::Vector3f axis = up.normalized();
  const pcl::PointCloud<PointT>& cloud = *input;
  const Eigen::Vector3f eye = cloud.sensor_origin_.template head<3>();
  auto rest = std::make_shared<pcl::Indices>(indices);
  std::vector<HorizontalPlane> planes;
  // Each round takes a plane's inliers out, kept or not, so the next round finds another; the
  // rounds are bounded so that a cluttered scan does not slice its clutter forever.
  for (std::size_t round = 0; round < 2 * params.max_planes && planes.size() < params.max_planes;
       ++round) {
    Eigen::Vector4f plane;
    std::vector<pcl::index_t> patch;
    if (!takeNextPlane<PointT>(
            input, rest, pcl::SACMODEL_PERPENDICULAR_PLANE, axis, params.max_up_angle, params,
            [&](const Eigen::Vector4f& p) { return p.template head<3>().dot(axis); }, plane, patch))
      break;

    HorizontalPlane h;
    h.coefficients = plane;
    h.sensor_height = plane.template head<3>().dot(eye) + plane[3];
    h.up_angle = static_cast<float>(std::acos(std::min(1.f, plane.template head<3>().dot(axis))) *
                                    180.0 / kPi);
    // The sensor must see the upper side: below a plane it sees a ceiling or an underside, and
    // the normal folded toward up of a wall facing a pitched camera points away from it.
    if (h.sensor_height <= 0.f || h.up_angle > params.max_up_angle)
      continue;
    h.inliers = std::move(patch);
    const Eigen::Vector3f n = plane.template head<3>();
    h.area = static_cast<float>(patchCells(cloud, h.inliers, plane, params).size() *
                                params.area_cell * params.area_cell);
    Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
    for (const auto i : h.inliers)
      centroid += cloud[i].getVector3fMap().template cast<double>();
    centroid /= static_cast<double>(h.inliers.size());
    h.level = planes.size();
    const float range = static_cast<float>((centroid - eye.template cast<double>()).norm());
    const float tolerance = std::max(
        static_cast<float>(params.distance_threshold),
        static_cast<float>(params.level_depth_steps * params.depth_step_per_m2) * range * range);
    for (std::size_t j = 0; j < planes.size() && h.level == planes.size(); ++j) {
      const auto& root = planes[j];
      if (root.level != j || root.coefficients.template head<3>().dot(n) <
                                 std::cos(params.level_max_angle * kPi / 180.0))
        continue;
      const float height =
          root.coefficients.template head<3>().dot(centroid.cast<float>()) + root.coefficients[3];
      if (std::abs(height) > tolerance)
        continue;
      // Touching: a cell of this patch within the bridged gap of a cell of the level's patches
      // (both in the level's plane).
      std::vector<pcl::index_t> level_points;
      for (const auto& member : planes)
        if (member.level == j)
          level_points.insert(level_points.end(), member.inliers.begin(), member.inliers.end());
      const auto level_cells = patchCells(cloud, level_points, root.coefficients, params);
      bool touches = false;
      for (const auto& [cell, points] : patchCells(cloud, h.inliers, root.coefficients, params))
        for (long du = -2; du <= 2 && !touches; ++du)
          for (long dv = -2; dv <= 2 && !touches; ++dv)
            touches = level_cells.count({cell.first + du, cell.second + dv}) > 0;
      if (touches)
        h.level = j;
    }
    planes.push_back(std::move(h));
  }
  return planes;
}

template <typename PointT>
pcl::Indices findWalls(const typename pcl::PointCloud<PointT>::ConstPtr& input,
                       const pcl::Indices& indices, const Eigen::Vector4f& support,
                       const pcl::Indices& support_points, const SupportPlaneParameters& params) {
  const Eigen::Vector3f up = support.template head<3>();
  const Eigen::Vector3f eye = input->sensor_origin_.template head<3>();
  auto rest = std::make_shared<pcl::Indices>(indices);
  pcl::Indices walls;
  for (std::size_t round = 0; round < params.max_planes; ++round) {
    // Oriented towards the sensor, so that "behind" is away from it.
    Eigen::Vector4f plane;
    std::vector<pcl::index_t> patch;
    if (!takeNextPlane<PointT>(
            input, rest, pcl::SACMODEL_PARALLEL_PLANE, up, params.wall_max_angle, params,
            [&](const Eigen::Vector4f& p) { return p.template head<3>().dot(eye) + p[3]; }, plane,
            patch))
      break;
    const double area = static_cast<double>(patchCells(*input, patch, plane, params).size()) *
                        params.area_cell * params.area_cell;
    if (area < params.min_area)
      continue;
    // A wall bounds the support: the support's points are all on the sensor's side of it. The
    // support goes on behind an object's face (round a box on the floor), not behind a wall.
    std::size_t behind = 0;
    for (const auto i : support_points)
      if (plane.template head<3>().dot((*input)[i].getVector3fMap()) + plane[3] <
          -2.f * static_cast<float>(params.distance_threshold))
        ++behind;
    if (behind <= params.wall_max_support_behind * support_points.size())
      walls.insert(walls.end(), patch.begin(), patch.end());
  }
  return walls;
}

} // namespace ibs
} // namespace pcl

#define PCL_INSTANTIATE_SupportPlane(T)                                                            \
  template std::vector<pcl::ibs::HorizontalPlane> pcl::ibs::extractHorizontalPlanes<T>(            \
      const pcl::PointCloud<T>::ConstPtr&, const pcl::Indices&, const Eigen::Vector3f&,            \
      const pcl::ibs::SupportPlaneParameters&);                                                    \
  template pcl::Indices pcl::ibs::findWalls<T>(                                                    \
      const pcl::PointCloud<T>::ConstPtr&, const pcl::Indices&, const Eigen::Vector4f&,            \
      const pcl::Indices&, const pcl::ibs::SupportPlaneParameters&);
