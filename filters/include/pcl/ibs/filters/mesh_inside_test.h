#pragma once
/**
 * \file mesh_inside_test.h
 * Is a point inside the solid a closed mesh bounds? Rays from the point through Embree
 * (pcl::ibs::RayCaster::crossings) in a few fixed directions, each counting the surfaces it
 * crosses; the majority decides, so one ray grazing an edge or a vertex cannot flip the answer.
 *
 * \code
 * pcl::ibs::MeshInsideTest inside;
 * if (inside.setMesh(*mesh) && inside.isClosed() && inside.isInside(q))
 *   ; // q lies in the mesh's solid (the SCF CLI flags such query points)
 * \endcode
 */
#include <pcl/ibs/filters/mesh_closure.h>
#include <pcl/ibs/filters/winding_number.h>
#include <pcl/ibs/ray_caster.h>

#include <Eigen/Geometry>

#include <memory>
#include <string>

namespace pcl {
namespace ibs {

/** \brief Inside a mesh or not, by Embree rays and a majority vote (winding numbers on
 * consistently wound meshes, parity otherwise). */
class MeshInsideTest {
public:
  using Ptr = std::shared_ptr<MeshInsideTest>; ///< shared pointer
  using ConstPtr = std::shared_ptr<const MeshInsideTest>; ///< shared pointer to const

  /** Rays per point, odd so the vote has a majority. */
  static constexpr int kRays = 5;

  MeshInsideTest() = default;

  /** Decide the mesh's closure (analyseClosure) and build its ray caster. False (PCL_ERROR,
   * getLastError) on a mesh the caster refuses (no triangle, a non-finite vertex, an index out
   * of range). An open mesh is accepted: it has no inside, so isInside() is false everywhere. */
  bool setMesh(const pcl::PolygonMesh& mesh);

  /** \brief The closure setMesh found. \return the mesh's closure analysis */
  const MeshClosure& getClosure() const { return closure_; }
  /** The mesh bounds a solid (MeshClosure::closed()). */
  bool isClosed() const { return closure_.closed(); }
  /** Treat a watertight mesh whose edges are not all manifold (no edge of one triangle, but
   * some of three or more: closed parts meeting along an edge, as a coat rack's hooks meet its
   * pole) as a solid too, by parity (default false: closed meshes only). A mesh with a boundary
   * edge still has no inside. */
  void setAcceptNonManifold(bool accept) { accept_nonmanifold_ = accept; }
  /** \brief The value set by setAcceptNonManifold. \return it */
  bool getAcceptNonManifold() const { return accept_nonmanifold_; }
  /** Give a mesh that is not watertight (a boundary edge; or non-manifold edges, unless
   * accepted above) the inside its generalized winding number bounds (WindingNumber: |w| > 1/2)
   * instead of none (default false). Rays cannot do it: along a ray that leaves through a hole
   * the crossings miscount. Watertight meshes keep the rays, which are faster. */
  void setOpenMeshesByWindingNumber(bool use) { open_by_winding_ = use; }
  /** \brief The value set by setOpenMeshesByWindingNumber. \return it */
  bool getOpenMeshesByWindingNumber() const { return open_by_winding_; }
  /** isInside() can answer true: the mesh is closed, watertight and accepted as above, or
   * open with the winding number rule on. */
  bool hasInside() const { return byRays() || (open_by_winding_ && closure_.triangles > 0); }
  /** isInside() decides by the winding number (the mesh has an inside, but not by rays). */
  bool byWindingNumber() const { return !byRays() && hasInside(); }
  /** Why the last setMesh failed; empty after a success. */
  const std::string& getLastError() const { return error_; }

  /**
   * True if q lies in the closed mesh's solid. Each ray votes by the winding number along it
   * (crossings from the back minus crossings from the front, non-zero inside) when the mesh is
   * consistently wound, so overlapping closed parts (a chair's legs pushed into its seat) count
   * as one solid; by the parity of its crossings when it is not. By the winding number on an
   * open mesh when setOpenMeshesByWindingNumber is on. False for a mesh without an
   * inside (hasInside), before setMesh, and outside the mesh's bounding box. Safe to call from
   * many threads.
   */
  bool isInside(const Eigen::Vector3f& q) const;

private:
  /** Watertight, as closed or as accepted non-manifold: the rays decide. */
  bool byRays() const {
    return isClosed() ||
           (accept_nonmanifold_ && closure_.triangles > 0 && closure_.boundary_edges == 0);
  }

  RayCaster caster_;
  WindingNumber winding_; ///< set for meshes that are not closed
  bool open_by_winding_ = false;
  MeshClosure closure_;
  Eigen::AlignedBox3f bounds_;
  bool accept_nonmanifold_ = false;
  std::string error_;
};

} // namespace ibs
} // namespace pcl
