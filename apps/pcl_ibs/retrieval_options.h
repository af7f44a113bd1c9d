#pragma once
// The options of the retrieval measure's kernel and weights, shared by 'query' and
// 'retrieval report' so both rank with the same s_sr and kernel.
#include "options.h"

#include <pcl/ibs/analysis/relation_retrieval.h>

#include <set>
#include <string>

namespace pcl_ibs_cli {

/** Usage lines of --kernel-power and --weights, defaults filled in. */
std::string retrievalMeasureUsage();

/** --kernel-power, --weights, --pfh, --kernel, --direction and --context into `params` (UsageError
 * otherwise). */
void parseRetrievalMeasureOptions(const Options& opt, pcl::ibs::RetrievalParameters& params);

} // namespace pcl_ibs_cli
