#include <pcl/ibs/analysis/retrieval_evaluation.h>
#include <pcl/ibs/parallel_for.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <fstream>
#include <random>
#include <stdexcept>

namespace pcl {
namespace ibs {

PrecisionRecall precisionRecall(const std::vector<bool>& relevant, std::size_t relevant_total) {
  PrecisionRecall pr;
  std::size_t hits = 0;
  for (std::size_t k = 0; k < relevant.size(); ++k) {
    hits += relevant[k] ? 1 : 0;
    pr.precision.push_back(static_cast<double>(hits) / static_cast<double>(k + 1));
    pr.recall.push_back(relevant_total ? static_cast<double>(hits) / relevant_total : 0.0);
  }
  return pr;
}

double precisionAtRecall(const PrecisionRecall& pr, double recall) {
  double best = 0.0;
  for (std::size_t k = 0; k < pr.recall.size(); ++k)
    if (pr.recall[k] >= recall - 1e-12)
      best = std::max(best, pr.precision[k]);
  return best;
}

std::vector<double> interpolatedCurve(const PrecisionRecall& pr) {
  std::vector<double> curve;
  for (int k = 0; k <= 20; ++k)
    curve.push_back(precisionAtRecall(pr, k / 20.0));
  return curve;
}

RoleTable readRoleTable(const std::string& path) {
  std::ifstream in(path);
  if (!in)
    throw std::runtime_error("cannot read roles '" + path + "'");
  RoleTable table;
  try {
    const nlohmann::json j = nlohmann::json::parse(in);
    for (const auto& [scene, objects] : j.at("scenes").items())
      for (const auto& [object, role] : objects.items())
        table[scene][object] = role.get<std::string>();
  } catch (const nlohmann::json::exception&) {
    throw std::runtime_error("'" + path +
                             "' is not a roles file ({\"scenes\": {scene: {object: role}}})");
  }
  return table;
}

std::string roleOf(const RoleTable& roles, const std::string& scene, const std::string& object) {
  const auto s = roles.find(scene);
  if (s == roles.end())
    return "";
  const auto it = s->second.find(object);
  return it == s->second.end() ? "" : it->second;
}

RetrievalQueryResults firstQueryOfRole(const std::vector<SceneContexts>& database,
                                       const RoleTable& roles, const std::string& role,
                                       const RetrievalParameters& params, std::size_t top) {
  RetrievalQueryResults out;
  for (std::size_t s = 0; s < database.size() && !out.found; ++s)
    for (std::size_t o = 0; o < database[s].objects.size() && !out.found; ++o)
      if (roleOf(roles, database[s].name, database[s].objects[o].name) == role) {
        out.found = true;
        out.scene = s;
        out.object = o;
      }
  if (out.found)
    out.results =
        retrieve(database, out.scene, out.object, params, featureRanges(database, params), top);
  return out;
}

std::vector<RoleRetrieval> evaluateRetrieval(const std::vector<SceneContexts>& database,
                                             const RoleTable& roles,
                                             const RetrievalParameters& params) {
  // The role of every database object ("" when it has none).
  std::vector<std::vector<std::string>> role_of(database.size());
  std::map<std::string, std::vector<std::pair<std::size_t, std::size_t>>> members;
  for (std::size_t s = 0; s < database.size(); ++s) {
    for (std::size_t o = 0; o < database[s].objects.size(); ++o) {
      const std::string role = roleOf(roles, database[s].name, database[s].objects[o].name);
      if (!role.empty())
        members[role].emplace_back(s, o);
      role_of[s].push_back(role);
    }
  }
  const FeatureRanges ranges = featureRanges(database, params);
  std::vector<std::pair<std::string, std::pair<std::size_t, std::size_t>>> queries;
  for (const auto& m : members)
    if (m.second.size() >= 2)
      for (const auto& q : m.second)
        queries.push_back({m.first, q});
  std::vector<PrecisionRecall> curves(queries.size());
  parallelFor(queries.size(), 0, [&](std::size_t k) {
    const auto& [role, q] = queries[k];
    const auto ranked = retrieve(database, q.first, q.second, params, ranges);
    std::vector<bool> relevant;
    for (const auto& r : ranked)
      relevant.push_back(role_of[r.scene][r.object] == role);
    curves[k] = precisionRecall(relevant, members.at(role).size() - 1);
  });

  std::vector<RoleRetrieval> out;
  for (std::size_t k = 0; k < queries.size(); ++k) {
    const std::string& role = queries[k].first;
    if (out.empty() || out.back().role != role) {
      out.emplace_back();
      out.back().role = role;
      out.back().curve.assign(21, 0.0);
    }
    RoleRetrieval& r = out.back();
    const std::vector<double> curve = interpolatedCurve(curves[k]);
    for (std::size_t i = 0; i < curve.size(); ++i)
      r.curve[i] += curve[i];
    r.per_query.push_back(precisionAtRecall(curves[k], 0.5));
    const auto& [s, o] = queries[k].second;
    r.query_objects.emplace_back(database[s].name, database[s].objects[o].name);
    ++r.queries;
  }
  for (auto& r : out) {
    for (auto& v : r.curve)
      v /= static_cast<double>(r.queries);
    double sum = 0.0;
    for (const double p : r.per_query)
      sum += p;
    r.precision_at_half = sum / static_cast<double>(r.queries);
  }
  return out;
}

double meanPrecisionAtHalf(const std::vector<RoleRetrieval>& roles) {
  if (roles.empty())
    return 0.0;
  double sum = 0.0;
  for (const auto& r : roles)
    sum += r.precision_at_half;
  return sum / static_cast<double>(roles.size());
}

std::pair<double, double> meanPrecisionInterval(const std::vector<RoleRetrieval>& roles,
                                                unsigned seed) {
  if (roles.empty())
    return {0.0, 0.0};
  std::mt19937 rng(seed);
  std::uniform_int_distribution<std::size_t> pick(0, roles.size() - 1);
  std::vector<double> means;
  for (int draw = 0; draw < 2000; ++draw) {
    double sum = 0.0;
    for (std::size_t k = 0; k < roles.size(); ++k)
      sum += roles[pick(rng)].precision_at_half;
    means.push_back(sum / static_cast<double>(roles.size()));
  }
  std::sort(means.begin(), means.end());
  return {means[50], means[1949]};
}

} // namespace ibs
} // namespace pcl
