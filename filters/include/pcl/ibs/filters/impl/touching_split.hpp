#pragma once
#include <pcl/features/normal_3d.h>
#include <pcl/filters/voxel_grid.h>

#include <Eigen/Eigenvalues>
#include <pcl/ibs/filters/touching_split.h>
#include <pcl/kdtree/kdtree_flann.h>
#include <pcl/search/kdtree.h>
#include <pcl/segmentation/extract_clusters.h>
#include <pcl/surface/convex_hull.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <utility>

namespace pcl {
namespace ibs {
namespace touching_split_detail {

/** A convex footprint on the support's plane (pcl::ConvexHull in 2D), corners in order. */
class Footprint {
public:
  explicit Footprint(const std::vector<Eigen::Vector2f>& points) {
    auto flat = std::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
    for (const auto& p : points)
      flat->push_back(pcl::PointXYZ(p.x(), p.y(), 0.f));
    pcl::PointCloud<pcl::PointXYZ> hull;
    pcl::ConvexHull<pcl::PointXYZ> builder;
    builder.setDimension(2);
    builder.setInputCloud(flat);
    builder.reconstruct(hull);
    for (const auto& c : hull)
      corners_.emplace_back(c.x, c.y);
    // The hull's corners come in angular order, either way round: make them counter-clockwise.
    if (area() < 0.f)
      std::reverse(corners_.begin(), corners_.end());
  }
  /** The area inside the border (negative while the corners run clockwise). */
  float area() const {
    float twice_area = 0.f;
    for (std::size_t i = 0; i < corners_.size(); ++i) {
      const auto& a = corners_[i];
      const auto& b = corners_[(i + 1) % corners_.size()];
      twice_area += a.x() * b.y() - b.x() * a.y();
    }
    return twice_area / 2;
  }
  /** How far \a p lies inside the border (negative outside; -inf for a degenerate hull). */
  float depth(const Eigen::Vector2f& p) const {
    if (corners_.size() < 3)
      return -std::numeric_limits<float>::infinity();
    float d = std::numeric_limits<float>::infinity();
    for (std::size_t i = 0; i < corners_.size(); ++i) {
      const Eigen::Vector2f e = corners_[(i + 1) % corners_.size()] - corners_[i];
      const float length = e.norm();
      if (length <= 0.f)
        continue;
      // Left of a counter-clockwise edge is inside.
      d = std::min(d, (e.x() * (p.y() - corners_[i].y()) - e.y() * (p.x() - corners_[i].x())) /
                          length);
    }
    return d;
  }

private:
  std::vector<Eigen::Vector2f> corners_;
};

/** Heights of the horizontal patches among \a heights (sorted in place), most points first:
 * the window of 2 x half_width holding the most heights, taken out, and again. */
inline std::vector<float> patchHeights(std::vector<float>& heights, double half_width,
                                       std::size_t min_points, std::size_t max_patches) {
  std::vector<float> out;
  std::sort(heights.begin(), heights.end());
  while (out.size() < max_patches && heights.size() >= min_points) {
    std::size_t best_begin = 0, best_count = 0;
    for (std::size_t b = 0, e = 0; b < heights.size(); ++b) {
      while (e < heights.size() && heights[e] <= heights[b] + 2 * half_width)
        ++e;
      if (e - b > best_count) {
        best_count = e - b;
        best_begin = b;
      }
    }
    if (best_count < min_points)
      break;
    out.push_back(heights[best_begin + best_count / 2]);
    heights.erase(heights.begin() + static_cast<std::ptrdiff_t>(best_begin),
                  heights.begin() + static_cast<std::ptrdiff_t>(best_begin + best_count));
  }
  return out;
}

/** The \a q quantile (0..1) of \a values (reordered). */
inline float quantile(std::vector<float>& values, double q) {
  const auto at = static_cast<std::ptrdiff_t>(q * static_cast<double>(values.size() - 1));
  std::nth_element(values.begin(), values.begin() + at, values.end());
  return values[static_cast<std::size_t>(at)];
}

} // namespace touching_split_detail

template <typename PointT>
std::vector<pcl::Indices>
splitTouchingObjects(const typename pcl::PointCloud<PointT>::ConstPtr& cloud,
                     const pcl::Indices& cluster, const Eigen::Vector4f& support,
                     const TouchingSplitParameters& params) {
  // Settings that leave nothing to measure (an empty base, a zero voxel) keep the cluster whole.
  if (!(params.analysis_leaf > 0.f) || !(params.base_band > 0.f) || !(params.normal_radius > 0.f) ||
      !(params.cluster_tolerance > 0.f) || !(params.patch_half_width > 0.f) ||
      params.min_part_points < 1 || cluster.size() < 2 * params.min_part_points)
    return {cluster};
  const Eigen::Vector3f up = support.head<3>();
  const Eigen::Vector3f e1 = up.unitOrthogonal(), e2 = up.cross(e1);
  auto raw = std::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
  raw->reserve(cluster.size());
  for (const auto i : cluster)
    raw->push_back(pcl::PointXYZ((*cloud)[i].x, (*cloud)[i].y, (*cloud)[i].z));
  auto local = std::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
  pcl::VoxelGrid<pcl::PointXYZ> grid;
  grid.setInputCloud(raw);
  const auto leaf = static_cast<float>(params.analysis_leaf);
  grid.setLeafSize(leaf, leaf, leaf);
  grid.filter(*local);
  const std::size_t n = local->size();
  if (n < 2 * params.min_part_points)
    return {cluster};
  std::vector<float> height(n);
  std::vector<Eigen::Vector2f> flat(n);
  for (std::size_t k = 0; k < n; ++k) {
    const Eigen::Vector3f p = (*local)[k].getVector3fMap();
    height[k] = up.dot(p) + support[3];
    flat[k] = Eigen::Vector2f(e1.dot(p), e2.dot(p));
  }

  // Which points lie on a horizontal face (either sign: NormalEstimation does not orient).
  pcl::NormalEstimation<pcl::PointXYZ, pcl::Normal> estimation;
  estimation.setInputCloud(local);
  estimation.setSearchMethod(std::make_shared<pcl::search::KdTree<pcl::PointXYZ>>());
  estimation.setRadiusSearch(params.normal_radius);
  pcl::PointCloud<pcl::Normal> normals;
  estimation.compute(normals);
  const float min_cos = static_cast<float>(std::cos(params.max_normal_angle * M_PI / 180.0));
  const float max_wall_cos = static_cast<float>(std::sin(params.max_normal_angle * M_PI / 180.0));
  std::vector<bool> horizontal(n, false), wall(n, false);
  for (std::size_t k = 0; k < n; ++k) {
    const Eigen::Vector3f m = normals[k].getNormalVector3fMap();
    horizontal[k] = m.allFinite() && std::abs(m.dot(up)) >= min_cos;
    wall[k] = m.allFinite() && std::abs(m.dot(up)) <= max_wall_cos;
  }

  // Side by side: `upper` rises from one edge of the face at height h of `part`. The cut is the
  // vertical plane along that edge, at the face's far side; the two parts are what lies on
  // either side of it (nothing, if the face is not one-sided or a part is no object).
  const auto sideBySide = [&](const pcl::Indices& part, float h,
                              const pcl::Indices& upper) -> std::vector<pcl::Indices> {
    float lowest = std::numeric_limits<float>::infinity();
    for (const auto k : upper)
      lowest = std::min(lowest, height[k]);
    auto base = std::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
    Eigen::Vector2f base_mean = Eigen::Vector2f::Zero();
    for (const auto k : upper)
      if (height[k] < lowest + params.base_band) {
        base->push_back(pcl::PointXYZ(flat[k].x(), flat[k].y(), 0.f));
        base_mean += flat[k];
      }
    base_mean /= static_cast<float>(base->size());
    pcl::KdTreeFLANN<pcl::PointXYZ> near_base;
    near_base.setInputCloud(base);
    std::vector<Eigen::Vector2f> face, edge;
    pcl::Indices k1(1);
    std::vector<float> d1(1);
    for (const auto k : part)
      if (horizontal[k] && std::abs(height[k] - h) <= params.patch_half_width) {
        face.push_back(flat[k]);
        if (near_base.nearestKSearch(pcl::PointXYZ(flat[k].x(), flat[k].y(), 0.f), 1, k1, d1) ==
                1 &&
            d1[0] <= params.edge_reach * params.edge_reach)
          edge.push_back(flat[k]);
      }
    if (edge.size() < 8)
      return {};
    // The edge's direction (its points' principal axis); across it, towards what rises.
    Eigen::Vector2f edge_mean = Eigen::Vector2f::Zero(), face_mean = Eigen::Vector2f::Zero();
    for (const auto& e : edge)
      edge_mean += e;
    edge_mean /= static_cast<float>(edge.size());
    for (const auto& f : face)
      face_mean += f;
    face_mean /= static_cast<float>(face.size());
    Eigen::Matrix2f scatter = Eigen::Matrix2f::Zero();
    for (const auto& e : edge)
      scatter += (e - edge_mean) * (e - edge_mean).transpose();
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2f> axes(scatter);
    Eigen::Vector2f across(-axes.eigenvectors()(1, 1), axes.eigenvectors()(0, 1));
    if (across.dot(base_mean - face_mean) < 0.f)
      across = -across;
    std::vector<float> offsets;
    for (const auto& f : face)
      offsets.push_back(across.dot(f));
    // The face's far side (its noise is a few millimetres: the rest of it would be a sliver of
    // the lower object beyond the cut).
    const float cut =
        touching_split_detail::quantile(offsets, 0.99) + static_cast<float>(params.inside_margin);
    std::size_t beyond = 0;
    for (const auto& b : *base)
      beyond += across.dot(Eigen::Vector2f(b.x, b.y)) >= cut - params.inside_margin;
    if (beyond < params.min_beyond_fraction * base->size())
      return {};
    pcl::Indices near_side, far_side;
    std::vector<float> far_offsets;
    bool near_foot = false, far_foot = false;
    for (const auto k : part) {
      const float o = across.dot(flat[k]);
      const bool foot = height[k] <= params.max_foot_height;
      if (o <= cut) {
        near_side.push_back(k);
        near_foot = near_foot || foot;
      } else {
        far_side.push_back(k);
        far_offsets.push_back(o);
        far_foot = far_foot || foot;
      }
    }
    if (near_side.size() < params.min_part_points || far_side.size() < params.min_part_points ||
        !near_foot || !far_foot)
      return {};
    const float far_near = touching_split_detail::quantile(far_offsets, 0.02);
    const float far_far = touching_split_detail::quantile(far_offsets, 0.98);
    if (far_far - far_near < params.min_side_depth)
      return {};
    return {near_side, far_side};
  };

  // A step from each part in `uppers` down to the face at height h (of `part`): of its lowest
  // points that border the face (a point of the face's level within edge_reach on the support's
  // plane), min_crease_fraction have one within max_crease_gap, as a wall has at its foot and a
  // slope has not. Lowest points with no face beside them (the far side, hidden from the camera;
  // a side-by-side pair's free sides) say nothing either way.
  const auto stepsDown = [&](const pcl::Indices& part, float h,
                             const std::vector<pcl::PointIndices>& uppers,
                             const std::vector<bool>& is_upper) {
    auto level = std::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
    for (const auto k : part)
      if (!is_upper[k] && std::abs(height[k] - h) <= params.patch_half_width / 2)
        level->push_back(pcl::PointXYZ(flat[k].x(), flat[k].y(), 0.f));
    if (level->empty())
      return false;
    pcl::KdTreeFLANN<pcl::PointXYZ> near_level;
    near_level.setInputCloud(level);
    pcl::Indices k1(1);
    std::vector<float> d1(1);
    const double gap2 = params.max_crease_gap * params.max_crease_gap;
    const double reach2 = params.edge_reach * params.edge_reach;
    for (const auto& u : uppers) {
      float lowest = std::numeric_limits<float>::infinity();
      for (const auto k : u.indices)
        lowest = std::min(lowest, height[k]);
      std::size_t bordering = 0, stepped = 0;
      for (const auto k : u.indices)
        if (height[k] < lowest + params.upper_clearance &&
            near_level.nearestKSearch(pcl::PointXYZ(flat[k].x(), flat[k].y(), 0.f), 1, k1, d1) ==
                1 &&
            d1[0] <= reach2) {
          ++bordering;
          stepped += d1[0] <= gap2;
        }
      if (bordering == 0 || stepped < params.min_crease_fraction * bordering)
        return false;
    }
    return true;
  };

  // One split of `part` (positions in local): the lower part first, then what stands on it.
  const auto splitOnce = [&](const pcl::Indices& part) -> std::vector<pcl::Indices> {
    std::vector<float> faces;
    for (const auto k : part)
      if (horizontal[k] && height[k] >= params.min_lower_height)
        faces.push_back(height[k]);
    for (const float h : touching_split_detail::patchHeights(faces, params.patch_half_width,
                                                             params.min_patch_points, 4)) {
      pcl::Indices above;
      for (const auto k : part)
        if (height[k] > h + params.upper_clearance)
          above.push_back(k);
      if (above.size() < params.min_part_points)
        continue;
      auto tree = std::make_shared<pcl::search::KdTree<pcl::PointXYZ>>();
      tree->setInputCloud(local, std::make_shared<pcl::Indices>(above));
      pcl::EuclideanClusterExtraction<pcl::PointXYZ> clustering;
      clustering.setClusterTolerance(params.cluster_tolerance);
      clustering.setMinClusterSize(static_cast<int>(params.min_part_points));
      clustering.setSearchMethod(tree);
      clustering.setInputCloud(local);
      clustering.setIndices(std::make_shared<pcl::Indices>(above));
      std::vector<pcl::PointIndices> uppers;
      clustering.extract(uppers);
      if (uppers.empty())
        continue;
      std::vector<bool> is_upper(n, false);
      for (const auto& u : uppers)
        for (const auto k : u.indices)
          is_upper[k] = true;
      pcl::Indices lower;
      std::vector<Eigen::Vector2f> lower_flat;
      for (const auto k : part)
        if (!is_upper[k]) {
          lower.push_back(k);
          lower_flat.push_back(flat[k]);
        }
      if (lower.size() < params.min_part_points)
        continue;
      // Each part above must stand inside the lower part's footprint: a rim, a back or the
      // taller of two objects side by side rises from its border.
      const touching_split_detail::Footprint footprint(lower_flat);
      bool stands_inside = true;
      std::vector<Eigen::Vector2f> top; // the face and the bases on it
      for (const auto k : part)
        if (horizontal[k] && std::abs(height[k] - h) <= params.patch_half_width)
          top.push_back(flat[k]);
      for (const auto& u : uppers) {
        float lowest = std::numeric_limits<float>::infinity();
        for (const auto k : u.indices)
          lowest = std::min(lowest, height[k]);
        std::size_t base = 0, inside = 0;
        for (const auto k : u.indices)
          if (height[k] < lowest + params.base_band) {
            ++base;
            inside += footprint.depth(flat[k]) >= params.inside_margin;
            top.push_back(flat[k]);
          }
        stands_inside = stands_inside && inside >= params.min_inside_fraction * base;
      }
      std::size_t under = 0, walls = 0;
      for (const auto k : lower)
        if (height[k] < h - params.upper_clearance) {
          ++under;
          walls += wall[k];
        }
      stands_inside = stands_inside && walls >= params.min_wall_fraction * under;
      // A rule that holds for a flat-topped bump must not split it either way below.
      const bool steps = params.max_crease_gap <= 0.0 || stepsDown(part, h, uppers, is_upper);
      stands_inside = stands_inside && steps;
      stands_inside = stands_inside && touching_split_detail::Footprint(top).area() >=
                                           params.min_top_cover * footprint.area();
      if (stands_inside) {
        // The clearance left the upper objects' lowest centimetre or so with the lower part:
        // what of it is no face point and lies next to an upper object is that object's.
        auto upper_points = std::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
        std::vector<std::size_t> owner;
        for (std::size_t u = 0; u < uppers.size(); ++u)
          for (const auto k : uppers[u].indices) {
            upper_points->push_back((*local)[k]);
            owner.push_back(u);
          }
        pcl::KdTreeFLANN<pcl::PointXYZ> near_upper;
        near_upper.setInputCloud(upper_points);
        pcl::Indices k1(1);
        std::vector<float> d1(1);
        const float reach = static_cast<float>(params.upper_clearance);
        std::vector<pcl::Indices> parts{pcl::Indices()};
        for (auto& u : uppers)
          parts.push_back(std::move(u.indices));
        for (const auto k : lower) {
          const bool band = height[k] > h + params.patch_half_width && !horizontal[k];
          if (band && near_upper.nearestKSearch((*local)[k], 1, k1, d1) == 1 &&
              d1[0] <= reach * reach)
            parts[owner[k1[0]] + 1].push_back(k);
          else
            parts[0].push_back(k);
        }
        return parts;
      }
      if (params.split_side_by_side && uppers.size() == 1 && steps) {
        auto parts = sideBySide(part, h, uppers[0].indices);
        if (!parts.empty())
          return parts;
      }
    }
    return {};
  };

  std::vector<pcl::Indices> done, todo{pcl::Indices()};
  for (std::size_t k = 0; k < n; ++k)
    todo[0].push_back(static_cast<pcl::index_t>(k));
  while (!todo.empty()) {
    pcl::Indices part = std::move(todo.back());
    todo.pop_back();
    std::vector<pcl::Indices> parts;
    if (static_cast<int>(done.size() + todo.size()) + 1 < params.max_parts)
      parts = splitOnce(part);
    if (parts.empty()) {
      done.push_back(std::move(part));
      continue;
    }
    for (auto& p : parts)
      todo.push_back(std::move(p));
  }
  if (done.size() == 1)
    return {cluster};
  // Back to the cloud's indices (each point to its nearest voxel's part), the lowest part first.
  std::vector<std::size_t> part_of(n, 0);
  std::vector<float> lowest(done.size(), std::numeric_limits<float>::infinity());
  for (std::size_t d = 0; d < done.size(); ++d)
    for (const auto k : done[d]) {
      part_of[k] = d;
      lowest[d] = std::min(lowest[d], height[k]);
    }
  pcl::KdTreeFLANN<pcl::PointXYZ> voxels;
  voxels.setInputCloud(local);
  std::vector<std::pair<float, pcl::Indices>> ordered(done.size());
  for (std::size_t d = 0; d < done.size(); ++d)
    ordered[d].first = lowest[d];
  pcl::Indices nearest(1);
  std::vector<float> d2(1);
  for (std::size_t r = 0; r < raw->size(); ++r)
    if (voxels.nearestKSearch((*raw)[r], 1, nearest, d2) == 1)
      ordered[part_of[nearest[0]]].second.push_back(cluster[r]);
  std::stable_sort(ordered.begin(), ordered.end(),
                   [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<pcl::Indices> out;
  for (auto& o : ordered)
    out.push_back(std::move(o.second));
  return out;
}

} // namespace ibs
} // namespace pcl

#define PCL_INSTANTIATE_TouchingSplit(T)                                                           \
  template std::vector<pcl::Indices> pcl::ibs::splitTouchingObjects<T>(                            \
      const pcl::PointCloud<T>::ConstPtr&, const pcl::Indices&, const Eigen::Vector4f&,            \
      const pcl::ibs::TouchingSplitParameters&);
