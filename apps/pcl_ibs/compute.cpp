// pcl_ibs compute: scene in, IBS (PLY), samples (PCD) and a summary (JSON) out.
#include "commands.h"
#include "options.h"
#include "scene_pipeline.h"

#include <pcl/ibs/betti_numbers.h>
#include <pcl/ibs/features/pair_summary.h>
#include <pcl/ibs/filters/scene_sampler.h>
#include <pcl/ibs/filters/scene_segmentation.h>
#include <pcl/ibs/interaction_bisector_surface.h>
#include <pcl/ibs/scene_io.h>
#include <pcl/ibs/visualization/ibs_view_io.h>

#include <nlohmann/json.hpp>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>

namespace pcl_ibs_cli {
namespace {

const char* kUsageFormat =
    "usage: pcl_ibs compute SCENE --output IBS.ply|IBS.vtk [--output ...] [options]\n\n"
    "SCENE is a labelled cloud (.pcd/.ply with a 'label' field), a JSON scene of meshes and\n"
    "clouds, or an unlabelled scan (segmented into a table and the objects on it).\n\n"
    "options:\n"
    "  --output IBS.ply|IBS.vtk  the IBS mesh, vertices coloured by object pair (required;\n"
    "                            give it twice for both): .ply the whole surface (what render\n"
    "                            reads), .vtk the mesh format pcl_viewer opens, with per-vertex\n"
    "                            pair, label_a, label_b, weight and distance, cut to:\n"
    "  --min-weight W            the .vtk keeps the polygons where the distance term of the\n"
    "                            importance weight, (1 - d/D)^20 (thesis eq. 3.3, D half the\n"
    "                            scene's diagonal), is at least W times its largest, as render\n"
    "                            shows them (default 0.2; 0 keeps the whole surface)\n"
    "  --summary SUMMARY.json    objects, small clusters, Betti numbers, pairs, refinement,\n"
    "                            timings\n"
    "  --scene-cloud SCENE.pcd   the samples, coloured and labelled by object\n"
    "%s";

/** Per pair of objects the contact distance and bisector tolerance (scene units), and per
 * object its sample spacing. */
nlohmann::json contactPairsJson(const pcl::ibs::RefinementReport& r) {
  nlohmann::json pairs = nlohmann::json::array();
  for (const auto& p : r.contact_pairs)
    pairs.push_back({{"labels", {p.label_a, p.label_b}},
                     {"contact_distance", p.contact_distance},
                     {"bisector_tolerance", p.bisector_tolerance}});
  nlohmann::json spacing = nlohmann::json::object();
  for (const auto& [label, s] : r.sample_spacing)
    spacing[std::to_string(label)] = s;
  return {{"pairs", pairs}, {"sample_spacing", spacing}};
}

/** The refinement report, each field named for what it counts (see RefinementReport). */
nlohmann::json refinementJson(const pcl::ibs::RefinementReport& r) {
  nlohmann::json rounds = nlohmann::json::array();
  for (const auto& k : r.per_round)
    rounds.push_back({{"offending_vertices", k.offending_vertices},
                      {"max_excess", k.max_excess},
                      {"inside_solid", k.inside},
                      {"max_depth", k.max_depth},
                      {"samples_added", k.samples_added}});
  return {{"checked", r.checked},
          {"criterion", "a penetration is an IBS vertex nearer to an object's true surface "
                        "(mesh triangles, or a cloud's points) than to the two samples it "
                        "bisects, by more than max(contact distance, 10% of that sample "
                        "distance); within twice its pair's contact distance of every object "
                        "it separates (the band), a vertex whose signed distances to them "
                        "differ by more than the pair's bisector_tolerance; and any vertex "
                        "deeper than half that tolerance inside a solid, except in the overlap "
                        "of the two it separates (inside_solid_left counts those)"},
          {"contact_distance", r.contact_distance},
          {"contact_distance_max", r.contact_distance_max},
          {"contact_rule", r.contact_rule},
          {"contact_pairs", contactPairsJson(r)},
          {"inside_solid_left", r.inside_solid_left},
          {"max_inside_depth_left", r.max_inside_depth_left},
          {"rounds", r.rounds},
          {"penetrations_initial", r.penetrations_initial},
          {"penetrations_left", r.penetrations_left},
          {"max_excess_left", r.max_excess_left},
          {"samples_added", r.samples_added},
          {"reference_promoted", r.reference_promoted},
          {"contact_paired", r.contact_paired},
          {"contact_moved", r.contact_moved},
          {"contact_dropped", r.contact_dropped},
          {"coincident_removed", r.coincident_removed},
          {"per_round", rounds}};
}

nlohmann::json bettiJson(const pcl::ibs::BettiNumbers& b) {
  return {{"b0", b.b0}, {"b1", b.b1}, {"b2", b.b2}};
}

int compute(const Options& opt) {
  auto run = parseSceneOptions(opt);
  const std::vector<std::string> meshes = opt.getAll("output");
  if (meshes.empty() || meshes.front().empty())
    throw UsageError("--output IBS.ply is required");
  const std::string& output = meshes.front();
  const bool overwrite = opt.has("overwrite");
  std::set<std::string> outputs;
  for (const char* name : {"output", "summary", "scene-cloud"})
    for (const auto& path : opt.getAll(name)) {
      checkWritableOutput(path, overwrite);
      if (!outputs.insert(std::filesystem::weakly_canonical(path).string()).second)
        throw UsageError("--" + std::string(name) + " '" + path +
                         "' names the same file as another output");
    }
  for (const auto& path : meshes)
    if (!pcl::ibs::hasExtension(path, ".ply") && !pcl::ibs::hasExtension(path, ".vtk"))
      throw UsageError("--output '" + path + "' must end in .ply or .vtk");
  pcl::ibs::IBSViewParameters view;
  view.min_weight = opt.getNumber("min-weight", view.min_weight);
  if (view.min_weight < 0.0 || view.min_weight > 1.0)
    throw UsageError("--min-weight must be in [0, 1]");

  Progress progress(opt);
  computeSceneIBS(*run, progress);
  const pcl::ibs::Scene& scene = run->scene;
  const pcl::ibs::SceneSamples& sampled = run->result.sampled;
  const auto& sampling = run->params.sampling;
  const auto& ibs = run->ibs();
  const pcl::ibs::IBSMesh& surface = ibs.getIBS();
  const auto& report = ibs.getRefinementReport();
  const auto& stats = ibs.getBisectorStats();
  nlohmann::json& timings = run->timings;

  const pcl::ibs::BettiNumbers betti = pcl::ibs::computeBettiNumbers(surface);
  const auto pairs = pcl::ibs::summarisePairs(surface);
  timings["topology"] = progress.done("topology", "b0=" + std::to_string(betti.b0) +
                                                      " b1=" + std::to_string(betti.b1) +
                                                      " b2=" + std::to_string(betti.b2));

  view.half_diagonal = 0.5 * pcl::ibs::sceneBounds(scene).diagonal().norm();
  for (const auto& path : meshes)
    if (!pcl::ibs::saveColouredIBS(surface, path, view))
      throw std::runtime_error("cannot write '" + path + "'");
  if (opt.has("scene-cloud") &&
      !pcl::ibs::saveColouredSamples(*ibs.getSamples(), opt.get("scene-cloud")))
    throw std::runtime_error("cannot write '" + opt.get("scene-cloud") + "'");
  std::string written = output;
  for (std::size_t i = 1; i < meshes.size(); ++i)
    written += ", " + meshes[i];
  timings["write"] = progress.done("write", written);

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
    const nlohmann::json summary = {
        {"scene", run->scene_path},
        {"output", output},
        {"outputs", meshes},
        {"vtk_min_weight", view.min_weight},
        {"parameters",
         {{"samples_per_object", sampling.samples_per_object},
          {"seed", sampling.seed},
          {"refine_rounds", run->params.ibs.max_refinement_rounds},
          {"bounding_sphere_scale", run->params.ibs.bounding_sphere_scale},
          {"keep_all_points", sampling.keep_all_points},
          {"label_scheme", run->label_scheme},
          {"cloud_unit_m", run->cloud_unit}}},
        {"objects", objects},
        {"small_clusters", smallClustersJson(run->small_clusters)},
        {"ibs",
         {{"polygons", surface.size()},
          {"vertices", surface.vertices.size()},
          {"area", surface.area(surface.allPolygons())},
          {"voronoi_sites", stats.sites},
          {"unbounded_ridges_dropped", stats.unbounded_dropped}}},
        {"betti", bettiJson(betti)},
        {"pairs", pair_list},
        {"refinement", refinementJson(report)},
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
  static const std::string usage = sceneUsage(kUsageFormat);
  std::set<std::string> valued = sceneValuedOptions();
  valued.insert({"output", "summary", "scene-cloud", "min-weight"});
  return runCommand("compute", usage.c_str(), argc, argv, valued, sceneFlagOptions(), compute);
}

} // namespace pcl_ibs_cli
