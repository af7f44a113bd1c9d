#include <pcl/ibs/motion/clip_retrieval_json.h>

namespace pcl {
namespace ibs {

nlohmann::json clipRankingJson(const std::string& query_path, FrameMeasure measure,
                               const std::vector<ClipMatch>& matches,
                               const std::vector<DescribedClip>& database) {
  nlohmann::json results = nlohmann::json::array();
  for (const auto& m : matches)
    results.push_back({{"clip", database[m.index].clip}, {"distance", m.distance}});
  return {{"query", query_path}, {"measure", frameMeasureName(measure)}, {"results", results}};
}

nlohmann::json clipDatabaseJson(const std::vector<DescribedClip>& database) {
  nlohmann::json clips = nlohmann::json::array();
  for (const auto& c : database)
    clips.push_back({{"clip", c.clip},
                     {"class", c.label},
                     {"keyframes", c.keyframes.size()},
                     {"frames", c.frames.size()}});
  return clips;
}

nlohmann::json retrievalScoresJson(const RetrievalScores& scores,
                                   const Eigen::MatrixXd& distances) {
  nlohmann::json classes = nlohmann::json::object();
  for (const auto& c : scores.classes)
    classes[c.label] = {{"queries", c.queries}, {"mean_ap", c.mean_ap}, {"curve", c.curve}};
  nlohmann::json matrix = nlohmann::json::array();
  for (Eigen::Index i = 0; i < distances.rows(); ++i)
    matrix.push_back(
        std::vector<double>(distances.row(i).data(), distances.row(i).data() + distances.cols()));
  return {{"mean_ap", scores.mean_ap},
          {"interval_95", {scores.interval.first, scores.interval.second}},
          {"classes", classes},
          {"average_precision", scores.average_precision},
          {"distances", matrix}};
}

} // namespace ibs
} // namespace pcl
