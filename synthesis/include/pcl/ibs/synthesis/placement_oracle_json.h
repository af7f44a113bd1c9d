#pragma once
/**
 * \file placement_oracle_json.h
 * The geometric oracle (placement_oracle.h) over a whole synthesis run: what `pcl_ibs oracle`
 * writes into a run's results.json (synthesis_json.h), each result's verdicts and the
 * example's own, so a library user judges a run the same way.
 */
#include <pcl/ibs/scene.h>
#include <pcl/ibs/synthesis/placement_oracle.h>

#include <nlohmann/json.hpp>

#include <cstddef>
#include <string>
#include <vector>

namespace pcl {
namespace ibs {

/** \brief One relation the oracle checks on every result: what example object `a` is to `b`. */
struct PlacementCheck {
  std::string a;                                               ///< an example object's name
  std::string b;                                               ///< another's
  PlacementRelation relation = PlacementRelation::TuckedUnder; ///< what a is to b
};

/** \brief One check's verdict as the oracle records it.
 * \param[in] check the check
 * \param[in] verdict judgePlacement's verdict on it
 * \return {a, b, relation, valid, reason, floor_checked, floor_offset, penetration_depth,
 * penetration_share, tucked_share, seat_height, top_underside, hanging_gap_deg, com_below_peg,
 * peg_samples, contact_area, contact_gap, com_over_support} */
nlohmann::json placementVerdictJson(const PlacementCheck& check, const PlacementVerdict& verdict);

/** \brief Every check on one scene.
 * \param[in] scene the scene judged (a result, or the example itself)
 * \param[in] example the example the result was made from
 * \param[in] checks the relations to check
 * \param[in] params the oracle's parameters
 * \return {valid (every check holds), pairs: [placementVerdictJson per check]} */
nlohmann::json judgeSceneJson(const Scene& scene, const Scene& example,
                              const std::vector<PlacementCheck>& checks,
                              const PlacementOracleParameters& params);

/** \brief Judges every result of a synthesis run, in its record: each result of
 * results["results"] gets "oracle": judgeSceneJson with "example_meshes" (how many of its
 * objects are the example's own mesh) and "is_example" (all are); results gets
 * "example_oracle" (the example judged against itself; a scanned example with
 * hidden_contact_gap = scan_contact_gap, since its sensor does not see its contacts) and
 * "oracle_criteria".
 * \param[in,out] results a run's results.json (synthesisResultsJson): "example" names the
 * example's scene file, each result's "scene" its file in `dir`
 * \param[in] dir the run's folder
 * \param[in] checks the relations to check
 * \param[in] params the oracle's parameters for the results
 * \param[in] scan_contact_gap hidden_contact_gap for a scanned example
 * (PlacementOracleParameters::kScanContactGap)
 * \return how many results are valid
 * \throws std::invalid_argument "the example has no object 'NAME'" when a check names none;
 * SceneError when a scene does not load */
std::size_t judgeSynthesisResults(nlohmann::json& results, const std::string& dir,
                                  const std::vector<PlacementCheck>& checks,
                                  const PlacementOracleParameters& params, float scan_contact_gap);

} // namespace ibs
} // namespace pcl
