#include <pcl/ibs/synthesis/support_contact.h>
#include <pcl/surface/convex_hull.h>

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
  /** Only the samples whose height along `up` is at most `top`. */
  Footprint(const pcl::PointCloud<pcl::PointXYZ>& object, const Eigen::Matrix4f& placement,
            const Eigen::Vector3f& up, float cell, float top)
      : e1_(up.unitOrthogonal()), e2_(up.cross(e1_)), cell_(cell) {
    for (const auto& s : object) {
      const Eigen::Vector3f p = (placement * s.getVector3fMap().homogeneous()).head<3>();
      if (up.dot(p) <= top)
        cells_.insert(cellOf(p));
    }
  }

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

namespace {

/** Whether `q` lies inside the convex polygon `hull` (its vertices in order, either way
 * round), all in the plane z = 0. */
bool insideConvexPolygon(const pcl::PointCloud<pcl::PointXYZ>& hull, const Eigen::Vector2f& q) {
  if (hull.size() < 3)
    return false;
  int sign = 0;
  for (std::size_t i = 0; i < hull.size(); ++i) {
    const Eigen::Vector2f a = hull[i].getVector3fMap().head<2>();
    const Eigen::Vector2f b = hull[(i + 1) % hull.size()].getVector3fMap().head<2>();
    const float cross = (b - a).x() * (q - a).y() - (b - a).y() * (q - a).x();
    const int s = cross > 0.f ? 1 : (cross < 0.f ? -1 : 0);
    if (s != 0 && sign != 0 && s != sign)
      return false;
    if (s != 0)
      sign = s;
  }
  return true;
}

} // namespace

bool restsStably(const pcl::PointCloud<pcl::PointXYZ>& object,
                 const Eigen::Matrix4f& object_placement,
                 const pcl::PointCloud<pcl::PointXYZ>& support,
                 const Eigen::Matrix4f& support_placement, const Eigen::Vector3f& up, float cell,
                 float band, std::size_t min_touching) {
  if (object.empty() || support.empty() || !(cell > 0.f) || !(band >= 0.f))
    return false;
  const float low = lowestSample(object, object_placement, up);
  const Footprint bottom(object, object_placement, up, cell, low + band);
  const Eigen::Vector3f e1 = up.unitOrthogonal(), e2 = up.cross(e1);
  // The support's level layer at the bottom's height, in plan coordinates.
  pcl::PointCloud<pcl::PointXYZ>::Ptr layer(new pcl::PointCloud<pcl::PointXYZ>);
  std::size_t touching = 0;
  for (const auto& s : support) {
    const Eigen::Vector3f p = (support_placement * s.getVector3fMap().homogeneous()).head<3>();
    if (std::abs(up.dot(p) - low) > band)
      continue;
    layer->push_back(pcl::PointXYZ(e1.dot(p), e2.dot(p), 0.f));
    touching += bottom.covers(p);
  }
  if (touching < min_touching || layer->size() < 3)
    return false;
  Eigen::Vector3f centre = Eigen::Vector3f::Zero();
  for (const auto& s : object)
    centre += (object_placement * s.getVector3fMap().homogeneous()).head<3>();
  centre /= static_cast<float>(object.size());
  pcl::ConvexHull<pcl::PointXYZ> builder;
  builder.setDimension(2);
  builder.setInputCloud(layer);
  pcl::PointCloud<pcl::PointXYZ> hull;
  std::vector<pcl::Vertices> polygons;
  builder.reconstruct(hull, polygons); // 2D: the hull's points in order round it
  return insideConvexPolygon(hull, Eigen::Vector2f(e1.dot(centre), e2.dot(centre)));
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
