#pragma once
// The options of the scene hierarchy (thesis 4.2), for every command that builds one
// (hierarchy, index add).
#include "options.h"

#include <pcl/ibs/analysis/scene_hierarchy.h>

namespace pcl_ibs_cli {

/** --tau, --contact-spacings, --closeness sum|min, --partner-ratio and --commitments
 * contacts|all into `params` (UsageError on values out of range). */
void applyHierarchyOptions(const Options& opt, pcl::ibs::SceneHierarchyParameters& params);

} // namespace pcl_ibs_cli
