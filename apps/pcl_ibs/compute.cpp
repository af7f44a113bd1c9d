// pcl_ibs compute: scene in, IBS (PLY), samples (PCD) and a summary (JSON) out.
#include "commands.h"
#include "json_output.h"
#include "options.h"
#include "scene_pipeline.h"

#include <pcl/ibs/analysis/scene_ibs_json.h>
#include <pcl/ibs/betti_numbers.h>
#include <pcl/ibs/features/pair_summary.h>
#include <pcl/ibs/scene_io.h>
#include <pcl/ibs/visualization/ibs_view_io.h>

#include <nlohmann/json.hpp>

#include <filesystem>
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
    "  --threads N               threads of the IBS (default 0: every core; the IBS is the\n"
    "                            same on any count)\n"
    "%s";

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
  opt.readNumber("min-weight", view.min_weight, 0, 1);

  run->params.ibs.threads =
      static_cast<unsigned>(opt.getCount("threads", run->params.ibs.threads, 1024));

  Progress progress(opt);
  computeSceneIBS(*run, progress);
  const pcl::ibs::Scene& scene = run->scene;
  const auto& ibs = run->ibs();
  const pcl::ibs::IBSMesh& surface = ibs.getIBS();
  nlohmann::json& timings = run->timings;

  const pcl::ibs::BettiNumbers betti = pcl::ibs::computeBettiNumbers(surface);
  const auto pairs = pcl::ibs::summarisePairs(surface);
  timings["topology"] = progress.done("topology", "b0=" + std::to_string(betti.b0) +
                                                      " b1=" + std::to_string(betti.b1) +
                                                      " b2=" + std::to_string(betti.b2));

  view.half_diagonal = 0.5 * pcl::ibs::sceneBounds(scene).diagonal().norm();
  view.origin = scene.origin; // the files go back to the input's frame
  for (const auto& path : meshes)
    if (!pcl::ibs::saveColouredIBS(surface, path, view))
      throw std::runtime_error("cannot write '" + path + "'");
  if (opt.has("scene-cloud") &&
      !pcl::ibs::saveColouredSamples(*ibs.getSamples(), opt.get("scene-cloud"), scene.origin))
    throw std::runtime_error("cannot write '" + opt.get("scene-cloud") + "'");
  std::string written = output;
  for (std::size_t i = 1; i < meshes.size(); ++i)
    written += ", " + meshes[i];
  timings["write"] = progress.done("write", written);

  if (opt.has("summary")) {
    timings["total"] = progress.total();
    nlohmann::json summary = pcl::ibs::sceneIBSJson(scene, run->result, betti, pairs);
    nlohmann::json parameters = pcl::ibs::sceneIBSParametersJson(run->params);
    parameters["label_scheme"] = run->label_scheme;
    parameters["cloud_unit_m"] = run->load.cloud_unit;
    summary.update({{"scene", run->scene_path},
                    {"output", output},
                    {"outputs", meshes},
                    {"vtk_min_weight", view.min_weight},
                    {"parameters", parameters},
                    {"small_clusters", pcl::ibs::smallClustersJson(run->small_clusters)},
                    {"timings_ms", timings}});
    writeJsonFile(summary, opt.get("summary"), 2);
  }
  return 0;
}

} // namespace

int runCompute(int argc, char** argv) {
  return runCommand("compute", sceneUsage(kUsageFormat), argc, argv, compute);
}

} // namespace pcl_ibs_cli
