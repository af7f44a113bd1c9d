#include <pcl/ibs/analysis/support_level.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>

namespace pcl {
namespace ibs {

std::vector<LevelRuleChange>
gateSupportByLevel(PairLabels& claims, const pcl::PointCloud<pcl::PointXYZL>& samples,
                   const SceneInteractions& interactions, std::uint32_t plane_label,
                   const Eigen::Vector3f& up, const InteractionParameters& params,
                   const SupportClassNames& names) {
  if (!up.allFinite() || up.norm() == 0.f)
    throw std::runtime_error("support level: the up axis must be a finite non-zero vector");
  if (!std::isfinite(params.contact_spacings) || params.contact_spacings < 0.f ||
      !std::isfinite(params.contact_distance) || params.contact_distance < 0.f)
    throw std::runtime_error("support level: the contact tolerance must be finite and >= 0");
  const Eigen::Vector3f u = up.normalized();
  std::map<std::uint32_t, double> lowest;
  for (const auto& s : samples) {
    const double h = s.getVector3fMap().dot(u);
    auto [it, inserted] = lowest.emplace(s.label, h);
    if (!inserted)
      it->second = std::min(it->second, h);
  }
  std::vector<LevelRuleChange> changes;
  for (auto& [pair, name] : claims) {
    const bool above = name == names.on_top_of;
    if (!above && name != names.supports)
      continue;
    // Both claims say the same: `upper` rests on `lower`.
    const std::uint32_t upper = above ? pair.first : pair.second;
    const std::uint32_t lower = above ? pair.second : pair.first;
    const std::size_t i = interactions.indexOf(upper), j = interactions.indexOf(lower);
    const auto lu = lowest.find(upper), ll = lowest.find(lower);
    if (lower == plane_label || i >= interactions.size() || j >= interactions.size() ||
        lu == lowest.end() || ll == lowest.end())
      continue;
    const double tolerance =
        params.contact_distance > 0.f
            ? params.contact_distance
            : params.contact_spacings * std::max(interactions.spacing[i], interactions.spacing[j]);
    const double rise = lu->second - ll->second;
    if (rise > tolerance)
      continue;
    LevelRuleChange change;
    change.pair = pair;
    change.from = name;
    change.to = above ? names.beside_higher : names.beside_lower;
    change.rise = rise;
    change.tolerance = tolerance;
    name = change.to;
    changes.push_back(change);
  }
  return changes;
}

} // namespace ibs
} // namespace pcl
