#pragma once
/**
 * \file ibs_view_io.h
 * Files of an IBS for a viewer: the IBS as a PLY (the whole surface) or a legacy VTK (the part
 * near the objects, with per-vertex fields pcl_viewer and ParaView colour by), coloured by
 * object pair; the scene samples as a PCD coloured by object. What `pcl_ibs compute` writes.
 */
#include <pcl/ibs/ibs_mesh.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <Eigen/Core>

#include <cstdint>
#include <string>

namespace pcl {
namespace ibs {

/** \brief A distinct, stable colour for an index (golden-ratio hue walk).
 * \param[in] k any index
 * \return 0xRRGGBB. */
std::uint32_t paletteColour(std::size_t k);

/** \brief Case-insensitive check of a file name's ending.
 * \param[in] path the file name
 * \param[in] ext the ending in lower case, e.g. ".vtk"
 * \return whether path ends in ext. */
bool hasExtension(const std::string& path, const std::string& ext);

/** \brief What the .vtk of the IBS keeps, for pcl_viewer. */
struct IBSViewParameters {
  /** Keep the polygons whose importance weight's distance term (thesis eq. 3.3, (1 - d/D)^20,
   * D = half_diagonal) is at least this fraction of the IBS's largest, as `pcl_ibs render`
   * shows them (its --min-weight, same default); 0 keeps the whole surface out to the trimming
   * sphere, which hides the objects in a viewer. */
  double min_weight = 0.2;
  /** Half the scene's diagonal: D of eq. 3.3. */
  double half_diagonal = 1.0;
  /** Added to every vertex, in double, so the file is in the input's frame
   * (pcl::ibs::Scene::origin of a scene far from 0); when non-zero the coordinates are written
   * as doubles (a float at x = 4e5 has a spacing of 3 cm). */
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();
};

/** \brief Saves the IBS mesh coloured by object pair.
 *
 * .ply: binary, always the whole surface (which `pcl_ibs render` and the other commands read
 * back). .vtk: legacy VTK, the mesh format pcl_viewer opens, the part `view` keeps, unused
 * vertices dropped. Each vertex takes the colour of the object pair of its first polygon (the
 * .vtk's active scalars, which pcl_viewer shows); the .vtk also carries per vertex `pair` (index
 * into IBSMesh::pairs()), `label_a`, `label_b`, `weight` (the largest relative weight of its
 * polygons, in [0, 1]) and `distance` (the smallest of its polygons' distances to their objects,
 * scene units), for viewers that colour by a field.
 * \param[in] ibs the IBS
 * \param[in] path a .ply or .vtk file (anything but .vtk is written as PLY)
 * \param[in] view what the .vtk keeps
 * \return whether the file was written. */
bool saveColouredIBS(const pcl::ibs::IBSMesh& ibs, const std::string& path,
                     const IBSViewParameters& view = {});

/** \brief Saves labelled samples as PointXYZRGBL (coloured by label, the label kept) so
 * pcl_viewer can show either.
 * \param[in] samples the samples
 * \param[in] path the .pcd file (binary compressed)
 * \param[in] origin added to every sample, in double, as IBSViewParameters::origin (x y z are
 * then doubles)
 * \return whether the file was written. */
bool saveColouredSamples(const pcl::PointCloud<pcl::PointXYZL>& samples, const std::string& path,
                         const Eigen::Vector3d& origin = Eigen::Vector3d::Zero());

/** \brief Reads back an IBS that saveColouredIBS wrote, in the frame of its scene.
 * \param[in] path the .ply or .vtk file
 * \param[in] origin the scene's origin (pcl::ibs::Scene::origin), subtracted in double
 * \param[out] mesh the IBS, float vertices in the scene's frame
 * \return "" when read; else one line saying why not (unreadable, no polygons, or a .vtk of a
 * scene far from 0, whose points VTK gives back as floats: read its .ply). */
std::string loadColouredIBS(const std::string& path, const Eigen::Vector3d& origin,
                            pcl::PolygonMesh& mesh);

} // namespace ibs
} // namespace pcl
