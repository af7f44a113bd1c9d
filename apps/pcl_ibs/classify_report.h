#pragma once
// pcl_ibs classify report: thesis tables 4.2 and 4.3 on the project's data.
#include "options.h"

#include <pcl/ibs/analysis/relation_classifier.h>

namespace pcl_ibs_cli {

int report(const Options& opt, const pcl::ibs::GridSearchParameters& grid);

} // namespace pcl_ibs_cli
