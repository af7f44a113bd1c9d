#include "classify_scans.h"

#include "classify_pipeline.h"
#include "scene_pipeline.h"

#include <pcl/ibs/analysis/relation_classifier.h>
#include <pcl/ibs/analysis/scan_evaluation.h>
#include <pcl/ibs/analysis/scene_relation_pipeline.h>
#include <pcl/ibs/filters/scene_segmentation.h>
#include <pcl/ibs/scene_io.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>

namespace pcl_ibs_cli {

namespace {

using Clock = std::chrono::steady_clock;

std::string objectName(const pcl::ibs::Scene& scene, std::uint32_t label) {
  for (const auto& o : scene.objects)
    if (o.label == label)
      return o.name;
  return std::to_string(label);
}

nlohmann::json pairJson(const pcl::ibs::Scene& scene, const pcl::ibs::DirectedPair& p) {
  return {{"reference", objectName(scene, p.first)}, {"other", objectName(scene, p.second)}};
}

/** A percentage, or "-" when undefined. */
std::string percent(double v) {
  if (std::isnan(v))
    return "    -";
  char buffer[16];
  std::snprintf(buffer, sizeof buffer, "%5.1f", 100.0 * v);
  return buffer;
}

std::string withInterval(double v, const pcl::ibs::MetricInterval& i) {
  return percent(v) + " [" + percent(i.low) + "," + percent(i.high) + "]";
}

nlohmann::json countsJson(const pcl::ibs::RelationCounts& c) {
  auto number = [](double v) {
    return std::isnan(v) ? nlohmann::json(nullptr) : nlohmann::json(v);
  };
  return {{"true_positives", c.true_positives},   {"false_positives", c.false_positives},
          {"false_negatives", c.false_negatives}, {"precision", number(c.precision())},
          {"recall", number(c.recall())},         {"f1", number(c.f1())}};
}

nlohmann::json summaryJson(const pcl::ibs::MetricSummary& s) {
  nlohmann::json j = countsJson(s.counts);
  const char* names[] = {"precision_95", "recall_95", "f1_95"};
  for (std::size_t m = 0; m < 3; ++m)
    j[names[m]] = {s.intervals[m].low, s.intervals[m].high};
  return j;
}

void printRow(const std::string& method, const std::string& what,
              const pcl::ibs::MetricSummary& s) {
  const auto& c = s.counts;
  std::printf("%-20s %-10s %4zu %4zu %4zu  %s  %s  %s\n", method.c_str(), what.c_str(),
              c.true_positives, c.false_positives, c.false_negatives,
              withInterval(c.precision(), s.intervals[0]).c_str(),
              withInterval(c.recall(), s.intervals[1]).c_str(),
              withInterval(c.f1(), s.intervals[2]).c_str());
}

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
  static const std::set<std::string> o = {"output", "table", "labels", "contact-spacings",
                                          "support-gate"};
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
  const std::string model_row = pcl::ibs::scanMethods().front();
  std::printf("truth: %s\n", hand_labels ? ("hand labels " + opt.get("labels")).c_str()
                                         : "the segmentation (findSupportRelations)");
  std::printf("%-14s %7s %6s %9s %9s %7s %6s %7s %7s\n", "scan", "objects", "truth", "model P",
              "model R", "gated", "interl", "seconds", "cpu s");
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
    const pcl::ibs::RelationCounts& c = e.scores.at(model_row).overall;
    std::printf("%-14s %7zu %6zu %9s %9s %7zu %6zu %7.1f %7.1f\n", name.c_str(), e.objects,
                e.truth.relations.size(), percent(c.precision()).c_str(),
                percent(c.recall()).c_str(), e.gated.size(), e.table_interlocked, wall, cpu);
    // What the model got wrong, against the truth (uncertain pairs are not listed).
    nlohmann::json misses = nlohmann::json::array(), claims = nlohmann::json::array(),
                   gated = nlohmann::json::array();
    const pcl::ibs::PairLabels& model = e.claims.at(model_row);
    for (const auto& [pair, expected] : e.truth.relations) {
      if (e.truth.uncertain.count(pair))
        continue;
      const auto it = model.find(pair);
      if (it != model.end() && it->second == expected)
        continue;
      nlohmann::json m = pairJson(scene, pair);
      m["expected"] = expected;
      m["predicted"] = it == model.end() ? nlohmann::json(nullptr) : nlohmann::json(it->second);
      std::printf("    missed:  %s %s %s (predicted %s)\n", objectName(scene, pair.first).c_str(),
                  expected.c_str(), objectName(scene, pair.second).c_str(),
                  it == model.end() ? "nothing: no shared IBS or no descriptor"
                                    : it->second.c_str());
      misses.push_back(m);
    }
    for (const auto& [pair, predicted] : model) {
      if (e.truth.uncertain.count(pair) ||
          (predicted != eval.names.on_top_of && predicted != eval.names.supports))
        continue;
      const auto it = e.truth.relations.find(pair);
      if (it != e.truth.relations.end() && it->second == predicted)
        continue;
      nlohmann::json m = pairJson(scene, pair);
      m["predicted"] = predicted;
      std::printf("    claimed: %s %s %s (not in the truth)\n",
                  objectName(scene, pair.first).c_str(), predicted.c_str(),
                  objectName(scene, pair.second).c_str());
      claims.push_back(m);
    }
    for (const auto& g : e.gated) {
      nlohmann::json m = pairJson(scene, g.pair);
      m["from"] = g.from;
      m["to"] = g.to;
      m["gap"] = std::isfinite(g.gap) ? nlohmann::json(g.gap) : nlohmann::json(nullptr);
      m["spacing"] = g.spacing;
      gated.push_back(m);
    }
    nlohmann::json scores;
    for (const auto& [method, score] : e.scores)
      scores[method] = countsJson(score.overall);
    nlohmann::json truth_json = nlohmann::json::array();
    for (const auto& [pair, label] : e.truth.relations)
      if (label == eval.names.on_top_of)
        truth_json.push_back({{"supported", objectName(scene, pair.first)},
                              {"support", objectName(scene, pair.second)}});
    per_scan.push_back({{"scan", path},
                        {"objects", e.objects},
                        {"rests_on", truth_json},
                        {"scores", scores},
                        {"contact_gated", gated},
                        {"misses", misses},
                        {"false_claims", claims},
                        {"table_interlocked", e.table_interlocked},
                        {"seconds", wall},
                        {"cpu_seconds", cpu}});
    std::fflush(stdout);
    evaluations.push_back(e);
  }

  // The table: every method measured the same way over the same candidate pairs; intervals are
  // 95 % bootstrap intervals over the scans.
  const std::vector<pcl::ibs::MethodSummary> summary = pcl::ibs::summarizeScans(evaluations, eval);
  std::printf("\n%zu scans, %.1f s (cpu %.1f s); 95 %% intervals: bootstrap over scans (%zu "
              "draws)\n",
              evaluations.size(), seconds, cpu_seconds, eval.bootstrap_resamples);
  std::printf("%-20s %-10s %4s %4s %4s  %-21s  %-21s  %-21s\n", "method", "class", "TP", "FP", "FN",
              "precision %", "recall %", "F1 %");
  nlohmann::json table = nlohmann::json::array();
  for (const auto& m : summary) {
    nlohmann::json row = {{"method", m.method}, {"overall", summaryJson(m.overall)}};
    printRow(m.method, "all", m.overall);
    for (const auto& [name, s] : m.per_class) {
      printRow("", name, s);
      row["per_class"][name] = summaryJson(s);
    }
    table.push_back(row);
  }
  if (opt.has("output")) {
    std::ofstream out(opt.get("output"));
    out << nlohmann::json(
               {{"model", model_path},
                {"descriptor_parameters", pcl::ibs::parametersKey(pipeline.getParameters())},
                {"truth", hand_labels ? opt.get("labels") : std::string("segmentation")},
                {"contact_spacings", eval.contact.contact_spacings},
                {"support_gate",
                 eval.gate == pcl::ibs::SupportGate::TouchingOnly ? "touching" : "unchained"},
                {"bootstrap",
                 {{"resamples", eval.bootstrap_resamples}, {"seed", eval.bootstrap_seed}}},
                {"table", table},
                {"scans", per_scan}})
               .dump(1)
        << "\n";
    if (!out)
      throw std::runtime_error("cannot write '" + opt.get("output") + "'");
  }
  return 0;
}

} // namespace pcl_ibs_cli
