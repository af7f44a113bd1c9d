#include "ibs_output.h"

#include <pcl/conversions.h>
#include <pcl/io/pcd_io.h>
#include <pcl/io/ply_io.h>
#include <pcl/io/vtk_io.h>

#include <algorithm>
#include <cctype>

#include <cmath>
#include <map>

namespace pcl_ibs_cli {

bool hasExtension(const std::string& path, const std::string& ext) {
  return path.size() >= ext.size() &&
         std::equal(ext.rbegin(), ext.rend(), path.rbegin(), [](char a, char b) {
           return a == std::tolower(static_cast<unsigned char>(b));
         });
}

std::uint32_t paletteColour(std::size_t k) {
  const double h = std::fmod(0.11 + 0.618033988749895 * static_cast<double>(k), 1.0) * 6.0;
  const double s = 0.75, v = 0.95, c = v * s, x = c * (1.0 - std::abs(std::fmod(h, 2.0) - 1.0));
  double r = 0, g = 0, b = 0;
  switch (static_cast<int>(h)) {
  case 0:
    r = c, g = x;
    break;
  case 1:
    r = x, g = c;
    break;
  case 2:
    g = c, b = x;
    break;
  case 3:
    g = x, b = c;
    break;
  case 4:
    r = x, b = c;
    break;
  default:
    r = c, b = x;
    break;
  }
  const auto q = [&](double u) {
    return static_cast<std::uint32_t>(std::lround((u + v - c) * 255.0));
  };
  return q(r) << 16 | q(g) << 8 | q(b);
}

bool saveColouredIBS(const pcl::ibs::IBSMesh& ibs, const std::string& path) {
  std::map<std::pair<std::uint32_t, std::uint32_t>, std::size_t> pair_index;
  for (const auto& p : ibs.pairs())
    pair_index.emplace(p, pair_index.size());
  pcl::PointCloud<pcl::PointXYZRGB> vertices;
  vertices.resize(ibs.vertices.size());
  std::vector<char> coloured(ibs.vertices.size(), 0);
  for (std::size_t k = 0; k < ibs.size(); ++k) {
    const auto rgb = paletteColour(pair_index[{ibs.info[k].label_a, ibs.info[k].label_b}]);
    for (const auto v : ibs.polygons[k].vertices)
      if (!coloured[v]) {
        coloured[v] = 1;
        vertices[v].rgba = rgb | 0xff000000u;
      }
  }
  for (std::size_t i = 0; i < vertices.size(); ++i)
    vertices[i].getVector3fMap() = ibs.vertices[i].getVector3fMap();
  pcl::PolygonMesh mesh;
  pcl::toPCLPointCloud2(vertices, mesh.cloud);
  mesh.polygons = ibs.polygons;
  if (hasExtension(path, ".vtk")) // what pcl_viewer opens as a mesh
    return pcl::io::saveVTKFile(path, mesh) == 0;
  return pcl::io::savePLYFileBinary(path, mesh) == 0;
}

bool saveColouredSamples(const pcl::PointCloud<pcl::PointXYZL>& samples, const std::string& path) {
  pcl::PointCloud<pcl::PointXYZRGBL> out;
  out.resize(samples.size());
  std::map<std::uint32_t, std::size_t> label_index;
  for (const auto& p : samples)
    label_index.emplace(p.label, label_index.size());
  for (std::size_t i = 0; i < samples.size(); ++i) {
    out[i].getVector3fMap() = samples[i].getVector3fMap();
    out[i].label = samples[i].label;
    // Offset the walk so objects and IBS pairs do not share the first colours.
    out[i].rgba = paletteColour(label_index[samples[i].label] + 7) | 0xff000000u;
  }
  return pcl::io::savePCDFileBinaryCompressed(path, out) == 0;
}

} // namespace pcl_ibs_cli
