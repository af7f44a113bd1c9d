#pragma once
/**
 * \file retrieval_report.h
 * How well relationship-based retrieval (thesis 4.3.4) finds objects of the same role, for the
 * IBS measure at each depth and for the DIS and BOX baselines, and the report `pcl_ibs
 * retrieval report` writes of it (report.json, report.md), so a library user gets the same
 * figures and files.
 */
#include <pcl/ibs/analysis/relation_retrieval.h>
#include <pcl/ibs/analysis/retrieval_evaluation.h>
#include <pcl/ibs/analysis/scene_contexts.h>

#include <nlohmann/json.hpp>

#include <cstddef>
#include <functional>
#include <string>
#include <utility>
#include <vector>

namespace pcl {
namespace ibs {

/** \brief One measure of the report evaluated over every role. */
struct MeasuredRetrieval {
  std::string name;                   ///< "IBS d=2", "DIS", "BOX"
  RetrievalParameters params;         ///< its measure, depth and kernel
  std::vector<RoleRetrieval> roles;   ///< evaluateRetrieval, one per role
  double mean = 0.0;                  ///< meanPrecisionAtHalf over the roles
  std::pair<double, double> interval; ///< meanPrecisionInterval (95 %, bootstrap over roles)
};

/** \brief Objects of a database that have a role.
 * \param[in] database the index's profiles
 * \param[in] roles the ground truth
 * \return how many objects the role table names */
std::size_t objectsWithRole(const std::vector<SceneContexts>& database, const RoleTable& roles);

/** \brief The report's measures, evaluated: the IBS measure at depths 1..max_depth, then DIS
 * and BOX at baseline_depth, all with `common`'s kernel.
 * \param[in] database the index's profiles
 * \param[in] roles the ground truth
 * \param[in] common the kernel every measure shares (its measure and depth are set per row)
 * \param[in] max_depth the deepest IBS depth (>= 1)
 * \param[in] baseline_depth the baselines' depth (>= 1)
 * \param[in] done called with each measure as it is evaluated (progress), may be empty
 * \return one row per measure, in that order */
std::vector<MeasuredRetrieval>
evaluateRetrievalMeasures(const std::vector<SceneContexts>& database, const RoleTable& roles,
                          const RetrievalParameters& common, std::size_t max_depth,
                          std::size_t baseline_depth,
                          const std::function<void(const MeasuredRetrieval&)>& done = {});

/** \brief The IBS row of highest mean precision (the first row if none is better).
 * \param[in] measured evaluateRetrievalMeasures's rows (not empty)
 * \return that row */
const MeasuredRetrieval& bestIBSMeasure(const std::vector<MeasuredRetrieval>& measured);

/** \brief The report as JSON (DIR/report.json).
 * \param[in] index the index's file, as recorded
 * \param[in] roles_path the role table's file, as recorded
 * \param[in] scenes scenes in the index
 * \param[in] objects_with_role objectsWithRole
 * \param[in] measured evaluateRetrievalMeasures's rows
 * \return {index, roles, scenes, objects_with_role, criterion, measures: [{measure, depth,
 * kernel_power, weights, kernel, pfh, direction, mean_precision_at_50_recall, interval_95,
 * roles: {role: {queries, precision_at_50_recall, curve}}}]} */
nlohmann::json retrievalReportJson(const std::string& index, const std::string& roles_path,
                                   std::size_t scenes, std::size_t objects_with_role,
                                   const std::vector<MeasuredRetrieval>& measured);

/** \brief The report as a Markdown table (DIR/report.md): a row per role (its queries and
 * precision at 50 % recall per measure), then the means with their 95 % intervals.
 * \param[in] measured evaluateRetrievalMeasures's rows (not empty)
 * \return the table, each line ending in a newline */
std::string retrievalReportMarkdown(const std::vector<MeasuredRetrieval>& measured);

} // namespace ibs
} // namespace pcl
