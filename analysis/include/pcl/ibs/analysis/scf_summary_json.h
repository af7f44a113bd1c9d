#pragma once
/**
 * \file scf_summary_json.h
 * The SCF of a set of query points as the record `pcl_ibs scf --summary` writes: the objects,
 * the engine's parameters, what became of the points and the timings, so a library user who
 * runs ShapeCoverage gets the same record; and the SCF's convergence with the bandwidth as
 * `pcl_ibs scf-bands --summary` records it.
 */
#include <pcl/ibs/features/scf_convergence.h>
#include <pcl/ibs/features/shape_coverage.h>
#include <pcl/ibs/scene.h>

#include <nlohmann/json.hpp>

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace pcl {
namespace ibs {

/** \brief `pcl_ibs scf --summary`'s record.
 * \param[in] object_path the object's (scene's) file, as recorded
 * \param[in] scene its objects (names)
 * \param[in] points the number of query points
 * \param[in] engine the engine after compute (parameters, rays, timings)
 * \param[in] status each point's status (ShapeCoverage::compute)
 * \param[in] inside each point's inside flag (insideClosedMeshes)
 * \param[in] embree_bytes the objects' Embree memory (objectRayCasters)
 * \param[in] build_ms the time to build the objects' ray casters
 * \param[in] total_ms the whole run's time
 * \return {object, objects, points, rays_per_point, bandwidth, degrees, variant
 * ("degree-energies" or "pole-magnitudes"), signature_size, points_seeing_nothing,
 * points_on_a_surface, points_inside_a_closed_mesh, embree_bytes, timings_ms: {build, cast,
 * transform, total}} */
nlohmann::json scfSummaryJson(const std::string& object_path, const Scene& scene,
                              std::size_t points, const ShapeCoverage& engine,
                              const std::vector<SCFPointStatus>& status,
                              const std::vector<std::uint8_t>& inside, std::size_t embree_bytes,
                              double build_ms, double total_ms);

/** \brief `pcl_ibs scf-bands --summary`'s record (thesis fig. 6.12).
 * \param[in] object_path the object's (scene's) file, as recorded
 * \param[in] points the number of query points
 * \param[in] benchmark_bands the benchmark bandwidth
 * \param[in] convergence what scfBandConvergence returned
 * \return {object, points, benchmark_bands, value_range, bandwidths: [{bands,
 * mean_abs_difference (per dimension), worst_relative_to_range (the largest over the value
 * range; 0 when the range is 0)}]} */
nlohmann::json scfConvergenceJson(const std::string& object_path, std::size_t points,
                                  int benchmark_bands, const SCFConvergence& convergence);

} // namespace ibs
} // namespace pcl
