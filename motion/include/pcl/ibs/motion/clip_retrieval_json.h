#pragma once
/**
 * \file clip_retrieval_json.h
 * Clip retrieval as JSON: what `pcl_ibs motion retrieve` prints (a ranking) and what
 * `pcl_ibs motion report` writes to report.json (the database and each measure's scores).
 */
#include <pcl/ibs/motion/motion_distance.h>
#include <pcl/ibs/motion/motion_retrieval.h>

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace pcl {
namespace ibs {

/** \brief A ranking of the database for a query.
 * \param[in] query_path the query clip, as the record names it
 * \param[in] measure the frame measure ranked by
 * \param[in] matches the ranking (retrieveClips)
 * \param[in] database the database the matches index
 * \return {"query", "measure", "results": [{"clip", "distance"}]}. */
nlohmann::json clipRankingJson(const std::string& query_path, FrameMeasure measure,
                               const std::vector<ClipMatch>& matches,
                               const std::vector<DescribedClip>& database);

/** \brief The clips of a database.
 * \param[in] database the described clips
 * \return [{"clip", "class", "keyframes", "frames"}] (counts of keyframes and frames). */
nlohmann::json clipDatabaseJson(const std::vector<DescribedClip>& database);

/** \brief One measure's retrieval scores with the distances they come from.
 * \param[in] scores scoreClipRetrieval of the distances
 * \param[in] distances the clip distance matrix (clipDistanceMatrix)
 * \return {"mean_ap", "interval_95", "classes": {label: {queries, mean_ap, curve}},
 * "average_precision", "distances" (row by row)}. */
nlohmann::json retrievalScoresJson(const RetrievalScores& scores, const Eigen::MatrixXd& distances);

} // namespace ibs
} // namespace pcl
