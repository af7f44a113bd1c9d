#include <pcl/ibs/motion/clip_retrieval_json.h>
#include <pcl/ibs/motion/clip_retrieval_report.h>

#include <algorithm>
#include <cstdio>

namespace pcl {
namespace ibs {

const std::vector<FrameMeasure>& clipReportMeasures() {
  static const std::vector<FrameMeasure> measures = {FrameMeasure::Relation, FrameMeasure::Shape,
                                                     FrameMeasure::PosObj, FrameMeasure::Multi};
  return measures;
}

std::vector<MeasuredClipRetrieval> evaluateClipMeasures(const std::vector<DescribedClip>& database,
                                                        const MotionDistanceParameters& base,
                                                        unsigned threads) {
  std::vector<std::string> labels;
  for (const auto& c : database)
    labels.push_back(c.label);
  std::vector<MeasuredClipRetrieval> measured;
  for (const FrameMeasure m : clipReportMeasures()) {
    MotionDistanceParameters p = base;
    p.measure = m;
    MeasuredClipRetrieval row;
    row.measure = m;
    row.distances = clipDistanceMatrix(database, p, threads);
    row.scores = scoreClipRetrieval(row.distances, labels);
    measured.push_back(std::move(row));
  }
  return measured;
}

std::string clipRetrievalReportTable(const std::vector<MeasuredClipRetrieval>& measured) {
  char line[160];
  std::snprintf(line, sizeof line, "%-10s %6s  %-15s\n", "measure", "mAP", "95% interval");
  std::string table = line;
  double relation = 0.0, pos_obj = 0.0;
  for (const auto& m : measured) {
    std::snprintf(line, sizeof line, "%-10s %6.3f  [%.3f, %.3f]\n", frameMeasureName(m.measure),
                  m.scores.mean_ap, m.scores.interval.first, m.scores.interval.second);
    table += line;
    if (m.measure == FrameMeasure::Relation)
      relation = m.scores.mean_ap;
    if (m.measure == FrameMeasure::PosObj)
      pos_obj = m.scores.mean_ap;
  }
  std::snprintf(line, sizeof line, "MULTI+PFH / POS+OBJ mAP: %.2f\n",
                relation / std::max(pos_obj, 1e-12));
  return table + line;
}

nlohmann::json clipRetrievalReportJson(const std::string& database_path,
                                       const ClipRetrievalDescription& describe,
                                       const MotionDistanceParameters& base,
                                       const std::vector<DescribedClip>& database,
                                       const std::vector<MeasuredClipRetrieval>& measured) {
  nlohmann::json measures = nlohmann::json::object();
  for (const auto& m : measured)
    measures[frameMeasureName(m.measure)] = retrievalScoresJson(m.scores, m.distances);
  return {{"database", database_path},
          {"description", descriptionKey(describe)},
          {"dtw", base.dtw.normalisation == DTWParameters::Normalisation::None ? "total" : "path"},
          {"w_multi", base.relation.w_multi},
          {"w_pfh", base.relation.w_shape},
          {"clips", clipDatabaseJson(database)},
          {"measures", measures}};
}

} // namespace ibs
} // namespace pcl
