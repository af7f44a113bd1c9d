#pragma once
/**
 * \file ibs_render.h
 * A scene and its IBS in one picture a person can read (what `pcl_ibs render` draws): each
 * object in a colour of its own, as a shaded mesh or as all its scan points; the IBS
 * translucent, coloured by the pair of objects it separates and shown only where it matters
 * (near the objects, where its importance weight is high); a legend of both; the camera on
 * where the objects interact.
 *
 *   pcl::ibs::PairedIBS ibs = pcl::ibs::pairPolygons(mesh, scene);   // mesh: a saved IBS
 *   pcl::ibs::IBSRenderParameters params;
 *   pcl::ibs::ShownIBS shown = pcl::ibs::selectShownIBS(ibs, scene, params);
 *   pcl::ibs::renderSceneIBS(scene, ibs, shown, scene.up, params, "view.png");
 */
#include <pcl/ibs/analysis/paired_ibs.h>
#include <pcl/ibs/scene.h>

#include <Eigen/Geometry>

#include <cstddef>
#include <string>
#include <utility>
#include <vector>

namespace pcl {
namespace ibs {

/** \brief What renderSceneIBS shows and how. */
struct IBSRenderParameters {
  int width = 1024; ///< image width in pixels
  int height = 768; ///< image height in pixels
  /** Show the IBS where the distance term of its importance weight, (1 - d/D)^20 (thesis
   * eq. 3.3: d to the two objects, D half the scene's diagonal), is at least this fraction of
   * its largest on this IBS; 0 shows all. The camera frames what is shown. */
  double min_weight = 0.2;
  /** And only inside the objects' bounding box grown by this fraction of its size on each
   * side; negative: no box. */
  double crop = 0.05;
  double opacity = 0.5; ///< of the IBS, in (0, 1]
  /** The direction from the scene toward the camera; zero: defaultViewDirection(up). */
  Eigen::Vector3f view = Eigen::Vector3f::Zero();
};

/** \brief The IBS polygons to draw, by object pair. */
struct ShownIBS {
  /** Per pair its polygons (indices into PairedIBS::polygons), the largest area first. */
  std::vector<std::pair<ObjectPair, std::vector<std::size_t>>> pairs;
  /** What the camera frames: the shown polygons and the balls about them that touch their two
   * objects (so the objects' near sides are in the picture). */
  Eigen::AlignedBox3f bounds;
};

/** \brief Selects the polygons worth showing (IBSRenderParameters::min_weight, crop).
 * \param[in] ibs the IBS with its polygons' pairs and distances (pairPolygons)
 * \param[in] scene its scene
 * \param[in] params min_weight and crop are used
 * \return the polygons by pair; no pair when none is near two objects. */
ShownIBS selectShownIBS(const PairedIBS& ibs, const pcl::ibs::Scene& scene,
                        const IBSRenderParameters& params);

/** \brief Renders the scene and the shown IBS off screen into a PNG.
 * \param[in] scene the scene
 * \param[in] ibs the IBS
 * \param[in] shown what of it to show (selectShownIBS)
 * \param[in] up the scene's up axis for the camera
 * \param[in] params image size, view, opacity
 * \param[in] png the file
 * \throws std::runtime_error (one line) without a display or if no image was written. */
void renderSceneIBS(const pcl::ibs::Scene& scene, const PairedIBS& ibs, const ShownIBS& shown,
                    const Eigen::Vector3f& up, const IBSRenderParameters& params,
                    const std::string& png);

} // namespace ibs
} // namespace pcl
