#pragma once
// The retrieval strip lives in the visualization module (pcl/ibs/visualization/
// retrieval_strip.h); this name keeps retrieval_report.cpp building unchanged.
#include <pcl/ibs/visualization/retrieval_strip.h>

namespace pcl_ibs_cli {
using pcl::ibs::StripPanel;
using pcl::ibs::writeRetrievalStrip;
} // namespace pcl_ibs_cli
