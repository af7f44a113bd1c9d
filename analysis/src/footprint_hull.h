#pragma once
// Footprints on a plane: points projected along up, their convex hull and point-in-hull, shared
// by the plane rest's guard (plane_rest.cpp) and the hidden contact's (hidden_contact.cpp).
#include <Eigen/Core>

#include <algorithm>
#include <cstddef>
#include <vector>

namespace pcl {
namespace ibs {
namespace footprint {

using Point2 = Eigen::Vector2d;

inline double cross(const Point2& o, const Point2& a, const Point2& b) {
  return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
}

/** The convex hull, counter-clockwise (Andrew's monotone chain); fewer than 3 points: as many. */
inline std::vector<Point2> convexHull(std::vector<Point2> p) {
  std::sort(p.begin(), p.end(), [](const Point2& a, const Point2& b) {
    return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
  });
  if (p.size() < 3)
    return p;
  std::vector<Point2> h(2 * p.size());
  std::size_t k = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    while (k >= 2 && cross(h[k - 2], h[k - 1], p[i]) <= 0)
      --k;
    h[k++] = p[i];
  }
  for (std::size_t i = p.size() - 1, t = k + 1; i > 0; --i) {
    while (k >= t && cross(h[k - 2], h[k - 1], p[i - 1]) <= 0)
      --k;
    h[k++] = p[i - 1];
  }
  h.resize(k - 1);
  return h;
}

/** Whether q lies in the hull (its boundary included); a hull of fewer than 3 points holds
 * nothing. */
inline bool inside(const std::vector<Point2>& hull, const Point2& q) {
  if (hull.size() < 3)
    return false;
  for (std::size_t i = 0; i < hull.size(); ++i)
    if (cross(hull[i], hull[(i + 1) % hull.size()], q) < 0)
      return false;
  return true;
}

/** Whether some point of `points` lies in `hull`. */
inline bool anyInside(const std::vector<Point2>& hull, const std::vector<Point2>& points) {
  return std::any_of(points.begin(), points.end(),
                     [&](const Point2& q) { return inside(hull, q); });
}

} // namespace footprint
} // namespace ibs
} // namespace pcl
