#pragma once
/**
 * \file retrieval_strip.h
 * The picture of one retrieval query (thesis 4.3.4, figs. 4.9-4.12): the query object in its
 * scene, then the best results, each object drawn in its own scene so its context shows,
 * framed green when its ground-truth role is the query's and red when not.
 */
#include <pcl/ibs/scene.h>

#include <string>
#include <vector>

namespace pcl {
namespace ibs {

/** \brief One panel of a retrieval strip. */
struct StripPanel {
  pcl::ibs::Scene scene; ///< the scene the object is drawn in
  std::string object;    ///< SceneObject::name of the highlighted object
  std::string caption;   ///< one line under the picture
  /** \brief The panel's frame: grey for the query, green for a relevant result, red else. */
  enum class Kind {
    Query,     ///< the query object (grey frame)
    Relevant,  ///< a result of the query's role (green frame)
    Irrelevant ///< a result of another role (red frame)
  };
  Kind kind = Kind::Query; ///< what the panel shows
};

/** \brief Renders the panels side by side into a PNG; each camera frames its highlighted
 * object with about its own size of context around it.
 * \param[in] panels the query first, then the results
 * \param[in] png the file
 * \param[in] panel a panel's side in pixels
 * \throws std::runtime_error (one line) without a display, for an object the scene lacks, or if
 * the PNG cannot be written. */
void writeRetrievalStrip(const std::vector<StripPanel>& panels, const std::string& png,
                         int panel = 360);

} // namespace ibs
} // namespace pcl
