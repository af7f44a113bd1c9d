#include <pcl/ibs/analysis/support_relations.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <utility>

namespace pcl {
namespace ibs {

namespace {

using Cell = std::pair<long, long>;

/** One object in plan view: per cell its lowest and highest height; its base and top. */
struct PlanView {
  std::map<Cell, std::pair<float, float>> cells; ///< cell -> (lowest, highest)
  float base = 0.f;
  float top = 0.f;    ///< the height below which all but base_percentile of its points lie
  float middle = 0.f; ///< the median height
  Cell lo, hi;        ///< plan bounds, in cells
  Cell centre;        ///< the cell of the plan centroid
};

PlanView planView(const pcl::PointCloud<pcl::PointXYZ>& cloud, const Eigen::Vector3f& up,
                  const Eigen::Vector3f& u, const Eigen::Vector3f& v, const SupportParameters& p) {
  PlanView view;
  std::vector<float> heights;
  heights.reserve(cloud.size());
  for (const auto& point : cloud) {
    const Eigen::Vector3f x = point.getVector3fMap();
    const float h = x.dot(up);
    heights.push_back(h);
    const Cell cell(static_cast<long>(std::floor(x.dot(u) / p.cell_size)),
                    static_cast<long>(std::floor(x.dot(v) / p.cell_size)));
    const auto it = view.cells.find(cell);
    if (it == view.cells.end()) {
      view.cells.emplace(cell, std::make_pair(h, h));
    } else {
      it->second.first = std::min(it->second.first, h);
      it->second.second = std::max(it->second.second, h);
    }
  }
  Eigen::Vector2d sum = Eigen::Vector2d::Zero();
  view.lo = {std::numeric_limits<long>::max(), std::numeric_limits<long>::max()};
  view.hi = {std::numeric_limits<long>::min(), std::numeric_limits<long>::min()};
  for (const auto& [cell, range] : view.cells) {
    view.lo = {std::min(view.lo.first, cell.first), std::min(view.lo.second, cell.second)};
    view.hi = {std::max(view.hi.first, cell.first), std::max(view.hi.second, cell.second)};
  }
  for (const auto& point : cloud)
    sum += Eigen::Vector2d(point.getVector3fMap().dot(u), point.getVector3fMap().dot(v));
  if (!cloud.empty())
    view.centre = {static_cast<long>(std::floor(sum.x() / cloud.size() / p.cell_size)),
                   static_cast<long>(std::floor(sum.y() / cloud.size() / p.cell_size))};
  if (!heights.empty()) {
    const auto m = heights.size() / 2;
    std::nth_element(heights.begin(), heights.begin() + m, heights.end());
    view.middle = heights[m];
    const auto k = static_cast<std::size_t>(p.base_percentile * (heights.size() - 1));
    std::nth_element(heights.begin(), heights.begin() + k, heights.end());
    view.base = heights[k];
    const std::size_t t = heights.size() - 1 - k;
    std::nth_element(heights.begin(), heights.begin() + t, heights.end());
    view.top = heights[t];
  }
  return view;
}

} // namespace

std::vector<SupportRelation> findSupportRelations(const Scene& scene, const Eigen::Vector3f& up,
                                                  const SupportParameters& params) {
  const Eigen::Vector3f n = up.normalized();
  // Plan axes: any orthonormal pair normal to up.
  const Eigen::Vector3f u = n.unitOrthogonal(), v = n.cross(u);
  std::vector<std::pair<std::uint32_t, PlanView>> views;
  for (const auto& o : scene.objects)
    if (o.cloud && !o.cloud->empty())
      views.emplace_back(o.label, planView(*o.cloud, n, u, v, params));

  std::vector<SupportRelation> out;
  for (const auto& [x_label, x] : views)
    for (const auto& [y_label, y] : views) {
      if (x_label == y_label)
        continue;
      std::size_t contacts = 0;
      const bool y_flat = y.top - y.base <= params.base_band;
      for (const auto& [cell, x_range] : x.cells) {
        const auto it = y.cells.find(cell);
        if (it == y.cells.end())
          continue;
        // X's low near its base on Y's high, and Y's high above Y's own base unless Y is flat
        // (a table): a cell at two objects' feet (both low at the table) is no contact.
        const float low = x_range.first, high = it->second.second;
        if (std::abs(low - high) <= params.max_gap && low <= x.base + params.base_band &&
            (y_flat || high > y.base + params.base_band))
          ++contacts;
      }
      // A flat support (a table) is a plane under everything over it: X rests on it when X's
      // base is at its height over its plan extent, even where the scan saw no contact (X's
      // foot hidden behind another object).
      const bool on_plane = y_flat && std::abs(x.base - y.middle) <= params.max_gap &&
                            y.lo.first <= x.centre.first && x.centre.first <= y.hi.first &&
                            y.lo.second <= x.centre.second && x.centre.second <= y.hi.second;
      if (contacts >= params.min_contact_cells || on_plane)
        out.push_back({x_label, y_label, contacts});
    }
  return out;
}

} // namespace ibs
} // namespace pcl
