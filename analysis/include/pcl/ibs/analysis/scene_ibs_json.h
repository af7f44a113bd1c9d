#pragma once
/**
 * \file scene_ibs_json.h
 * A scene's IBS as JSON: what `pcl_ibs compute --summary` writes beside the surface (its
 * objects, pairs, Betti numbers and refinement), so a library user gets the same record.
 */
#include <pcl/ibs/analysis/scene_ibs.h>
#include <pcl/ibs/betti_numbers.h>
#include <pcl/ibs/features/pair_summary.h>
#include <pcl/ibs/filters/tabletop_segmentation.h>
#include <pcl/ibs/scene.h>

#include <nlohmann/json.hpp>

#include <vector>

namespace pcl {
namespace ibs {

/** \brief Betti numbers as JSON.
 * \param[in] b the numbers
 * \return {"b0", "b1", "b2"}. */
nlohmann::json bettiJson(const BettiNumbers& b);

/** \brief The refinement report, each field named for what it counts (RefinementReport), with
 * the penetration criterion in words and each pair's contact distance and bisector tolerance.
 * \param[in] r the report
 * \return {"checked", "criterion", "contact_distance", ..., "contact_pairs": {"pairs",
 * "sample_spacing"}, "per_round": [...]}. */
nlohmann::json refinementJson(const RefinementReport& r);

/** \brief What became of an unlabelled scan's small clusters (ScenePreparationResult).
 * \param[in] small the clusters
 * \return [{points, extent_m, largest_extent_m, gap_m, merged_into (label, or null when
 * dropped)}]. */
nlohmann::json smallClustersJson(const std::vector<SmallCluster>& small);

/** \brief A scene's IBS as `pcl_ibs compute --summary` records it.
 * \param[in] scene the scene the IBS was computed for
 * \param[in] result its IBS (computeSceneIBS)
 * \param[in] betti the Betti numbers of the whole surface (computeBettiNumbers)
 * \param[in] pairs the per-pair summaries of the surface (summarisePairs)
 * \return {"objects": [{name, label, source, samples, samples_after_refinement}], "ibs":
 * {polygons, vertices, area, voronoi_sites, unbounded_ridges_dropped}, "betti", "pairs": [{a, b,
 * label_a, label_b, polygons, area, min_distance, mean_distance, betti}], "origin" (Scene::origin,
 * metres: added to the summary's frame gives the input's; [0, 0, 0] unless the input lay far
 * from 0), "refinement"}. */
nlohmann::json sceneIBSJson(const Scene& scene, const SceneIBS& result, const BettiNumbers& betti,
                            const std::vector<PairSummary>& pairs);

/** \brief The sampling and IBS parameters `pcl_ibs compute --summary` records.
 * \param[in] params the parameters of computeSceneIBS
 * \return {samples_per_object, seed, refine_rounds, bounding_sphere_scale, keep_all_points}. */
nlohmann::json sceneIBSParametersJson(const SceneIBSParameters& params);

} // namespace ibs
} // namespace pcl
