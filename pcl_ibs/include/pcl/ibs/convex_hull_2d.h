#pragma once
// Convex hulls of points in a plane, and point-in-hull: footprints seen along up, as the scans'
// plane rest and hidden contact guards (analysis) and the placement oracle's seat and contact
// areas (synthesis) use them. Header-only: the points are Eigen 2-vectors of either scalar.
#include <algorithm>
#include <cstddef>

namespace pcl {
namespace ibs {

/** Twice the signed area of the triangle (o, a, b): positive when b lies left of o -> a. */
template <typename Point2>
inline typename Point2::Scalar hullCross(const Point2& o, const Point2& a, const Point2& b) {
  return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
}

/** The convex hull of \a p (a std::vector of Eigen 2-vectors, any allocator) by Andrew's
 * monotone chain: counter-clockwise, no repeated first point, collinear points left out. Fewer
 * than 3 points come back as they are (sorted). */
template <typename Polygon>
Polygon convexHull2D(Polygon p) {
  using Point2 = typename Polygon::value_type;
  std::sort(p.begin(), p.end(), [](const Point2& a, const Point2& b) {
    return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
  });
  if (p.size() < 3)
    return p;
  Polygon h(2 * p.size());
  std::size_t k = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    while (k >= 2 && hullCross(h[k - 2], h[k - 1], p[i]) <= 0)
      --k;
    h[k++] = p[i];
  }
  for (std::size_t i = p.size() - 1, t = k + 1; i > 0; --i) {
    while (k >= t && hullCross(h[k - 2], h[k - 1], p[i - 1]) <= 0)
      --k;
    h[k++] = p[i - 1];
  }
  h.resize(k - 1);
  return h;
}

/** Whether \a q lies in the counter-clockwise convex \a hull, its boundary included; a hull of
 * fewer than 3 points holds nothing. */
template <typename Polygon, typename Point2>
bool insideConvexHull2D(const Polygon& hull, const Point2& q) {
  if (hull.size() < 3)
    return false;
  for (std::size_t i = 0; i < hull.size(); ++i)
    if (hullCross(hull[i], hull[(i + 1) % hull.size()], q) < 0)
      return false;
  return true;
}

} // namespace ibs
} // namespace pcl
