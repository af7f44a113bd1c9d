#include "retrieval_options.h"

#include <cmath>

namespace pcl_ibs_cli {

std::string retrievalMeasureUsage() {
  const pcl::ibs::RetrievalParameters defaults;
  return std::string("  --kernel-power P        the kernel of eq. 4.8 sums s_sr^P (default ") +
         shortNumber(defaults.kernel_power) +
         "; the thesis: 1)\n"
         "  --weights fixed|variance  a, b, c of eq. 4.4: the thesis's 0.1, 0.4, 0.5, or by\n"
         "                          inverse variance over the database (default " +
         pcl::ibs::toString(defaults.weighting) +
         ")\n"
         "  --pfh full|mean         the PFH part of eq. 4.4 over the thesis's 250 values\n"
         "                          (means and per-bin deviations) or the 125 means only\n"
         "                          (default " +
         std::string(defaults.shape_deviation ? "full" : "mean") +
         ")\n"
         "  --kernel sum|match      profiles compared by eq. 4.8's sum over every pair of\n"
         "                          relations (the thesis) or each relation's best match\n"
         "                          (default " +
         pcl::ibs::toString(defaults.kernel) +
         ")\n"
         "  --direction l1|emd      direction histograms compared by the thesis's L1 or\n"
         "                          the earth mover's distance over their ordered bins\n"
         "                          (default " +
         pcl::ibs::toString(defaults.direction_distance) +
         ")\n"
         "  --context W             add W x the similarity of the objects' partners' own\n"
         "                          relations (context profiles; default " +
         shortNumber(defaults.context_weight) + "; 0: the thesis's s_all alone)\n";
}

void parseRetrievalMeasureOptions(const Options& opt, pcl::ibs::RetrievalParameters& params) {
  params.kernel_power = opt.getNumber("kernel-power", params.kernel_power);
  if (!(params.kernel_power > 0.0))
    throw UsageError("--kernel-power must be positive");
  if (opt.has("weights") && !pcl::ibs::parsePartWeighting(opt.get("weights"), params.weighting))
    throw UsageError("--weights is fixed or variance, not '" + opt.get("weights") + "'");
  const std::string pfh = opt.get("pfh", params.shape_deviation ? "full" : "mean");
  if (pfh != "full" && pfh != "mean")
    throw UsageError("--pfh is full or mean, not '" + pfh + "'");
  params.shape_deviation = pfh == "full";
  if (opt.has("kernel") && !pcl::ibs::parseProfileKernel(opt.get("kernel"), params.kernel))
    throw UsageError("--kernel is sum or match, not '" + opt.get("kernel") + "'");
  if (opt.has("direction") &&
      !pcl::ibs::parseHistogramDistance(opt.get("direction"), params.direction_distance))
    throw UsageError("--direction is l1 or emd, not '" + opt.get("direction") + "'");
  params.context_weight = opt.getNumber("context", params.context_weight);
  if (!(params.context_weight >= 0.0) || !std::isfinite(params.context_weight))
    throw UsageError("--context must be a number >= 0");
}

} // namespace pcl_ibs_cli
