// pcl_ibs retrieval report: how well relationship-based retrieval (thesis 4.3.4) finds objects
// of the same ground-truth role, for the IBS measure at each depth and for the DIS and BOX
// baselines, from an index alone. The evaluation is pcl::ibs::evaluateRetrieval; this file
// parses options, draws the precision-recall curves and writes the report.
#include "commands.h"
#include "json_output.h"
#include "options.h"
#include "retrieval_options.h"

#include <pcl/ibs/analysis/retrieval_report.h>
#include <pcl/ibs/analysis/scene_index.h>
#include <pcl/ibs/visualization/retrieval_report_pictures.h>

#include <nlohmann/json.hpp>

#include <cstdio>
#include <filesystem>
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
  const std::size_t with_role = pcl::ibs::objectsWithRole(database, roles);
  if (with_role == 0)
    throw std::runtime_error("no object of '" + db + "' has a role in '" + roles_path +
                             "' (is it the roles file of these scenes?)");
  std::filesystem::create_directories(dir);

  pcl::ibs::RetrievalParameters common;
  parseRetrievalMeasureOptions(opt, common); // the same kernel for the IBS and the baselines
  common.betti_switch = opt.has("betti-switch") ? 1 : 0;
  const bool quiet = opt.has("quiet");
  const std::vector<pcl::ibs::MeasuredRetrieval> measured = pcl::ibs::evaluateRetrievalMeasures(
      database, roles, common, max_depth, baseline_depth,
      [quiet](const pcl::ibs::MeasuredRetrieval& m) {
        if (!quiet)
          std::fprintf(stderr,
                       "[pcl_ibs] %-8s precision at 50%% recall %.3f [%.3f, %.3f] over %zu roles\n",
                       m.name.c_str(), m.mean, m.interval.first, m.interval.second, m.roles.size());
      });
  writeJsonFile(pcl::ibs::retrievalReportJson(db, roles_path, database.size(), with_role, measured),
                (dir / "report.json").string());
  writeTextFile(pcl::ibs::retrievalReportMarkdown(measured), (dir / "report.md").string());

  if (opt.has("strips")) {
    std::map<std::string, std::string> sources;
    for (const auto& s : index.list())
      sources[s.name] = s.source;
    const std::size_t top = opt.getCount("strip-results", 5, 20);
    std::vector<std::string> strip_roles;
    std::stringstream roles_in(
        opt.has("strip-roles") ? opt.get("strip-roles")
                               : std::string("plate_on_table,lamp_on_desk,chair_at_table,desk"));
    for (std::string role; std::getline(roles_in, role, ',');)
      strip_roles.push_back(role);
    std::vector<std::string> missing;
    // The IBS depth of highest mean precision answers the pictured queries.
    const nlohmann::json pictured = pcl::ibs::writeRetrievalQueryStrips(
        database, roles, sources, pcl::ibs::bestIBSMeasure(measured), strip_roles, top,
        dir.string(), missing);
    for (const auto& role : missing)
      std::fprintf(stderr, "[pcl_ibs] no object of role '%s' to picture\n", role.c_str());
    writeJsonFile(pictured, (dir / "queries.json").string());
  }
  pcl::ibs::writeRetrievalReportCurves(measured, dir.string());
  return 0;
}

} // namespace

int runRetrieval(int argc, char** argv) {
  static const std::string usage =
      fillDefaults(kUsage, {{"measure_options", retrievalMeasureUsage()}});
  return runCommand("retrieval", usage, argc, argv, report);
}

} // namespace pcl_ibs_cli
