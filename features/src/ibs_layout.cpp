#include <pcl/ibs/features/ibs_histograms.h>
#include <pcl/ibs/features/ibs_layout.h>

#include <pcl/console/print.h>

#include <algorithm>
#include <cmath>
#include <cstddef>

namespace pcl {
namespace ibs {

bool ibsLayoutHistogram(const pcl::PointCloud<IBSSample>& samples, const Eigen::Vector3f& up,
                        float low, float high, float range, std::vector<float>& out) {
  out.clear();
  if (!(low <= high) || !(range > 0.f) || !up.allFinite() || !(up.norm() > 0.f)) {
    PCL_ERROR("[pcl::ibs::ibsLayoutHistogram] Bad extent [%g, %g], range %g or up axis.\n", low,
              high, range);
    return false;
  }
  const Eigen::Vector3f u = up.normalized();
  std::vector<std::size_t> zones(kLayoutZones * kLayoutDirectionBins, 0),
      distances(kLayoutDistanceBins, 0);
  std::size_t used = 0;
  for (const auto& s : samples) {
    const Eigen::Vector3f p = s.getVector3fMap(), n = s.getNormalVector3fMap();
    const float norm = n.norm();
    if (!p.allFinite() || !n.allFinite() || !(norm > 0.f) || !std::isfinite(s.distance))
      continue;
    const float h = p.dot(u);
    const int zone = h < low ? 0 : h > high ? 2 : 1;
    const double theta = std::acos(std::clamp(static_cast<double>(n.dot(u) / norm), -1.0, 1.0));
    ++zones[zone * kLayoutDirectionBins + detail::histogramBin(theta, M_PI, kLayoutDirectionBins)];
    ++distances[detail::histogramBin(s.distance, range, kLayoutDistanceBins)];
    ++used;
  }
  if (used == 0) {
    PCL_ERROR("[pcl::ibs::ibsLayoutHistogram] No usable sample.\n");
    return false;
  }
  out.resize(kLayoutSize);
  detail::normaliseCounts(zones, used, out.data());
  detail::normaliseCounts(distances, used, out.data() + zones.size());
  return true;
}

} // namespace ibs
} // namespace pcl
