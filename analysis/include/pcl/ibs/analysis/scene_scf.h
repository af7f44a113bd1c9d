#pragma once
/**
 * \file scene_scf.h
 * The shape coverage feature (thesis 6.3) of query points around a scene's objects, from the
 * objects to what `pcl_ibs scf` writes: one ray caster per object, the signatures and each
 * point's status, and which points lie inside a closed mesh.
 *
 *   pcl::ibs::ShapeCoverage engine;
 *   engine.setParameters(params);                 // bandwidth, degrees, pole, threads
 *   const pcl::ibs::SceneSCF scf = pcl::ibs::computeSceneSCF(engine, scene, points);
 *   const auto cloud = pcl::ibs::scfSignatureCloud(points, scf.signatures, scf.status, scf.inside);
 */
#include <pcl/ibs/features/shape_coverage.h>
#include <pcl/ibs/scene.h>

#include <Eigen/Core>

#include <cstddef>
#include <cstdint>
#include <vector>

namespace pcl {
namespace ibs {

/** \brief The SCF of a scene's query points and what each point is. */
struct SceneSCF {
  /** signatureSize() x points, one column per query point (ShapeCoverage::compute). */
  Eigen::MatrixXf signatures;
  std::vector<SCFPointStatus> status; ///< per point: valid, nothing hit, on a surface
  /** Per point, 1 if a closed mesh of the scene contains it (insideClosedMeshes), else 0. */
  std::vector<std::uint8_t> inside;
  std::size_t embree_bytes = 0; ///< Embree's memory for the objects' ray casters
  double build_ms = 0.0;        ///< building the ray casters
};

/** \brief Builds one ray caster per object of the scene, computes the SCF of every query point
 * with the engine's parameters and flags the points inside a closed mesh.
 * \param[in,out] engine its parameters set; its objects are set to the scene's casters and its
 * timings (getTimings) are those of this call
 * \param[in] scene the objects the rays hit (meshes as triangles, clouds as points)
 * \param[in] points the query points, in the scene's frame
 * \return the signatures, statuses, inside flags and the casters' memory and build time.
 * \throws SceneError naming the object whose caster cannot be built, or with the engine's
 * reason if the SCF cannot be computed. */
SceneSCF computeSceneSCF(ShapeCoverage& engine, const Scene& scene,
                         const ShapeCoverage::Points& points);

} // namespace ibs
} // namespace pcl
