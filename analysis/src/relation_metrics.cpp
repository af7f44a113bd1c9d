#include <pcl/ibs/analysis/relation_metrics.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>

namespace pcl {
namespace ibs {

namespace {

double ratio(std::size_t numerator, std::size_t denominator) {
  return denominator == 0 ? std::numeric_limits<double>::quiet_NaN()
                          : static_cast<double>(numerator) / static_cast<double>(denominator);
}

/** The value at quantile q of sorted values (linear interpolation between order statistics). */
double quantile(const std::vector<double>& sorted, double q) {
  const double position = q * static_cast<double>(sorted.size() - 1);
  const auto below = static_cast<std::size_t>(std::floor(position));
  const std::size_t above = std::min(below + 1, sorted.size() - 1);
  const double t = position - static_cast<double>(below);
  return sorted[below] * (1.0 - t) + sorted[above] * t;
}

} // namespace

double RelationCounts::precision() const {
  return ratio(true_positives, true_positives + false_positives);
}

double RelationCounts::recall() const {
  return ratio(true_positives, true_positives + false_negatives);
}

double RelationCounts::f1() const {
  return ratio(2 * true_positives, 2 * true_positives + false_positives + false_negatives);
}

RelationCounts& RelationCounts::operator+=(const RelationCounts& other) {
  true_positives += other.true_positives;
  false_positives += other.false_positives;
  false_negatives += other.false_negatives;
  return *this;
}

RelationScore& RelationScore::operator+=(const RelationScore& other) {
  for (const auto& [name, counts] : other.per_class)
    per_class[name] += counts;
  overall += other.overall;
  return *this;
}

RelationScore scoreRelations(const PairLabels& truth, const PairLabels& predicted,
                             const std::vector<std::string>& classes) {
  RelationScore score;
  for (const std::string& c : classes) {
    RelationCounts& counts = score.per_class[c];
    for (const auto& [pair, name] : predicted) {
      if (name != c)
        continue;
      const auto it = truth.find(pair);
      if (it != truth.end() && it->second == c)
        ++counts.true_positives;
      else
        ++counts.false_positives;
    }
    for (const auto& [pair, name] : truth) {
      if (name != c)
        continue;
      const auto it = predicted.find(pair);
      if (it == predicted.end() || it->second != c)
        ++counts.false_negatives;
    }
    score.overall += counts;
  }
  return score;
}

double metricValue(const RelationCounts& counts, RelationMetric metric) {
  switch (metric) {
  case RelationMetric::Precision:
    return counts.precision();
  case RelationMetric::Recall:
    return counts.recall();
  case RelationMetric::F1:
    return counts.f1();
  }
  return std::numeric_limits<double>::quiet_NaN();
}

MetricInterval bootstrapInterval(const std::vector<RelationCounts>& units, RelationMetric metric,
                                 std::size_t resamples, std::uint32_t seed, double level) {
  if (units.empty())
    throw std::runtime_error("bootstrap interval: no unit to resample");
  if (resamples == 0)
    throw std::runtime_error("bootstrap interval: the number of resamples must be positive");
  if (!(level > 0.0 && level < 1.0))
    throw std::runtime_error("bootstrap interval: the level must lie in (0, 1)");
  std::mt19937 rng(seed);
  std::uniform_int_distribution<std::size_t> pick(0, units.size() - 1);
  std::vector<double> values;
  values.reserve(resamples);
  for (std::size_t draw = 0; draw < resamples; ++draw) {
    RelationCounts sum;
    for (std::size_t k = 0; k < units.size(); ++k)
      sum += units[pick(rng)];
    const double value = metricValue(sum, metric);
    if (!std::isnan(value))
      values.push_back(value);
  }
  if (2 * values.size() < resamples) {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    return {nan, nan};
  }
  std::sort(values.begin(), values.end());
  return {quantile(values, (1.0 - level) / 2.0), quantile(values, (1.0 + level) / 2.0)};
}

} // namespace ibs
} // namespace pcl
