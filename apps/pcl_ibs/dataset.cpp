// pcl_ibs dataset pairs: the seeded benchmark of labelled object pairs in the 16 relationship
// classes of thesis table 4.1, written as JSON scenes plus an index; pcl_ibs dataset scenes
// (dataset_scenes.cpp): indoor scenes with ground-truth roles.
#include "commands.h"
#include "dataset_commands.h"
#include "options.h"
#include "progress_bar.h"
#include "scene_pipeline.h"

#include <pcl/ibs/generators/honest_pair_dataset.h>
#include <pcl/ibs/generators/pair_dataset.h>
#include <pcl/ibs/generators/pair_dataset_report.h>
#include <pcl/ibs/generators/scene_dataset.h>

#include <cstdio>

namespace pcl_ibs_cli {
namespace {

const char* kUsageHead =
    "usage: pcl_ibs dataset pairs --output DIR [--count N] [--seed S] [--min-complex M]\n"
    "       pcl_ibs dataset pairs --generator honest --meshes MESHDIR --output DIR [--count N]\n"
    "                             [--hard-groups G] [--seed S]\n"
    "       pcl_ibs dataset pictures DIR --output SHEET.png [--per-class K] [--size PX]\n"
    "       pcl_ibs dataset scenes --output DIR [--count N] [--seed S] [--min-objects A]\n"
    "                              [--max-objects B] [--meshes MESHDIR] [--mesh-axes FILE]\n"
    "                              [--group-scale MIN,MAX] [--furniture-sizes varied|narrow]\n"
    "                              [--overwrite]\n"
    "       pcl_ibs dataset furniture --output DIR [--seed S] [--desks N] [--chairs N]\n"
    "                              [--lamps N] [--racks N] [--bags N] [--canonical] "
    "[--overwrite]\n"
    "       pcl_ibs dataset scans --output DIR [--count N] [--seed S] [--min-objects A]\n"
    "                              [--max-objects B] [--meshes MESHDIR] [--overwrite]\n"
    "       pcl_ibs dataset scans --segment-truth DIR [--split-touching on|off]\n\n"
    "pairs     writes N labelled object pairs (default 1381, as the thesis) in the 16 classes\n"
    "          of thesis table 4.1, at least M of them complex (classes 1-5; default 92), one\n"
    "          JSON scene each (objects 'a', the reference, and 'b') with its meshes, and\n"
    "          DIR/index.json mapping scene to class. DIR must be empty, missing, or a data set\n"
    "          written before (whose pair files are replaced).\n"
    "          --generator honest: the benchmark of issue 8 instead (honest_pair_dataset.h):\n"
    "          class boundaries crossed and labelled by rule, contact, real meshes from\n"
    "          MESHDIR (classic/, household/, furniture/, hanging/), and G hard-negative\n"
    "          groups (same boxes, other relation); every pair records its group, family and\n"
    "          size in index.json.\n"
    "pictures  a PNG contact sheet of the first K pairs of every class (a orange, b blue,\n"
    "          their IBS green); needs a display (run under xvfb-run on a server).\n";

const char* kUsageOptions =
    "\noptions:\n"
    "  --output DIR|PNG  the data set folder, or the contact sheet (required)\n"
    "  --count N         pairs (default 1381); scenes (default {scene_count})\n"
    "  --seed S          generator seed (default 1)\n"
    "  --min-complex M   complex pairs at least (default: the thesis's 92 in 1381)\n"
    "  --generator G     thesis (default) or honest\n"
    "  --hard-groups G   honest: hard-negative groups (default 100)\n"
    "  --per-class K     pictures: pairs per class (default 2)\n"
    "  --size PX         pictures: side of one picture (default 200)\n"
    "  --samples N       pictures: samples per object for the IBS (default 800)\n"
    "  --min-objects A   scenes: objects per scene at least (default {min_objects})\n"
    "  --max-objects B   scenes: objects per scene at most (default {max_objects})\n"
    "  --meshes MESHDIR  honest: the real-mesh folder (required); scenes: default the\n"
    "                    folder the mesh axes file names\n"
    "  --mesh-axes FILE  scenes: the real meshes' up axes and units (default the source\n"
    "                    tree's data/mesh_axes.json)\n"
    "  --overwrite       pictures: replace the PNG if it exists; scenes: replace a scene\n"
    "                    data set written before\n"
    "  --segment-truth DIR  scans: write the unlabelled scans' truth of DIR (see above)\n"
    "  --split-touching on|off  scans --segment-truth: segment as classify scans\n"
    "                    --split-touching does (default off)\n"
    "  --quiet           no progress lines\n";

void writeWithProgress(const std::vector<pcl::ibs::PairSample>& pairs, const std::string& dir,
                       const std::string& generator, bool quiet) {
  ProgressBar bar("write", quiet);
  pcl::ibs::writePairDataset(pairs, dir, generator,
                             [&](std::size_t done, std::size_t total) { bar.update(done, total); });
  bar.finish(dir + "/index.json");
}

int honestDataset(const Options& opt, const std::string& dir, std::size_t count) {
  if (opt.has("min-complex"))
    throw UsageError("--min-complex is the thesis generator's; the honest one balances classes");
  pcl::ibs::HonestDatasetParameters params;
  params.count = count;
  params.hard_groups = opt.getCount("hard-groups", params.hard_groups, 1000000UL);
  params.seed = static_cast<unsigned>(opt.getCount("seed", params.seed, 0xffffffffUL));
  params.mesh_dir = opt.get("meshes");
  if (params.mesh_dir.empty())
    throw UsageError("--generator honest needs --meshes MESHDIR (e.g. ../shared/data/meshes)");
  Progress progress(opt.has("quiet"));
  const auto pairs = pcl::ibs::generateHonestPairDataset(params);
  progress.done("generate", pcl::ibs::honestDatasetCounts(pairs));
  writeWithProgress(pairs, dir, "honest", opt.has("quiet"));
  return 0;
}

int dataset(const Options& opt) {
  if (!opt.positional().empty() && opt.positional()[0] == "scenes")
    return datasetScenes(opt);
  if (!opt.positional().empty() && opt.positional()[0] == "furniture")
    return datasetFurniture(opt);
  if (!opt.positional().empty() && opt.positional()[0] == "scans")
    return datasetScans(opt);
  if (!opt.positional().empty() && opt.positional()[0] == "pictures") {
    opt.requireOnly({"output", "per-class", "size", "samples", "seed", "overwrite", "quiet"},
                    "dataset pictures");
    return datasetPictures(opt);
  }
  opt.requireOnly(
      {"output", "count", "seed", "min-complex", "quiet", "generator", "meshes", "hard-groups"},
      "dataset pairs");
  if (opt.positional() != std::vector<std::string>{"pairs"})
    throw UsageError("expected 'pcl_ibs dataset pairs --output DIR', 'pcl_ibs dataset "
                     "pictures DIR --output SHEET.png' or 'pcl_ibs dataset scenes --output DIR' "
                     "(see --help)");
  const std::string dir = opt.get("output");
  if (dir.empty())
    throw UsageError("--output DIR is required");
  const std::size_t count = opt.getCount("count", 1381, 10000000UL);
  if (count == 0)
    throw UsageError("--count must be at least 1");
  const std::string generator = opt.has("generator") ? opt.get("generator") : "thesis";
  if (generator != "thesis" && generator != "honest")
    throw UsageError("--generator must be 'thesis' or 'honest'");
  if (generator == "honest")
    return honestDataset(opt, dir, count);
  if (opt.has("meshes") || opt.has("hard-groups"))
    throw UsageError("--meshes and --hard-groups need --generator honest");
  const std::size_t min_complex =
      opt.getCount("min-complex", pcl::ibs::defaultComplexPairs(count), 10000000UL);
  if (min_complex > count)
    throw UsageError("--min-complex cannot exceed --count");
  const auto seed = static_cast<unsigned>(opt.getCount("seed", 1, 0xffffffffUL));

  Progress progress(opt.has("quiet"));
  const auto pairs = pcl::ibs::generatePairDataset(count, seed, min_complex);
  progress.done("generate", pcl::ibs::pairDatasetCounts(pairs));
  writeWithProgress(pairs, dir, "", opt.has("quiet"));
  return 0;
}

} // namespace

int runDataset(int argc, char** argv) {
  const pcl::ibs::SceneDatasetParameters scene_defaults;
  static const std::string usage = fillDefaults(
      std::string(kUsageHead) + kScenesUsage + kFurnitureUsage + kScansUsage + kUsageOptions,
      {{"scene_count", std::to_string(scene_defaults.count)},
       {"min_objects", std::to_string(scene_defaults.min_objects)},
       {"max_objects", std::to_string(scene_defaults.max_objects)}});
  return runCommand("dataset", usage, argc, argv, dataset);
}

} // namespace pcl_ibs_cli
