// pcl_ibs dataset pairs: the seeded benchmark of labelled object pairs in the 16 relationship
// classes of thesis table 4.1, written as JSON scenes plus an index.
#include "commands.h"
#include "dataset_pictures.h"
#include "options.h"
#include "progress_bar.h"
#include "scene_pipeline.h"

#include <pcl/ibs/generators/pair_dataset.h>

#include <algorithm>
#include <cstdio>
#include <map>

namespace pcl_ibs_cli {
namespace {

const char* kUsage =
    "usage: pcl_ibs dataset pairs --output DIR [--count N] [--seed S] [--min-complex M]\n"
    "       pcl_ibs dataset pictures DIR --output SHEET.png [--per-class K] [--size PX]\n\n"
    "pairs     writes N labelled object pairs (default 1381, as the thesis) in the 16 classes\n"
    "          of thesis table 4.1, at least M of them complex (classes 1-5; default 92), one\n"
    "          JSON scene each (objects 'a', the reference, and 'b') with its meshes, and\n"
    "          DIR/index.json mapping scene to class. DIR must be empty, missing, or a data set\n"
    "          written before (whose pair files are replaced).\n"
    "pictures  a PNG contact sheet of the first K pairs of every class (a orange, b blue,\n"
    "          their IBS green); needs a display (run under xvfb-run on a server).\n\n"
    "options:\n"
    "  --output DIR|PNG  the data set folder, or the contact sheet (required)\n"
    "  --count N         pairs (default 1381)\n"
    "  --seed S          generator seed (default 1)\n"
    "  --min-complex M   complex pairs at least (default: the thesis's 92 in 1381)\n"
    "  --per-class K     pictures: pairs per class (default 2)\n"
    "  --size PX         pictures: side of one picture (default 200)\n"
    "  --samples N       pictures: samples per object for the IBS (default 800)\n"
    "  --overwrite       pictures: replace the PNG if it exists\n"
    "  --quiet           no progress lines\n";

int dataset(const Options& opt) {
  if (!opt.positional().empty() && opt.positional()[0] == "pictures") {
    opt.requireOnly({"output", "per-class", "size", "samples", "seed", "overwrite", "quiet"},
                    "dataset pictures");
    return datasetPictures(opt);
  }
  opt.requireOnly({"output", "count", "seed", "min-complex", "quiet"}, "dataset pairs");
  if (opt.positional() != std::vector<std::string>{"pairs"})
    throw UsageError("expected 'pcl_ibs dataset pairs --output DIR' or 'pcl_ibs dataset "
                     "pictures DIR --output SHEET.png' (see --help)");
  const std::string dir = opt.get("output");
  if (dir.empty())
    throw UsageError("--output DIR is required");
  const std::size_t count = opt.getCount("count", 1381, 10000000UL);
  if (count == 0)
    throw UsageError("--count must be at least 1");
  // The thesis's share of complex pairs (92 of 1381), but at least one for each complex class.
  const std::size_t default_complex = std::min(count, std::max<std::size_t>(5, count * 92 / 1381));
  const std::size_t min_complex = opt.getCount("min-complex", default_complex, 10000000UL);
  if (min_complex > count)
    throw UsageError("--min-complex cannot exceed --count");
  const auto seed = static_cast<unsigned>(opt.getCount("seed", 1, 0xffffffffUL));

  Progress progress(opt.has("quiet"));
  const auto pairs = pcl::ibs::generatePairDataset(count, seed, min_complex);
  std::map<int, std::size_t> per_class;
  std::size_t complex = 0;
  for (const auto& p : pairs) {
    ++per_class[p.class_id];
    complex += p.complex;
  }
  progress.done("generate", std::to_string(pairs.size()) + " pairs, " + std::to_string(complex) +
                                " complex, " + std::to_string(per_class.size()) + " classes");
  ProgressBar bar("write", opt.has("quiet"));
  pcl::ibs::writePairDataset(pairs, dir,
                             [&](std::size_t done, std::size_t total) { bar.update(done, total); });
  bar.finish(dir + "/index.json");
  return 0;
}

} // namespace

int runDataset(int argc, char** argv) {
  std::set<std::string> valued = sceneValuedOptions();
  valued.insert({"output", "count", "min-complex", "per-class", "size"});
  return runCommand("dataset", kUsage, argc, argv, valued, sceneFlagOptions(), dataset);
}

} // namespace pcl_ibs_cli
