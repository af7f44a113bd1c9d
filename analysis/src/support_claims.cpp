#include <pcl/ibs/analysis/support_claims.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <set>

namespace pcl {
namespace ibs {

PairLabels supportTruth(const Scene& scene, const Eigen::Vector3f& up,
                        const SupportParameters& params, const SupportClassNames& names) {
  PairLabels truth;
  for (const SupportRelation& s : findSupportRelations(scene, up, params)) {
    truth[{s.supported, s.support}] = names.on_top_of;
    truth[{s.support, s.supported}] = names.supports;
  }
  return truth;
}

PairLabels heightRuleClaims(const Scene& scene, const Eigen::Vector3f& up,
                            const std::vector<DirectedPair>& candidates,
                            const SupportClassNames& names) {
  // The median height is what "higher" means to someone looking at the scan: extremes are
  // noise, and a tall object beside a short one is higher even though their bases are level.
  std::map<std::uint32_t, float> median;
  for (const SceneObject& o : scene.objects) {
    if (!o.cloud || o.cloud->empty())
      continue;
    std::vector<float> heights;
    heights.reserve(o.cloud->size());
    for (const auto& p : *o.cloud)
      heights.push_back(p.getVector3fMap().dot(up));
    std::nth_element(heights.begin(), heights.begin() + heights.size() / 2, heights.end());
    median[o.label] = heights[heights.size() / 2];
  }
  PairLabels claims;
  for (const auto& [x, y] : candidates) {
    const auto hx = median.find(x), hy = median.find(y);
    if (hx == median.end() || hy == median.end() || hx->second == hy->second)
      continue;
    claims[{x, y}] = hx->second > hy->second ? names.on_top_of : names.supports;
  }
  return claims;
}

PairLabels everythingOnTableClaims(std::uint32_t table, const std::vector<DirectedPair>& candidates,
                                   const SupportClassNames& names) {
  PairLabels claims;
  for (const auto& [x, y] : candidates) {
    if (y == table && x != table)
      claims[{x, y}] = names.on_top_of;
    else if (x == table && y != table)
      claims[{x, y}] = names.supports;
  }
  return claims;
}

namespace {

/** X rests on Y according to a claim in either direction. */
bool claimsRest(const PairLabels& claims, std::uint32_t x, std::uint32_t y,
                const SupportClassNames& names) {
  const auto up = claims.find({x, y}), down = claims.find({y, x});
  return (up != claims.end() && up->second == names.on_top_of) ||
         (down != claims.end() && down->second == names.supports);
}

} // namespace

std::vector<ContactGateChange> gateSupportByContact(PairLabels& claims,
                                                    const SceneInteractions& interactions,
                                                    const SupportClassNames& names,
                                                    SupportGate gate) {
  auto touching = [&](std::uint32_t a, std::uint32_t b) {
    const std::size_t i = interactions.indexOf(a), j = interactions.indexOf(b);
    return i < interactions.size() && j < interactions.size() && interactions.contact(i, j) != 0;
  };
  // The claims as given: the chains are read from them, not from the claims already changed.
  const PairLabels given = claims;
  std::map<std::uint32_t, std::set<std::uint32_t>> supports_of; // X -> every Y claimed under X
  for (const auto& [pair, name] : given)
    if (name == names.on_top_of)
      supports_of[pair.first].insert(pair.second);
    else if (name == names.supports)
      supports_of[pair.second].insert(pair.first);
  auto kept = [&](std::uint32_t x, std::uint32_t y) {
    if (touching(x, y))
      return true;
    if (gate == SupportGate::TouchingOnly)
      return false;
    const std::set<std::uint32_t>& under = supports_of[x];
    return std::none_of(under.begin(), under.end(), [&](std::uint32_t z) {
      return z != y && (touching(x, z) || claimsRest(given, z, y, names));
    });
  };
  std::vector<ContactGateChange> changes;
  for (auto& [pair, name] : claims) {
    const bool above = name == names.on_top_of;
    if (!above && name != names.supports)
      continue;
    // Both claims say the same: X (the upper object) rests on Y.
    if (above ? kept(pair.first, pair.second) : kept(pair.second, pair.first))
      continue;
    const std::size_t i = interactions.indexOf(pair.first), j = interactions.indexOf(pair.second);
    const bool known = i < interactions.size() && j < interactions.size();
    ContactGateChange change;
    change.pair = pair;
    change.from = name;
    change.to = above ? names.above_without_contact : names.below_without_contact;
    change.gap = known ? interactions.gap(i, j) : std::numeric_limits<double>::infinity();
    change.spacing = known ? std::max(interactions.spacing[i], interactions.spacing[j]) : 0.0;
    name = change.to;
    changes.push_back(change);
  }
  return changes;
}

} // namespace ibs
} // namespace pcl
