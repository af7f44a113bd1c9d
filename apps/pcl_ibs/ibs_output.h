#pragma once
// What `pcl_ibs compute` writes: the IBS as a PLY coloured by object pair, the scene samples as a
// PCD coloured by object (both open in pcl_viewer together), and the summary JSON.
#include <pcl/ibs/betti_numbers.h>
#include <pcl/ibs/ibs_mesh.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <cstdint>
#include <string>

namespace pcl_ibs_cli {

/** A distinct, stable colour for index k (golden-ratio hue walk). */
std::uint32_t paletteColour(std::size_t k);

/** Case-insensitive check of a file name's ending, e.g. ".vtk". */
bool hasExtension(const std::string& path, const std::string& ext);

/** What the .vtk of the IBS keeps, for pcl_viewer. */
struct IBSViewParameters {
  /** Keep the polygons whose importance weight's distance term (thesis eq. 3.3, (1 - d/D)^20,
   * D = half_diagonal) is at least this fraction of the IBS's largest, as `pcl_ibs render`
   * shows them (its --min-weight, same default); 0 keeps the whole surface out to the trimming
   * sphere, which hides the objects in a viewer. */
  double min_weight = 0.2;
  /** Half the scene's diagonal: D of eq. 3.3. */
  double half_diagonal = 1.0;
};

/** Saves the IBS mesh as .ply (binary; always the whole surface, which `pcl_ibs render` and the
 * other commands read back) or .vtk (legacy VTK, the mesh format pcl_viewer opens: the part
 * `view` keeps, unused vertices dropped). Each vertex takes the colour of the object pair of its
 * first polygon (the .vtk's active scalars, which pcl_viewer shows); the .vtk also carries per
 * vertex `pair` (index into IBSMesh::pairs()), `label_a`, `label_b`, `weight` (the largest
 * relative weight of its polygons, in [0, 1]) and `distance` (the smallest of its polygons'
 * distances to their objects, metres), for viewers that colour by a field (ParaView). */
bool saveColouredIBS(const pcl::ibs::IBSMesh& ibs, const std::string& path,
                     const IBSViewParameters& view = {});

/** Saves labelled samples as PointXYZRGBL (colour by label) so pcl_viewer can show either. */
bool saveColouredSamples(const pcl::PointCloud<pcl::PointXYZL>& samples, const std::string& path);

} // namespace pcl_ibs_cli
