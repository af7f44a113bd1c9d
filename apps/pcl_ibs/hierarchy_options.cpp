#include "hierarchy_options.h"

namespace pcl_ibs_cli {

void applyHierarchyOptions(const Options& opt, pcl::ibs::SceneHierarchyParameters& params) {
  params.tau = opt.getNumber("tau", params.tau);
  if (!(params.tau >= 0.0 && params.tau <= 2.0))
    throw UsageError("--tau must be in [0, 2] (the closeness R_c is at most 2)");
  params.interactions.contact_spacings =
      static_cast<float>(opt.getNumber("contact-spacings", params.interactions.contact_spacings));
  if (params.interactions.contact_spacings < 0.f)
    throw UsageError("--contact-spacings must be >= 0");
  const std::string rule =
      opt.get("closeness", params.closeness == pcl::ibs::ClosenessRule::Sum ? "sum" : "min");
  if (rule == "sum")
    params.closeness = pcl::ibs::ClosenessRule::Sum;
  else if (rule == "min")
    params.closeness = pcl::ibs::ClosenessRule::Min;
  else
    throw UsageError("--closeness must be min or sum (eq. 4.1), not '" + rule + "'");
  params.partner_ratio = opt.getNumber("partner-ratio", params.partner_ratio);
  if (!(params.partner_ratio >= 0.0 && params.partner_ratio <= 1.0))
    throw UsageError("--partner-ratio must be in [0, 1]");
  const std::string commitments =
      opt.get("commitments", params.contact_commitments ? "contacts" : "all");
  if (commitments != "contacts" && commitments != "all")
    throw UsageError("--commitments must be contacts or all, not '" + commitments + "'");
  params.contact_commitments = commitments == "contacts";
}

} // namespace pcl_ibs_cli
