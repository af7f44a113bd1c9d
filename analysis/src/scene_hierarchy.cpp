#include <pcl/ibs/analysis/scene_hierarchy.h>
#include <pcl/ibs/scene_io.h>
#include <pcl/ibs/union_find.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <map>
#include <stdexcept>

namespace pcl {
namespace ibs {

std::size_t Hierarchy::nodeOf(std::size_t level, std::uint32_t label) const {
  const auto& nodes = levels.at(level);
  for (std::size_t x = 0; x < nodes.size(); ++x)
    if (std::binary_search(nodes[x].members.begin(), nodes[x].members.end(), label))
      return x;
  return nodes.size();
}

std::size_t Hierarchy::rank(std::uint32_t a, std::uint32_t b) const {
  for (std::size_t level = 0; level < levels.size(); ++level) {
    const std::size_t x = nodeOf(level, a);
    if (x < levels[level].size() && x == nodeOf(level, b))
      return level + 1;
  }
  return 0;
}

std::vector<std::uint32_t> Hierarchy::objects() const {
  std::vector<std::uint32_t> all;
  if (!levels.empty())
    for (const auto& node : levels.front())
      all.insert(all.end(), node.members.begin(), node.members.end());
  std::sort(all.begin(), all.end());
  return all;
}

namespace {

/** Member indices (into interactions.labels) of each node of a level. */
using Level = std::vector<std::vector<std::size_t>>;

/** R_c of the nodes of one level (symmetric, zero diagonal), and M3 (gated by M2) if `gate`. */
Eigen::MatrixXd closenessOf(const SceneInteractions& in, const Level& nodes, bool gate,
                            ClosenessRule rule, bool contact_commitments) {
  const std::size_t m = nodes.size();
  Eigen::MatrixXd between = Eigen::MatrixXd::Zero(m, m); // W(IBS(g_x, g_y))
  Eigen::MatrixXi touching = Eigen::MatrixXi::Zero(m, m);
  for (std::size_t x = 0; x < m; ++x)
    for (std::size_t y = x + 1; y < m; ++y) {
      double w = 0.0;
      int contact = 0;
      for (const auto i : nodes[x])
        for (const auto j : nodes[y]) {
          w += in.weight(i, j);
          contact |= in.contact(i, j);
        }
      between(x, y) = between(y, x) = w;
      touching(x, y) = touching(y, x) = contact;
    }
  // While the gate is on only touching nodes can join, so a node's commitments are taken among
  // the nodes it touches (contact_commitments): a monitor that shares 90 % of its IBS weight
  // with the wall 15 cm behind it still commits wholly to the desk it stands on.
  if (gate && contact_commitments && touching.any())
    between = between.cwiseProduct(touching.cast<double>()).eval();
  const Eigen::VectorXd outside = between.rowwise().sum(); // W(IBS(g_x, G \ g_x))
  Eigen::MatrixXd closeness = Eigen::MatrixXd::Zero(m, m);
  for (std::size_t x = 0; x < m; ++x)
    for (std::size_t y = 0; y < m; ++y)
      if (x != y && outside(x) > 0.0)
        closeness(x, y) += between(x, y) / outside(x); // R_ratio(x, y)
  if (rule == ClosenessRule::Sum)
    closeness = (closeness + closeness.transpose()).eval(); // R_ratio(x, y) + R_ratio(y, x)
  else
    closeness = (2.0 * closeness.cwiseMin(closeness.transpose())).eval();
  if (gate && touching.any())
    closeness = closeness.cwiseProduct(touching.cast<double>());
  return closeness;
}

} // namespace

Eigen::MatrixXd objectCloseness(const SceneInteractions& in, ClosenessRule rule) {
  Level singles(in.size());
  for (std::size_t i = 0; i < in.size(); ++i)
    singles[i] = {i};
  return closenessOf(in, singles, false, rule, false);
}

Hierarchy buildHierarchy(const SceneInteractions& in, double tau, ClosenessRule rule,
                         double partner_ratio, bool contact_commitments) {
  if (!(std::isfinite(tau) && tau >= 0.0 && tau <= 2.0))
    throw std::runtime_error("hierarchy: tau must be in [0, 2] (the closeness R_c is at most 2)");
  if (!(std::isfinite(partner_ratio) && partner_ratio >= 0.0 && partner_ratio <= 1.0))
    throw std::runtime_error("hierarchy: the partner ratio must be in [0, 1]");
  const std::size_t n = in.size();
  if (n == 0)
    throw std::runtime_error("hierarchy: the scene has no objects");

  Hierarchy h;
  Level nodes(n);
  h.levels.emplace_back();
  for (std::size_t i = 0; i < n; ++i) {
    nodes[i] = {i};
    h.levels.back().push_back(HierarchyNode{{in.labels[i]}, {}, 0.0, false});
  }
  while (nodes.size() > 1) {
    const std::size_t m = nodes.size();
    const Eigen::MatrixXd closeness = closenessOf(in, nodes, true, rule, contact_commitments);
    // Each node's closest partner: a pair joins only if it is near the closest of both.
    const Eigen::VectorXd closest = closeness.rowwise().maxCoeff();
    detail::UnionFind groups(m);
    std::vector<double> formed_at(m, 0.0); // largest joined closeness, per root
    bool joined = false;
    for (std::size_t x = 0; x < m; ++x)
      for (std::size_t y = x + 1; y < m; ++y)
        if (closeness(x, y) > tau &&
            closeness(x, y) >= partner_ratio * std::max(closest(x), closest(y))) {
          groups.unite(static_cast<std::uint32_t>(x), static_cast<std::uint32_t>(y));
          joined = true;
        }
    bool forced = false;
    if (!joined) {
      // No pair passes tau: join the closest pair alone, or everything if nothing is close.
      Eigen::Index bx = 0, by = 0;
      if (closeness.maxCoeff(&bx, &by) > 0.0) {
        groups.unite(static_cast<std::uint32_t>(bx), static_cast<std::uint32_t>(by));
      } else {
        for (std::size_t x = 1; x < m; ++x)
          groups.unite(0, static_cast<std::uint32_t>(x));
      }
      forced = true;
    }
    for (std::size_t x = 0; x < m; ++x)
      for (std::size_t y = x + 1; y < m; ++y)
        if (groups.find(static_cast<std::uint32_t>(x)) ==
            groups.find(static_cast<std::uint32_t>(y))) {
          auto& f = formed_at[groups.find(static_cast<std::uint32_t>(x))];
          f = std::max(f, closeness(x, y));
        }

    // The next level, its nodes in the order of their first child.
    std::map<std::uint32_t, std::size_t> slot;
    Level next;
    std::vector<HierarchyNode> level;
    for (std::size_t x = 0; x < m; ++x) {
      const std::uint32_t root = groups.find(static_cast<std::uint32_t>(x));
      auto it = slot.find(root);
      if (it == slot.end()) {
        it = slot.emplace(root, next.size()).first;
        next.emplace_back();
        level.emplace_back();
      }
      auto& node = level[it->second];
      next[it->second].insert(next[it->second].end(), nodes[x].begin(), nodes[x].end());
      node.children.push_back(x);
    }
    for (std::size_t k = 0; k < next.size(); ++k) {
      std::sort(next[k].begin(), next[k].end());
      auto& node = level[k];
      for (const auto i : next[k])
        node.members.push_back(in.labels[i]);
      std::sort(node.members.begin(), node.members.end());
      if (node.children.size() > 1) {
        node.closeness = formed_at[groups.find(static_cast<std::uint32_t>(node.children[0]))];
        node.forced = forced;
      }
    }
    nodes = std::move(next);
    h.levels.push_back(std::move(level));
  }
  return h;
}

double goodmanKruskalGamma(const Hierarchy& h1, const Hierarchy& h2) {
  const std::vector<std::uint32_t> objects = h1.objects();
  if (objects != h2.objects())
    throw std::runtime_error("gamma: the two hierarchies do not hold the same objects");
  std::vector<std::pair<long, long>> ranks; // (r(h1, p), r(h2, p)) per object pair p
  for (std::size_t a = 0; a < objects.size(); ++a)
    for (std::size_t b = a + 1; b < objects.size(); ++b)
      ranks.emplace_back(static_cast<long>(h1.rank(objects[a], objects[b])),
                         static_cast<long>(h2.rank(objects[a], objects[b])));
  double concordant = 0.0, discordant = 0.0;
  for (std::size_t i = 0; i < ranks.size(); ++i)
    for (std::size_t j = i + 1; j < ranks.size(); ++j) {
      const long d1 = ranks[i].first - ranks[j].first, d2 = ranks[i].second - ranks[j].second;
      if (d1 == 0 || d2 == 0)
        continue; // tied in either: Pi_t
      ((d1 > 0) == (d2 > 0) ? concordant : discordant) += 1.0;
    }
  if (concordant + discordant == 0.0)
    return std::numeric_limits<double>::quiet_NaN();
  return (concordant - discordant) / (concordant + discordant); // eq. C.2, 1 - Pi_t = Pi_s + Pi_d
}

HierarchyStability hierarchyStability(const SceneInteractions& interactions,
                                      const std::vector<double>& taus, ClosenessRule rule,
                                      double partner_ratio, bool contact_commitments) {
  HierarchyStability s;
  s.taus = taus;
  std::vector<Hierarchy> built;
  for (const double tau : taus)
    built.push_back(buildHierarchy(interactions, tau, rule, partner_ratio, contact_commitments));
  double sum = 0.0;
  std::size_t defined = 0;
  s.minimum = std::numeric_limits<double>::quiet_NaN();
  for (std::size_t i = 0; i < built.size(); ++i)
    for (std::size_t j = i + 1; j < built.size(); ++j) {
      const double g = goodmanKruskalGamma(built[i], built[j]);
      s.gammas.push_back(g);
      if (std::isnan(g)) {
        ++s.undefined;
        continue;
      }
      sum += g;
      ++defined;
      s.minimum = std::isnan(s.minimum) ? g : std::min(s.minimum, g);
    }
  s.mean = defined ? sum / static_cast<double>(defined) : std::numeric_limits<double>::quiet_NaN();
  return s;
}

SceneHierarchyResult SceneHierarchy::compute(const Scene& scene) const {
  if (scene.objects.empty())
    throw SceneError("'" + scene.source +
                     "': a hierarchy needs labelled objects (segment an unlabelled scan first)");
  requireAtLeastTwoObjects(scene);
  if (progress_)
    progress_(0, 2);
  SceneIBS ibs = computeSceneIBS(scene, params_.description.sceneIBS());
  if (progress_)
    progress_(1, 2);
  return compute(std::move(ibs));
}

SceneHierarchyResult SceneHierarchy::compute(SceneIBS ibs) const {
  if (!ibs.surface)
    throw std::runtime_error("hierarchy: no IBS");
  const auto start = std::chrono::steady_clock::now();
  SceneHierarchyResult r;
  r.ibs = std::move(ibs);
  r.interactions = measureInteractions(std::make_shared<const IBSMesh>(r.ibs.surface->getIBS()),
                                       r.ibs.surface->getSamples(), params_.interactions);
  r.hierarchy = buildHierarchy(r.interactions, params_.tau, params_.closeness,
                               params_.partner_ratio, params_.contact_commitments);
  r.hierarchy_ms = millisecondsSince(start);
  if (progress_)
    progress_(2, 2);
  return r;
}

} // namespace ibs
} // namespace pcl
