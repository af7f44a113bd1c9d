// pcl_ibs segment: the objects every scene command starts from, written out before any IBS or
// classifier runs: an unlabelled scan segmented into its table and the clusters on it, as a
// labelled cloud, so the segments can be inspected and labelled by hand (blind truth for
// `classify scans --labels`) with the very labels the other commands give them.
#include "commands.h"
#include "json_output.h"
#include "options.h"
#include "scene_pipeline.h"

#include <pcl/ibs/analysis/scene_ibs_json.h>
#include <pcl/ibs/filters/scene_segmentation.h>
#include <pcl/ibs/visualization/ibs_view_io.h>
#include <pcl/io/pcd_io.h>

#include <nlohmann/json.hpp>

#include <stdexcept>

namespace pcl_ibs_cli {
namespace {

const char* kUsageFormat =
    "usage: pcl_ibs segment SCENE --output SEGMENTS.pcd [options]\n\n"
    "The scene's objects as 'compute', 'classify predict' and 'classify scans' prepare them (an\n"
    "unlabelled scan: the table, label 1, is the highest large plane seen from above (an\n"
    "organized scan's camera up read from its grid; else its dominant plane), the clusters on it\n"
    "2, 3, ... by\n"
    "decreasing size; small clusters merged or dropped), as one cloud with a 'label' field per\n"
    "object, in the input's frame. Nothing else is computed.\n\n"
    "options:\n"
    "  --output SEGMENTS.pcd     the labelled cloud (required; binary PCD)\n"
    "  --summary SUMMARY.json    each object's label, name and point count, the small clusters\n"
    "%s";

int segment(const Options& opt) {
  auto run = parseSceneOptions(opt);
  const std::string output = opt.get("output");
  if (output.empty())
    throw UsageError("--output SEGMENTS.pcd is required");
  if (!pcl::ibs::hasExtension(output, ".pcd"))
    throw UsageError("--output '" + output + "' must end in .pcd");
  checkWritableOutput(output, opt.has("overwrite"));
  if (opt.has("summary"))
    checkWritableOutput(opt.get("summary"), opt.has("overwrite"));
  Progress progress(opt);
  loadSceneObjects(*run, progress);
  const pcl::PointCloud<pcl::PointXYZL> cloud = pcl::ibs::labelledSceneCloud(run->scene);
  if (pcl::io::savePCDFileBinary(output, cloud) != 0)
    throw std::runtime_error("cannot write '" + output + "'");
  progress.done("write", output);
  if (opt.has("summary")) {
    nlohmann::json objects = nlohmann::json::array();
    for (const auto& o : run->scene.objects)
      objects.push_back({{"label", o.label}, {"name", o.name}, {"points", o.cloud->size()}});
    writeJsonFile({{"scene", run->scene_path},
                   {"output", output},
                   {"objects", objects},
                   {"small_clusters", pcl::ibs::smallClustersJson(run->small_clusters)}},
                  opt.get("summary"), 2);
  }
  return 0;
}

} // namespace

int runSegment(int argc, char** argv) {
  return runCommand("segment", sceneUsage(kUsageFormat), argc, argv, segment);
}

} // namespace pcl_ibs_cli
