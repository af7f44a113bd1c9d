#include "retrieval_options.h"

#include <cstdio>

namespace pcl_ibs_cli {

std::string retrievalMeasureUsage() {
  const pcl::ibs::RetrievalParameters defaults;
  char power[32];
  std::snprintf(power, sizeof power, "%g", defaults.kernel_power);
  return std::string("  --kernel-power P        the kernel of eq. 4.8 sums s_sr^P (default ") +
         power +
         "; the thesis: 1)\n"
         "  --weights fixed|variance  a, b, c of eq. 4.4: the thesis's 0.1, 0.4, 0.5, or by\n"
         "                          inverse variance over the database (default " +
         pcl::ibs::toString(defaults.weighting) + ")\n";
}

void parseRetrievalMeasureOptions(const Options& opt, pcl::ibs::RetrievalParameters& params) {
  params.kernel_power = opt.getNumber("kernel-power", params.kernel_power);
  if (!(params.kernel_power > 0.0))
    throw UsageError("--kernel-power must be positive");
  if (opt.has("weights") && !pcl::ibs::parsePartWeighting(opt.get("weights"), params.weighting))
    throw UsageError("--weights is fixed or variance, not '" + opt.get("weights") + "'");
}

} // namespace pcl_ibs_cli
