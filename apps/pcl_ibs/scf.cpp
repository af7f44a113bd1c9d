// pcl_ibs scf: the shape coverage feature (thesis 6.3) of query points around an object, to a
// PCD that pcl_viewer colours by any signature dimension (one float field per dimension).
#include "commands.h"
#include "json_output.h"
#include "options.h"
#include "scene_pipeline.h"
#include "scf_inputs.h"

#include <pcl/ibs/analysis/scene_scf.h>
#include <pcl/ibs/analysis/scf_summary_json.h>
#include <pcl/ibs/features/scf_cloud.h>
#include <pcl/ibs/features/shape_coverage.h>
#include <pcl/ibs/filters/open_space_sampling.h>
#include <pcl/ibs/scene_io.h>
#include <pcl/ibs/visualization/ibs_view_io.h>
#include <pcl/ibs/visualization/scf_render.h>

#include <pcl/PCLPointCloud2.h>
#include <pcl/io/pcd_io.h>

#include <nlohmann/json.hpp>

#include <algorithm>

namespace pcl_ibs_cli {
namespace {

const char* kUsage =
    "usage: pcl_ibs scf OBJECT (--points P.pcd | --open-space N) --output F.pcd [options]\n\n"
    "The shape coverage feature (SCF) of query points w.r.t. OBJECT: a mesh (.obj/.ply/.stl),\n"
    "a cloud (.pcd/.ply; a labelled one is one object per label) or a JSON scene (all its\n"
    "objects). Rays from each point on a 2B x 2B grid, VDF = nearest / distance, and its\n"
    "spherical harmonics: |a_lm| for l < L (the thesis), or per-degree energies (--invariant).\n"
    "F.pcd holds x y z, scf_0 .. scf_<n-1>, status (0 valid, 1 nothing hit, 2 on a surface:\n"
    "NaN) and inside (1: inside a closed mesh, allowed but counted in the summary).\n\n"
    "options:\n"
    "  --points P.pcd            the query points (x y z; every point must be finite)\n"
    "  --open-space N            instead, N blue-noise points of the open space around the\n"
    "                            object(s): outside closed meshes, {clearance} to {margin} of\n"
    "                            the objects' diagonal from their surfaces (OpenSpaceSampling)\n"
    "  --seed S                  seed of --open-space (default 0)\n"
    "  --bands B                 bandwidth of the ray grid (default {bandwidth})\n"
    "  --degrees L               degrees l < L (default {pole_degrees}; {energy_degrees} with\n"
    "                            --invariant)\n"
    "  --invariant               per-degree energies: invariant to every rotation (the default\n"
    "                            |a_lm| only to rotations about the pole)\n"
    "  --pole x,y,z              the pole of the ray grid (default: the scene's up, +z)\n"
    "  --object NAME|LABEL       only this object of a scene or labelled cloud\n"
    "  --label-scheme as-is|mosd labels as they are, or mOSD's (table parts -> 1, label/10)\n"
    "  --summary S.json          points, rays_per_point, timings_ms {build, cast, transform,\n"
    "                            total}, the points that see nothing or lie inside\n"
    "  --threads T               threads casting rays (default: all cores)\n"
    "  --render VIEW.png         the object and the points coloured by the first three values,\n"
    "                            one panel each, red low to blue high (needs a display:\n"
    "                            xvfb-run -a)\n"
    "  --overwrite               replace existing output files\n"
    "  --quiet                   no progress lines\n";

int scf(const Options& opt) {
  if (opt.positional().size() != 1)
    throw UsageError("expected exactly one OBJECT argument (see --help)");
  auto run = parseSceneOptions(opt, opt.positional()[0]);
  const std::string output = opt.get("output");
  if (output.empty())
    throw UsageError("--output F.pcd is required");
  if (!pcl::ibs::hasExtension(output, ".pcd"))
    throw UsageError("--output '" + output + "' must end in .pcd");
  checkQueryPointOptions(opt);
  const bool overwrite = opt.has("overwrite");
  checkWritableOutput(output, overwrite);
  const std::string summary_path = opt.get("summary"), render_path = opt.get("render");
  if (!summary_path.empty())
    checkWritableOutput(summary_path, overwrite);
  if (!render_path.empty()) {
    if (!pcl::ibs::hasExtension(render_path, ".png"))
      throw UsageError("--render '" + render_path + "' must end in .png");
    checkWritableOutput(render_path, overwrite);
  }

  pcl::ibs::SCFParameters parameters;
  parameters.bandwidth = opt.getInt("bands", parameters.bandwidth);
  parameters.degrees = opt.getInt("degrees", 0);
  parameters.variant = opt.has("invariant") ? pcl::ibs::SCFVariant::DegreeEnergies
                                            : pcl::ibs::SCFVariant::PoleMagnitudes;
  parameters.threads = static_cast<unsigned>(opt.getCount("threads", 0, 1024));
  pcl::ibs::ShapeCoverage engine;
  if (opt.has("pole"))
    parameters.pole = parseAxis("pole", opt.get("pole"));
  if (!engine.setParameters(parameters)) // checked again below once the scene's up is known
    throw UsageError(engine.getLastError());

  Progress progress(opt);
  const pcl::ibs::Scene scene = loadSCFObjects(opt, *run);
  const auto points = queryPoints(opt, scene);
  progress.done("load", std::to_string(scene.objects.size()) + " object(s), " +
                            std::to_string(points.size()) + " query points");
  if (!opt.has("pole"))
    parameters.pole = scene.up;
  engine.setParameters(parameters);

  const pcl::ibs::SceneSCF scf = pcl::ibs::computeSceneSCF(engine, scene, points);
  progress.report("build", scf.build_ms,
                  std::to_string(scf.embree_bytes / 1024) + " KB of Embree scenes");
  progress.report("scf", engine.getTimings().total_ms,
                  std::to_string(engine.raysPerPoint()) + " rays x " +
                      std::to_string(points.size()) + " points");

  if (!render_path.empty()) { // before the PCD: a missing display writes nothing
    std::vector<std::string> names;
    for (int k = 0; k < std::min(3, engine.signatureSize()); ++k)
      names.push_back(pcl::ibs::scfDimensionName(engine.getParameters().variant, k));
    pcl::ibs::renderSCF(scene, points, scf.signatures, names, engine.getParameters().pole, 600,
                        render_path);
    progress.done("render", render_path);
  }
  const auto cloud = pcl::ibs::scfSignatureCloud(points, scf.signatures, scf.status, scf.inside);
  if (pcl::io::savePCDFile(output, cloud, Eigen::Vector4f::Zero(), Eigen::Quaternionf::Identity(),
                           true) < 0)
    throw pcl::ibs::SceneError("cannot write '" + output + "'");
  if (!summary_path.empty())
    writeJsonFile(pcl::ibs::scfSummaryJson(run->scene_path, scene, points.size(), engine,
                                           scf.status, scf.inside, scf.embree_bytes, scf.build_ms,
                                           progress.total()),
                  summary_path, 2);
  return 0;
}

} // namespace

int runSCF(int argc, char** argv) {
  const pcl::ibs::SCFParameters defaults;
  const auto percent = [](float f) {
    return std::to_string(static_cast<int>(100 * f + 0.5f)) + " %";
  };
  const std::string usage = fillDefaults(
      kUsage, {{"bandwidth", std::to_string(defaults.bandwidth)},
               {"clearance", percent(pcl::ibs::OpenSpaceSampling::kDefaultClearanceFactor)},
               {"margin", percent(pcl::ibs::OpenSpaceSampling::kDefaultMarginFactor)},
               {"pole_degrees", "4"},
               {"energy_degrees", "10"}});
  return runCommand("scf", usage, argc, argv, scf);
}

} // namespace pcl_ibs_cli
