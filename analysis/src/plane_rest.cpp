#include <pcl/ibs/analysis/plane_contact.h>
#include <pcl/ibs/analysis/plane_rest.h>

#include "footprint_hull.h"

#include <algorithm>
#include <cmath>
#include <map>

namespace pcl {
namespace ibs {

namespace {

using footprint::Point2;

/** One object's samples on the plane (coordinates along two axes orthogonal to up), their hull
 * and their extent along up. */
struct Footprint {
  std::vector<Point2> points, hull;
  double low = 0.0, high = 0.0;
};

bool overlap(const Footprint& a, const Footprint& b) {
  return footprint::anyInside(a.hull, b.points) || footprint::anyInside(b.hull, a.points);
}

} // namespace

std::set<std::uint32_t> objectsOverOthers(const pcl::PointCloud<pcl::PointXYZL>& samples,
                                          const SceneInteractions& interactions,
                                          std::uint32_t plane_label, const Eigen::Vector3f& up,
                                          const InteractionParameters& params) {
  checkPlaneContactInputs(up, params, "plane rest");
  const Eigen::Vector3f u = up.normalized();
  const Eigen::Vector3f a = u.unitOrthogonal(), b = u.cross(a);
  std::map<std::uint32_t, Footprint> feet;
  for (const auto& s : samples) {
    if (s.label == plane_label)
      continue;
    const Eigen::Vector3f p = s.getVector3fMap();
    const double h = p.dot(u);
    auto [it, inserted] = feet.emplace(s.label, Footprint{});
    Footprint& f = it->second;
    f.low = inserted ? h : std::min(f.low, h);
    f.high = inserted ? h : std::max(f.high, h);
    f.points.emplace_back(p.dot(a), p.dot(b));
  }
  for (auto& [label, f] : feet)
    f.hull = footprint::convexHull(f.points);
  auto tolerance = [&](std::uint32_t label) {
    const std::size_t i = interactions.indexOf(label);
    return i < interactions.size() ? contactTolerance(params, interactions.spacing[i]) : 0.0;
  };
  auto touching = [&](std::uint32_t a, std::uint32_t b) {
    const std::size_t i = interactions.indexOf(a), j = interactions.indexOf(b);
    return i < interactions.size() && j < interactions.size() && interactions.contact(i, j) != 0;
  };
  std::set<std::uint32_t> over;
  for (const auto& [x, fx] : feet)
    for (const auto& [z, fz] : feet) {
      if (z == x)
        continue;
      // Both extremes carry their object's noise, hence both tolerances.
      const double tolerances = tolerance(x) + tolerance(z);
      if ((fz.high <= fx.low + tolerances && overlap(fx, fz)) ||
          (touching(x, z) && fz.low < fx.low - tolerances)) {
        over.insert(x);
        break;
      }
    }
  return over;
}

std::vector<PlaneRestChange> claimPlaneRests(PairLabels& claims,
                                             const pcl::PointCloud<pcl::PointXYZL>& samples,
                                             const SceneInteractions& interactions,
                                             std::uint32_t plane_label, const Eigen::Vector3f& up,
                                             const InteractionParameters& params,
                                             const SupportClassNames& names) {
  const std::set<std::uint32_t> over =
      objectsOverOthers(samples, interactions, plane_label, up, params);
  const std::size_t p = interactions.indexOf(plane_label);
  std::vector<PlaneRestChange> changes;
  if (p >= interactions.size())
    return changes;
  const Eigen::Vector3f u = up.normalized();
  const double plane_height = planeHeight(samples, plane_label, u);
  if (!std::isfinite(plane_height))
    return changes;
  for (const auto& [x, low] : lowestHeights(samples, u)) {
    const std::size_t i = interactions.indexOf(x);
    if (x == plane_label || i >= interactions.size() || over.count(x) ||
        !std::isfinite(interactions.gap(i, p)) ||
        std::abs(low - plane_height) > contactTolerance(params, interactions.spacing[i]))
      continue;
    const std::pair<DirectedPair, const std::string*> wanted[] = {
        {{x, plane_label}, &names.on_top_of}, {{plane_label, x}, &names.supports}};
    for (const auto& [pair, name] : wanted) {
      const auto claim = claims.find(pair);
      if (claim == claims.end() || claim->second == *name)
        continue;
      changes.push_back({pair, claim->second, *name, low - plane_height});
      claim->second = *name;
    }
  }
  return changes;
}

} // namespace ibs
} // namespace pcl
