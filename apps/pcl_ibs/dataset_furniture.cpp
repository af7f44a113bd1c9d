// pcl_ibs dataset furniture: seeded desks, chairs, lamps, racks and bags, each in its own unit,
// yaw, offset and up (generators/furniture_set.h). Options in, library call, one summary line.
#include "dataset_commands.h"

#include <pcl/ibs/generators/furniture_set.h>

#include <cstdio>

namespace pcl_ibs_cli {

const char* kFurnitureUsage =
    "furniture writes seeded new shapes for pcl_ibs synthesize (DIR/<kind>_NN.obj and\n"
    "          DIR/manifest.json with each file's kind, variant, metres per unit and up axis):\n"
    "          desks, chairs, lamps, racks (mug trees) and bags, each closed, in metres,\n"
    "          centimetres or millimetres, turned and moved, z or y up (--canonical: metres,\n"
    "          z up, base on the origin). --desks/--chairs/--lamps/--racks/--bags N set how\n"
    "          many (default 6, 6, 3, 5, 5).\n";

int datasetFurniture(const Options& opt) {
  opt.requireOnly({"output", "seed", "desks", "chairs", "lamps", "racks", "bags", "canonical",
                   "overwrite", "quiet"},
                  "dataset furniture");
  if (opt.positional().size() != 1)
    throw UsageError("'dataset furniture' takes no positional arguments (see --help)");
  const std::string dir = opt.get("output");
  if (dir.empty())
    throw UsageError("--output DIR is required");
  pcl::ibs::FurnitureSetParameters params;
  params.seed = static_cast<unsigned>(opt.getCount("seed", params.seed, 0xffffffffUL));
  params.desks = opt.getCount("desks", params.desks, 1000UL);
  params.chairs = opt.getCount("chairs", params.chairs, 1000UL);
  params.lamps = opt.getCount("lamps", params.lamps, 1000UL);
  params.racks = opt.getCount("racks", params.racks, 1000UL);
  params.bags = opt.getCount("bags", params.bags, 1000UL);
  params.vary_units = params.vary_pose = !opt.has("canonical");
  const pcl::ibs::FurnitureSet set = pcl::ibs::generateFurnitureSet(params);
  pcl::ibs::writeFurnitureSet(set, dir, opt.has("overwrite"));
  if (!opt.has("quiet"))
    std::printf("%s/manifest.json: %zu shapes, seed %u\n", dir.c_str(), set.shapes.size(),
                set.seed);
  return 0;
}

} // namespace pcl_ibs_cli
