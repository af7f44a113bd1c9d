#pragma once
/**
 * \file cloud_blob.h
 * Whether a pcl::PCLPointCloud2 (a mesh's vertices, a loaded PCD) can be converted to points.
 * pcl::fromPCLPointCloud2 does not check: it takes &data[0] of an empty buffer (undefined
 * behaviour, "reference binding to null pointer" under UBSan) and reads width x height x
 * point_step bytes whatever the buffer holds. Check with xyzBlobProblem first.
 */
#include <pcl/PCLPointCloud2.h>

#include <cstddef>
#include <string>

namespace pcl {
namespace ibs {

/** Why `cloud` cannot be read as x, y, z points; empty when it can: it has points, float32
 * fields x, y and z inside point_step, and at least width x height x point_step bytes. */
inline std::string xyzBlobProblem(const pcl::PCLPointCloud2& cloud) {
  const std::size_t points = static_cast<std::size_t>(cloud.width) * cloud.height;
  if (points == 0 || cloud.data.empty())
    return "no points";
  for (const char* name : {"x", "y", "z"}) {
    bool found = false;
    for (const auto& f : cloud.fields)
      found = found || (f.name == name && f.datatype == pcl::PCLPointField::FLOAT32 &&
                        f.count >= 1 && f.offset + 4u <= cloud.point_step);
    if (!found)
      return std::string("no float32 field '") + name + "'";
  }
  if (cloud.data.size() < points * cloud.point_step)
    return std::to_string(cloud.data.size()) + " bytes for " + std::to_string(points) +
           " points of " + std::to_string(cloud.point_step) + " bytes";
  return {};
}

} // namespace ibs
} // namespace pcl
