#pragma once
#include "options.h"

namespace pcl_ibs_cli {

/** pcl_ibs dataset scenes: the seeded indoor scenes with ground-truth roles. */
int datasetScenes(const Options& opt);
/** Its usage lines, for pcl_ibs dataset --help. */
extern const char* kScenesUsage;

} // namespace pcl_ibs_cli
