#pragma once
/**
 * \file scene_io.h
 * Reading scenes from disk: labelled point clouds (.pcd/.ply) and JSON scene files that place
 * meshes and clouds. Every failure is a SceneError with a one-line message naming the file, so
 * the CLI can print what() as-is.
 */
#include <pcl/ibs/scene.h>
#include <pcl/ibs/scene_origin.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace pcl {
namespace ibs {

/** \brief A scene could not be read or is unusable. what() is one user-facing line naming the
 * file. */
class SceneError : public std::runtime_error {
public:
  using std::runtime_error::runtime_error;
};

/** \brief How the label field of a labelled cloud maps to objects. */
enum class LabelScheme {
  /** Every distinct label value is one object, label kept as it is. */
  AsIs,
  /** mOSD (PCL data, segmentation/mOSD): 0 = invalid (dropped), 1..9 = table parts (-> 1),
   * 20..29 = parts of the 1st object (-> 2), 30..39 = the 2nd (-> 3), ... i.e. label / 10. */
  MOSD
};

/** \brief How loadScene reads a cloud's labels and units. */
struct SceneLoadOptions {
  LabelScheme label_scheme = LabelScheme::AsIs; ///< labels as they are, or mOSD's
  /** Metres per unit of a .pcd/.ply scene's coordinates (0.001 for a scan in millimetres);
   * applied at load, so everything after works in metres. JSON scenes state their own "unit";
   * giving both is an error. */
  float cloud_unit = 1.0f;
  /** Centre the scene (Scene::origin) when its largest |coordinate|, in metres, exceeds this
   * many of its diagonals: there a float's spacing exceeds 2^-17 of the diagonal. 0 always
   * centres; infinity never does. Coordinates are read as doubles (x y z fields of type double
   * or float, JSON transforms) and centred before they become floats. */
  double centre_beyond_diagonals = kCentreBeyondDiagonals;
};

/** \brief Load a scene.
 *
 * Coordinates may be floats or doubles; a scene far from 0 is centred in double
 * (SceneLoadOptions::centre_beyond_diagonals, Scene::origin).
 *
 * - `.pcd` / `.ply` point cloud with a `label` field: one object per distinct label (after
 *   options.label_scheme), named "label_<n>", sorted by label; non-finite points dropped.
 * - `.pcd` / `.ply` cloud without a `label` field: Scene::unlabelled (organized: its grid, NaNs).
 * - `.json`: {"up": [0,0,1], "unit": 1.0, "objects": [{"name": "chair", "mesh": "chair.obj",
 *   "transform": [16 numbers, row-major 4x4]}, {"name": "cup", "cloud": "cup.pcd"}]}; paths are
 *   relative to the JSON file; up, unit and transform are optional (z up, 1.0, identity); each
 *   object has exactly one of mesh (.obj, .ply, .stl) or cloud (.pcd, .ply; labels ignored);
 *   labels are 1..N in file order; coordinates are transformed, then multiplied by unit.
 *
 * \param path the scene file
 * \param options label scheme and unit of a cloud
 * \return the scene, in metres
 * \throws SceneError on any problem (missing file, bad type, malformed JSON, empty mesh,
 * all-NaN cloud, duplicate names, ...).
 */
Scene loadScene(const std::string& path, const SceneLoadOptions& options = {});

/** \brief A labelled scan as the sensor gave it: loadScene's objects lose the pixel grid (finite
 * points only), but the seen surface of an object (its neighbouring pixels joined) and the free
 * space in front of it (what lies between the sensor and a seen point) need it. */
struct OrganizedScan {
  /** Every pixel, NaN where the sensor saw nothing; coordinates times the unit (metres), in the
   * file's frame, which for a Kinect scan is the sensor's (the sensor at the origin). */
  pcl::PointCloud<pcl::PointXYZ>::Ptr cloud{new pcl::PointCloud<pcl::PointXYZ>};
  /** Per pixel, its object's label after the label scheme (as loadScene labels objects);
   * 0 for a pixel of no object (NaN, or dropped by the scheme). */
  std::vector<std::uint32_t> labels;
  std::string source; ///< the file it was read from
  /** Subtracted from every pixel, as Scene::origin (chosen from all finite pixels, so loadScene
   * of the same file and options gives the same origin). */
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();
};

/** \brief Reads a labelled, organized .pcd/.ply cloud (height > 1) keeping its grid.
 * \param path the cloud file
 * \param options label scheme and unit
 * \return every pixel and its label
 * \throws SceneError (one line) as loadScene, and for an unorganized cloud or one without a
 * label field. */
OrganizedScan loadOrganizedScan(const std::string& path, const SceneLoadOptions& options = {});

/** \brief Whether loadMesh reads the file.
 * \param path a file name (a .ply's header is read)
 * \return true for .obj, .stl, or a .ply whose header declares faces (a .ply of vertices only is
 * a cloud) */
bool isMeshFile(const std::string& path);

/** \brief Load one mesh file (.obj, .ply, .stl) as a scene's mesh object would be.
 * \param path the mesh file
 * \return the mesh, coincident vertices welded, faces of fewer than 3 vertices dropped, in file
 * units
 * \throws SceneError on a missing or unreadable file or an empty mesh. */
pcl::PolygonMesh::Ptr loadMesh(const std::string& path);

/** \brief The same, in the frame of a scene with this Scene::origin: the file's vertices (a
 * .ply's doubles kept as doubles) less \a origin, in double, then as floats. What reads back a
 * file written in a far scene's input frame (an IBS .ply).
 * \param path the mesh file
 * \param origin subtracted from every vertex
 * \return the mesh
 * \throws SceneError as loadMesh. */
pcl::PolygonMesh::Ptr loadMesh(const std::string& path, const Eigen::Vector3d& origin);

/** \brief Checks a scene has an IBS to compute.
 * \param scene the scene
 * \throws SceneError if the scene has fewer than two objects (the IBS needs at least two). */
void requireAtLeastTwoObjects(const Scene& scene);

} // namespace ibs
} // namespace pcl
