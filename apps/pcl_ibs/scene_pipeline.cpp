#include "scene_pipeline.h"

#include <pcl/ibs/filters/scene_segmentation.h>
#include <pcl/ibs/scene_io.h>

#include <cstdio>

namespace pcl_ibs_cli {

Progress::Progress(bool quiet) : quiet_(quiet), start_(Clock::now()), stage_(start_) {}

double Progress::done(const char* what, const std::string& detail) {
  const auto now = Clock::now();
  const double ms = std::chrono::duration<double, std::milli>(now - stage_).count();
  stage_ = now;
  if (!quiet_)
    std::fprintf(stderr, "[pcl_ibs] %-10s %8.0f ms  %s\n", what, ms, detail.c_str());
  return ms;
}

double Progress::total() const {
  return std::chrono::duration<double, std::milli>(Clock::now() - start_).count();
}

const std::set<std::string>& sceneValuedOptions() {
  static const std::set<std::string> v = {"samples", "refine-rounds", "seed", "sphere-scale",
                                          "label-scheme", "unit"};
  return v;
}

const std::set<std::string>& sceneFlagOptions() {
  static const std::set<std::string> f = {"keep-all-points", "overwrite", "quiet"};
  return f;
}

namespace {
const char* kSceneOptionsHelp =
    "  --samples N               samples per object (default 2000)\n"
    "  --refine-rounds K         refinement rounds at most (default 8; 0 = off)\n"
    "  --seed S                  sampling seed (default 1)\n"
    "  --sphere-scale F          bounding sphere diameter / scene diagonal (default 1.5)\n"
    "  --label-scheme as-is|mosd labels as they are, or mOSD's (table parts -> 1, label/10)\n"
    "  --unit m|cm|mm            unit of a .pcd/.ply scene's coordinates (default m)\n"
    "  --keep-all-points         use a cloud's points as they are (no thinning)\n"
    "  --overwrite               replace output files that exist\n"
    "  --quiet                   no progress lines\n";
} // namespace

const char* kUpOptionsHelp =
    "  --up x,y,z                the scene's up axis (default: the scene's; a segmented scan's\n"
    "                            is its table's normal)\n"
    "  --up-from NAME|LABEL      up = normal of the plane fitted to this object (the table of a\n"
    "                            labelled tabletop scan), oriented toward the other objects\n";

std::string sceneUsage(const char* format, bool with_up) {
  std::string u(format);
  return u.replace(u.find("%s"), 2, std::string(with_up ? kUpOptionsHelp : "") + kSceneOptionsHelp);
}

const std::set<std::string>& upOptions() {
  static const std::set<std::string> v = {"up", "up-from"};
  return v;
}

Eigen::Vector3f sceneUp(const Options& opt, const pcl::ibs::Scene& scene) {
  if (opt.has("up") && opt.has("up-from"))
    throw UsageError("give --up or --up-from, not both");
  if (opt.has("up-from"))
    return pcl::ibs::supportPlaneUp(scene, findObject(scene, opt.get("up-from")).label);
  if (!opt.has("up"))
    return scene.up.normalized();
  return parseAxis("up", opt.get("up"));
}

std::unique_ptr<SceneIBS> parseSceneOptions(const Options& opt) {
  if (opt.positional().size() != 1)
    throw UsageError("expected exactly one SCENE argument (see --help)");
  return parseSceneOptions(opt, opt.positional()[0]);
}

std::unique_ptr<SceneIBS> parseSceneOptions(const Options& opt, const std::string& scene_path) {
  auto run = std::make_unique<SceneIBS>();
  run->scene_path = scene_path;
  run->label_scheme = opt.get("label-scheme", "as-is");
  const std::string unit = opt.get("unit", "m");
  if (unit == "m")
    run->cloud_unit = 1.0f;
  else if (unit == "cm")
    run->cloud_unit = 0.01f;
  else if (unit == "mm")
    run->cloud_unit = 0.001f;
  else
    throw UsageError("--unit is 'm', 'cm' or 'mm', not '" + unit + "'");
  if (run->label_scheme != "as-is" && run->label_scheme != "mosd")
    throw UsageError("--label-scheme is 'as-is' or 'mosd', not '" + run->label_scheme + "'");
  run->sampling.samples_per_object = opt.getCount("samples", 2000);
  if (run->sampling.samples_per_object < 4)
    throw UsageError("--samples must be at least 4");
  run->sampling.seed = static_cast<unsigned>(opt.getCount("seed", 1, 0xffffffffUL));
  run->sampling.keep_all_points = opt.has("keep-all-points");
  run->refine_rounds = static_cast<unsigned>(
      opt.getCount("refine-rounds", pcl::ibs::IBSParameters().max_refinement_rounds, 1000));
  run->sphere_scale = static_cast<float>(opt.getNumber("sphere-scale", 1.5));
  if (!(run->sphere_scale > 1.0f) || run->sphere_scale > 1000.f)
    throw UsageError("--sphere-scale must be greater than 1 (and sensible)");
  return run;
}

void computeSceneIBS(SceneIBS& run, Progress& progress) {
  loadSceneObjects(run, progress);
  computeLoadedSceneIBS(run, progress);
}

void loadSceneObjects(SceneIBS& run, Progress& progress) {
  pcl::ibs::SceneLoadOptions load_options;
  if (run.label_scheme == "mosd")
    load_options.label_scheme = pcl::ibs::LabelScheme::MOSD;
  load_options.cloud_unit = run.cloud_unit;
  run.scene = pcl::ibs::loadScene(run.scene_path, load_options);
  run.timings["load"] = progress.done("load", run.scene_path);
  if (run.scene.unlabelled) {
    run.scene = pcl::ibs::segmentUnlabelledScene(run.scene);
    run.timings["segment"] = progress.done("segment", std::to_string(run.scene.objects.size()) +
                                                          " objects (table + clusters)");
  }
  pcl::ibs::requireAtLeastTwoObjects(run.scene);
}

void computeLoadedSceneIBS(SceneIBS& run, Progress& progress) {
  run.sampled = pcl::ibs::sampleScene(run.scene, run.sampling);
  run.timings["sample"] = progress.done(
      "sample", std::to_string(run.sampled.samples->size()) + " samples, " +
                    std::to_string(run.sampled.reference->size()) + " reference points");

  run.ibs.setInputCloud(run.sampled.samples);
  run.ibs.setReferenceCloud(run.sampled.reference);
  run.ibs.setObjectSurfaces(run.sampled.surfaces);
  run.ibs.setMaxRefinementRounds(run.refine_rounds);
  run.ibs.setBoundingSphereScale(run.sphere_scale);
  pcl::PolygonMesh mesh;
  run.ibs.reconstruct(mesh);
  const pcl::ibs::IBSMesh& surface = run.ibs.getIBS();
  if (surface.empty())
    throw std::runtime_error("the IBS is empty (Qhull failed, or no two objects face each other)");
  const auto& report = run.ibs.getRefinementReport();
  run.timings["ibs"] =
      progress.done("ibs", std::to_string(surface.size()) + " polygons, " +
                               std::to_string(report.rounds) + " refinement rounds, " +
                               std::to_string(report.penetrations_left) + " penetrations left");
  const auto& stats = run.ibs.getBisectorStats();
  run.timings["qhull"] = stats.qhull_ms;
  run.timings["ridge_extraction"] = stats.extraction_ms;
  run.timings["refinement"] = report.milliseconds;
}

const pcl::ibs::SceneObject& findObject(const pcl::ibs::Scene& scene, const std::string& key) {
  for (const auto& o : scene.objects)
    if (o.name == key)
      return o;
  char* end = nullptr;
  const unsigned long label = std::strtoul(key.c_str(), &end, 10);
  if (!key.empty() && *end == '\0')
    for (const auto& o : scene.objects)
      if (o.label == label)
        return o;
  std::string names;
  for (const auto& o : scene.objects)
    names += (names.empty() ? "" : ", ") + o.name + " (" + std::to_string(o.label) + ")";
  throw UsageError("no object '" + key + "' in the scene; it has " + names);
}

} // namespace pcl_ibs_cli
