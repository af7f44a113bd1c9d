#include "scene_pipeline.h"

#include <pcl/ibs/analysis/scene_ibs_report.h>
#include <pcl/ibs/analysis/scene_preparation.h>
#include <pcl/ibs/filters/scene_segmentation.h>
#include <pcl/ibs/scene_io.h>

#include <cmath>
#include <cstdio>

namespace pcl_ibs_cli {

Progress::Progress(bool quiet, bool verbose)
    : quiet_(quiet), verbose_(verbose && !quiet), start_(Clock::now()), stage_(start_) {}

Progress::Progress(const Options& opt) : Progress(opt.has("quiet"), opt.has("verbose")) {}

double Progress::done(const char* what, const std::string& detail) {
  return report(what, std::chrono::duration<double, std::milli>(Clock::now() - stage_).count(),
                detail);
}

double Progress::report(const char* what, double ms, const std::string& detail) {
  stage_ = Clock::now();
  if (!quiet_)
    std::fprintf(stderr, "[pcl_ibs] %-10s %8.0f ms  %s\n", what, ms, detail.c_str());
  return ms;
}

void Progress::detail(const std::string& line) const {
  if (verbose_)
    std::fprintf(stderr, "[pcl_ibs]   %s\n", line.c_str());
}

double Progress::total() const {
  return std::chrono::duration<double, std::milli>(Clock::now() - start_).count();
}

namespace {
/** The help text of the scene options, with the library's defaults. */
std::string sceneOptionsHelp(const pcl::ibs::SceneIBSParameters& d) {
  char text[1024];
  std::snprintf(
      text, sizeof text,
      "  --samples N               samples per object (default %zu)\n"
      "  --refine-rounds K         refinement rounds at most (default %u; 0 = off)\n"
      "  --seed S                  sampling seed (default %u)\n"
      "  --sphere-scale F          bounding sphere diameter / scene diagonal (default %g)\n"
      "  --contact-length L        contact distance in scene units for every pair (default:\n"
      "                            %g x the finer object's sample spacing)\n"
      "  --label-scheme as-is|mosd labels as they are, or mOSD's (table parts -> 1, label/10)\n"
      "  --unit m|cm|mm            unit of a .pcd/.ply scene's coordinates (default m)\n"
      "  --split-touching on|off   an unlabelled scan: split clusters where objects touch (a\n"
      "                            stack, two side by side; default off)\n"
      "  --keep-all-points         use a cloud's points as they are (no thinning)\n"
      "  --overwrite               replace output files that exist\n"
      "  --quiet                   no progress lines\n"
      "  --verbose                 progress lines with what each count is made of\n",
      d.sampling.samples_per_object, d.ibs.max_refinement_rounds, d.sampling.seed,
      d.ibs.bounding_sphere_scale, d.ibs.contact_spacing_ratio);
  return text;
}
} // namespace

const char* kUpOptionsHelp =
    "  --up x,y,z                the scene's up axis (default: the scene's; a segmented scan's\n"
    "                            is its table's normal)\n"
    "  --up-from NAME|LABEL      up = normal of the plane fitted to this object (the table of a\n"
    "                            labelled tabletop scan), oriented toward the other objects\n";

std::string sceneUsage(const char* format, bool with_up,
                       const pcl::ibs::SceneIBSParameters& defaults) {
  std::string u(format);
  return u.replace(u.find("%s"), 2,
                   std::string(with_up ? kUpOptionsHelp : "") + sceneOptionsHelp(defaults));
}

const OptionNames& sceneOptions() {
  static const OptionNames names = documentedOptions(sceneUsage("%s"));
  return names;
}

const std::set<std::string>& upOptions() {
  static const std::set<std::string> v = {"up", "up-from"};
  return v;
}

Eigen::Vector3f sceneUp(const Options& opt, const pcl::ibs::Scene& scene) {
  if (opt.has("up") && opt.has("up-from"))
    throw UsageError("give --up or --up-from, not both");
  if (opt.has("up")) // a unit direction already: not normalised twice
    return parseAxis("up", opt.get("up"));
  pcl::ibs::ScenePreparationParameters preparation;
  if (opt.has("up-from")) { // an object the user named: not found is a usage error (exit 2)
    findObject(scene, opt.get("up-from"));
    preparation.up_from = opt.get("up-from"); // the same lookup, so the same object
  }
  return pcl::ibs::preparedUp(scene, preparation);
}

std::unique_ptr<SceneRun> parseSceneOptions(const Options& opt) {
  if (opt.positional().size() != 1)
    throw UsageError("expected exactly one SCENE argument (see --help)");
  return parseSceneOptions(opt, opt.positional()[0]);
}

std::unique_ptr<SceneRun> parseSceneOptions(const Options& opt, const std::string& scene_path) {
  auto run = std::make_unique<SceneRun>();
  run->scene_path = scene_path;
  run->label_scheme = opt.get("label-scheme", "as-is");
  run->load = parseLoadOptions(opt);
  run->split_touching = parseSplitTouching(opt);
  applySceneOptions(opt, run->params.sampling, run->params.ibs);
  return run;
}

bool parseSplitTouching(const Options& opt) {
  const std::string split = opt.get("split-touching", "off");
  if (split != "on" && split != "off")
    throw UsageError("--split-touching is 'on' or 'off', not '" + split + "'");
  return split == "on";
}

pcl::ibs::SceneLoadOptions parseLoadOptions(const Options& opt) {
  pcl::ibs::SceneLoadOptions load;
  const std::string unit = opt.get("unit", "m");
  if (unit == "cm")
    load.cloud_unit = 0.01f;
  else if (unit == "mm")
    load.cloud_unit = 0.001f;
  else if (unit != "m")
    throw UsageError("--unit is 'm', 'cm' or 'mm', not '" + unit + "'");
  const std::string scheme = opt.get("label-scheme", "as-is");
  if (scheme != "as-is" && scheme != "mosd")
    throw UsageError("--label-scheme is 'as-is' or 'mosd', not '" + scheme + "'");
  if (scheme == "mosd")
    load.label_scheme = pcl::ibs::LabelScheme::MOSD;
  return load;
}

void applySceneOptions(const Options& opt, pcl::ibs::SceneSamplingParameters& sampling,
                       pcl::ibs::IBSParameters& ibs) {
  if (opt.has("samples")) {
    sampling.samples_per_object = opt.getCount("samples", 0);
    if (sampling.samples_per_object < 4)
      throw UsageError("--samples must be at least 4");
  }
  if (opt.has("seed"))
    sampling.seed = static_cast<unsigned>(opt.getCount("seed", 0, 0xffffffffUL));
  if (opt.has("keep-all-points"))
    sampling.keep_all_points = true;
  if (opt.has("refine-rounds"))
    ibs.max_refinement_rounds = static_cast<unsigned>(opt.getCount("refine-rounds", 0, 1000));
  if (opt.has("contact-length")) {
    ibs.contact_length = static_cast<float>(opt.getNumber("contact-length", 0.0));
    if (!(ibs.contact_length > 0.f) || !std::isfinite(ibs.contact_length))
      throw UsageError("--contact-length must be a positive length");
  }
  if (opt.has("sphere-scale")) {
    ibs.bounding_sphere_scale = static_cast<float>(opt.getNumber("sphere-scale", 0.0));
    if (!(ibs.bounding_sphere_scale > 1.0f) || ibs.bounding_sphere_scale > 1000.f)
      throw UsageError("--sphere-scale must be greater than 1 (and sensible)");
  }
}

void computeSceneIBS(SceneRun& run, Progress& progress) {
  loadSceneObjects(run, progress);
  computeLoadedSceneIBS(run, progress);
}

void loadSceneObjects(SceneRun& run, Progress& progress) {
  pcl::ibs::ScenePreparationParameters preparation;
  preparation.load = run.load;
  preparation.split_touching = run.split_touching;
  const pcl::ibs::Scene loaded = pcl::ibs::loadScene(run.scene_path, preparation.load);
  run.timings["load"] = progress.done("load", run.scene_path);
  pcl::ibs::ScenePreparationResult prepared = pcl::ibs::prepareScene(loaded, preparation);
  if (loaded.unlabelled) {
    run.timings["segment"] =
        progress.report("segment", prepared.segment_ms, pcl::ibs::segmentationCounts(prepared));
    for (const std::string& line : pcl::ibs::smallClusterLines(prepared))
      progress.detail(line);
  }
  run.scene = std::move(prepared.scene);
  run.small_clusters = std::move(prepared.small_clusters);
}

void loadSceneObjects(SceneRun& run, Progress& progress, const Options& up_options) {
  loadSceneObjects(run, progress);
  run.scene.up = sceneUp(up_options, run.scene);
}

void computeLoadedSceneIBS(SceneRun& run, Progress& progress) {
  run.result = pcl::ibs::computeSceneIBS(run.scene, run.params);
  const auto& stats = run.ibs().getBisectorStats();
  run.timings["sample"] =
      progress.report("sample", run.result.sample_ms, pcl::ibs::sampleCounts(run.result));
  run.timings["ibs"] = progress.report("ibs", run.result.ibs_ms, pcl::ibs::ibsCounts(run.result));
  run.timings["qhull"] = stats.qhull_ms;
  run.timings["ridge_extraction"] = stats.extraction_ms;
  run.timings["refinement"] = run.ibs().getRefinementReport().milliseconds;
}

const pcl::ibs::SceneObject& findObject(const pcl::ibs::Scene& scene, const std::string& key) {
  try {
    return pcl::ibs::findSceneObject(scene, key);
  } catch (const pcl::ibs::SceneError& e) { // a name the user typed: a usage error (exit 2)
    throw UsageError(e.what());
  }
}

} // namespace pcl_ibs_cli
