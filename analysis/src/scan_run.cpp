#include <pcl/ibs/analysis/scan_run.h>

#include <pcl/ibs/analysis/scan_evaluation_report.h>
#include <pcl/ibs/analysis/support_claims.h>
#include <pcl/ibs/filters/scene_segmentation.h>

#include <algorithm>
#include <chrono>
#include <ctime>
#include <filesystem>
#include <memory>
#include <stdexcept>

namespace pcl {
namespace ibs {

void checkSupportLabels(const SupportLabels& truth, const Scene& scene, const std::string& scan) {
  const auto known = [&](std::uint32_t label) {
    return std::any_of(scene.objects.begin(), scene.objects.end(),
                       [&](const SceneObject& o) { return o.label == label; });
  };
  for (const auto& [pair, name] : truth.relations)
    if (!known(pair.first) || !known(pair.second))
      throw std::runtime_error("--labels: scan '" + scan + "' has no object " +
                               std::to_string(known(pair.first) ? pair.second : pair.first));
}

void requireSupportClasses(const RelationClassifier& model, const SupportClassNames& names,
                           const std::string& model_path) {
  for (const std::string& name : {names.on_top_of, names.supports})
    if (std::none_of(model.classes().begin(), model.classes().end(),
                     [&](int c) { return model.className(c) == name; }))
      throw std::runtime_error("model '" + model_path + "' has no class " + name);
}

ScanView scanView(const Scene& scene, std::uint32_t support_label, std::size_t support_added) {
  auto seen = std::make_shared<pcl::PointCloud<pcl::PointXYZL>>();
  for (const SceneObject& o : scene.objects) {
    if (!o.cloud)
      continue;
    // completeSupportPlane appends its points after the support's own: what the camera saw
    // is what comes before them.
    const std::size_t n =
        o.cloud->size() - (o.label == support_label ? std::min(support_added, o.cloud->size()) : 0);
    for (std::size_t i = 0; i < n; ++i) {
      pcl::PointXYZL p;
      p.getVector3fMap() = (*o.cloud)[i].getVector3fMap();
      p.label = o.label;
      seen->push_back(p);
    }
  }
  ScanView view;
  view.seen = seen;
  // Where the loader put the camera (a file's VIEWPOINT, unit, origin shift and placement
  // applied: scene_io's sensor_origin_); a cloud without one was taken in the camera's frame,
  // whose 0 is at -origin in the scene.
  view.camera = (-scene.origin).cast<float>();
  for (const auto& o : scene.objects)
    if (o.cloud && o.cloud->sensor_origin_.head<3>().allFinite() &&
        !o.cloud->sensor_origin_.head<3>().isZero()) {
      view.camera = o.cloud->sensor_origin_.head<3>();
      break;
    }
  return view;
}

ScanRun evaluateScanFile(const std::string& path, const ScenePreparationParameters& preparation,
                         const SceneRelationPipeline& pipeline, const RelationClassifier& model,
                         const SupportLabels* hand_truth, const ScanEvaluationParameters& params) {
  using Clock = std::chrono::steady_clock;
  const std::string name = std::filesystem::path(path).stem().string();
  const auto start = Clock::now();
  const std::clock_t cpu_start = std::clock();
  ScanRun run;
  const ScenePreparationResult prepared = loadPreparedScene(path, preparation);
  run.scene = prepared.scene;
  run.scene.up = supportPlaneUp(run.scene, params.table);
  const ScanView view = scanView(run.scene, preparation.support_label.value_or(params.table),
                                 prepared.support_points_added);
  SupportLabels truth;
  if (hand_truth) {
    truth = *hand_truth;
    checkSupportLabels(truth, run.scene, name);
  } else {
    truth.relations = supportTruth(run.scene, run.scene.up, {}, params.names);
  }
  run.evaluation = evaluateScan(name, pipeline.compute(run.scene), model, truth, params, &view);
  run.seconds = std::chrono::duration<double>(Clock::now() - start).count();
  run.cpu_seconds = static_cast<double>(std::clock() - cpu_start) / CLOCKS_PER_SEC;
  return run;
}

nlohmann::json scanRunJson(const std::string& model_path,
                           const PairDescriptionParameters& description, const std::string& truth,
                           const ScanEvaluationParameters& params,
                           const std::vector<MethodSummary>& summary, const nlohmann::json& scans) {
  return {
      {"model", model_path},
      {"descriptor_parameters", parametersKey(description)},
      {"truth", truth},
      {"contact_spacings", params.contact.contact_spacings},
      {"support_gate", params.gate == SupportGate::TouchingOnly ? "touching" : "unchained"},
      {"table_contact", params.table_plane_contact ? "plane" : "samples"},
      {"level_rule", params.level_rule},
      {"hidden_table_contact", params.hidden_table_contact},
      {"hidden_seen_under_guard", params.hidden.seen_under_guard},
      {"table_rest_claims", params.table_rest_claims},
      {"bootstrap", {{"resamples", params.bootstrap_resamples}, {"seed", params.bootstrap_seed}}},
      {"table", methodSummaryJson(summary)},
      {"scans", scans}};
}

} // namespace ibs
} // namespace pcl
