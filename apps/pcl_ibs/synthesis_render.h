#pragma once
// The scene panels live in the visualization module (pcl/ibs/visualization/synthesis_render.h);
// this name keeps the commands that include it (synthesize.cpp) building unchanged.
#include <pcl/ibs/visualization/synthesis_render.h>

namespace pcl_ibs_cli {
using pcl::ibs::renderSynthesizedScene;
using pcl::ibs::writeSheet;
} // namespace pcl_ibs_cli
