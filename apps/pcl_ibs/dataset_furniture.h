#pragma once
#include "options.h"

namespace pcl_ibs_cli {

/** pcl_ibs dataset furniture: seeded new shapes for the synthesis experiments. */
int datasetFurniture(const Options& opt);
/** Its usage lines, for pcl_ibs dataset --help. */
extern const char* kFurnitureUsage;

} // namespace pcl_ibs_cli
