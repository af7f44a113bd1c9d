#include "hierarchy_options.h"

namespace pcl_ibs_cli {

void applyHierarchyOptions(const Options& opt, pcl::ibs::SceneHierarchyParameters& params) {
  opt.readNumber("tau", params.tau, 0, 2, " (the closeness R_c is at most 2)");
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
  opt.readNumber("partner-ratio", params.partner_ratio, 0, 1);
  const std::string commitments =
      opt.get("commitments", params.contact_commitments ? "contacts" : "all");
  if (commitments != "contacts" && commitments != "all")
    throw UsageError("--commitments must be contacts or all, not '" + commitments + "'");
  params.contact_commitments = commitments == "contacts";
}

} // namespace pcl_ibs_cli
