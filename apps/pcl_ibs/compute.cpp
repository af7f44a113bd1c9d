// pcl_ibs compute: scene in, IBS (PLY), samples (PCD) and a summary (JSON) out.
#include "commands.h"
#include "ibs_output.h"
#include "options.h"

#include <pcl/ibs/betti_numbers.h>
#include <pcl/ibs/features/pair_summary.h>
#include <pcl/ibs/filters/scene_sampler.h>
#include <pcl/ibs/filters/scene_segmentation.h>
#include <pcl/ibs/interaction_bisector_surface.h>
#include <pcl/ibs/scene_io.h>

#include <nlohmann/json.hpp>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>

namespace pcl_ibs_cli {
namespace {

const char* kUsage =
    "usage: pcl_ibs compute SCENE --output IBS.ply [options]\n\n"
    "SCENE is a labelled cloud (.pcd/.ply with a 'label' field), a JSON scene of meshes and\n"
    "clouds, or an unlabelled scan (segmented into a table and the objects on it).\n\n"
    "options:\n"
    "  --output IBS.ply|IBS.vtk  the IBS mesh, vertices coloured by object pair (required);\n"
    "                            .vtk is the mesh format pcl_viewer opens\n"
    "  --summary SUMMARY.json    objects, Betti numbers, pairs, refinement, timings\n"
    "  --scene-cloud SCENE.pcd   the samples, coloured and labelled by object\n"
    "  --samples N               samples per object (default 2000)\n"
    "  --refine-rounds K         penetration refinement rounds at most (default 4; 0 = off)\n"
    "  --seed S                  sampling seed (default 1)\n"
    "  --sphere-scale F          bounding sphere diameter / scene diagonal (default 1.5)\n"
    "  --label-scheme as-is|mosd labels as they are, or mOSD's (table parts -> 1, label/10)\n"
    "  --keep-all-points         use a cloud's points as they are (no thinning)\n"
    "  --overwrite               replace output files that exist\n"
    "  --quiet                   no progress lines\n";

using Clock = std::chrono::steady_clock;

/** Progress on stderr: one line a stage, so a long run shows where it is. */
class Progress {
public:
  explicit Progress(bool quiet) : quiet_(quiet), start_(Clock::now()), stage_(start_) {}
  /** Ends the current stage; returns its milliseconds. */
  double done(const char* what, const std::string& detail = "") {
    const auto now = Clock::now();
    const double ms = std::chrono::duration<double, std::milli>(now - stage_).count();
    stage_ = now;
    if (!quiet_)
      std::fprintf(stderr, "[pcl_ibs] %-10s %8.0f ms  %s\n", what, ms, detail.c_str());
    return ms;
  }
  double total() const {
    return std::chrono::duration<double, std::milli>(Clock::now() - start_).count();
  }

private:
  bool quiet_;
  Clock::time_point start_, stage_;
};

nlohmann::json bettiJson(const pcl::ibs::BettiNumbers& b) {
  return {{"b0", b.b0}, {"b1", b.b1}, {"b2", b.b2}};
}

int compute(const Options& opt) {
  if (opt.positional().size() != 1)
    throw UsageError("expected exactly one SCENE argument (see --help)");
  const std::string scene_path = opt.positional()[0];
  const std::string output = opt.get("output");
  if (output.empty())
    throw UsageError("--output IBS.ply is required");
  const bool overwrite = opt.has("overwrite");
  std::set<std::string> outputs;
  for (const char* name : {"output", "summary", "scene-cloud"}) {
    if (!opt.has(name))
      continue;
    checkWritableOutput(opt.get(name), overwrite);
    if (!outputs.insert(std::filesystem::weakly_canonical(opt.get(name)).string()).second)
      throw UsageError("--" + std::string(name) + " '" + opt.get(name) +
                       "' names the same file as another output");
  }
  if (!hasExtension(output, ".ply") && !hasExtension(output, ".vtk"))
    throw UsageError("--output '" + output + "' must end in .ply or .vtk");

  pcl::ibs::SceneLoadOptions load_options;
  const std::string scheme = opt.get("label-scheme", "as-is");
  if (scheme == "mosd")
    load_options.label_scheme = pcl::ibs::LabelScheme::MOSD;
  else if (scheme != "as-is")
    throw UsageError("--label-scheme is 'as-is' or 'mosd', not '" + scheme + "'");
  pcl::ibs::SceneSamplingParameters sampling;
  sampling.samples_per_object = opt.getCount("samples", 2000);
  if (sampling.samples_per_object < 4)
    throw UsageError("--samples must be at least 4");
  sampling.seed = static_cast<unsigned>(opt.getCount("seed", 1, 0xffffffffUL));
  sampling.keep_all_points = opt.has("keep-all-points");
  const unsigned rounds = static_cast<unsigned>(opt.getCount("refine-rounds", 4, 1000));
  const float sphere_scale = static_cast<float>(opt.getNumber("sphere-scale", 1.5));
  if (!(sphere_scale > 1.0f) || sphere_scale > 1000.f)
    throw UsageError("--sphere-scale must be greater than 1 (and sensible)");

  Progress progress(opt.has("quiet"));
  nlohmann::json timings;
  pcl::ibs::Scene scene = pcl::ibs::loadScene(scene_path, load_options);
  timings["load"] = progress.done("load", scene_path);
  if (scene.unlabelled) {
    scene = pcl::ibs::segmentUnlabelledScene(scene);
    timings["segment"] = progress.done("segment", std::to_string(scene.objects.size()) +
                                                      " objects (table + clusters)");
  }
  pcl::ibs::requireAtLeastTwoObjects(scene);
  const pcl::ibs::SceneSamples sampled = pcl::ibs::sampleScene(scene, sampling);
  timings["sample"] =
      progress.done("sample", std::to_string(sampled.samples->size()) + " samples, " +
                                  std::to_string(sampled.reference->size()) + " reference points");

  pcl::ibs::InteractionBisectorSurface<pcl::PointXYZL> ibs;
  ibs.setInputCloud(sampled.samples);
  ibs.setReferenceCloud(sampled.reference);
  ibs.setMaxRefinementRounds(rounds);
  ibs.setBoundingSphereScale(sphere_scale);
  pcl::PolygonMesh mesh;
  ibs.reconstruct(mesh);
  const pcl::ibs::IBSMesh& surface = ibs.getIBS();
  if (surface.empty())
    throw std::runtime_error("the IBS is empty (Qhull failed, or no two objects face each other)");
  const auto& report = ibs.getRefinementReport();
  timings["ibs"] =
      progress.done("ibs", std::to_string(surface.size()) + " polygons, " +
                               std::to_string(report.rounds) + " refinement rounds, " +
                               std::to_string(report.penetrations_left) + " penetrations left");
  const auto& stats = ibs.getBisectorStats();
  timings["qhull"] = stats.qhull_ms;
  timings["ridge_extraction"] = stats.extraction_ms;
  timings["refinement"] = report.milliseconds;

  const pcl::ibs::BettiNumbers betti = pcl::ibs::computeBettiNumbers(surface);
  const auto pairs = pcl::ibs::summarisePairs(surface);
  timings["topology"] = progress.done("topology", "b0=" + std::to_string(betti.b0) +
                                                      " b1=" + std::to_string(betti.b1) +
                                                      " b2=" + std::to_string(betti.b2));

  if (!saveColouredIBS(surface, output))
    throw std::runtime_error("cannot write '" + output + "'");
  if (opt.has("scene-cloud") && !saveColouredSamples(*ibs.getSamples(), opt.get("scene-cloud")))
    throw std::runtime_error("cannot write '" + opt.get("scene-cloud") + "'");
  timings["write"] = progress.done("write", output);

  if (opt.has("summary")) {
    std::map<std::uint32_t, std::string> names;
    nlohmann::json objects = nlohmann::json::array();
    std::map<std::uint32_t, std::size_t> final_counts;
    for (const auto& p : *ibs.getSamples())
      ++final_counts[p.label];
    for (std::size_t k = 0; k < scene.objects.size(); ++k) {
      const auto& o = scene.objects[k];
      names[o.label] = o.name;
      objects.push_back({{"name", o.name},
                         {"label", o.label},
                         {"source", o.mesh ? "mesh" : "cloud"},
                         {"samples", sampled.samples_per_label[k]},
                         {"samples_after_refinement", final_counts[o.label]}});
    }
    nlohmann::json pair_list = nlohmann::json::array();
    for (const auto& s : pairs)
      pair_list.push_back({{"a", names[s.label_a]},
                           {"b", names[s.label_b]},
                           {"label_a", s.label_a},
                           {"label_b", s.label_b},
                           {"polygons", s.polygons},
                           {"area", s.area},
                           {"min_distance", s.min_distance},
                           {"mean_distance", s.mean_distance},
                           {"betti", bettiJson(s.betti)}});
    timings["total"] = progress.total();
    const nlohmann::json summary = {{"scene", scene_path},
                                    {"output", output},
                                    {"parameters",
                                     {{"samples_per_object", sampling.samples_per_object},
                                      {"seed", sampling.seed},
                                      {"refine_rounds", rounds},
                                      {"bounding_sphere_scale", sphere_scale},
                                      {"keep_all_points", sampling.keep_all_points},
                                      {"label_scheme", scheme}}},
                                    {"objects", objects},
                                    {"ibs",
                                     {{"polygons", surface.size()},
                                      {"vertices", surface.vertices.size()},
                                      {"area", surface.area(surface.allPolygons())},
                                      {"voronoi_sites", stats.sites},
                                      {"unbounded_ridges_dropped", stats.unbounded_dropped}}},
                                    {"betti", bettiJson(betti)},
                                    {"pairs", pair_list},
                                    {"refinement",
                                     {{"checked", report.checked},
                                      {"rounds", report.rounds},
                                      {"penetrations_initial", report.penetrations_initial},
                                      {"penetrations_left", report.penetrations_left},
                                      {"samples_added", report.samples_added},
                                      {"per_round", report.per_round}}},
                                    {"timings_ms", timings}};
    std::ofstream out(opt.get("summary"));
    out << summary.dump(2) << "\n";
    if (!out)
      throw std::runtime_error("cannot write '" + opt.get("summary") + "'");
  }
  return 0;
}

} // namespace

int runCompute(int argc, char** argv) {
  return runCommand("compute", kUsage, argc, argv,
                    {"output", "summary", "scene-cloud", "samples", "refine-rounds", "seed",
                     "sphere-scale", "label-scheme"},
                    {"keep-all-points", "overwrite", "quiet"}, compute);
}

} // namespace pcl_ibs_cli
