// pcl_ibs dataset scans: seeded Kinect-style tabletop scans whose support relations are known by
// construction (generators/simulated_tabletop_scans.h). Options in, library call, one line a scan.
#include "dataset_commands.h"
#include "scene_pipeline.h"

#include <pcl/ibs/analysis/segment_truth.h>
#include <pcl/ibs/generators/scene_dataset.h>
#include <pcl/ibs/generators/simulated_tabletop_scans.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>

namespace pcl_ibs_cli {

const char* kScansUsage =
    "scans     writes N (default 60) simulated Kinect scans of tabletop scenes (a table on a "
    "floor, A-B\n"
    "          objects: boxes and real meshes from MESHDIR, alone on the table, stacked,\n"
    "          side by side touching or 1-3 cm apart; a 640 x 480 camera at 0.8-1.5 m looking\n"
    "          down 30-60 degrees, Kinect noise and dropout): DIR/labelled/scan_NNNN.pcd\n"
    "          (mOSD's labels: table 1-5, objects 20, 30, ...), DIR/unlabelled/ (the label\n"
    "          dropped), DIR/truth.json (who rests on whom, for classify scans --labels) and\n"
    "          DIR/manifest.json. Scan i of a seed is the same whatever N.\n"
    "          --segment-truth DIR: the truth of the unlabelled path instead: each unlabelled\n"
    "          scan segmented as classify scans does, its segments mapped onto the labelled\n"
    "          objects (DIR/unlabelled/truth.json; truth_errors_excluded.json leaves out the\n"
    "          pairs of fragments and segments that are no object); one line a scan.\n";

namespace {

int segmentTruth(const Options& opt) {
  opt.requireOnly({"segment-truth", "split-touching", "quiet"}, "dataset scans --segment-truth");
  const std::string dir = opt.get("segment-truth");
  pcl::ibs::ScenePreparationParameters preparation;
  preparation.split_touching = parseSplitTouching(opt);
  std::size_t lost = 0, merged = 0, relations = 0, refused = 0;
  const auto all = pcl::ibs::writeSegmentTruths(dir, preparation, [&](const auto& s) {
    lost += s.truth.lost.size();
    merged += s.truth.lost_merged;
    relations += s.truth.rests_on.size() + s.truth.lost.size();
    refused += !s.refused.empty();
    if (!opt.has("quiet") && !s.refused.empty())
      std::printf("%s: refused (%s); its %zu relations lost\n", s.scan.c_str(), s.refused.c_str(),
                  s.truth.lost.size());
    else if (!opt.has("quiet"))
      std::printf("%s: %zu segments of %zu objects; %zu fragments, %zu not objects; %zu of %zu "
                  "relations lost (%zu merged, %zu missed)\n",
                  s.scan.c_str(), s.segments, s.objects, s.truth.fragments.size(),
                  s.truth.not_objects.size(), s.truth.lost.size(),
                  s.truth.rests_on.size() + s.truth.lost.size(), s.truth.lost_merged,
                  s.truth.lost_missed);
    std::fflush(stdout);
  });
  std::printf("%s/unlabelled/truth.json: %zu scans, %zu refused by the pipeline; %zu of %zu true "
              "relations have no segment pair (%zu merged into another object's segment, %zu "
              "missed)\n",
              dir.c_str(), all.size(), refused, lost, relations, merged, lost - merged);
  return 0;
}

} // namespace

int datasetScans(const Options& opt) {
  if (opt.has("segment-truth"))
    return segmentTruth(opt);
  opt.requireOnly({"output", "count", "seed", "min-objects", "max-objects", "meshes", "mesh-axes",
                   "overwrite", "quiet"},
                  "dataset scans");
  if (opt.positional().size() != 1)
    throw UsageError("'dataset scans' takes no positional arguments (see --help)");
  const std::string dir = opt.get("output");
  if (dir.empty())
    throw UsageError("--output DIR is required");
  const std::size_t count = opt.getCount("count", 60, 100000UL);
  if (count == 0)
    throw UsageError("--count must be at least 1");
  pcl::ibs::SimulatedScanParameters params;
  params.seed = static_cast<unsigned>(opt.getCount("seed", params.seed, 0xffffffffUL));
  params.min_objects = opt.getCount("min-objects", params.min_objects, 8UL);
  params.max_objects = opt.getCount("max-objects", params.max_objects, 8UL);
  if (params.min_objects < 1 || params.min_objects > params.max_objects)
    throw UsageError("--min-objects and --max-objects need 1 <= min <= max <= 8");
  params.mesh_dir = opt.has("meshes")
                        ? opt.get("meshes")
                        : pcl::ibs::meshFolderOf(opt.get("mesh-axes", PCL_IBS_DEFAULT_MESH_AXES));
  if (!std::filesystem::is_directory(params.mesh_dir))
    throw UsageError("the mesh folder '" + params.mesh_dir + "' does not exist (--meshes MESHDIR)");
  pcl::ibs::SimulatedTabletopScans generator;
  generator.setParameters(params);
  const bool quiet = opt.has("quiet");
  pcl::ibs::writeSimulatedScans(
      generator, count, dir, opt.has("overwrite"),
      [&](const pcl::ibs::SimulatedScan& s, std::size_t done, std::size_t total) {
        if (quiet)
          return;
        std::printf("[%zu/%zu] %s/labelled/%s.pcd: %zu objects, %zu rest on the table, range "
                    "%.2f m, pitch %.0f, roll %.0f\n",
                    done, total, dir.c_str(), s.id.c_str(), s.objects.size(),
                    static_cast<std::size_t>(std::count_if(
                        s.objects.begin(), s.objects.end(),
                        [](const pcl::ibs::SimulatedObject& o) { return o.support < 0; })),
                    s.range, s.pitch, s.roll);
        std::fflush(stdout);
      });
  if (!quiet)
    std::printf("%s/truth.json: %zu scans, seed %u\n", dir.c_str(), count, params.seed);
  return 0;
}

} // namespace pcl_ibs_cli
