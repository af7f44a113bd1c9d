#pragma once
// The hierarchy picture lives in the visualization module (pcl/ibs/visualization/
// hierarchy_picture.h); this name keeps hierarchy.cpp building unchanged.
#include <pcl/ibs/visualization/hierarchy_picture.h>

namespace pcl_ibs_cli {
using pcl::ibs::writeHierarchyPicture;
} // namespace pcl_ibs_cli
