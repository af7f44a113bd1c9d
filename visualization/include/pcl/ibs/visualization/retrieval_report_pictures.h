#pragma once
/**
 * \file retrieval_report_pictures.h
 * The pictures of `pcl_ibs retrieval report` (retrieval_report.h): precision-recall curves per
 * role and their mean, and the queries of thesis 4.3.4 as strips (retrieval_strip.h), so a
 * library user draws the report's figures the same way.
 */
#include <pcl/ibs/analysis/retrieval_report.h>

#include <nlohmann/json.hpp>

#include <cstddef>
#include <map>
#include <string>
#include <vector>

namespace pcl {
namespace ibs {

/** \brief A role in a form a file name can hold: every character but letters, digits and '_'
 * made '_'.
 * \param[in] role the role
 * \return the name part */
std::string fileSafeRole(std::string role);

/** \brief Every measure's precision-recall curve of one role, or their mean over the roles, as
 * a line plot (the baselines dashed).
 * \param[in] measured evaluateRetrievalMeasures's rows
 * \param[in] role a role's index in each row's roles, or roles.size() for the mean
 * \param[in] title the plot's title
 * \param[in] png the file
 * \throws std::runtime_error when the PNG cannot be written */
void writeRetrievalCurves(const std::vector<MeasuredRetrieval>& measured, std::size_t role,
                          const std::string& title, const std::string& png);

/** \brief The report's curves: DIR/pr_mean.png and DIR/pr_ROLE.png for each role.
 * \param[in] measured evaluateRetrievalMeasures's rows (not empty)
 * \param[in] dir an existing folder
 * \throws std::runtime_error when a PNG cannot be written */
void writeRetrievalReportCurves(const std::vector<MeasuredRetrieval>& measured,
                                const std::string& dir);

/** \brief The queries of thesis 4.3.4 as pictures, DIR/query_ROLE.png: per role its first
 * object (in index order) in its scene, then its best results by `measure`, framed green when
 * of the query's role, red when not (needs a display).
 * \param[in] database the index's profiles
 * \param[in] roles the ground truth
 * \param[in] sources each indexed scene's file by name (SceneIndex::list)
 * \param[in] measure the row whose parameters answer the queries (bestIBSMeasure)
 * \param[in] strip_roles the roles to picture
 * \param[in] top results per picture
 * \param[in] dir an existing folder
 * \param[out] missing the roles of strip_roles no object has (not pictured)
 * \return [{role, measure, scene, object, results: [{scene, object, role, score}], picture}]
 * (DIR/queries.json)
 * \throws std::runtime_error without a display or when a PNG cannot be written */
nlohmann::json writeRetrievalQueryStrips(const std::vector<SceneContexts>& database,
                                         const RoleTable& roles,
                                         const std::map<std::string, std::string>& sources,
                                         const MeasuredRetrieval& measure,
                                         const std::vector<std::string>& strip_roles,
                                         std::size_t top, const std::string& dir,
                                         std::vector<std::string>& missing);

} // namespace ibs
} // namespace pcl
