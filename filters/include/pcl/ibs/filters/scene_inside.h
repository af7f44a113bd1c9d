#pragma once
/**
 * \file scene_inside.h
 * Which query points lie inside a scene's solids: the inside flags of SCF query points (a point
 * inside an object sees only that object's inner walls, so its SCF describes no open space).
 */
#include <pcl/ibs/scene.h>

#include <Eigen/Core>
#include <Eigen/StdVector>

#include <cstdint>
#include <vector>

namespace pcl {
namespace ibs {

/** \brief Flags the points inside any closed mesh of a scene, in parallel over the points.
 * \param scene the objects; clouds and open meshes have no inside and flag nothing
 * \param points the query points, in the scene's frame
 * \return per point, 1 if some closed mesh contains it (MeshInsideTest: Embree rays, majority
 * vote), else 0 */
std::vector<std::uint8_t> insideClosedMeshes(
    const Scene& scene,
    const std::vector<Eigen::Vector3f, Eigen::aligned_allocator<Eigen::Vector3f>>& points);

} // namespace ibs
} // namespace pcl
