// pcl_ibs scf-bands: how far the SCF of a bandwidth B is from that of a large one (thesis fig.
// 6.12: B = 40 as the benchmark, the mean difference per dimension over the query points), as a
// plot and a summary, to choose B with the figures in hand.
#include "commands.h"
#include "json_output.h"
#include "options.h"
#include "scene_pipeline.h"
#include "scf_inputs.h"

#include <pcl/ibs/analysis/scf_summary_json.h>
#include <pcl/ibs/features/scf_convergence.h>
#include <pcl/ibs/visualization/band_curves.h>
#include <pcl/ibs/visualization/ibs_view_io.h>

#include <filesystem>

namespace pcl_ibs_cli {
namespace {

const char* kUsage =
    "usage: pcl_ibs scf-bands OBJECT (--points P.pcd | --open-space N) --output CURVE.png\n"
    "                         [options]\n\n"
    "The thesis's SCF (|a_lm|, l < 4) of the query points at bandwidths B = 4, 6, ... up to\n"
    "--max-bands, and per dimension the mean |SCF_B - SCF_max| over the points (fig. 6.12).\n\n"
    "options:\n"
    "  --points P.pcd            the query points (x y z; every point must be finite)\n"
    "  --open-space N            instead, N blue-noise points of the open space around it\n"
    "  --seed S                  seed of --open-space (default 0)\n"
    "  --max-bands B             the benchmark bandwidth (default 40, as the thesis)\n"
    "  --pole x,y,z              the pole of the ray grid (default: the scene's up, +z)\n"
    "  --object NAME|LABEL       only this object of a scene or labelled cloud\n"
    "  --label-scheme as-is|mosd labels as they are, or mOSD's\n"
    "  --summary S.json          the differences per B and dimension, and the value range\n"
    "  --title TEXT              the plot's title (default: OBJECT's file name)\n"
    "  --threads T               threads casting rays (default: all cores)\n"
    "  --overwrite               replace existing output files\n"
    "  --quiet                   no progress lines\n";

constexpr int kDegrees = 4; // the thesis's L: 10 values

int scfBands(const Options& opt) {
  if (opt.positional().size() != 1)
    throw UsageError("expected exactly one OBJECT argument (see --help)");
  auto run = parseSceneOptions(opt, opt.positional()[0]);
  const std::string output = opt.get("output"), summary_path = opt.get("summary");
  if (output.empty() || !pcl::ibs::hasExtension(output, ".png"))
    throw UsageError("--output CURVE.png is required");
  checkQueryPointOptions(opt);
  const int max_bands = opt.getInt("max-bands", 40);
  if (max_bands < kDegrees + 2 || max_bands > 128)
    throw UsageError("--max-bands must be in [" + std::to_string(kDegrees + 2) + ", 128]");
  checkWritableOutput(output, opt.has("overwrite"));
  if (!summary_path.empty())
    checkWritableOutput(summary_path, opt.has("overwrite"));

  Progress progress(opt.has("quiet"));
  const pcl::ibs::Scene scene = loadSCFObjects(opt, *run);
  const auto points = queryPoints(opt, scene);
  std::size_t bytes = 0;
  pcl::ibs::ShapeCoverage engine;
  engine.setObjects(pcl::ibs::objectRayCasters(scene, bytes));
  pcl::ibs::SCFParameters parameters;
  parameters.degrees = kDegrees;
  parameters.pole = opt.has("pole") ? parseAxis("pole", opt.get("pole")) : scene.up;
  parameters.threads = static_cast<unsigned>(opt.getCount("threads", 0, 1024));
  progress.done("load", std::to_string(points.size()) + " query points");

  pcl::ibs::SCFConvergenceParameters sweep;
  sweep.max_bands = max_bands;
  sweep.min_bands = kDegrees;
  const pcl::ibs::SCFConvergence result = pcl::ibs::scfBandConvergence(
      engine, points, parameters, sweep, [&](std::size_t done, std::size_t) {
        if (done == 1)
          progress.done("benchmark", "B = " + std::to_string(max_bands));
      });
  progress.done("bands", std::to_string(result.bands.size()) + " bandwidths");

  const std::string title =
      opt.get("title", std::filesystem::path(run->scene_path).filename().string()) +
      ": mean |SCF(B) - SCF(" + std::to_string(max_bands) + ")|";
  pcl::ibs::writeBandCurves(result.bands, result.mean_difference, title, output);
  if (!summary_path.empty())
    writeJsonFile(pcl::ibs::scfConvergenceJson(run->scene_path, points.size(), max_bands, result),
                  summary_path, 2);
  return 0;
}

} // namespace

int runSCFBands(int argc, char** argv) {
  return runCommand("scf-bands", kUsage, argc, argv, scfBands);
}

} // namespace pcl_ibs_cli
