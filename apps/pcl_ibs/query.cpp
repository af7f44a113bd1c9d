// pcl_ibs query: relationship-based retrieval (thesis 4.3) answered from the index alone: the
// stored profiles are read (SceneIndex::loadAll) and ranked by pcl::ibs::retrieve; no IBS is
// computed. This file parses options and writes the JSON.
#include "commands.h"
#include "json_output.h"
#include "options.h"
#include "retrieval_options.h"

#include <pcl/ibs/analysis/relation_retrieval.h>
#include <pcl/ibs/analysis/retrieval_query.h>
#include <pcl/ibs/analysis/scene_index.h>
#include <pcl/ibs/progress.h>

#include <nlohmann/json.hpp>

#include <chrono>
#include <cstdio>

namespace pcl_ibs_cli {
namespace {

const char* kUsage =
    "usage: pcl_ibs query DB --scene NAME --object NAME [options]\n\n"
    "Ranks every object of the index DB (made by 'pcl_ibs index add') by how alike its relations\n"
    "to its surroundings are to those of the query object, at increasing depth of the scenes'\n"
    "hierarchies (thesis 4.3, s_all of eq. 4.12), best first, the query itself left out. Writes\n"
    "{\"query\": {\"scene\", \"object\"}, \"measure\", \"depth\", \"results\": [{\"scene\", "
    "\"object\", \"score\"}]}.\n\n"
    "options:\n"
    "  --scene NAME            the query's scene (its file name without extension)\n"
    "  --object NAME           the query object (its name in the scene file)\n"
    "  --measure ibs|dis|box   relation similarity: IBS descriptors, or the DIS or BOX baseline\n"
    "                          (default {measure})\n"
    "  --depth D               hierarchy depths compared, d_depth of eq. 4.12 (default {depth})\n"
    "{measure_options}"
    "  --top K                 the K best only (default: every object)\n"
    "  --output R.json         write there instead of stdout\n"
    "  --overwrite             replace R.json if it exists\n"
    "  --quiet                 no timing line on stderr\n";

int query(const Options& opt) {
  if (opt.positional().size() != 1)
    throw UsageError("expected exactly one DB (see --help)");
  const std::string scene_name = opt.get("scene"), object_name = opt.get("object");
  if (scene_name.empty() || object_name.empty())
    throw UsageError("--scene and --object are required (see --help)");
  pcl::ibs::RetrievalParameters params;
  if (opt.has("measure") && !pcl::ibs::parseRetrievalMeasure(opt.get("measure"), params.measure))
    throw UsageError("--measure is ibs, dis or box, not '" + opt.get("measure") + "'");
  parseRetrievalMeasureOptions(opt, params);
  params.depth = opt.getCount("depth", params.depth, 100);
  if (params.depth < 1)
    throw UsageError("--depth must be at least 1");
  const std::size_t top = opt.getCount("top", 0);
  if (opt.has("top") && top < 1)
    throw UsageError("--top must be at least 1");
  const std::string output = opt.get("output");
  if (!output.empty())
    checkWritableOutput(output, opt.has("overwrite"));

  const auto start = std::chrono::steady_clock::now();
  const pcl::ibs::SceneIndex index(opt.positional()[0], pcl::ibs::SceneIndex::Mode::Open);
  const std::vector<pcl::ibs::SceneContexts> database = index.loadAll();
  const auto [s, o] = pcl::ibs::findIndexedObject(database, scene_name, object_name, index.path());
  const auto results =
      pcl::ibs::retrieve(database, s, o, params, pcl::ibs::featureRanges(database, params), top);
  writeJsonOutput(pcl::ibs::retrievalAnswerJson(database, s, o, params, results), output,
                  output.empty());
  if (!opt.has("quiet"))
    std::fprintf(stderr, "[pcl_ibs] query: %zu results from %zu scenes in %.1f ms\n",
                 results.size(), database.size(), pcl::ibs::millisecondsSince(start));
  return 0;
}

} // namespace

int runQuery(int argc, char** argv) {
  static const std::string usage = fillDefaults(
      kUsage, {{"measure", pcl::ibs::toString(pcl::ibs::RetrievalParameters().measure)},
               {"depth", std::to_string(pcl::ibs::RetrievalParameters().depth)},
               {"measure_options", retrievalMeasureUsage()}});
  return runCommand("query", usage, argc, argv, query);
}

} // namespace pcl_ibs_cli
