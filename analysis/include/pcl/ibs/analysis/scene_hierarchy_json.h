#pragma once
/**
 * \file scene_hierarchy_json.h
 * A scene's hierarchy as the record `pcl_ibs hierarchy --output` writes: its objects, the
 * levels of Algorithm 1, every pair sharing IBS and the stability over tau, so a library user
 * who runs SceneHierarchy gets the same file.
 */
#include <pcl/ibs/analysis/scene_hierarchy.h>
#include <pcl/ibs/scene.h>

#include <nlohmann/json.hpp>

#include <cstdint>
#include <map>
#include <string>

namespace pcl {
namespace ibs {

/** \brief The levels of a hierarchy, bottom up.
 * \param[in] h the hierarchy
 * \param[in] names each object's name by label
 * \return [{level (1 = the objects), nodes: [{members (names), labels, children, closeness,
 * forced}]}] */
nlohmann::json hierarchyLevelsJson(const Hierarchy& h,
                                   const std::map<std::uint32_t, std::string>& names);

/** \brief The stability of a hierarchy over tau (appendix C).
 * \param[in] s hierarchyStability's result
 * \return {criterion (in words), mean, minimum, undefined, pairs: [{tau_a, tau_b, gamma}]};
 * null where a gamma is undefined */
nlohmann::json hierarchyStabilityJson(const HierarchyStability& s);

/** \brief A scene's hierarchy as `pcl_ibs hierarchy --output` records it.
 * \param[in] scene_path the scene's file, as recorded
 * \param[in] scene the scene (object names)
 * \param[in] r SceneHierarchy::compute's result
 * \param[in] stability hierarchyStability over r.interactions
 * \param[in] params the parameters r was computed with
 * \param[in] timings the run's timings, milliseconds by stage
 * \return {scene, tau, closeness_rule, partner_ratio, commitments, contact_criterion, objects:
 * [{name, label, sample_spacing_m}], levels, pairs: [{objects, weight, closeness, contact,
 * gap_m}] (every pair sharing IBS: what level 1 compares), stability, timings_ms} */
nlohmann::json sceneHierarchyJson(const std::string& scene_path, const Scene& scene,
                                  const SceneHierarchyResult& r,
                                  const HierarchyStability& stability,
                                  const SceneHierarchyParameters& params,
                                  const nlohmann::json& timings);

} // namespace ibs
} // namespace pcl
