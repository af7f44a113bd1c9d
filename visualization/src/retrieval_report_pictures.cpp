#include <pcl/ibs/scene_io.h>
#include <pcl/ibs/visualization/line_plot.h>
#include <pcl/ibs/visualization/retrieval_report_pictures.h>
#include <pcl/ibs/visualization/retrieval_strip.h>

#include <cctype>
#include <cstdio>
#include <filesystem>

namespace pcl {
namespace ibs {
namespace {

/** The 21 recall levels of RoleRetrieval::curve. */
std::vector<double> recallAxis() {
  std::vector<double> x;
  for (int k = 0; k <= 20; ++k)
    x.push_back(k / 20.0);
  return x;
}

} // namespace

std::string fileSafeRole(std::string s) {
  for (auto& c : s)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_')
      c = '_';
  return s;
}

void writeRetrievalCurves(const std::vector<MeasuredRetrieval>& measured, std::size_t role,
                          const std::string& title, const std::string& png) {
  LinePlot plot;
  plot.title = title;
  plot.x_label = "recall";
  plot.y_label = "precision";
  for (const auto& m : measured) {
    PlotSeries s;
    s.name = m.name;
    s.x = recallAxis();
    s.dashed = m.params.measure != RetrievalMeasure::IBS;
    if (role < m.roles.size()) {
      s.y = m.roles[role].curve;
    } else { // the mean over roles
      s.y.assign(21, 0.0);
      for (const auto& r : m.roles)
        for (std::size_t i = 0; i < 21; ++i)
          s.y[i] += r.curve[i] / static_cast<double>(m.roles.size());
    }
    plot.series.push_back(std::move(s));
  }
  writeLinePlot(plot, png);
}

void writeRetrievalReportCurves(const std::vector<MeasuredRetrieval>& measured,
                                const std::string& dir) {
  const std::filesystem::path folder = dir;
  const auto& roles = measured.front().roles;
  writeRetrievalCurves(measured, roles.size(), "mean over roles",
                       (folder / "pr_mean.png").string());
  for (std::size_t r = 0; r < roles.size(); ++r)
    writeRetrievalCurves(measured, r, roles[r].role,
                         (folder / ("pr_" + fileSafeRole(roles[r].role) + ".png")).string());
}

nlohmann::json writeRetrievalQueryStrips(const std::vector<SceneContexts>& database,
                                         const RoleTable& roles,
                                         const std::map<std::string, std::string>& sources,
                                         const MeasuredRetrieval& measure,
                                         const std::vector<std::string>& strip_roles,
                                         std::size_t top, const std::string& dir,
                                         std::vector<std::string>& missing) {
  nlohmann::json pictured = nlohmann::json::array();
  auto panelOf = [&](std::size_t scene, std::size_t object) {
    StripPanel p;
    p.scene = loadScene(sources.at(database[scene].name));
    p.object = database[scene].objects[object].name;
    return p;
  };
  for (const std::string& role : strip_roles) {
    const RetrievalQueryResults q = firstQueryOfRole(database, roles, role, measure.params, top);
    if (!q.found) {
      missing.push_back(role);
      continue;
    }
    std::vector<StripPanel> panels;
    StripPanel query = panelOf(q.scene, q.object);
    query.caption = "query: " + database[q.scene].name + " " + query.object + " (" + role + ")";
    panels.push_back(std::move(query));
    nlohmann::json results = nlohmann::json::array();
    for (std::size_t k = 0; k < q.results.size(); ++k) {
      const auto& r = q.results[k];
      StripPanel p = panelOf(r.scene, r.object);
      const std::string result_role = roleOf(roles, database[r.scene].name, p.object);
      p.kind = result_role == role ? StripPanel::Kind::Relevant : StripPanel::Kind::Irrelevant;
      char caption[160];
      std::snprintf(caption, sizeof caption, "%zu: %s (score %.3f)", k + 1,
                    result_role.empty() ? "no role" : result_role.c_str(), r.score);
      p.caption = caption;
      results.push_back({{"scene", database[r.scene].name},
                         {"object", p.object},
                         {"role", result_role},
                         {"score", r.score}});
      panels.push_back(std::move(p));
    }
    const std::string png =
        (std::filesystem::path(dir) / ("query_" + fileSafeRole(role) + ".png")).string();
    writeRetrievalStrip(panels, png);
    pictured.push_back({{"role", role},
                        {"measure", measure.name},
                        {"scene", database[q.scene].name},
                        {"object", database[q.scene].objects[q.object].name},
                        {"results", results},
                        {"picture", png}});
  }
  return pictured;
}

} // namespace ibs
} // namespace pcl
