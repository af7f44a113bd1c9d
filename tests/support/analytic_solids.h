#pragma once
// Analytic solids (box, ball, tube) as depth functions, and the check the contact tests make
// with them: how deep any IBS vertex or polygon centroid lies inside a solid. A second method
// beside the refinement's own (mesh distances): the procedural meshes approximate these solids
// from inside, so a point inside a mesh is inside its analytic solid too.
#include <pcl/ibs/ibs_mesh.h>

#include <Eigen/Core>

#include <functional>
#include <vector>

namespace pcl_ibs_test {

/** Depth inside an analytic solid: > 0 inside (distance to its boundary), <= 0 outside. */
using Depth = std::function<float(const Eigen::Vector3f&)>;

Depth boxDepth(const Eigen::Vector3f& lo, const Eigen::Vector3f& hi);
Depth ballDepth(const Eigen::Vector3f& centre, float radius);
/** Tube along z from `base`: inner <= radius <= outer, base.z <= z <= base.z + height. */
Depth tubeDepth(const Eigen::Vector3f& base, float inner, float outer, float height);

struct DepthCheck {
  std::size_t points = 0, inside = 0; ///< IBS vertices and centroids; inside any solid
  float deepest = 0.f;
};

/** Every IBS vertex and polygon centroid against the solids. */
DepthCheck deepestInside(const pcl::ibs::IBSMesh& ibs, const std::vector<Depth>& solids);

} // namespace pcl_ibs_test
