#pragma once
/**
 * \file winding_number.h
 * The generalized winding number of a triangle mesh (Jacobson, Kavan and Sorkine-Hornung,
 * "Robust inside-outside segmentation using generalized winding numbers", SIGGRAPH 2013): the
 * signed solid angle the triangles subtend at a point, over 4 pi. It is 1 inside a closed
 * outward-wound surface and 0 outside; where the surface has holes (a desk modelled without
 * the undersides of its panels, a lamp shade open at both ends) it changes smoothly across the
 * hole instead of flipping, so |w| > 1/2 is an inside test for meshes that are not watertight,
 * where the parity of crossings along a ray depends on whether the ray leaves through a hole.
 * A flat sheet (a leaf, a bag's handle) subtends at most a hemisphere from either side: it has
 * no inside; a curved shell has one only where it wraps round a point by more than that.
 *
 * \code
 * pcl::ibs::WindingNumber winding;
 * if (winding.setMesh(*desk) && winding.isInside(q))
 *   ; // q is in the desk's top, a leg or a drawer, whatever the mesh's holes
 * \endcode
 */
#include <pcl/PolygonMesh.h>
#include <pcl/ibs/filters/mesh_closure.h>

#include <Eigen/Geometry>

#include <array>
#include <cstddef>
#include <memory>
#include <string>
#include <vector>

namespace pcl {
namespace ibs {

/** \brief The generalized winding number of a triangle mesh (inside where it rounds to 1). */
class WindingNumber {
public:
  using Ptr = std::shared_ptr<WindingNumber>; ///< shared pointer
  using ConstPtr = std::shared_ptr<const WindingNumber>; ///< shared pointer to const

  WindingNumber() = default;

  /**
   * Take the mesh's triangles over welded vertices (weldTriangles) and wind them consistently:
   * across every edge two triangles share, the second is turned to run along it opposite to the
   * first, patch by patch (a patch: triangles joined through such edges); in each patch the
   * winding of the larger area is kept, so a consistently wound mesh is left as its author wound
   * it (an inward-wound inner shell still bounds a cavity). Triangles meeting at a non-manifold
   * edge are not compared. False (PCL_ERROR, getLastError) on a mesh with no triangle.
   */
  bool setMesh(const pcl::PolygonMesh& mesh, double weld_tolerance = kDefaultWeldTolerance);

  /** The winding number at q: sum of the triangles' signed solid angles / (4 pi) (van Oosterom
   * and Strackee's formula, in double). 0 before setMesh. Safe to call from many threads. */
  double compute(const Eigen::Vector3f& q) const;

  /** |compute(q)| > 1/2 (the sign is dropped so a mesh wound inside out still has an inside).
   * False outside the mesh's bounding box without summing: there a plane separates q from
   * every triangle, so a surface that does not cover itself as seen from q subtends at most a
   * hemisphere (layers wound the same way over each other could sum to more; they are taken
   * as outside). */
  bool isInside(const Eigen::Vector3f& q) const;

  /** Triangles whose winding setMesh reversed to agree with their patch. */
  std::size_t getFlippedTriangles() const { return flipped_; }
  /** \brief Triangles of the mesh. \return their number */
  std::size_t getTriangleCount() const { return triangles_.size(); }
  /** \brief Why setMesh failed. \return one line, empty after a success */
  const std::string& getLastError() const { return error_; }

private:
  std::vector<std::array<Eigen::Vector3d, 3>> triangles_;
  Eigen::AlignedBox3f bounds_;
  std::size_t flipped_ = 0;
  std::string error_;
};

} // namespace ibs
} // namespace pcl
