#include <pcl/ibs/filters/impl/support_plane.hpp>

namespace pcl {
namespace ibs {

std::optional<std::size_t> selectSupportPlane(const std::vector<HorizontalPlane>& planes,
                                              const SupportPlaneParameters& params) {
  std::optional<std::size_t> best;
  for (const auto& p : planes) {
    if (p.area < params.min_area)
      continue; // a box's top, a chair's seat: not what a scene stands on
    // Highest: the sensor nearest above it. The floor under a table is lower.
    if (!best || planes[p.level].sensor_height < planes[*best].sensor_height)
      best = p.level;
  }
  return best;
}

} // namespace ibs
} // namespace pcl

// The common point types of scans; other types compile the templates with PCL_NO_PRECOMPILE.
PCL_INSTANTIATE_SupportPlane(pcl::PointXYZ);
PCL_INSTANTIATE_SupportPlane(pcl::PointXYZRGB);
PCL_INSTANTIATE_SupportPlane(pcl::PointXYZRGBA);
