// The "index add" pipeline: hash, skip, load, describe, write; one scene at a time, a failing
// scene recorded and the others carried on.
#include <pcl/ibs/analysis/scene_index.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <limits>
#include <map>

namespace pcl {
namespace ibs {

namespace {
using Clock = std::chrono::steady_clock;
double msSince(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}
} // namespace

std::string parametersJson(const IndexParameters& params) {
  const SceneContextParameters& c = params.contexts;
  const SceneHierarchyParameters& h = c.hierarchy;
  return nlohmann::json({{"tau", h.tau},
                         {"contact_spacings", h.interactions.contact_spacings},
                         {"closeness", h.closeness == ClosenessRule::Sum ? "sum" : "min"},
                         {"partner_ratio", h.partner_ratio},
                         {"contact_commitments", h.contact_commitments},
                         {"max_depth", c.max_depth},
                         {"local_profile", toString(c.local_profile)},
                         {"min_relation_share", c.min_relation_share},
                         {"share_either_side", c.share_either_side},
                         {"cloud_unit", params.load.cloud_unit},
                         {"mosd_labels", params.load.label_scheme == LabelScheme::MOSD},
                         {"centre_beyond_diagonals", params.load.centre_beyond_diagonals},
                         {"description", parametersKey(h.description)}})
      .dump();
}

PreparedScene rejectedScene(const std::string& path, const std::string& error) {
  PreparedScene p;
  p.status = PreparedScene::Status::Failed;
  p.path = path;
  p.name = std::filesystem::path(path).stem().string();
  p.error = error;
  return p;
}

PreparedScene prepareScene(const std::string& path, const IndexParameters& params,
                           const IndexedPredicate& indexed) {
  const auto start = Clock::now();
  PreparedScene p = rejectedScene(path, "");
  try {
    p.hash = sceneContentHash(path);
    if (!params.force && indexed && indexed(p.name, p.hash)) {
      p.status = PreparedScene::Status::Skipped;
      return p;
    }
    const Scene scene = loadScene(path, params.load);
    const SceneHierarchyParameters& h = params.contexts.hierarchy;
    SceneHierarchy builder;
    builder.setParameters(h);
    const SceneHierarchyResult result = builder.compute(scene);
    p.stability = hierarchyStability(result.interactions, {0.1, 0.2, 0.3, 0.4, 0.5}, h.closeness,
                                     h.partner_ratio, h.contact_commitments);
    p.contexts = describeContexts(scene, result, p.name, params.contexts);
    p.status = PreparedScene::Status::Computed;
  } catch (const std::exception& e) {
    p.status = PreparedScene::Status::Failed;
    p.error = e.what();
    p.contexts = SceneContexts();
    p.stability = HierarchyStability();
  }
  p.compute_ms = msSince(start);
  return p;
}

IndexOutcome commitPrepared(SceneIndex& index, const PreparedScene& p,
                            const std::string& parameters) {
  IndexOutcome o;
  o.status = p.status;
  o.path = p.path;
  o.name = p.name;
  o.error = p.error;
  o.compute_ms = p.compute_ms;
  if (p.status != PreparedScene::Status::Computed)
    return o;
  o.stability = p.stability;
  const auto start = Clock::now();
  try {
    index.add(p.contexts, p.path, p.hash, parameters);
    o.objects = p.contexts.objects.size();
    o.relations = p.contexts.relations.size();
  } catch (const std::exception& e) {
    o.status = PreparedScene::Status::Failed;
    o.error = e.what();
  }
  o.write_ms = msSince(start);
  return o;
}

void record(IndexRun& run, IndexOutcome outcome) {
  switch (outcome.status) {
  case PreparedScene::Status::Computed:
    ++run.added;
    break;
  case PreparedScene::Status::Skipped:
    ++run.skipped;
    break;
  case PreparedScene::Status::Failed:
    ++run.failed;
    break;
  }
  run.scenes.push_back(std::move(outcome));
}

RunStability runStability(const IndexRun& run) {
  RunStability s;
  s.mean = s.minimum = std::numeric_limits<double>::quiet_NaN();
  double sum = 0.0;
  for (const IndexOutcome& o : run.scenes) {
    if (o.status != PreparedScene::Status::Computed)
      continue;
    ++s.scenes;
    if (std::isnan(o.stability.mean) || o.stability.taus.empty())
      continue;
    sum += o.stability.mean;
    s.minimum = s.defined++ == 0 ? o.stability.minimum : std::min(s.minimum, o.stability.minimum);
  }
  if (s.defined > 0)
    s.mean = sum / static_cast<double>(s.defined);
  return s;
}

std::vector<std::string> duplicateNames(const std::vector<std::string>& paths) {
  std::vector<std::string> errors(paths.size());
  std::map<std::string, std::string> first;
  for (std::size_t k = 0; k < paths.size(); ++k) {
    const std::string name = std::filesystem::path(paths[k]).stem().string();
    const auto it = first.emplace(name, paths[k]).first;
    if (it->second != paths[k])
      errors[k] = "scene name '" + name + "' is also that of '" + it->second + "'";
  }
  return errors;
}

IndexRun indexScenes(SceneIndex& index, const std::vector<std::string>& paths,
                     const IndexParameters& params, const OutcomeCallback& on_scene) {
  const std::string parameters = parametersJson(params);
  const std::vector<std::string> duplicates = duplicateNames(paths);
  const IndexedPredicate indexed = [&](const std::string& name, std::uint64_t hash) {
    return index.contains(name, hash, parameters);
  };
  IndexRun run;
  for (std::size_t k = 0; k < paths.size(); ++k) {
    const PreparedScene p = duplicates[k].empty() ? prepareScene(paths[k], params, indexed)
                                                  : rejectedScene(paths[k], duplicates[k]);
    IndexOutcome o = commitPrepared(index, p, parameters);
    if (on_scene)
      on_scene(o);
    record(run, std::move(o));
  }
  return run;
}

} // namespace ibs
} // namespace pcl
