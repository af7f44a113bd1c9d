#pragma once
/**
 * \file mesh_closure.h
 * Whether a mesh bounds a solid: every edge shared by exactly two triangles once coincident
 * vertices are welded (a triangle soup from an STL file is closed if its triangles fit), and
 * whether the two triangles of every edge traverse it in opposite directions (consistently
 * wound, so crossings along a ray can be signed and summed to a winding number).
 */
#include <pcl/PolygonMesh.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace pcl {
namespace ibs {

/** How the triangles of a mesh fit together after welding (analyseClosure). */
struct MeshClosure {
  std::size_t vertices = 0;          ///< distinct welded vertices the triangles use
  std::size_t triangles = 0;         ///< fan triangles with three distinct welded corners
  std::size_t boundary_edges = 0;    ///< edges of one triangle only
  std::size_t nonmanifold_edges = 0; ///< edges of more than two triangles
  std::size_t misoriented_edges = 0; ///< edges whose two triangles run along them the same way

  /** A solid: at least one triangle and every edge shared by exactly two. */
  bool closed() const { return triangles > 0 && boundary_edges == 0 && nonmanifold_edges == 0; }
  /** Closed and consistently wound (each component all outward or all inward). */
  bool oriented() const { return closed() && misoriented_edges == 0; }
};

/** Default welding distance, as a fraction of the mesh's bounding-box diagonal: float round-off
 * of the coordinates of one vertex written twice, far below any real feature. */
constexpr double kDefaultWeldTolerance = 1e-6;

/** A mesh's triangles over its welded vertices (weldTriangles). */
struct WeldedTriangles {
  pcl::PointCloud<pcl::PointXYZ> vertices; ///< the mesh's vertices, as given (unused ones too)
  /** Corners by index into `vertices`, each corner its weld class's representative; triangles
   * with two corners in one class are left out. */
  std::vector<std::array<std::uint32_t, 3>> triangles;
};

/**
 * The mesh's polygons fan-triangulated over welded vertices: vertices within weld_tolerance x
 * the bounding-box diagonal of each other are one (the first in index order; not transitive).
 * Polygons with out-of-range indices or non-finite corners are left out. What analyseClosure
 * counts, and what WindingNumber orients.
 */
WeldedTriangles weldTriangles(const pcl::PolygonMesh& mesh,
                              double weld_tolerance = kDefaultWeldTolerance);

/**
 * The closure of `mesh` (its cloud any type with x, y, z; polygons fan-triangulated). Vertices
 * within weld_tolerance x the bounding-box diagonal of each other are one. Polygons with
 * out-of-range indices or non-finite corners and triangles with two welded corners alike are
 * left out; an empty mesh gives triangles = 0 (not closed).
 */
MeshClosure analyseClosure(const pcl::PolygonMesh& mesh,
                           double weld_tolerance = kDefaultWeldTolerance);

} // namespace ibs
} // namespace pcl
