#pragma once
/**
 * \file synthesis_json.h
 * A synthesis run as records: what `pcl_ibs synthesize` writes (DIR/results.json, which ranks
 * the results, and DIR/result_NN.json, each a scene `pcl_ibs compute` reads), so a library user
 * who runs SceneSynthesis gets the same files.
 */
#include <pcl/ibs/synthesis/candidate_object.h>
#include <pcl/ibs/synthesis/object_fitting.h>
#include <pcl/ibs/synthesis/scan_example.h>
#include <pcl/ibs/synthesis/scene_synthesis.h>
#include <pcl/ibs/synthesis/synthesis_example.h>
#include <pcl/ibs/synthesis/synthesis_parameters.h>

#include <nlohmann/json.hpp>

#include <Eigen/Core>

#include <cstddef>
#include <map>
#include <string>

namespace pcl {
namespace ibs {

/** \brief Writes \a mesh as binary PLY to \a path, the format every written synthesis mesh
 * has; throws std::runtime_error naming the file when it cannot be written. */
void writeSynthesisMesh(const pcl::PolygonMesh& mesh, const std::string& path);

/** \brief The file stem of a ranked result: "result_NN", the rank in two digits at least.
 * \param[in] rank SynthesizedScene::rank (1 = best)
 * \return "result_01" for rank 1 */
std::string synthesizedSceneStem(std::size_t rank);

/** \brief One fit of a candidate to an example object, as results.json lists it.
 * \param[in] fit the fit (SynthesisResult::fits)
 * \return {object, mesh, accepted, reason, scale, transform (row-major), tilt_deg,
 * relative_distance_error, scf_mismatch, feature_points, candidate_points, hashing_inliers,
 * attempts, timings_ms: {open_space, scf, candidates, hashing, icp, total}} */
nlohmann::json objectFitJson(const ObjectFit& fit);

/** \brief A ranked result as a scene file: the example's up, unit 1 (the example's units),
 * each new mesh by a path relative to the folder the file is written to, placed by its
 * similarity; then the fixed objects (a scan example's support), so each new object keeps the
 * example's colour.
 * \param[in] result the synthesis result
 * \param[in] scene one of result.scenes
 * \param[in] up the example's up
 * \param[in] dir the folder the scene file goes to
 * \param[in] fixed objects every result holds (scene-file entries), or null for none
 * \return {up, unit, objects: [{name, mesh, transform}, ...]} */
nlohmann::json synthesizedSceneFileJson(const SynthesisResult& result,
                                        const SynthesizedScene& scene, const Eigen::Vector3f& up,
                                        const std::string& dir, const nlohmann::json& fixed);

/** \brief A ranked result as results.json lists it (its scene file named by
 * synthesizedSceneStem).
 * \param[in] result the synthesis result
 * \param[in] scene one of result.scenes
 * \return {rank, score, scene, objects: [{name, mesh, transform}], tilt_deg,
 * penetration_depth, penetration_fraction, adjustments} */
nlohmann::json synthesizedSceneJson(const SynthesisResult& result, const SynthesizedScene& scene);

/** \brief What results.json says the results were judged by: each criterion in words and the
 * tolerances the run used.
 * \param[in] params the run's parameters
 * \param[in] example_diagonal SynthesisExample::diagonal (the relative tolerances' scale)
 * \return {score, tilt_deg, penetration_depth, penetration_fraction (in words),
 * penetration_tolerance, penetration_fraction_tolerance, contact_band, upright_deg,
 * stand_on_floor, floor_tolerance, rest_on_support, clear_penetrations, size ("diagonal" or
 * "real"), max_clearing_shift, and the opt-in paths: hang_through_held_part,
 * hang_fit_scale_only, prior_starts, scale_on_floor, nominal_stood_starts,
 * nominal_stood_scale_factor, hang_over_part} */
nlohmann::json synthesisCriteriaJson(const SynthesisParameters& params, float example_diagonal);

/** \brief The new objects taken from scans (loadScanObject), by candidate id.
 * \param[in] from_scans each scan candidate by the --new item it came from
 * ("scan PATH:LABEL")
 * \return {id: {from, unseen_open_space_samples}} */
nlohmann::json scanCandidatesJson(const std::map<std::string, CandidateObject::Ptr>& from_scans);

/** \brief DIR/results.json of a synthesis run.
 * \param[in] example the prepared example (SceneSynthesis::getExample)
 * \param[in] result what SceneSynthesis::compute returned
 * \param[in] params the run's parameters
 * \param[in] example_file the example's scene file (canonical; a scan example's written scene)
 * \param[in] scan_objects scanCandidatesJson of the candidates from scans
 * \param[in] total_ms the whole run's time
 * \return {example, example_objects: [{name, feature_points, unseen_feature_points_dropped}],
 * interactions: [{a, b, gap, ibs_polygons}], criteria, results, valid_combinations, rejected:
 * [{objects, reason}], fits, scan_objects, timings_ms: {example, per_object (summed fit time
 * per candidate), total}} */
nlohmann::json synthesisResultsJson(const SynthesisExample& example, const SynthesisResult& result,
                                    const SynthesisParameters& params,
                                    const std::string& example_file,
                                    const nlohmann::json& scan_objects, double total_ms);

/** \brief Writes a scan example as a scene file beside the results, DIR/example.json: each
 * object's completed surface (what the synthesis used) as DIR/example_NAME.ply, its seen
 * surface as DIR/example_NAME_seen.ply (to look at), and the support's slab as
 * DIR/example_SUPPORT.ply (the oracle and `compute` read it; renders show it).
 * \param[in] scan the example (loadScanExample)
 * \param[in] dir an existing folder
 * \param[out] support the support's scene-file entry, [{name, mesh}]: every result holds it
 * (synthesizedSceneFileJson's `fixed`)
 * \return the path of DIR/example.json
 * \throws std::runtime_error "cannot write 'PATH'" */
std::string writeScanExampleScene(const ScanExample& scan, const std::string& dir,
                                  nlohmann::json& support);

} // namespace ibs
} // namespace pcl
