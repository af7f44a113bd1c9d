#pragma once
// The relations' JSON lives in the analysis module (pcl/ibs/analysis/relation_json.h); this
// name keeps classify.cpp building unchanged.
#include <pcl/ibs/analysis/relation_json.h>

namespace pcl_ibs_cli {
using pcl::ibs::descriptorJson;
using pcl::ibs::pairJson;
} // namespace pcl_ibs_cli
