#pragma once
/**
 * \file scan_evaluation_report.h
 * `pcl_ibs classify scans` as records: each scan's row, what the model got wrong on it, its
 * JSON record, and the table over the scans (text and JSON), from evaluateScan and
 * summarizeScans (scan_evaluation.h), so a library user gets the command's report.
 */
#include <pcl/ibs/analysis/relation_metrics.h>
#include <pcl/ibs/analysis/scan_evaluation.h>
#include <pcl/ibs/scene.h>

#include <nlohmann/json.hpp>

#include <optional>
#include <string>
#include <vector>

namespace pcl {
namespace ibs {

/** \brief A true relation of a scan the model did not give (uncertain pairs are not listed). */
struct ScanMiss {
  DirectedPair pair;                    ///< (reference, other) labels
  std::string expected;                 ///< the truth's class
  std::optional<std::string> predicted; ///< the model's class, none: no shared IBS or descriptor
};

/** \brief A support relation the model claimed that is not in the truth. */
struct ScanFalseClaim {
  DirectedPair pair;     ///< (reference, other) labels
  std::string predicted; ///< on_top_of or supports (SupportClassNames)
};

/** \brief What a method got wrong on a scan, against its truth.
 * \param[in] e the scan's evaluation
 * \param[in] method a row of scanMethods() (the model's is the first)
 * \param[in] names the support classes' names
 * \return the misses (truth order) and the false support claims (claim order) */
std::pair<std::vector<ScanMiss>, std::vector<ScanFalseClaim>>
scanMistakes(const ScanEvaluation& e, const std::string& method, const SupportClassNames& names);

/** \brief An object's name in a scene, or its label as text when no object has it.
 * \param[in] scene the scene
 * \param[in] label an object label
 * \return the name */
std::string objectNameOf(const Scene& scene, std::uint32_t label);

/** \brief A precision, recall or F1 as the scans table prints it: a percentage, "%5.1f", or
 * "    -" when undefined (NaN).
 * \param[in] v the figure in [0, 1] or NaN
 * \return five characters */
std::string scanPercent(double v);

/** \brief Relation counts and their figures (null where undefined).
 * \param[in] c the counts
 * \return {true_positives, false_positives, false_negatives, precision, recall, f1} */
nlohmann::json relationCountsJson(const RelationCounts& c);

/** \brief A method's summary over the scans: its counts and their 95 % bootstrap intervals.
 * \param[in] s the summary
 * \return relationCountsJson with precision_95, recall_95, f1_95: [low, high] */
nlohmann::json metricSummaryJson(const MetricSummary& s);

/** \brief One scan as `classify scans --output` records it.
 * \param[in] path the scan's file
 * \param[in] scene the scan's scene (object names)
 * \param[in] e its evaluation
 * \param[in] names the support classes' names
 * \param[in] seconds wall time of the scan
 * \param[in] cpu_seconds CPU time of all threads for it
 * \return {scan, objects, rests_on: [{supported, support}], scores: {method: counts},
 * contact_gated: [{reference, other, from, to, gap, spacing}], misses: [{reference, other,
 * expected, predicted}], false_claims: [{reference, other, predicted}], table_interlocked,
 * seconds, cpu_seconds} */
nlohmann::json scanEvaluationJson(const std::string& path, const Scene& scene,
                                  const ScanEvaluation& e, const SupportClassNames& names,
                                  double seconds, double cpu_seconds);

/** \brief The scans table's line for one scan: name, objects, true relations, the model's
 * precision and recall, gated claims, table interlocks, seconds, CPU seconds.
 * \param[in] e the scan's evaluation
 * \param[in] seconds wall time
 * \param[in] cpu_seconds CPU time
 * \return the line, without newline; scanTableHeader names its columns */
std::string scanTableRow(const ScanEvaluation& e, double seconds, double cpu_seconds);

/** \brief The header of scanTableRow's lines.
 * \return the line, without newline */
std::string scanTableHeader();

/** \brief What the model got wrong on a scan, a line each: "    missed:  A CLASS B (predicted
 * ...)" and "    claimed: A CLASS B (not in the truth)".
 * \param[in] scene the scan's scene (object names)
 * \param[in] e its evaluation
 * \param[in] names the support classes' names
 * \return the lines, each ending in a newline */
std::string scanMistakeLines(const Scene& scene, const ScanEvaluation& e,
                             const SupportClassNames& names);

/** \brief The summary table over the scans: a header, then per method its overall row and one
 * row per class (TP, FP, FN, precision, recall and F1 in % with their 95 % intervals).
 * \param[in] summary summarizeScans's rows
 * \return the lines, each ending in a newline */
std::string methodSummaryTable(const std::vector<MethodSummary>& summary);

/** \brief The summary table as JSON.
 * \param[in] summary summarizeScans's rows
 * \return [{method, overall, per_class: {class: metricSummaryJson}}] */
nlohmann::json methodSummaryJson(const std::vector<MethodSummary>& summary);

} // namespace ibs
} // namespace pcl
