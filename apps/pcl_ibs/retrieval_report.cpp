// pcl_ibs retrieval report: how well relationship-based retrieval (thesis 4.3.4) finds objects
// of the same ground-truth role, for the IBS measure at each depth and for the DIS and BOX
// baselines, from an index alone. The evaluation is pcl::ibs::evaluateRetrieval; this file
// parses options, draws the precision-recall curves and writes the report.
#include "commands.h"
#include "options.h"
#include "retrieval_options.h"

#include <pcl/ibs/analysis/retrieval_evaluation.h>
#include <pcl/ibs/analysis/scene_index.h>
#include <pcl/ibs/scene_io.h>
#include <pcl/ibs/visualization/line_plot.h>
#include <pcl/ibs/visualization/retrieval_strip.h>

#include <nlohmann/json.hpp>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>

namespace pcl_ibs_cli {
namespace {

const char* kUsage =
    "usage: pcl_ibs retrieval report DB --roles roles.json --output DIR [options]\n\n"
    "Every object with a ground-truth role (roles.json of 'pcl_ibs dataset scenes'; the index\n"
    "never saw it) queries all other objects of the index DB; relevant = same role. For the IBS\n"
    "measure at depths 1..D and the DIS and BOX baselines (same profiles and kernel), writes\n"
    "DIR/report.json and DIR/report.md (precision at 50 % recall per role, their mean with a\n"
    "95 % bootstrap interval over roles) and precision-recall curves DIR/pr_mean.png and\n"
    "DIR/pr_<role>.png. With --strips, the queries of thesis 4.3.4 as pictures\n"
    "DIR/query_<role>.png: for each role of --strip-roles its first object (in index order)\n"
    "in its scene, then its best results by the IBS depth of highest mean precision, framed\n"
    "green when of the query's role, red when not (needs a display: run under xvfb-run).\n\n"
    "options:\n"
    "  --roles roles.json      ground truth (required)\n"
    "  --output DIR            report folder (required; refused if it holds a report, unless\n"
    "                          --overwrite)\n"
    "  --max-depth D           IBS depths 1..D (default 3)\n"
    "  --baseline-depth D      depth of the DIS and BOX baselines (default 1, the depth\n"
    "                          of the best IBS figure, so they are compared there)\n"
    "  --betti-switch          w = 1 in eq. 4.5 (Betti numbers must match)\n"
    "{measure_options}"
    "  --strips                the query pictures\n"
    "  --strip-roles R,...     their roles (default plate_on_table,lamp_on_desk,\n"
    "                          chair_at_table,desk: the thesis's plate, dispenser-like object\n"
    "                          on a counter, chair and desk)\n"
    "  --strip-results K       results per picture (default 5)\n"
    "  --overwrite             replace an earlier report in DIR\n"
    "  --quiet                 no progress on stderr\n";

struct Measured {
  std::string name; ///< "IBS d=2", "DIS", "BOX"
  pcl::ibs::RetrievalParameters params;
  std::vector<pcl::ibs::RoleRetrieval> roles;
  double mean = 0.0;
  std::pair<double, double> interval;
};

std::vector<double> recallAxis() {
  std::vector<double> x;
  for (int k = 0; k <= 20; ++k)
    x.push_back(k / 20.0);
  return x;
}

/** A file-name-safe form of a role. */
std::string fileSafe(std::string s) {
  for (auto& c : s)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_')
      c = '_';
  return s;
}

void writeCurves(const std::vector<Measured>& measured, std::size_t role, const std::string& title,
                 const std::string& png) {
  pcl::ibs::LinePlot plot;
  plot.title = title;
  plot.x_label = "recall";
  plot.y_label = "precision";
  for (const auto& m : measured) {
    pcl::ibs::PlotSeries s;
    s.name = m.name;
    s.x = recallAxis();
    s.dashed = m.params.measure != pcl::ibs::RetrievalMeasure::IBS;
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
  pcl::ibs::writeLinePlot(plot, png);
}

int report(const Options& opt) {
  if (opt.positional().size() != 2 || opt.positional()[0] != "report")
    throw UsageError("expected 'report DB' (see --help)");
  const std::string db = opt.positional()[1], roles_path = opt.get("roles"),
                    output = opt.get("output");
  if (roles_path.empty() || output.empty())
    throw UsageError("--roles and --output are required (see --help)");
  const std::size_t max_depth = opt.getCount("max-depth", 3, 16);
  const std::size_t baseline_depth = opt.getCount("baseline-depth", 1, 16);
  if (max_depth == 0 || baseline_depth == 0)
    throw UsageError("--max-depth and --baseline-depth must be at least 1");
  const std::filesystem::path dir(output);
  if (std::filesystem::exists(dir / "report.json") && !opt.has("overwrite"))
    throw UsageError("'" + output + "' already holds a report (give --overwrite to replace it)");
  const pcl::ibs::RoleTable roles = pcl::ibs::readRoleTable(roles_path);
  const pcl::ibs::SceneIndex index(db, pcl::ibs::SceneIndex::Mode::Open);
  const std::vector<pcl::ibs::SceneContexts> database = index.loadAll();
  std::size_t with_role = 0;
  for (const auto& scene : database) {
    const auto it = roles.find(scene.name);
    if (it != roles.end())
      for (const auto& o : scene.objects)
        with_role += it->second.count(o.name);
  }
  if (with_role == 0)
    throw std::runtime_error("no object of '" + db + "' has a role in '" + roles_path +
                             "' (is it the roles file of these scenes?)");
  std::filesystem::create_directories(dir);

  pcl::ibs::RetrievalParameters common;
  parseRetrievalMeasureOptions(opt, common); // the same kernel for the IBS and the baselines
  common.betti_switch = opt.has("betti-switch") ? 1 : 0;
  std::vector<Measured> measured;
  for (std::size_t d = 1; d <= max_depth; ++d) {
    Measured m;
    m.params = common;
    m.name = "IBS d=" + std::to_string(d);
    m.params.depth = d;
    measured.push_back(m);
  }
  for (const auto measure : {pcl::ibs::RetrievalMeasure::DIS, pcl::ibs::RetrievalMeasure::Box}) {
    Measured m;
    m.params = common;
    m.name = measure == pcl::ibs::RetrievalMeasure::DIS ? "DIS" : "BOX";
    m.params.measure = measure;
    m.params.depth = baseline_depth;
    measured.push_back(m);
  }
  for (auto& m : measured) {
    m.roles = pcl::ibs::evaluateRetrieval(database, roles, m.params);
    m.mean = pcl::ibs::meanPrecisionAtHalf(m.roles);
    m.interval = pcl::ibs::meanPrecisionInterval(m.roles);
    if (!opt.has("quiet"))
      std::fprintf(stderr,
                   "[pcl_ibs] %-8s precision at 50%% recall %.3f [%.3f, %.3f] over %zu roles\n",
                   m.name.c_str(), m.mean, m.interval.first, m.interval.second, m.roles.size());
  }

  // report.json and report.md: one row per role, one column per measure.
  nlohmann::json j_measures = nlohmann::json::array();
  for (const auto& m : measured) {
    nlohmann::json per_role = nlohmann::json::object();
    for (const auto& r : m.roles)
      per_role[r.role] = {{"queries", r.queries},
                          {"precision_at_50_recall", r.precision_at_half},
                          {"curve", r.curve}};
    j_measures.push_back({{"measure", m.name},
                          {"depth", m.params.depth},
                          {"kernel_power", m.params.kernel_power},
                          {"weights", pcl::ibs::toString(m.params.weighting)},
                          {"kernel", pcl::ibs::toString(m.params.kernel)},
                          {"pfh", m.params.shape_deviation ? "full" : "mean"},
                          {"direction", pcl::ibs::toString(m.params.direction_distance)},
                          {"context_weight", m.params.context_weight},
                          {"mean_precision_at_50_recall", m.mean},
                          {"interval_95", {m.interval.first, m.interval.second}},
                          {"roles", per_role}});
  }
  std::ofstream json((dir / "report.json").string());
  json << nlohmann::json({{"index", db},
                          {"roles", roles_path},
                          {"scenes", database.size()},
                          {"objects_with_role", with_role},
                          {"criterion", "relevant = same role; interpolated precision at 50 % "
                                        "recall, mean over a role's queries, then over roles"},
                          {"measures", j_measures}})
              .dump(1)
       << "\n";
  std::ofstream md((dir / "report.md").string());
  md << "| role | queries |";
  for (const auto& m : measured)
    md << " " << m.name << " |";
  md << "\n|---|---|";
  for (std::size_t k = 0; k < measured.size(); ++k)
    md << "---|";
  md << "\n";
  char cell[64];
  for (std::size_t r = 0; r < measured.front().roles.size(); ++r) {
    md << "| " << measured.front().roles[r].role << " | " << measured.front().roles[r].queries
       << " |";
    for (const auto& m : measured) {
      std::snprintf(cell, sizeof cell, " %.2f |", m.roles[r].precision_at_half);
      md << cell;
    }
    md << "\n";
  }
  md << "| **mean (95 % interval)** | |";
  for (const auto& m : measured) {
    std::snprintf(cell, sizeof cell, " **%.2f** (%.2f-%.2f) |", m.mean, m.interval.first,
                  m.interval.second);
    md << cell;
  }
  md << "\n";
  if (!json || !md)
    throw std::runtime_error("cannot write the report into '" + output + "'");

  if (opt.has("strips")) {
    // The IBS depth of highest mean precision answers the pictured queries.
    const Measured* best = &measured.front();
    for (const auto& m : measured)
      if (m.params.measure == pcl::ibs::RetrievalMeasure::IBS && m.mean > best->mean)
        best = &m;
    std::map<std::string, std::string> sources;
    for (const auto& s : index.list())
      sources[s.name] = s.source;
    const std::size_t top = opt.getCount("strip-results", 5, 20);
    const std::string role_list =
        opt.has("strip-roles") ? opt.get("strip-roles")
                               : std::string("plate_on_table,lamp_on_desk,chair_at_table,desk");
    nlohmann::json pictured = nlohmann::json::array();
    std::stringstream roles_in(role_list);
    for (std::string role; std::getline(roles_in, role, ',');) {
      const pcl::ibs::RetrievalQueryResults q =
          pcl::ibs::firstQueryOfRole(database, roles, role, best->params, top);
      if (!q.found) {
        std::fprintf(stderr, "[pcl_ibs] no object of role '%s' to picture\n", role.c_str());
        continue;
      }
      std::vector<pcl::ibs::StripPanel> panels;
      auto panelOf = [&](std::size_t scene, std::size_t object) {
        const std::string& name = database[scene].name;
        pcl::ibs::StripPanel p;
        p.scene = pcl::ibs::loadScene(sources.at(name));
        p.object = database[scene].objects[object].name;
        return p;
      };
      pcl::ibs::StripPanel query = panelOf(q.scene, q.object);
      query.caption = "query: " + database[q.scene].name + " " + query.object + " (" + role + ")";
      panels.push_back(std::move(query));
      nlohmann::json results = nlohmann::json::array();
      for (std::size_t k = 0; k < q.results.size(); ++k) {
        const auto& r = q.results[k];
        pcl::ibs::StripPanel p = panelOf(r.scene, r.object);
        const std::string result_role = pcl::ibs::roleOf(roles, database[r.scene].name, p.object);
        p.kind = result_role == role ? pcl::ibs::StripPanel::Kind::Relevant
                                     : pcl::ibs::StripPanel::Kind::Irrelevant;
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
      const std::string png = (dir / ("query_" + fileSafe(role) + ".png")).string();
      pcl::ibs::writeRetrievalStrip(panels, png);
      pictured.push_back({{"role", role},
                          {"measure", best->name},
                          {"scene", database[q.scene].name},
                          {"object", database[q.scene].objects[q.object].name},
                          {"results", results},
                          {"picture", png}});
    }
    std::ofstream queries((dir / "queries.json").string());
    queries << pictured.dump(1) << "\n";
  }
  writeCurves(measured, measured.front().roles.size(), "mean over roles",
              (dir / "pr_mean.png").string());
  for (std::size_t r = 0; r < measured.front().roles.size(); ++r)
    writeCurves(measured, r, measured.front().roles[r].role,
                (dir / ("pr_" + fileSafe(measured.front().roles[r].role) + ".png")).string());
  return 0;
}

} // namespace

int runRetrieval(int argc, char** argv) {
  static const std::string usage =
      fillDefaults(kUsage, {{"measure_options", retrievalMeasureUsage()}});
  return runCommand("retrieval", usage.c_str(), argc, argv,
                    withRetrievalMeasureOptions({"roles", "output", "max-depth", "baseline-depth",
                                                 "strip-roles", "strip-results"}),
                    {"betti-switch", "overwrite", "quiet", "strips"}, report);
}

} // namespace pcl_ibs_cli
