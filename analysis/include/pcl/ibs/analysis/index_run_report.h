#pragma once
/**
 * \file index_run_report.h
 * `pcl_ibs index add` as text: a line per scene of an index run, the run's summary and, when
 * scenes failed, the one error line naming each (scene_index.h, indexScenes and
 * distributed_index.h, indexScenesDistributed), so a library user reports a run as the command
 * does.
 */
#include <pcl/ibs/analysis/scene_index.h>

#include <string>
#include <vector>

namespace pcl {
namespace ibs {

/** \brief What became of a scene, as one word.
 * \param[in] status the scene's status
 * \return "added", "skipped" or "failed" */
const char* indexStatusText(PreparedScene::Status status);

/** \brief Gamma over tau (appendix C) with three decimals.
 * \param[in] mean the mean gamma, NaN when undefined (a hierarchy of leaves and root only)
 * \param[in] minimum the lowest gamma
 * \return "M (lowest L)", or "undefined" when `mean` is NaN */
std::string gammaText(double mean, double minimum);

/** \brief One scene of a run: "index STATUS NAME (detail)", without a prefix or newline.
 * \param[in] outcome the scene's outcome
 * \param[in] rank the MPI rank that prepared it, or -1 (one process: not printed)
 * \return the line; a computed scene's holds its objects, relations, times and gamma */
std::string indexOutcomeLine(const IndexOutcome& outcome, int rank = -1);

/** \brief The run's counts and time, and the gamma of the scenes it added (runStability).
 * \param[in] run the run
 * \param[in] ms the run's wall time in milliseconds
 * \return one or two lines, each without a prefix or newline */
std::vector<std::string> indexRunSummary(const IndexRun& run, double ms);

/** \brief The one error line of a run in which scenes failed.
 * \param[in] run the run
 * \return "F of N scenes failed (the others are indexed): PATH: ERROR; ...", the path left
 * out where the error names it already; empty when no scene failed */
std::string indexRunFailure(const IndexRun& run);

} // namespace ibs
} // namespace pcl
