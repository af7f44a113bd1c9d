#include <pcl/ibs/analysis/scan_evaluation_report.h>

#include <cmath>
#include <cstdarg>
#include <cstdio>

namespace pcl {
namespace ibs {
namespace {

/** printf into a string (the table's columns are printf widths). */
std::string format(const char* fmt, ...) __attribute__((format(printf, 1, 2)));
std::string format(const char* fmt, ...) {
  va_list args;
  va_start(args, fmt);
  va_list again;
  va_copy(again, args);
  const int size = std::vsnprintf(nullptr, 0, fmt, args);
  va_end(args);
  std::string text(static_cast<std::size_t>(size > 0 ? size : 0) + 1, '\0');
  std::vsnprintf(text.data(), text.size(), fmt, again);
  va_end(again);
  text.pop_back();
  return text;
}

nlohmann::json pairJson(const Scene& scene, const DirectedPair& p) {
  return {{"reference", objectNameOf(scene, p.first)}, {"other", objectNameOf(scene, p.second)}};
}

std::string withInterval(double v, const MetricInterval& i) {
  return scanPercent(v) + " [" + scanPercent(i.low) + "," + scanPercent(i.high) + "]";
}

std::string summaryRow(const std::string& method, const std::string& what, const MetricSummary& s) {
  const auto& c = s.counts;
  return format("%-24s %-10s %4zu %4zu %4zu  %s  %s  %s\n", method.c_str(), what.c_str(),
                c.true_positives, c.false_positives, c.false_negatives,
                withInterval(c.precision(), s.intervals[0]).c_str(),
                withInterval(c.recall(), s.intervals[1]).c_str(),
                withInterval(c.f1(), s.intervals[2]).c_str());
}

} // namespace

std::string objectNameOf(const Scene& scene, std::uint32_t label) {
  for (const auto& o : scene.objects)
    if (o.label == label)
      return o.name;
  return std::to_string(label);
}

std::string scanPercent(double v) {
  if (std::isnan(v))
    return "    -";
  return format("%5.1f", 100.0 * v);
}

std::pair<std::vector<ScanMiss>, std::vector<ScanFalseClaim>>
scanMistakes(const ScanEvaluation& e, const std::string& method, const SupportClassNames& names) {
  std::vector<ScanMiss> misses;
  std::vector<ScanFalseClaim> claims;
  const PairLabels& model = e.claims.at(method);
  for (const auto& [pair, expected] : e.truth.relations) {
    if (e.truth.uncertain.count(pair))
      continue;
    const auto it = model.find(pair);
    if (it != model.end() && it->second == expected)
      continue;
    ScanMiss m{pair, expected, std::nullopt};
    if (it != model.end())
      m.predicted = it->second;
    misses.push_back(m);
  }
  for (const auto& [pair, predicted] : model) {
    if (e.truth.uncertain.count(pair) ||
        (predicted != names.on_top_of && predicted != names.supports))
      continue;
    const auto it = e.truth.relations.find(pair);
    if (it != e.truth.relations.end() && it->second == predicted)
      continue;
    claims.push_back({pair, predicted});
  }
  return {misses, claims};
}

nlohmann::json relationCountsJson(const RelationCounts& c) {
  auto number = [](double v) {
    return std::isnan(v) ? nlohmann::json(nullptr) : nlohmann::json(v);
  };
  return {{"true_positives", c.true_positives},   {"false_positives", c.false_positives},
          {"false_negatives", c.false_negatives}, {"precision", number(c.precision())},
          {"recall", number(c.recall())},         {"f1", number(c.f1())}};
}

nlohmann::json metricSummaryJson(const MetricSummary& s) {
  nlohmann::json j = relationCountsJson(s.counts);
  const char* names[] = {"precision_95", "recall_95", "f1_95"};
  for (std::size_t m = 0; m < 3; ++m)
    j[names[m]] = {s.intervals[m].low, s.intervals[m].high};
  return j;
}

nlohmann::json scanEvaluationJson(const std::string& path, const Scene& scene,
                                  const ScanEvaluation& e, const SupportClassNames& names,
                                  double seconds, double cpu_seconds) {
  const auto [mistakes, false_claims] = scanMistakes(e, scanMethods().front(), names);
  nlohmann::json misses = nlohmann::json::array(), claims = nlohmann::json::array(),
                 gated = nlohmann::json::array();
  for (const auto& miss : mistakes) {
    nlohmann::json m = pairJson(scene, miss.pair);
    m["expected"] = miss.expected;
    m["predicted"] = miss.predicted ? nlohmann::json(*miss.predicted) : nlohmann::json(nullptr);
    misses.push_back(m);
  }
  for (const auto& claim : false_claims) {
    nlohmann::json m = pairJson(scene, claim.pair);
    m["predicted"] = claim.predicted;
    claims.push_back(m);
  }
  for (const auto& g : e.gated) {
    nlohmann::json m = pairJson(scene, g.pair);
    m["from"] = g.from;
    m["to"] = g.to;
    m["gap"] = std::isfinite(g.gap) ? nlohmann::json(g.gap) : nlohmann::json(nullptr);
    m["spacing"] = g.spacing;
    gated.push_back(m);
  }
  nlohmann::json levelled = nlohmann::json::array();
  for (const auto& l : e.levelled) {
    nlohmann::json m = pairJson(scene, l.pair);
    m["from"] = l.from;
    m["to"] = l.to;
    m["rise"] = l.rise;
    m["tolerance"] = l.tolerance;
    levelled.push_back(m);
  }
  nlohmann::json rests = nlohmann::json::array();
  for (const auto& r : e.table_rests) {
    nlohmann::json m = pairJson(scene, r.pair);
    m["from"] = r.from;
    m["to"] = r.to;
    m["height"] = r.height;
    rests.push_back(m);
  }
  // What the hidden contact's row changed, beside the truth, to tell its errors apart.
  nlohmann::json hidden = nlohmann::json::array();
  for (const HiddenContactChange& c : e.hidden_changes) {
    nlohmann::json m = pairJson(scene, c.pair);
    const auto truth = e.truth.relations.find(c.pair);
    m["from"] = c.from;
    m["to"] = c.to;
    m["truth"] =
        truth == e.truth.relations.end() ? nlohmann::json(nullptr) : nlohmann::json(truth->second);
    hidden.push_back(m);
  }
  nlohmann::json scores;
  for (const auto& [method, score] : e.scores)
    scores[method] = relationCountsJson(score.overall);
  nlohmann::json truth = nlohmann::json::array();
  for (const auto& [pair, label] : e.truth.relations)
    if (label == names.on_top_of)
      truth.push_back({{"supported", objectNameOf(scene, pair.first)},
                       {"support", objectNameOf(scene, pair.second)}});
  return {{"scan", path},
          {"objects", e.objects},
          {"rests_on", truth},
          {"scores", scores},
          {"contact_gated", gated},
          {"level_rule", levelled},
          {"misses", misses},
          {"false_claims", claims},
          {"table_interlocked", e.table_interlocked},
          {"plane_contacts", e.plane_contacts},
          {"hidden_contacts", e.hidden_contacts},
          {"hidden_contact_changes", hidden},
          {"table_rests", rests},
          {"seconds", seconds},
          {"cpu_seconds", cpu_seconds}};
}

std::string scanTableHeader() {
  return format("%-14s %7s %6s %9s %9s %7s %6s %7s %7s", "scan", "objects", "truth", "model P",
                "model R", "gated", "interl", "seconds", "cpu s");
}

std::string scanTableRow(const ScanEvaluation& e, double seconds, double cpu_seconds) {
  const RelationCounts& c = e.scores.at(scanMethods().front()).overall;
  return format("%-14s %7zu %6zu %9s %9s %7zu %6zu %7.1f %7.1f", e.scan.c_str(), e.objects,
                e.truth.relations.size(), scanPercent(c.precision()).c_str(),
                scanPercent(c.recall()).c_str(), e.gated.size(), e.table_interlocked, seconds,
                cpu_seconds);
}

std::string scanMistakeLines(const Scene& scene, const ScanEvaluation& e,
                             const SupportClassNames& names) {
  const auto [misses, claims] = scanMistakes(e, scanMethods().front(), names);
  std::string lines;
  for (const auto& m : misses)
    lines +=
        format("    missed:  %s %s %s (predicted %s)\n", objectNameOf(scene, m.pair.first).c_str(),
               m.expected.c_str(), objectNameOf(scene, m.pair.second).c_str(),
               m.predicted ? m.predicted->c_str() : "nothing: no shared IBS or no descriptor");
  for (const auto& c : claims)
    lines += format("    claimed: %s %s %s (not in the truth)\n",
                    objectNameOf(scene, c.pair.first).c_str(), c.predicted.c_str(),
                    objectNameOf(scene, c.pair.second).c_str());
  return lines;
}

std::string methodSummaryTable(const std::vector<MethodSummary>& summary) {
  std::string table = format("%-24s %-10s %4s %4s %4s  %-21s  %-21s  %-21s\n", "method", "class",
                             "TP", "FP", "FN", "precision %", "recall %", "F1 %");
  for (const auto& m : summary) {
    table += summaryRow(m.method, "all", m.overall);
    for (const auto& [name, s] : m.per_class)
      table += summaryRow("", name, s);
  }
  return table;
}

nlohmann::json methodSummaryJson(const std::vector<MethodSummary>& summary) {
  nlohmann::json table = nlohmann::json::array();
  for (const auto& m : summary) {
    nlohmann::json row = {{"method", m.method}, {"overall", metricSummaryJson(m.overall)}};
    for (const auto& [name, s] : m.per_class)
      row["per_class"][name] = metricSummaryJson(s);
    table.push_back(row);
  }
  return table;
}

} // namespace ibs
} // namespace pcl
