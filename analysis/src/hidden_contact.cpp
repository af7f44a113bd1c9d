#include <pcl/ibs/analysis/hidden_contact.h>
#include <pcl/ibs/analysis/plane_contact.h>
#include <pcl/ibs/analysis/plane_rest.h>

#include "footprint_hull.h"

#include <pcl/kdtree/kdtree_flann.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <memory>
#include <set>
#include <stdexcept>
#include <vector>

namespace pcl {
namespace ibs {

namespace {

/** The seen points as directions from the camera (unit vectors) with their ranges. */
struct Rays {
  pcl::PointCloud<pcl::PointXYZ>::Ptr directions{new pcl::PointCloud<pcl::PointXYZ>};
  std::vector<float> ranges;
  pcl::KdTreeFLANN<pcl::PointXYZ> tree;
  float max_chord = 0.f; ///< a return must be this near the probe's direction

  Rays(const pcl::PointCloud<pcl::PointXYZL>& seen, const Eigen::Vector3f& camera) {
    for (const auto& s : seen) {
      const Eigen::Vector3f d = s.getVector3fMap() - camera;
      const float r = d.norm();
      if (!std::isfinite(r) || r <= 0.f)
        continue;
      const Eigen::Vector3f n = d / r;
      directions->push_back(pcl::PointXYZ(n.x(), n.y(), n.z()));
      ranges.push_back(r);
    }
    if (directions->size() < 2)
      return;
    tree.setInputCloud(directions);
    // The angle between neighbouring rays (a pixel, for a depth camera): the median over a
    // spread of points, so holes and edges do not move it.
    std::vector<float> chords;
    const std::size_t stride = std::max<std::size_t>(1, directions->size() / 2000);
    std::vector<int> k(2);
    std::vector<float> d2(2);
    for (std::size_t i = 0; i < directions->size(); i += stride)
      if (tree.nearestKSearch((*directions)[i], 2, k, d2) == 2)
        chords.push_back(std::sqrt(d2[1]));
    std::nth_element(chords.begin(), chords.begin() + chords.size() / 2, chords.end());
    max_chord = 1.5f * chords[chords.size() / 2];
  }

  bool usable() const { return directions->size() >= 2 && max_chord > 0.f; }

  /** +1: the camera sees past q (empty there); -1: something at or before q; 0: no return. */
  int probe(const Eigen::Vector3f& q, const Eigen::Vector3f& camera,
            const HiddenContactParameters& params) {
    const Eigen::Vector3f d = q - camera;
    const float r = d.norm();
    if (!(r > 0.f) || !std::isfinite(r))
      return 0; // a probe at the camera has no direction
    const Eigen::Vector3f n = d / r;
    std::vector<int> k(1);
    std::vector<float> d2(1);
    if (tree.nearestKSearch(pcl::PointXYZ(n.x(), n.y(), n.z()), 1, k, d2) != 1 ||
        std::sqrt(d2[0]) > max_chord)
      return 0;
    const float noise = params.noise_sigmas * params.depth_noise * r * r;
    return ranges[k[0]] > r + noise ? 1 : -1;
  }
};

/** The seen points projected on the plane (along two axes orthogonal to up) with their heights. */
struct Projected {
  footprint::Point2 at;
  double height;
  std::uint32_t label;
};

/**
 * Whether some other object's seen points lie in the gap under X: at heights above the plane
 * (beyond X's tolerance) and at most X's lowest seen point plus the tolerance, and either
 * inside X's footprint (the hull of its seen points) or holding X's foot (its probed points)
 * inside the hull of those points. A support under X is seen from the side (its face below X's
 * foot, or its top round X); a neighbour that hides X's foot lies in front of it, outside both.
 */
bool seenUnder(const std::vector<Projected>& seen, std::uint32_t x, std::uint32_t plane_label,
               double floor, double top, const std::vector<footprint::Point2>& x_points,
               const std::vector<footprint::Point2>& foot) {
  std::map<std::uint32_t, std::vector<footprint::Point2>> band;
  for (const Projected& s : seen)
    if (s.label != x && s.label != plane_label && s.height > floor && s.height <= top)
      band[s.label].push_back(s.at);
  if (band.empty())
    return false;
  const std::vector<footprint::Point2> x_hull = footprint::convexHull(x_points);
  for (const auto& [z, points] : band)
    if (footprint::anyInside(x_hull, points) ||
        footprint::anyInside(footprint::convexHull(points), foot))
      return true;
  return false;
}

} // namespace

std::size_t addHiddenPlaneContacts(SceneInteractions& interactions,
                                   const pcl::PointCloud<pcl::PointXYZL>& samples,
                                   const pcl::PointCloud<pcl::PointXYZL>& seen,
                                   std::uint32_t plane_label, const Eigen::Vector3f& up,
                                   const Eigen::Vector3f& camera,
                                   const InteractionParameters& contact,
                                   const HiddenContactParameters& params) {
  checkPlaneContactInputs(up, contact, "hidden contact");
  if (!camera.allFinite())
    throw std::runtime_error("hidden contact: the camera's position must be finite");
  if (!std::isfinite(params.depth_noise) || params.depth_noise < 0.f ||
      !std::isfinite(params.noise_sigmas) || params.noise_sigmas < 0.f ||
      !(params.seen_share >= 0.f && params.seen_share <= 1.f))
    throw std::runtime_error("hidden contact: the noise must be finite and >= 0, the seen share "
                             "in [0, 1]");
  const std::optional<PlaneInScene> plane = findPlane(interactions, samples, plane_label, up);
  if (!plane)
    return 0;
  const std::size_t p = plane->index;
  const Eigen::Vector3f u = plane->up;
  const double plane_height = plane->height;
  Rays rays(seen, camera);
  if (!rays.usable())
    return 0;
  const std::set<std::uint32_t> over =
      objectsOverOthers(samples, interactions, plane_label, up, contact);
  const Eigen::Vector3f ax = u.unitOrthogonal(), bx = u.cross(ax);
  std::vector<Projected> projected;
  projected.reserve(seen.size());
  for (const auto& s : seen)
    if (s.getVector3fMap().allFinite())
      projected.push_back(
          {footprint::Point2(s.getVector3fMap().dot(ax), s.getVector3fMap().dot(bx)),
           static_cast<double>(s.getVector3fMap().dot(u)), s.label});
  std::size_t added = 0;
  for (std::size_t i = 0; i < interactions.size(); ++i) {
    const std::uint32_t x = interactions.labels[i];
    const double step = interactions.spacing[i];
    if (x == plane_label || over.count(x) || interactions.contact(i, p) != 0 ||
        !std::isfinite(interactions.gap(i, p)) || !(step > 0.0))
      continue;
    std::vector<Eigen::Vector3f> points;
    double low = std::numeric_limits<double>::infinity();
    for (const auto& s : seen)
      if (s.label == x && s.getVector3fMap().allFinite()) {
        points.push_back(s.getVector3fMap());
        low = std::min(low, static_cast<double>(points.back().dot(u)));
      }
    const double tolerance = contactTolerance(contact, step);
    const double floor = plane_height + tolerance;
    if (params.seen_under_guard && !points.empty()) {
      std::vector<footprint::Point2> x_points, foot;
      for (const Eigen::Vector3f& s : points) {
        x_points.emplace_back(s.dot(ax), s.dot(bx));
        if (s.dot(u) <= low + step)
          foot.push_back(x_points.back());
      }
      if (seenUnder(projected, x, plane_label, floor, low + tolerance, x_points, foot))
        continue;
    }
    std::size_t empty = 0, hidden = 0, probes = 0;
    for (const Eigen::Vector3f& s : points) {
      const double h = s.dot(u);
      if (h > low + step)
        continue;
      for (double t = h - step; t > floor; t -= step, ++probes) {
        const int seen_there = rays.probe(s - static_cast<float>(h - t) * u, camera, params);
        empty += seen_there > 0;
        hidden += seen_there < 0;
      }
    }
    const std::size_t answered = empty + hidden;
    if (probes == 0 || (answered > 0 && static_cast<double>(empty) >= params.seen_share * answered))
      continue;
    interactions.contact(i, p) = interactions.contact(p, i) = 1;
    ++added;
  }
  return added;
}

} // namespace ibs
} // namespace pcl
