#include <pcl/ibs/analysis/retrieval_report.h>

#include <cstdio>
#include <sstream>

namespace pcl {
namespace ibs {

std::size_t objectsWithRole(const std::vector<SceneContexts>& database, const RoleTable& roles) {
  std::size_t with_role = 0;
  for (const auto& scene : database) {
    const auto it = roles.find(scene.name);
    if (it != roles.end())
      for (const auto& o : scene.objects)
        with_role += it->second.count(o.name);
  }
  return with_role;
}

std::vector<MeasuredRetrieval>
evaluateRetrievalMeasures(const std::vector<SceneContexts>& database, const RoleTable& roles,
                          const RetrievalParameters& common, std::size_t max_depth,
                          std::size_t baseline_depth,
                          const std::function<void(const MeasuredRetrieval&)>& done) {
  std::vector<MeasuredRetrieval> measured;
  for (std::size_t d = 1; d <= max_depth; ++d) {
    MeasuredRetrieval m;
    m.params = common;
    m.name = "IBS d=" + std::to_string(d);
    m.params.depth = d;
    measured.push_back(m);
  }
  // The baselines share the IBS rows' profiles and kernel, so only the relation measure differs.
  for (const auto measure : {RetrievalMeasure::DIS, RetrievalMeasure::Box}) {
    MeasuredRetrieval m;
    m.params = common;
    m.name = measure == RetrievalMeasure::DIS ? "DIS" : "BOX";
    m.params.measure = measure;
    m.params.depth = baseline_depth;
    measured.push_back(m);
  }
  for (auto& m : measured) {
    m.roles = evaluateRetrieval(database, roles, m.params);
    m.mean = meanPrecisionAtHalf(m.roles);
    m.interval = meanPrecisionInterval(m.roles);
    if (done)
      done(m);
  }
  return measured;
}

const MeasuredRetrieval& bestIBSMeasure(const std::vector<MeasuredRetrieval>& measured) {
  const MeasuredRetrieval* best = &measured.front();
  for (const auto& m : measured)
    if (m.params.measure == RetrievalMeasure::IBS && m.mean > best->mean)
      best = &m;
  return *best;
}

nlohmann::json retrievalReportJson(const std::string& index, const std::string& roles_path,
                                   std::size_t scenes, std::size_t objects_with_role,
                                   const std::vector<MeasuredRetrieval>& measured) {
  nlohmann::json measures = nlohmann::json::array();
  for (const auto& m : measured) {
    nlohmann::json per_role = nlohmann::json::object();
    for (const auto& r : m.roles) {
      nlohmann::json each = nlohmann::json::array();
      for (std::size_t k = 0; k < r.per_query.size() && k < r.query_objects.size(); ++k)
        each.push_back({{"scene", r.query_objects[k].first},
                        {"object", r.query_objects[k].second},
                        {"precision_at_50_recall", r.per_query[k]}});
      per_role[r.role] = {{"queries", r.queries},
                          {"precision_at_50_recall", r.precision_at_half},
                          {"curve", r.curve},
                          {"per_query", each}};
    }
    measures.push_back({{"measure", m.name},
                        {"depth", m.params.depth},
                        {"kernel_power", m.params.kernel_power},
                        {"weights", toString(m.params.weighting)},
                        {"kernel", toString(m.params.kernel)},
                        {"pfh", m.params.shape_deviation ? "full" : "mean"},
                        {"direction", toString(m.params.direction_distance)},
                        {"context_weight", m.params.context_weight},
                        {"mean_precision_at_50_recall", m.mean},
                        {"interval_95", {m.interval.first, m.interval.second}},
                        {"roles", per_role}});
  }
  return {{"index", index},
          {"roles", roles_path},
          {"scenes", scenes},
          {"objects_with_role", objects_with_role},
          {"criterion", "relevant = same role; interpolated precision at 50 % "
                        "recall, mean over a role's queries, then over roles"},
          {"measures", measures}};
}

std::string retrievalReportMarkdown(const std::vector<MeasuredRetrieval>& measured) {
  std::ostringstream md;
  md << "| role | queries |";
  for (const auto& m : measured)
    md << " " << m.name << " |";
  md << "\n|---|---|";
  for (std::size_t k = 0; k < measured.size(); ++k)
    md << "---|";
  md << "\n";
  char cell[64];
  for (std::size_t r = 0; r < measured.front().roles.size(); ++r) {
    md << "| " << measured.front().roles[r].role << " | " << measured.front().roles[r].queries
       << " |";
    for (const auto& m : measured) {
      std::snprintf(cell, sizeof cell, " %.2f |", m.roles[r].precision_at_half);
      md << cell;
    }
    md << "\n";
  }
  md << "| **mean (95 % interval)** | |";
  for (const auto& m : measured) {
    std::snprintf(cell, sizeof cell, " **%.2f** (%.2f-%.2f) |", m.mean, m.interval.first,
                  m.interval.second);
    md << cell;
  }
  md << "\n";
  return md.str();
}

} // namespace ibs
} // namespace pcl
