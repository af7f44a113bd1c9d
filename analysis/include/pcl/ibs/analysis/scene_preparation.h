#pragma once
/**
 * \file scene_preparation.h
 * A scene made ready for the IBS, the one way every command and SceneRelationPipeline do it:
 * loaded (unit, label scheme), an unlabelled scan segmented into its table and the clusters on
 * it, the support's plane completed where the sensor did not see it, the up axis given or
 * fitted to a support object, and at least two objects.
 *
 *   pcl::ibs::ScenePreparationParameters params;
 *   params.load.cloud_unit = 0.01f;              // a scan in centimetres
 *   params.up_from = "table";                    // up = the table's normal
 *   pcl::ibs::ScenePreparationResult p = pcl::ibs::loadPreparedScene("scan.pcd", params);
 *   pcl::ibs::SceneIBS s = pcl::ibs::computeSceneIBS(p.scene, {});
 */
#include <pcl/ibs/filters/tabletop_segmentation.h>
#include <pcl/ibs/scene.h>
#include <pcl/ibs/scene_io.h>

#include <Eigen/Core>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace pcl {
namespace ibs {

/** \brief How a scene is made ready for the IBS. */
struct ScenePreparationParameters {
  /** How a file is read: label scheme (as-is or mOSD's), metres per unit of a cloud. */
  SceneLoadOptions load;
  /** Complete the plane of this object (a scan's table: completeSupportPlane) under and behind
   * the other objects; none: leave it as scanned. */
  std::optional<std::uint32_t> support_label;
  /** The scene's up axis, given (normalised on use); none: the scene's, or up_from's. */
  std::optional<Eigen::Vector3f> up;
  /** Up = the normal of the plane fitted to this object (supportPlaneUp), toward the others: an
   * object's name, or its label when no object has that name. Empty: not used. */
  std::string up_from;
  /** An unlabelled scan's clusters split where objects touch in them (a stack, two side by
   * side: TabletopSegmentation::setSplitTouching, touching_split.h); false: the Euclidean
   * clusters as they are (the default; docs/scan_metrics.md, "Objects that touch", says why). */
  bool split_touching = false;
};

/** \brief A scene ready for the IBS, and what preparing it found. */
struct ScenePreparationResult {
  Scene scene; ///< labelled objects, at least two; its up as the parameters say
  /** An unlabelled scan's clusters too small to be objects (merged or dropped). */
  std::vector<SmallCluster> small_clusters;
  /** The segmenter's rule for small clusters: below this fraction of the widest's extent. */
  double min_relative_extent = 0.0;
  std::size_t support_points_added = 0; ///< points completeSupportPlane added
  double load_ms = 0.0;                 ///< reading the file (loadPreparedScene only)
  double segment_ms = 0.0;              ///< segmenting an unlabelled scan (0 otherwise)
};

/** \brief The object with this name, or with this label when the key is a number and no
 * object has that name.
 * \param[in] scene the scene
 * \param[in] key a name or a label
 * \return the object.
 * \throws SceneError naming the scene's objects when there is none. */
const SceneObject& findSceneObject(const Scene& scene, const std::string& key);

/** \brief The up axis the parameters ask for: `up` (normalised), else the normal of up_from's
 * plane, else the scene's (normalised).
 * \param[in] scene the scene (segmented already)
 * \param[in] params up and up_from are used
 * \return the unit up axis.
 * \throws SceneError if both up and up_from are given, up is zero or not finite, up_from names
 * no object or the object has no plane. */
Eigen::Vector3f preparedUp(const Scene& scene, const ScenePreparationParameters& params);

/** \brief Prepares a loaded scene: segments an unlabelled scan (TabletopSegmentation's
 * defaults, split_touching as given), completes the support, sets the up axis when up or
 * up_from is given.
 * \param[in] scene the scene as loaded
 * \param[in] params the preparation (load is not used)
 * \return the prepared scene.
 * \throws SceneError (one line) if the segmentation finds no table or object, the support or
 * up_from object is missing, or fewer than two objects remain. */
ScenePreparationResult prepareScene(const Scene& scene, const ScenePreparationParameters& params);

/** \brief Loads a scene file (loadScene with params.load) and prepares it (prepareScene).
 * \param[in] path a JSON scene, a labelled or unlabelled cloud
 * \param[in] params the preparation
 * \return the prepared scene, load_ms filled.
 * \throws SceneError (one line) as loadScene and prepareScene. */
ScenePreparationResult loadPreparedScene(const std::string& path,
                                         const ScenePreparationParameters& params);

} // namespace ibs
} // namespace pcl
