#include <pcl/ibs/analysis/scene_hierarchy_json.h>

#include <cmath>

namespace pcl {
namespace ibs {
namespace {

/** A figure, or null where undefined (NaN). */
nlohmann::json number(double v) {
  return std::isnan(v) ? nlohmann::json() : nlohmann::json(v);
}

} // namespace

nlohmann::json hierarchyLevelsJson(const Hierarchy& h,
                                   const std::map<std::uint32_t, std::string>& names) {
  nlohmann::json levels = nlohmann::json::array();
  for (std::size_t level = 0; level < h.levels.size(); ++level) {
    nlohmann::json nodes = nlohmann::json::array();
    for (const auto& node : h.levels[level]) {
      nlohmann::json members = nlohmann::json::array();
      for (const auto label : node.members)
        members.push_back(names.at(label));
      nodes.push_back({{"members", members},
                       {"labels", node.members},
                       {"children", node.children},
                       {"closeness", node.closeness},
                       {"forced", node.forced}});
    }
    levels.push_back({{"level", level + 1}, {"nodes", nodes}});
  }
  return levels;
}

nlohmann::json hierarchyStabilityJson(const HierarchyStability& s) {
  nlohmann::json gammas = nlohmann::json::array();
  std::size_t k = 0;
  for (std::size_t i = 0; i < s.taus.size(); ++i)
    for (std::size_t j = i + 1; j < s.taus.size(); ++j, ++k)
      gammas.push_back(
          {{"tau_a", s.taus[i]}, {"tau_b", s.taus[j]}, {"gamma", number(s.gammas[k])}});
  return {{"criterion", "Goodman-Kruskal gamma of the hierarchies built with each pair of taus; "
                        "null where no pair of object pairs is ordered by both"},
          {"mean", number(s.mean)},
          {"minimum", number(s.minimum)},
          {"undefined", s.undefined},
          {"pairs", gammas}};
}

nlohmann::json sceneHierarchyJson(const std::string& scene_path, const Scene& scene,
                                  const SceneHierarchyResult& r,
                                  const HierarchyStability& stability,
                                  const SceneHierarchyParameters& params,
                                  const nlohmann::json& timings) {
  std::map<std::uint32_t, std::string> names;
  for (const auto& o : scene.objects)
    names[o.label] = o.name;
  const auto& in = r.interactions;
  nlohmann::json objects = nlohmann::json::array();
  for (std::size_t i = 0; i < in.size(); ++i)
    objects.push_back({{"name", names.at(in.labels[i])},
                       {"label", in.labels[i]},
                       {"sample_spacing_m", in.spacing[i]}});
  // Every pair of objects that shares IBS: what level 1 of Algorithm 1 compares.
  nlohmann::json pairs = nlohmann::json::array();
  const Eigen::MatrixXd closeness = objectCloseness(in, params.closeness);
  for (std::size_t i = 0; i < in.size(); ++i)
    for (std::size_t j = i + 1; j < in.size(); ++j)
      if (std::isfinite(in.gap(i, j)))
        pairs.push_back({{"objects", {names.at(in.labels[i]), names.at(in.labels[j])}},
                         {"weight", in.weight(i, j)},
                         {"closeness", closeness(i, j)},
                         {"contact", in.contact(i, j) == 1},
                         {"gap_m", in.gap(i, j)}});
  return {{"scene", scene_path},
          {"tau", params.tau},
          {"closeness_rule", params.closeness == ClosenessRule::Sum ? "sum" : "min"},
          {"partner_ratio", params.partner_ratio},
          {"commitments", params.contact_commitments ? "contacts" : "all"},
          {"contact_criterion", "closest samples at most " +
                                    std::to_string(params.interactions.contact_spacings) +
                                    " x the coarser object's sample spacing apart"},
          {"objects", objects},
          {"levels", hierarchyLevelsJson(r.hierarchy, names)},
          {"pairs", pairs},
          {"stability", hierarchyStabilityJson(stability)},
          {"timings_ms", timings}};
}

} // namespace ibs
} // namespace pcl
