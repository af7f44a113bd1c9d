#pragma once
// The picture of one retrieval query (thesis 4.3.4, figs. 4.9-4.12): the query object in its
// scene, then the best results, each object drawn in its own scene so its context shows, framed
// green when its ground-truth role is the query's and red when not.
#include <pcl/ibs/scene.h>

#include <string>
#include <vector>

namespace pcl_ibs_cli {

struct StripPanel {
  pcl::ibs::Scene scene;
  std::string object;  ///< SceneObject::name of the highlighted object
  std::string caption; ///< one line under the picture
  enum class Kind { Query, Relevant, Irrelevant } kind = Kind::Query;
};

/** Renders the panels side by side (panel x panel pixels each) into `png`; each camera frames
 * its highlighted object with about its own size of context around it. \throws
 * std::runtime_error (one line) without a display, for an object the scene lacks, or if the PNG
 * cannot be written. */
void writeRetrievalStrip(const std::vector<StripPanel>& panels, const std::string& png,
                         int panel = 360);

} // namespace pcl_ibs_cli
