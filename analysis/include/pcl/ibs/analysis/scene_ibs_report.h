#pragma once
/**
 * \file scene_ibs_report.h
 * The progress lines of a scene made ready (scene_preparation.h) and of its IBS (scene_ibs.h)
 * as text that fits a terminal line: counts on the line, what each counted item was on lines
 * of their own (the commands print those with --verbose; the summary JSON holds them too), so
 * a library user reports a scene as the commands do.
 */
#include <pcl/ibs/analysis/scene_ibs.h>
#include <pcl/ibs/analysis/scene_preparation.h>

#include <string>
#include <vector>

namespace pcl {
namespace ibs {

/** \brief The objects a segmented scan became and what became of its small clusters.
 * \param[in] prepared the prepared scan
 * \return "N objects (table + clusters)", then "; K small cluster(s): M merged, D dropped"
 * when there were small clusters */
std::string segmentationCounts(const ScenePreparationResult& prepared);

/** \brief What each small cluster of a segmented scan was, one line each, after the rule.
 * \param[in] prepared the prepared scan
 * \return empty without small clusters; else the rule ("no object: a cluster under P % of the
 * widest's E cm") and a line per cluster (points, extent, merged into which object or dropped,
 * and how far from the nearest object) */
std::vector<std::string> smallClusterLines(const ScenePreparationResult& prepared);

/** \brief The samples a scene's IBS was computed from.
 * \param[in] ibs the scene's IBS
 * \return "S samples, R reference points" */
std::string sampleCounts(const SceneIBS& ibs);

/** \brief The scene's IBS and its refinement.
 * \param[in] ibs the scene's IBS
 * \return "P polygons, K refinement rounds, L penetrations left" */
std::string ibsCounts(const SceneIBS& ibs);

} // namespace ibs
} // namespace pcl
