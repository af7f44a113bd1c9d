#include "obj_file.h"

#include <pcl/conversions.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <cstdio>
#include <stdexcept>

namespace pcl {
namespace ibs {

void throwWriterError(const std::string& caller, const std::string& what) {
  throw std::runtime_error("[" + caller + "] " + what);
}

void writeObjFile(const pcl::PolygonMesh& mesh, const std::string& path, const std::string& comment,
                  const std::string& caller) {
  pcl::PointCloud<pcl::PointXYZ> cloud;
  pcl::fromPCLPointCloud2(mesh.cloud, cloud);
  std::FILE* f = std::fopen(path.c_str(), "w");
  if (!f)
    throwWriterError(caller, "cannot write '" + path + "'");
  std::fprintf(f, "# %s\n", comment.c_str());
  // %.9g round-trips a float: the files hold the generated vertices exactly.
  for (const auto& p : cloud)
    std::fprintf(f, "v %.9g %.9g %.9g\n", p.x, p.y, p.z);
  for (const auto& poly : mesh.polygons) {
    std::fputc('f', f);
    for (auto i : poly.vertices)
      std::fprintf(f, " %lld", static_cast<long long>(i) + 1);
    std::fputc('\n', f);
  }
  const bool ok = std::ferror(f) == 0;
  if (std::fclose(f) != 0 || !ok)
    throwWriterError(caller, "cannot write '" + path + "'");
}

} // namespace ibs
} // namespace pcl
