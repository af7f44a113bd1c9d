#pragma once
// Footprints on a plane: points projected along up, their convex hull and point-in-hull, shared
// by the plane rest's guard (plane_rest.cpp) and the hidden contact's (hidden_contact.cpp).
#include <pcl/ibs/convex_hull_2d.h>

#include <Eigen/Core>

#include <algorithm>
#include <utility>
#include <vector>

namespace pcl {
namespace ibs {
namespace footprint {

using Point2 = Eigen::Vector2d;

/** The convex hull, counter-clockwise (convex_hull_2d.h); fewer than 3 points: as many. */
inline std::vector<Point2> convexHull(std::vector<Point2> p) {
  return convexHull2D(std::move(p));
}

/** Whether q lies in the hull (its boundary included); a hull of fewer than 3 points holds
 * nothing. */
inline bool inside(const std::vector<Point2>& hull, const Point2& q) {
  return insideConvexHull2D(hull, q);
}

/** Whether some point of `points` lies in `hull`. */
inline bool anyInside(const std::vector<Point2>& hull, const std::vector<Point2>& points) {
  return std::any_of(points.begin(), points.end(),
                     [&](const Point2& q) { return inside(hull, q); });
}

} // namespace footprint
} // namespace ibs
} // namespace pcl
