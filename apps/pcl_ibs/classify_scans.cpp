#include "classify_scans.h"

#include "classify_pipeline.h"
#include "scene_pipeline.h"

#include <pcl/ibs/analysis/relation_classifier.h>
#include <pcl/ibs/analysis/scene_relation_pipeline.h>
#include <pcl/ibs/analysis/support_relations.h>
#include <pcl/ibs/filters/scene_segmentation.h>
#include <pcl/ibs/scene_io.h>

#include <nlohmann/json.hpp>

#include <chrono>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <map>
#include <utility>

namespace pcl_ibs_cli {

namespace {

using Clock = std::chrono::steady_clock;

/** One scan's score. */
struct ScanScore {
  std::size_t objects = 0;
  std::size_t truth = 0;         ///< directed support relations the segmentation implies
  std::size_t right = 0;         ///< of them, predicted as such
  std::size_t false_support = 0; ///< on_top_of / supports predicted where there is no support
  std::size_t table_interlocked = 0;
  double seconds = 0.0;
  /** CPU time of all threads: on a machine shared with other work, cpu_seconds / cores is what
   * the scan takes on that many idle cores. */
  double cpu_seconds = 0.0;
  nlohmann::json misses = nlohmann::json::array();
  nlohmann::json false_claims = nlohmann::json::array();
};

std::string objectName(const pcl::ibs::Scene& scene, std::uint32_t label) {
  for (const auto& o : scene.objects)
    if (o.label == label)
      return o.name;
  return std::to_string(label);
}

/** The id of the class named `name`, 0 if the model has none. */
int classIdOf(const pcl::ibs::RelationClassifier& classifier, const std::string& name) {
  for (const int c : classifier.classes())
    if (classifier.className(c) == name)
      return c;
  return 0;
}

} // namespace

const std::set<std::string>& scansOptions() {
  static const std::set<std::string> o = {"output", "table"};
  return o;
}

int scans(const Options& opt) {
  if (opt.positional().size() < 2)
    throw UsageError("expected 'pcl_ibs classify scans --model M SCAN...' (see --help)");
  const std::string model_path = opt.get("model");
  if (opt.has("output"))
    checkWritableOutput(opt.get("output"), opt.has("overwrite"));
  const auto table = static_cast<std::uint32_t>(opt.getCount("table", 1, 0xffffffffUL));
  const pcl::ibs::RelationClassifier::Ptr classifier = loadModel(opt);
  const int on_top_of = classIdOf(*classifier, "on_top_of"),
            supports = classIdOf(*classifier, "supports"),
            interlocked = classIdOf(*classifier, "interlocked");
  if (on_top_of == 0 || supports == 0)
    throw std::runtime_error("model '" + model_path + "' has no classes on_top_of and supports");

  const pcl::ibs::SceneRelationPipeline pipeline = scenePipeline(opt, classifier);
  const pcl::ibs::PairDescriptionParameters& params = pipeline.getParameters();

  ScanScore all;
  nlohmann::json per_scan = nlohmann::json::array();
  std::printf("%-14s %7s %13s %9s %12s %7s %7s\n", "scan", "objects", "support right", "false",
              "table interl", "seconds", "cpu s");
  for (std::size_t i = 1; i < opt.positional().size(); ++i) {
    const std::string path = opt.positional()[i];
    const auto start = Clock::now();
    const std::clock_t cpu_start = std::clock();
    std::unique_ptr<SceneRun> run = parseSceneOptions(opt, path);
    Progress quiet(true);
    loadSceneObjects(*run, quiet);
    pcl::ibs::Scene scene = run->scene;
    scene.up = pcl::ibs::supportPlaneUp(scene, table);
    const pcl::ibs::SceneRelations result = pipeline.compute(scene);
    ScanScore score;
    score.seconds = std::chrono::duration<double>(Clock::now() - start).count();
    score.cpu_seconds = static_cast<double>(std::clock() - cpu_start) / CLOCKS_PER_SEC;
    score.objects = scene.objects.size();

    // The directed relations the ground truth implies: X on_top_of Y and Y supports X.
    std::map<std::pair<std::uint32_t, std::uint32_t>, int> truth;
    nlohmann::json rests_on = nlohmann::json::array();
    for (const auto& s : pcl::ibs::findSupportRelations(scene, scene.up)) {
      truth[{s.supported, s.support}] = on_top_of;
      truth[{s.support, s.supported}] = supports;
      rests_on.push_back({{"supported", objectName(scene, s.supported)},
                          {"support", objectName(scene, s.support)},
                          {"contact_cells", s.contact_cells}});
    }
    std::map<std::pair<std::uint32_t, std::uint32_t>, int> predicted;
    for (const auto& r : result.relations)
      if (r.described())
        predicted[{r.reference, r.other}] = r.prediction.class_id;
    score.truth = truth.size();
    for (const auto& [pair, expected] : truth) {
      const auto it = predicted.find(pair);
      if (it != predicted.end() && it->second == expected) {
        ++score.right;
        continue;
      }
      score.misses.push_back(
          {{"reference", objectName(scene, pair.first)},
           {"other", objectName(scene, pair.second)},
           {"expected", classifier->className(expected)},
           {"predicted", it == predicted.end()
                             ? nlohmann::json(nullptr)
                             : nlohmann::json(classifier->className(it->second))}});
    }
    for (const auto& [pair, class_id] : predicted) {
      if ((class_id == on_top_of || class_id == supports) && !truth.count(pair)) {
        ++score.false_support;
        score.false_claims.push_back({{"reference", objectName(scene, pair.first)},
                                      {"other", objectName(scene, pair.second)},
                                      {"predicted", classifier->className(class_id)}});
      }
      if (class_id == interlocked && (pair.first == table || pair.second == table))
        ++score.table_interlocked;
    }
    const std::string name = std::filesystem::path(path).stem().string();
    std::printf("%-14s %7zu %6zu / %-4zu %9zu %12zu %7.1f %7.1f\n", name.c_str(), score.objects,
                score.right, score.truth, score.false_support, score.table_interlocked,
                score.seconds, score.cpu_seconds);
    for (const auto& m : score.misses)
      std::printf("    missed: %s %s %s (predicted %s)\n",
                  m["reference"].get<std::string>().c_str(),
                  m["expected"].get<std::string>().c_str(), m["other"].get<std::string>().c_str(),
                  m["predicted"].is_null() ? "nothing: no shared IBS or no descriptor"
                                           : m["predicted"].get<std::string>().c_str());
    for (const auto& m : score.false_claims)
      std::printf("    claimed: %s %s %s (no support in the segmentation)\n",
                  m["reference"].get<std::string>().c_str(),
                  m["predicted"].get<std::string>().c_str(), m["other"].get<std::string>().c_str());
    std::fflush(stdout);
    per_scan.push_back({{"scan", path},
                        {"objects", score.objects},
                        {"support_relations", score.truth},
                        {"rests_on", rests_on},
                        {"right", score.right},
                        {"false_support", score.false_support},
                        {"table_interlocked", score.table_interlocked},
                        {"seconds", score.seconds},
                        {"cpu_seconds", score.cpu_seconds},
                        {"misses", score.misses},
                        {"false_claims", score.false_claims}});
    all.objects += score.objects;
    all.truth += score.truth;
    all.right += score.right;
    all.false_support += score.false_support;
    all.table_interlocked += score.table_interlocked;
    all.seconds += score.seconds;
    all.cpu_seconds += score.cpu_seconds;
  }
  std::printf("%-14s %7zu %6zu / %-4zu %9zu %12zu %7.1f %7.1f  (%.1f %% right)\n", "all",
              all.objects, all.right, all.truth, all.false_support, all.table_interlocked,
              all.seconds, all.cpu_seconds, all.truth ? 100.0 * all.right / all.truth : 0.0);
  if (opt.has("output")) {
    std::ofstream out(opt.get("output"));
    out << nlohmann::json({{"model", model_path},
                           {"descriptor_parameters", pcl::ibs::parametersKey(params)},
                           {"scans", per_scan},
                           {"right", all.right},
                           {"support_relations", all.truth}})
               .dump(1)
        << "\n";
    if (!out)
      throw std::runtime_error("cannot write '" + opt.get("output") + "'");
  }
  return 0;
}

} // namespace pcl_ibs_cli
