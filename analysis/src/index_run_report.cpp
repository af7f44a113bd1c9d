#include <pcl/ibs/analysis/index_run_report.h>

#include <cmath>
#include <cstdio>

namespace pcl {
namespace ibs {

const char* indexStatusText(PreparedScene::Status status) {
  switch (status) {
  case PreparedScene::Status::Computed:
    return "added";
  case PreparedScene::Status::Skipped:
    return "skipped";
  case PreparedScene::Status::Failed:
    return "failed";
  }
  return "?";
}

std::string gammaText(double mean, double minimum) {
  if (std::isnan(mean))
    return "undefined";
  char text[64];
  std::snprintf(text, sizeof text, "%.3f (lowest %.3f)", mean, minimum);
  return text;
}

std::string indexOutcomeLine(const IndexOutcome& o, int rank) {
  std::string detail;
  if (o.status == PreparedScene::Status::Computed)
    detail = std::to_string(o.objects) + " objects, " + std::to_string(o.relations) +
             " relations, " + std::to_string(static_cast<long>(o.compute_ms)) + " ms + " +
             std::to_string(static_cast<long>(o.write_ms)) + " ms write, gamma over tau " +
             gammaText(o.stability.mean, o.stability.minimum);
  else if (o.status == PreparedScene::Status::Skipped)
    detail = "already indexed with the same content and parameters";
  else
    detail = "the reason is on the last line";
  if (rank >= 0)
    detail += ", rank " + std::to_string(rank);
  char status[16];
  std::snprintf(status, sizeof status, "%-8s", indexStatusText(o.status));
  return std::string("index ") + status + " " + o.name + " (" + detail + ")";
}

std::vector<std::string> indexRunSummary(const IndexRun& run, double ms) {
  char text[160];
  std::snprintf(text, sizeof text, "index: %zu added, %zu skipped, %zu failed in %.1f s", run.added,
                run.skipped, run.failed, ms / 1000.0);
  std::vector<std::string> summary = {text};
  const RunStability s = runStability(run);
  if (s.scenes > 0)
    summary.push_back("index: gamma over tau 0.1 ... 0.5 of the " + std::to_string(s.scenes) +
                      " scenes added: mean " + gammaText(s.mean, s.minimum) + " over " +
                      std::to_string(s.defined) + " defined (thesis: 0.989 / 0.779)");
  return summary;
}

std::string indexRunFailure(const IndexRun& run) {
  if (run.failed == 0)
    return "";
  std::string line = std::to_string(run.failed) + " of " + std::to_string(run.scenes.size()) +
                     " scenes failed (the others are indexed):";
  for (const auto& o : run.scenes)
    if (o.status == PreparedScene::Status::Failed)
      line +=
          " " + (o.error.find(o.path) == std::string::npos ? o.path + ": " : "") + o.error + ";";
  line.pop_back();
  return line;
}

} // namespace ibs
} // namespace pcl
