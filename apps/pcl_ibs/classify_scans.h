#pragma once
// pcl_ibs classify scans: a model's support relations on labelled tabletop scans, scored
// against the support read from each scan's ground-truth segmentation (support_relations.h).
#include "options.h"

#include <set>
#include <string>

namespace pcl_ibs_cli {

/** The options `classify scans` takes beyond the scene options. */
const std::set<std::string>& scansOptions();

int scans(const Options& opt);

} // namespace pcl_ibs_cli
