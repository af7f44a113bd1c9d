#pragma once
/**
 * \file synthesis_progress.h
 * A synthesis run's progress as text that fits a terminal line: the prepared example's counts
 * on the line, each object's on a line of its own (`pcl_ibs synthesize --verbose`; results.json
 * holds them too), so a library user reports a run as the command does.
 */
#include <pcl/ibs/synthesis/synthesis_example.h>

#include <string>
#include <vector>

namespace pcl {
namespace ibs {

/** \brief The prepared example's counts.
 * \param[in] example what SceneSynthesis::getExample returns after setExample
 * \param[in] from_scan whether the example came from a scan (its unseen feature points dropped)
 * \return "I interacting pair(s), F feature points on N objects", then " (U unseen dropped)"
 * from a scan */
std::string exampleCounts(const SynthesisExample& example, bool from_scan);

/** \brief Each example object's feature points, one line each.
 * \param[in] example the prepared example
 * \param[in] from_scan whether the example came from a scan
 * \return "NAME: F feature points", then " (U unseen dropped)" from a scan, in the example's
 * order */
std::vector<std::string> exampleObjectLines(const SynthesisExample& example, bool from_scan);

} // namespace ibs
} // namespace pcl
