#include <pcl/ibs/analysis/plane_contact.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace pcl {
namespace ibs {

void checkPlaneContactInputs(const Eigen::Vector3f& up, const InteractionParameters& params,
                             const char* what) {
  if (!up.allFinite() || up.norm() == 0.f)
    throw std::runtime_error(std::string(what) + ": the up axis must be a finite non-zero vector");
  if (!std::isfinite(params.contact_spacings) || params.contact_spacings < 0.f ||
      !std::isfinite(params.contact_distance) || params.contact_distance < 0.f)
    throw std::runtime_error(std::string(what) + ": the contact tolerance must be finite and >= 0");
}

double contactTolerance(const InteractionParameters& params, double spacing) {
  return params.contact_distance > 0.f ? params.contact_distance
                                       : params.contact_spacings * spacing;
}

double planeHeight(const pcl::PointCloud<pcl::PointXYZL>& samples, std::uint32_t plane_label,
                   const Eigen::Vector3f& up) {
  std::vector<float> heights;
  for (const auto& s : samples)
    if (s.label == plane_label)
      heights.push_back(s.getVector3fMap().dot(up));
  if (heights.empty())
    return std::numeric_limits<double>::quiet_NaN();
  std::nth_element(heights.begin(), heights.begin() + heights.size() / 2, heights.end());
  return heights[heights.size() / 2];
}

std::optional<PlaneInScene> findPlane(const SceneInteractions& interactions,
                                      const pcl::PointCloud<pcl::PointXYZL>& samples,
                                      std::uint32_t plane_label, const Eigen::Vector3f& up) {
  PlaneInScene plane;
  plane.index = interactions.indexOf(plane_label);
  if (plane.index >= interactions.size())
    return std::nullopt;
  plane.up = up.normalized();
  plane.height = planeHeight(samples, plane_label, plane.up);
  if (!std::isfinite(plane.height))
    return std::nullopt;
  return plane;
}

std::map<std::uint32_t, double> lowestHeights(const pcl::PointCloud<pcl::PointXYZL>& samples,
                                              const Eigen::Vector3f& up) {
  std::map<std::uint32_t, double> lowest;
  for (const auto& s : samples) {
    const double h = s.getVector3fMap().dot(up);
    auto [it, inserted] = lowest.emplace(s.label, h);
    if (!inserted)
      it->second = std::min(it->second, h);
  }
  return lowest;
}

std::size_t addPlaneContacts(SceneInteractions& interactions,
                             const pcl::PointCloud<pcl::PointXYZL>& samples,
                             std::uint32_t plane_label, const Eigen::Vector3f& up,
                             const InteractionParameters& params) {
  checkPlaneContactInputs(up, params, "plane contact");
  const std::optional<PlaneInScene> plane = findPlane(interactions, samples, plane_label, up);
  if (!plane)
    return 0;
  const std::size_t p = plane->index;
  const Eigen::Vector3f u = plane->up;
  const double plane_height = plane->height;
  std::size_t added = 0;
  for (const auto& [label, height] : lowestHeights(samples, u)) {
    const std::size_t i = interactions.indexOf(label);
    if (label == plane_label || i >= interactions.size() || interactions.contact(i, p) != 0 ||
        !std::isfinite(interactions.gap(i, p)))
      continue;
    if (std::abs(height - plane_height) <= contactTolerance(params, interactions.spacing[i])) {
      interactions.contact(i, p) = interactions.contact(p, i) = 1;
      ++added;
    }
  }
  return added;
}

} // namespace ibs
} // namespace pcl
