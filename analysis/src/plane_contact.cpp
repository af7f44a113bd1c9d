#include <pcl/ibs/analysis/plane_contact.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <stdexcept>
#include <vector>

namespace pcl {
namespace ibs {

std::size_t addPlaneContacts(SceneInteractions& interactions,
                             const pcl::PointCloud<pcl::PointXYZL>& samples,
                             std::uint32_t plane_label, const Eigen::Vector3f& up,
                             const InteractionParameters& params) {
  if (!up.allFinite() || up.norm() == 0.f)
    throw std::runtime_error("plane contact: the up axis must be a finite non-zero vector");
  if (!std::isfinite(params.contact_spacings) || params.contact_spacings < 0.f ||
      !std::isfinite(params.contact_distance) || params.contact_distance < 0.f)
    throw std::runtime_error("plane contact: the contact tolerance must be finite and >= 0");
  const std::size_t p = interactions.indexOf(plane_label);
  if (p >= interactions.size())
    return 0;
  const Eigen::Vector3f u = up.normalized();
  std::vector<float> plane_heights;
  std::map<std::uint32_t, float> lowest;
  for (const auto& s : samples) {
    const float h = s.getVector3fMap().dot(u);
    if (s.label == plane_label) {
      plane_heights.push_back(h);
      continue;
    }
    auto [it, inserted] = lowest.emplace(s.label, h);
    if (!inserted)
      it->second = std::min(it->second, h);
  }
  if (plane_heights.empty())
    return 0;
  // The median: the plane's samples lie on it up to noise, and a few stray ones do not move it.
  std::nth_element(plane_heights.begin(), plane_heights.begin() + plane_heights.size() / 2,
                   plane_heights.end());
  const double plane_height = plane_heights[plane_heights.size() / 2];
  std::size_t added = 0;
  for (const auto& [label, height] : lowest) {
    const std::size_t i = interactions.indexOf(label);
    if (i >= interactions.size() || interactions.contact(i, p) != 0 ||
        !std::isfinite(interactions.gap(i, p)))
      continue;
    const double tolerance = params.contact_distance > 0.f
                                 ? params.contact_distance
                                 : params.contact_spacings * interactions.spacing[i];
    if (std::abs(height - plane_height) <= tolerance) {
      interactions.contact(i, p) = interactions.contact(p, i) = 1;
      ++added;
    }
  }
  return added;
}

} // namespace ibs
} // namespace pcl
