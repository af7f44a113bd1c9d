#pragma once
/**
 * \file clip_retrieval_report.h
 * The clip retrieval report of thesis 5.5.3 (`pcl_ibs motion report`): every clip with a class
 * queries all others under MULTI+PFH, PFH, POS+OBJ and MULTI; the scores per measure, the
 * printed table and DIR/report.json, so a library user gets the command's figures.
 */
#include <pcl/ibs/motion/motion_distance.h>
#include <pcl/ibs/motion/motion_retrieval.h>

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace pcl {
namespace ibs {

/** \brief One frame measure of the report, evaluated. */
struct MeasuredClipRetrieval {
  FrameMeasure measure = FrameMeasure::Relation; ///< the frame measure
  Eigen::MatrixXd distances;                     ///< clipDistanceMatrix under it
  RetrievalScores scores;                        ///< scoreClipRetrieval of the distances
};

/** \brief The report's measures in its order: MULTI+PFH (d_relation), PFH, POS+OBJ, MULTI.
 * \return the measures */
const std::vector<FrameMeasure>& clipReportMeasures();

/** \brief Every measure of clipReportMeasures over a database.
 * \param[in] database the described clips (loadClipDatabase)
 * \param[in] base the distance parameters but the measure (DTW normalisation, weights)
 * \param[in] threads distance matrices in parallel (0 = all cores)
 * \return one row per measure, in clipReportMeasures's order */
std::vector<MeasuredClipRetrieval> evaluateClipMeasures(const std::vector<DescribedClip>& database,
                                                        const MotionDistanceParameters& base,
                                                        unsigned threads = 0);

/** \brief The printed table: mAP per measure with its 95 % interval, then MULTI+PFH over
 * POS+OBJ.
 * \param[in] measured evaluateClipMeasures's rows (in its order)
 * \return the lines, each ending in a newline, the header first */
std::string clipRetrievalReportTable(const std::vector<MeasuredClipRetrieval>& measured);

/** \brief DIR/report.json.
 * \param[in] database_path the clips' folder, as recorded
 * \param[in] describe how the clips were described
 * \param[in] base the distance parameters but the measure
 * \param[in] database the described clips
 * \param[in] measured evaluateClipMeasures's rows
 * \return {database, description, dtw ("total" or "path"), w_multi, w_pfh, clips, measures:
 * {name: retrievalScoresJson}} */
nlohmann::json clipRetrievalReportJson(const std::string& database_path,
                                       const ClipRetrievalDescription& describe,
                                       const MotionDistanceParameters& base,
                                       const std::vector<DescribedClip>& database,
                                       const std::vector<MeasuredClipRetrieval>& measured);

} // namespace ibs
} // namespace pcl
