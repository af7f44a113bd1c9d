#include "classify_commands.h"
#include "json_output.h"
#include "scene_pipeline.h"

#include <pcl/ibs/analysis/relation_classifier.h>
#include <pcl/ibs/analysis/scan_evaluation.h>
#include <pcl/ibs/analysis/scan_evaluation_report.h>
#include <pcl/ibs/analysis/scan_run.h>
#include <pcl/ibs/analysis/scene_relation_pipeline.h>

#include <nlohmann/json.hpp>

#include <cstdio>
#include <filesystem>
#include <map>
#include <optional>

namespace pcl_ibs_cli {

const std::set<std::string>& scansOptions() {
  static const std::set<std::string> o = {
      "output",        "table",      "labels",         "contact-spacings", "support-gate",
      "table-contact", "level-rule", "hidden-contact", "table-rest",       "hidden-guard"};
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
  if (opt.has("level-rule")) {
    const std::string rule = opt.get("level-rule");
    if (rule != "on" && rule != "off")
      throw UsageError("--level-rule must be 'on' or 'off'");
    eval.level_rule = rule == "on";
  }
  if (opt.has("hidden-contact")) {
    const std::string rule = opt.get("hidden-contact");
    if (rule != "on" && rule != "off")
      throw UsageError("--hidden-contact must be 'on' or 'off'");
    eval.hidden_table_contact = rule == "on";
  }
  if (opt.has("hidden-guard")) {
    const std::string rule = opt.get("hidden-guard");
    if (rule != "on" && rule != "off")
      throw UsageError("--hidden-guard must be 'on' or 'off'");
    eval.hidden.seen_under_guard = rule == "on";
  }
  if (opt.has("table-rest")) {
    const std::string rule = opt.get("table-rest");
    if (rule != "on" && rule != "off")
      throw UsageError("--table-rest must be 'on' or 'off'");
    eval.table_rest_claims = rule == "on";
  }
  std::optional<std::map<std::string, pcl::ibs::SupportLabels>> hand_labels;
  std::string labels_names;
  if (opt.has("labels")) {
    hand_labels.emplace();
    for (const std::string& file : opt.getAll("labels")) {
      for (auto& [scan, labels] : pcl::ibs::readSupportLabels(file, eval.names))
        if (!hand_labels->emplace(scan, std::move(labels)).second)
          throw UsageError("--labels: scan '" + scan + "' is in two label files");
      labels_names += (labels_names.empty() ? "" : ", ") + file;
    }
    for (std::size_t i = 1; i < opt.positional().size(); ++i) {
      const std::string name = std::filesystem::path(opt.positional()[i]).stem().string();
      if (!hand_labels->count(name))
        throw UsageError("--labels '" + labels_names + "' has no scan '" + name + "'");
    }
  }
  const pcl::ibs::RelationClassifier::Ptr classifier = loadModel(opt);
  pcl::ibs::requireSupportClasses(*classifier, eval.names, model_path);

  const pcl::ibs::SceneRelationPipeline pipeline = scenePipeline(opt, classifier);
  pcl::ibs::ScenePreparationParameters preparation;
  preparation.load = parseLoadOptions(opt);
  preparation.split_touching = parseSplitTouching(opt);
  std::printf("truth: %s\n", hand_labels ? ("hand labels " + labels_names).c_str()
                                         : "the segmentation (findSupportRelations)");
  std::printf("%s\n", pcl::ibs::scanTableHeader().c_str());
  std::vector<pcl::ibs::ScanEvaluation> evaluations;
  nlohmann::json per_scan = nlohmann::json::array();
  double seconds = 0.0, cpu_seconds = 0.0;
  for (std::size_t i = 1; i < opt.positional().size(); ++i) {
    const std::string path = opt.positional()[i];
    const std::string name = std::filesystem::path(path).stem().string();
    const pcl::ibs::ScanRun run =
        pcl::ibs::evaluateScanFile(path, preparation, pipeline, *classifier,
                                   hand_labels ? &hand_labels->at(name) : nullptr, eval);
    seconds += run.seconds;
    cpu_seconds += run.cpu_seconds;
    std::printf("%s\n%s",
                pcl::ibs::scanTableRow(run.evaluation, run.seconds, run.cpu_seconds).c_str(),
                pcl::ibs::scanMistakeLines(run.scene, run.evaluation, eval.names).c_str());
    per_scan.push_back(pcl::ibs::scanEvaluationJson(path, run.scene, run.evaluation, eval.names,
                                                    run.seconds, run.cpu_seconds));
    std::fflush(stdout);
    evaluations.push_back(run.evaluation);
  }

  // The table: every method measured the same way over the same candidate pairs; intervals are
  // 95 % bootstrap intervals over the scans.
  const std::vector<pcl::ibs::MethodSummary> summary = pcl::ibs::summarizeScans(evaluations, eval);
  std::printf("\n%zu scans, %.1f s (cpu %.1f s); 95 %% intervals: bootstrap over scans (%zu "
              "draws)\n",
              evaluations.size(), seconds, cpu_seconds, eval.bootstrap_resamples);
  std::fputs(pcl::ibs::methodSummaryTable(summary).c_str(), stdout);
  if (opt.has("output"))
    writeJsonFile(pcl::ibs::scanRunJson(model_path, pipeline.getParameters(),
                                        hand_labels ? labels_names : "segmentation", eval, summary,
                                        per_scan),
                  opt.get("output"));
  return 0;
}

} // namespace pcl_ibs_cli
