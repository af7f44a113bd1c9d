#pragma once
/**
 * \file object_surface.h
 * The true surface of one object, for nearest-point queries: a triangle mesh (exact
 * point-triangle distance through a bounding-volume hierarchy) or a dense point set (a scan's raw
 * points, through a kd-tree). The IBS refinement asks it "how far is this IBS vertex from the
 * object, really?", which the samples alone cannot answer between them (thesis 3.2).
 */
#include <pcl/PolygonMesh.h>
#include <pcl/make_shared.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <Eigen/Geometry>

#include <cstdint>
#include <limits>
#include <map>
#include <memory>
#include <vector>

namespace pcl {
namespace ibs {

/** The point of a surface nearest to a query. */
struct SurfacePoint {
  Eigen::Vector3f point = Eigen::Vector3f::Zero(); ///< the nearest point
  /// Outward unit normal where known (a closed mesh, or a mesh as wound); zero for point sets.
  Eigen::Vector3f normal = Eigen::Vector3f::Zero();
  float distance = 0.f; ///< from the query to point
  bool found = false; ///< false when nothing lies within the query's distance bound
};

/** \brief The true surface of one object (a mesh or a dense point set), for the nearest point
 * to a query and, for a closed mesh, inside tests. */
class ObjectSurface {
public:
  using Ptr = shared_ptr<ObjectSurface>;            ///< shared pointer, as PCL's classes
  using ConstPtr = shared_ptr<const ObjectSurface>; ///< shared pointer to const

  /** Triangles of the mesh (polygons fan-triangulated; degenerate and out-of-range ones
   * skipped). A closed, consistently wound mesh is oriented outward by its signed volume, so
   * normals and contains() hold for meshes wound either way. Null if no triangle is usable
   * or the vertices cannot be read (xyzBlobProblem). */
  static Ptr fromMesh(const pcl::PolygonMesh& mesh);
  /** A point set (finite points only). Null if it has none. */
  static Ptr fromPoints(const pcl::PointCloud<pcl::PointXYZ>& points);

  /** Nearest surface point to q, looking no farther than max_distance (found = false beyond).
   * Thread-safe. */
  SurfacePoint nearest(const Eigen::Vector3f& q,
                       float max_distance = std::numeric_limits<float>::infinity()) const;

  /** True for a mesh whose every edge joins exactly two triangles in opposite directions: a
   * solid with an inside. */
  bool isClosed() const { return closed_; }
  /** Inside the solid (closed meshes: parity of three ray crossings, majority); false for point
   * sets and open meshes, whose inside is not defined. */
  bool contains(const Eigen::Vector3f& q) const;

  /** \brief Axis-aligned bounds. \return the bounds of the triangles or points */
  const Eigen::AlignedBox3f& bounds() const { return bounds_; }
  /** Triangles of a mesh, or points of a point set. */
  std::size_t size() const { return tri_.size(); }
  /** \brief Whether it was made by fromPoints. \return true for a point set */
  bool isPointSet() const { return points_only_; }

private:
  struct Node {
    Eigen::AlignedBox3f box;
    std::uint32_t first = 0, count = 0; ///< leaf: range in order_; inner: count = 0
    std::uint32_t left = 0, right = 0;
  };
  struct Triangle {
    Eigen::Vector3f a, b, c, normal;
  };
  std::uint32_t build(std::uint32_t first, std::uint32_t count, int depth);
  int crossings(const Eigen::Vector3f& origin, const Eigen::Vector3f& dir) const;

  std::vector<Triangle> tri_;
  std::vector<std::uint32_t> order_;
  std::vector<Node> nodes_;
  std::vector<Eigen::Vector3f, Eigen::aligned_allocator<Eigen::Vector3f>> centroids_;
  bool points_only_ = false; ///< a point set: every "triangle" is one point (a = b = c)
  Eigen::AlignedBox3f bounds_;
  bool closed_ = false;
};

/** The surfaces of a scene's objects, by object label. */
using ObjectSurfaces = std::map<std::uint32_t, ObjectSurface::ConstPtr>;

} // namespace ibs
} // namespace pcl
