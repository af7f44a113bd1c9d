#include "classify_scans.h"

#include "classify_pipeline.h"
#include "json_output.h"
#include "scene_pipeline.h"

#include <pcl/ibs/analysis/relation_classifier.h>
#include <pcl/ibs/analysis/scan_evaluation.h>
#include <pcl/ibs/analysis/scan_evaluation_report.h>
#include <pcl/ibs/analysis/scene_relation_pipeline.h>
#include <pcl/ibs/filters/scene_segmentation.h>
#include <pcl/ibs/scene_io.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <map>
#include <optional>

namespace pcl_ibs_cli {

namespace {

using Clock = std::chrono::steady_clock;

/** Every label of `truth` is an object of `scene` (a labels file written for another scan or
 * another label scheme would otherwise score silently wrong). */
void checkLabels(const pcl::ibs::SupportLabels& truth, const pcl::ibs::Scene& scene,
                 const std::string& scan) {
  auto known = [&](std::uint32_t label) {
    for (const auto& o : scene.objects)
      if (o.label == label)
        return true;
    return false;
  };
  for (const auto& [pair, name] : truth.relations)
    if (!known(pair.first) || !known(pair.second))
      throw std::runtime_error("--labels: scan '" + scan + "' has no object " +
                               std::to_string(known(pair.first) ? pair.second : pair.first));
}

} // namespace

const std::set<std::string>& scansOptions() {
  static const std::set<std::string> o = {"output",           "table",        "labels",
                                          "contact-spacings", "support-gate", "table-contact"};
  return o;
}

int scans(const Options& opt) {
  if (opt.positional().size() < 2)
    throw UsageError("expected 'pcl_ibs classify scans --model M SCAN...' (see --help)");
  const std::string model_path = opt.get("model");
  if (opt.has("output"))
    checkWritableOutput(opt.get("output"), opt.has("overwrite"));
  pcl::ibs::ScanEvaluationParameters eval;
  eval.table = static_cast<std::uint32_t>(opt.getCount("table", 1, 0xffffffffUL));
  eval.contact.contact_spacings =
      static_cast<float>(opt.getNumber("contact-spacings", eval.contact.contact_spacings));
  if (!(eval.contact.contact_spacings >= 0.f))
    throw UsageError("--contact-spacings must be >= 0");
  if (opt.has("support-gate")) {
    const std::string gate = opt.get("support-gate");
    if (gate != "unchained" && gate != "touching")
      throw UsageError("--support-gate must be 'unchained' or 'touching'");
    eval.gate = gate == "touching" ? pcl::ibs::SupportGate::TouchingOnly
                                   : pcl::ibs::SupportGate::TouchingOrUnchained;
  }
  if (opt.has("table-contact")) {
    const std::string rule = opt.get("table-contact");
    if (rule != "plane" && rule != "samples")
      throw UsageError("--table-contact must be 'plane' or 'samples'");
    eval.table_plane_contact = rule == "plane";
  }
  std::optional<std::map<std::string, pcl::ibs::SupportLabels>> hand_labels;
  if (opt.has("labels")) {
    hand_labels = pcl::ibs::readSupportLabels(opt.get("labels"), eval.names);
    for (std::size_t i = 1; i < opt.positional().size(); ++i) {
      const std::string name = std::filesystem::path(opt.positional()[i]).stem().string();
      if (!hand_labels->count(name))
        throw UsageError("--labels '" + opt.get("labels") + "' has no scan '" + name + "'");
    }
  }
  const pcl::ibs::RelationClassifier::Ptr classifier = loadModel(opt);
  for (const std::string& name : {eval.names.on_top_of, eval.names.supports})
    if (std::find_if(classifier->classes().begin(), classifier->classes().end(), [&](int c) {
          return classifier->className(c) == name;
        }) == classifier->classes().end())
      throw std::runtime_error("model '" + model_path + "' has no class " + name);

  const pcl::ibs::SceneRelationPipeline pipeline = scenePipeline(opt, classifier);
  std::printf("truth: %s\n", hand_labels ? ("hand labels " + opt.get("labels")).c_str()
                                         : "the segmentation (findSupportRelations)");
  std::printf("%s\n", pcl::ibs::scanTableHeader().c_str());
  std::vector<pcl::ibs::ScanEvaluation> evaluations;
  nlohmann::json per_scan = nlohmann::json::array();
  double seconds = 0.0, cpu_seconds = 0.0;
  for (std::size_t i = 1; i < opt.positional().size(); ++i) {
    const std::string path = opt.positional()[i];
    const std::string name = std::filesystem::path(path).stem().string();
    const auto start = Clock::now();
    const std::clock_t cpu_start = std::clock();
    std::unique_ptr<SceneRun> run = parseSceneOptions(opt, path);
    Progress quiet(true);
    loadSceneObjects(*run, quiet);
    pcl::ibs::Scene scene = run->scene;
    scene.up = pcl::ibs::supportPlaneUp(scene, eval.table);
    pcl::ibs::SupportLabels truth;
    if (hand_labels) {
      truth = hand_labels->at(name);
      checkLabels(truth, scene, name);
    } else {
      truth.relations = pcl::ibs::supportTruth(scene, scene.up, {}, eval.names);
    }
    const pcl::ibs::SceneRelations result = pipeline.compute(scene);
    const pcl::ibs::ScanEvaluation e =
        pcl::ibs::evaluateScan(name, result, *classifier, truth, eval);
    const double wall = std::chrono::duration<double>(Clock::now() - start).count();
    // CPU time of all threads: on a machine shared with other work, cpu / cores is what the
    // scan takes on that many idle cores.
    const double cpu = static_cast<double>(std::clock() - cpu_start) / CLOCKS_PER_SEC;
    seconds += wall;
    cpu_seconds += cpu;
    std::printf("%s\n%s", pcl::ibs::scanTableRow(e, wall, cpu).c_str(),
                pcl::ibs::scanMistakeLines(scene, e, eval.names).c_str());
    per_scan.push_back(pcl::ibs::scanEvaluationJson(path, scene, e, eval.names, wall, cpu));
    std::fflush(stdout);
    evaluations.push_back(e);
  }

  // The table: every method measured the same way over the same candidate pairs; intervals are
  // 95 % bootstrap intervals over the scans.
  const std::vector<pcl::ibs::MethodSummary> summary = pcl::ibs::summarizeScans(evaluations, eval);
  std::printf("\n%zu scans, %.1f s (cpu %.1f s); 95 %% intervals: bootstrap over scans (%zu "
              "draws)\n",
              evaluations.size(), seconds, cpu_seconds, eval.bootstrap_resamples);
  std::fputs(pcl::ibs::methodSummaryTable(summary).c_str(), stdout);
  if (opt.has("output"))
    writeJsonFile(
        nlohmann::json(
            {{"model", model_path},
             {"descriptor_parameters", pcl::ibs::parametersKey(pipeline.getParameters())},
             {"truth", hand_labels ? opt.get("labels") : std::string("segmentation")},
             {"contact_spacings", eval.contact.contact_spacings},
             {"support_gate",
              eval.gate == pcl::ibs::SupportGate::TouchingOnly ? "touching" : "unchained"},
             {"table_contact", eval.table_plane_contact ? "plane" : "samples"},
             {"bootstrap",
              {{"resamples", eval.bootstrap_resamples}, {"seed", eval.bootstrap_seed}}},
             {"table", pcl::ibs::methodSummaryJson(summary)},
             {"scans", per_scan}}),
        opt.get("output"));
  return 0;
}

} // namespace pcl_ibs_cli
