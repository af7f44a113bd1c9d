#include <pcl/ibs/synthesis/support_contact.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>
#include <utility>
#include <vector>

namespace pcl {
namespace ibs {

namespace {

/** The plan-view cells, `cell` wide, an object's samples occupy. */
class Footprint {
public:
  Footprint(const pcl::PointCloud<pcl::PointXYZ>& object, const Eigen::Matrix4f& placement,
            const Eigen::Vector3f& up, float cell)
      : e1_(up.unitOrthogonal()), e2_(up.cross(e1_)), cell_(cell) {
    for (const auto& s : object)
      cells_.insert(cellOf((placement * s.getVector3fMap().homogeneous()).head<3>()));
  }
  bool covers(const Eigen::Vector3f& p) const { return cells_.count(cellOf(p)) > 0; }

private:
  std::pair<long, long> cellOf(const Eigen::Vector3f& p) const {
    return {static_cast<long>(std::floor(e1_.dot(p) / cell_)),
            static_cast<long>(std::floor(e2_.dot(p) / cell_))};
  }
  Eigen::Vector3f e1_, e2_;
  float cell_;
  std::set<std::pair<long, long>> cells_;
};

} // namespace

float supportHeightUnder(const pcl::PointCloud<pcl::PointXYZ>& object,
                         const Eigen::Matrix4f& object_placement,
                         const pcl::PointCloud<pcl::PointXYZ>& support,
                         const Eigen::Matrix4f& support_placement, const Eigen::Vector3f& up,
                         float cell) {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  if (object.empty() || support.empty() || !(cell > 0.f))
    return nan;
  const Footprint footprint(object, object_placement, up, cell);
  float under = -std::numeric_limits<float>::infinity();
  for (const auto& s : support) {
    const Eigen::Vector3f p = (support_placement * s.getVector3fMap().homogeneous()).head<3>();
    const float h = up.dot(p);
    if (h > under && footprint.covers(p))
      under = h;
  }
  return std::isfinite(under) ? under : nan;
}

std::size_t samplesOverFootprint(const pcl::PointCloud<pcl::PointXYZ>& object,
                                 const Eigen::Matrix4f& object_placement,
                                 const pcl::PointCloud<pcl::PointXYZ>& holder,
                                 const Eigen::Matrix4f& holder_placement, const Eigen::Vector3f& up,
                                 float cell, float above) {
  if (object.empty() || holder.empty() || !(cell > 0.f))
    return 0;
  const Footprint footprint(object, object_placement, up, cell);
  std::size_t over = 0;
  for (const auto& s : holder) {
    const Eigen::Vector3f p = (holder_placement * s.getVector3fMap().homogeneous()).head<3>();
    over += up.dot(p) > above && footprint.covers(p);
  }
  return over;
}

float lowestSample(const pcl::PointCloud<pcl::PointXYZ>& samples, const Eigen::Matrix4f& placement,
                   const Eigen::Vector3f& up) {
  float low = std::numeric_limits<float>::infinity();
  for (const auto& s : samples)
    low = std::min(low, up.dot((placement * s.getVector3fMap().homogeneous()).head<3>()));
  return low;
}

} // namespace ibs
} // namespace pcl
