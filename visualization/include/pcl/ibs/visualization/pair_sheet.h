#pragma once
/**
 * \file pair_sheet.h
 * A contact sheet of a pair data set (what `pcl_ibs dataset pictures` draws): the first pairs
 * of every class with their IBS, so one can see what each class means and how much it varies.
 */
#include <pcl/ibs/analysis/scene_ibs.h>
#include <pcl/ibs/progress.h>
#include <pcl/ibs/scene.h>

#include <opencv2/core.hpp>

#include <cstddef>
#include <string>

namespace pcl {
namespace ibs {

/** \brief What the sheet shows. */
struct PairSheetParameters {
  std::size_t per_class = 2; ///< pairs per class, side by side in the class's cell
  int size = 200;            ///< side of one pair's picture in pixels
  /** The IBS of each pair: the defaults but 800 samples per object (a thumbnail needs no
   * more). */
  SceneIBSParameters ibs = thumbnailIBS();

  /** \brief SceneIBSParameters's defaults with 800 samples per object.
   * \return the parameters. */
  static SceneIBSParameters thumbnailIBS() {
    SceneIBSParameters p;
    p.sampling.samples_per_object = 800;
    return p;
  }
};

/** \brief One pair off screen: object a in orange, b in blue, their IBS in translucent green,
 * cropped to 15 % around the pair.
 * \param[in] scene the pair's scene (objects a and b, meshes)
 * \param[in] ibs its IBS
 * \param[in] size the picture's side in pixels
 * \return the picture, BGR.
 * \throws std::runtime_error (one line) without a display. */
cv::Mat renderPairThumbnail(const pcl::ibs::Scene& scene, const IBSMesh& ibs, int size);

/** \brief What writePairSheet drew. */
struct PairSheetCounts {
  std::size_t pairs = 0;   ///< pictures
  std::size_t classes = 0; ///< class cells
};

/** \brief Draws the sheet of a data set folder: classes in a grid of four columns, each cell its
 * name and its first pairs.
 * \param[in] dir the data set (index.json and its scenes: writePairDataset)
 * \param[in] params pairs per class, picture size, IBS parameters
 * \param[in] png the file
 * \param[in] progress called with (pairs drawn, pairs in all)
 * \return the counts.
 * \throws SceneError or std::runtime_error (one line) if the index or a scene cannot be read,
 * there is no display, or the PNG cannot be written. */
PairSheetCounts writePairSheet(const std::string& dir, const PairSheetParameters& params,
                               const std::string& png, const ProgressCallback& progress = {});

} // namespace ibs
} // namespace pcl
