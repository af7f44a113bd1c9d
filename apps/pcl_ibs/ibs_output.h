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

/** Saves the IBS mesh as .ply (binary) or .vtk (legacy VTK: the mesh format pcl_viewer opens);
 * each vertex takes the colour of the object pair of its first polygon. */
bool saveColouredIBS(const pcl::ibs::IBSMesh& ibs, const std::string& path);

/** Saves labelled samples as PointXYZRGBL (colour by label) so pcl_viewer can show either. */
bool saveColouredSamples(const pcl::PointCloud<pcl::PointXYZL>& samples, const std::string& path);

} // namespace pcl_ibs_cli
