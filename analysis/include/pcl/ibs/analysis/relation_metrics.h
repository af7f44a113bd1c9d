#pragma once
/**
 * \file relation_metrics.h
 * Precision, recall and F1 of directed relations (X `on_top_of` Y, Y `supports` X, ...) over
 * every pair a method describes, per class and overall, and a bootstrap interval over units
 * (scans) for each figure. Why not the share of true relations found: a method that calls every
 * pair `on_top_of` finds all of them; precision counts the false claims that figure leaves out.
 *
 * A pair (reference, other) carries at most one scored class. For class c: a true positive is a
 * pair whose truth and prediction are both c; a false positive one predicted c whose truth is not
 * (another class or none); a false negative one whose truth is c and whose prediction is not
 * (another class, or no prediction at all: a pair the method did not describe). Overall sums the
 * counts over the classes (micro average), so every claim and every miss weighs the same.
 */
#include <cstddef>
#include <cstdint>
#include <map>
#include <string>
#include <utility>
#include <vector>

namespace pcl {
namespace ibs {

/** A directed pair of object labels: the relation of `first` with respect to `second`. */
using DirectedPair = std::pair<std::uint32_t, std::uint32_t>;
/** Directed pair -> its class name; a pair not in the map holds none of the scored classes. */
using PairLabels = std::map<DirectedPair, std::string>;

struct RelationCounts {
  std::size_t true_positives = 0;
  std::size_t false_positives = 0;
  std::size_t false_negatives = 0;

  /** TP / (TP + FP); NaN without any claim. */
  double precision() const;
  /** TP / (TP + FN); NaN without any true relation. */
  double recall() const;
  /** 2 TP / (2 TP + FP + FN), the harmonic mean of the two; NaN when all counts are 0. */
  double f1() const;
  RelationCounts& operator+=(const RelationCounts& other);
};

/** The counts of one method against one truth. */
struct RelationScore {
  std::map<std::string, RelationCounts> per_class; ///< every scored class, also with zero counts
  RelationCounts overall;                          ///< the sum over the classes
  RelationScore& operator+=(const RelationScore& other);
};

/** Scores `predicted` against `truth` on `classes` (names; labels of other classes count as
 * "none of the scored classes"). */
RelationScore scoreRelations(const PairLabels& truth, const PairLabels& predicted,
                             const std::vector<std::string>& classes);

/** A figure's interval; NaN bounds when it is undefined in too many resamples. */
struct MetricInterval {
  double low = 0.0;
  double high = 0.0;
};

/** Which figure of RelationCounts an interval is for. */
enum class RelationMetric { Precision, Recall, F1 };

double metricValue(const RelationCounts& counts, RelationMetric metric);

/**
 * Percentile bootstrap over units: `resamples` times, draw as many units as there are with
 * replacement (seeded), sum their counts, compute the metric; the (1 - level) / 2 and
 * (1 + level) / 2 quantiles of the values. Resamples in which the metric is undefined (no claim
 * for precision) are left out; if more than half are, both bounds are NaN.
 * Units are scans: relations of one scan are not independent (one wrong segmentation or one
 * wrong table plane moves several), so resampling pairs would give too narrow an interval.
 * \throws std::runtime_error on no unit, no resample or a level outside (0, 1).
 */
MetricInterval bootstrapInterval(const std::vector<RelationCounts>& units, RelationMetric metric,
                                 std::size_t resamples = 2000, std::uint32_t seed = 1,
                                 double level = 0.95);

} // namespace ibs
} // namespace pcl
