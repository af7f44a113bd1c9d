// pcl_ibs index add|list: the retrieval index (thesis 4.3) in one SQLite file. The pipeline is
// pcl::ibs::indexScenes (analysis/scene_index.h), under mpirun indexScenesDistributed over
// MPI's ranks (analysis/distributed_index.h); this file parses options and prints outcomes.
#include "commands.h"
#include "hierarchy_options.h"
#include "mpi_world.h"
#include "options.h"
#include "scene_pipeline.h"

#include <pcl/ibs/analysis/distributed_index.h>
#include <pcl/ibs/analysis/index_run_report.h>
#include <pcl/ibs/analysis/scene_index.h>
#include <pcl/ibs/progress.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <set>

namespace pcl_ibs_cli {
namespace {

using pcl::ibs::IndexOutcome;
using pcl::ibs::PreparedScene;

const char* kUsage =
    "usage: pcl_ibs index add DB SCENE... [options]\n"
    "       pcl_ibs index list DB\n\n"
    "add: describes each scene (IBS, hierarchy, the profiles retrieval compares)\n"
    "and stores it in the SQLite file DB (created if missing), one transaction a\n"
    "scene: a scene already indexed with the same files (content hash of the\n"
    "scene and its meshes) is skipped, a changed one replaced, and a scene that\n"
    "fails is reported while the others go on (exit 1 if any failed). Under\n"
    "mpirun the scenes are shared out across the ranks; rank 0 writes DB.\n"
    "list: one line a scene: its name and its number of objects.\n\n"
    "add options:\n"
    "  --tau T                 grouping threshold of the hierarchy (default {tau})\n"
    "  --contact-spacings K    contact distance in sample spacings (default "
    "{contact_spacings})\n"
    "  --closeness sum|min     R_ratio(x, y) + R_ratio(y, x) (eq. 4.1, default) or twice\n"
    "                          the smaller\n"
    "  --partner-ratio R       a pair joins only if at least R x each one's closest\n"
    "                          partner's closeness (default {partner_ratio}; 0: the thesis)\n"
    "  --commitments contacts|all  while some nodes touch, R_ratio among the nodes each\n"
    "                          touches (default) or over all its IBS (the thesis)\n"
    "  --distance-range reference|pair  distance histogram over 0.5 x the diagonal of\n"
    "                          the reference community (default {distance_range}) or of\n"
    "                          both (thesis 3.4.3)\n"
    "  --importance-range reference|pair  D of the importance weights (eq. 3.3) from\n"
    "                          the reference community's diagonal or both communities'\n"
    "                          (default {importance_range})\n"
    "  --local-profile siblings|neighbours  depth-1 profile: the relations with the\n"
    "                          communities that joined the object first (fig. 4.5) or\n"
    "                          with every neighbour object (eq. 4.9 at level 1; default\n"
    "                          {local_profile})\n"
    "  --max-depth D           profiles kept to this depth (default {max_depth})\n"
    "  --threads N             relations described in parallel (default 0 = all "
    "cores)\n"
    "  --force                 recompute scenes even when already indexed\n"
    "%s";

/** --NAME reference|pair into `from_reference` (unchanged when the option is not given). */
void readReferenceOrPair(const Options& opt, const std::string& name, bool& from_reference) {
  const std::string value = opt.get(name, from_reference ? "reference" : "pair");
  if (value != "reference" && value != "pair")
    throw UsageError("--" + name + " must be reference or pair, not '" + value + "'");
  from_reference = value == "reference";
}

pcl::ibs::IndexParameters indexParameters(const Options& opt) {
  pcl::ibs::IndexParameters params;
  // The index loads labelled scenes as they are (scene_index_run.cpp): nothing is segmented.
  if (opt.has("split-touching"))
    throw UsageError("--split-touching does not apply to 'index' (its scenes are not segmented)");
  params.load = parseLoadOptions(opt);
  auto& hierarchy = params.contexts.hierarchy;
  // The options given, over the hierarchy's own defaults (what the usage states), as
  // `pcl_ibs hierarchy` does; not over the scene commands' defaults.
  applySceneOptions(opt, hierarchy.description.sampling, hierarchy.description.ibs);
  applyHierarchyOptions(opt, hierarchy);
  auto& relation = hierarchy.description.relation;
  readReferenceOrPair(opt, "distance-range", relation.distance_from_reference);
  readReferenceOrPair(opt, "importance-range", relation.importance_from_reference);
  if (opt.has("local-profile") &&
      !pcl::ibs::parseLocalProfile(opt.get("local-profile"), params.contexts.local_profile))
    throw UsageError("--local-profile must be siblings or neighbours, not '" +
                     opt.get("local-profile") + "'");
  params.contexts.max_depth = opt.getCount("max-depth", params.contexts.max_depth, 100);
  if (params.contexts.max_depth < 1)
    throw UsageError("--max-depth must be at least 1");
  params.contexts.threads = static_cast<unsigned>(opt.getCount("threads", 0, 1024));
  params.force = opt.has("force");
  return params;
}

void printOutcome(const IndexOutcome& o, bool quiet, int rank = -1) {
  if (!quiet)
    std::fprintf(stderr, "[pcl_ibs] %s\n", pcl::ibs::indexOutcomeLine(o, rank).c_str());
}

/** The run's summary on stderr and, if any scene failed, the one error line (thrown). */
int finish(const pcl::ibs::IndexRun& run, double ms, bool quiet) {
  if (!quiet)
    for (const std::string& line : pcl::ibs::indexRunSummary(run, ms))
      std::fprintf(stderr, "[pcl_ibs] %s\n", line.c_str());
  if (run.failed == 0)
    return 0;
  throw std::runtime_error(pcl::ibs::indexRunFailure(run));
}

int add(const Options& opt) {
  const auto& args = opt.positional();
  if (args.size() < 2)
    throw UsageError("expected DB and at least one SCENE (see --help)");
  const pcl::ibs::IndexParameters params = indexParameters(opt);
  const std::vector<std::string> paths(args.begin() + 1, args.end());
  const bool quiet = opt.has("quiet");
  MpiWorld world;
  const auto start = std::chrono::steady_clock::now();
  if (world.size() > 1) { // under mpirun: rank 0 writes DB, the others prepare scenes for it
    const pcl::ibs::IndexRun run = pcl::ibs::indexScenesDistributed(
        world, args[0], paths, params,
        [quiet](const IndexOutcome& o, int rank) { printOutcome(o, quiet, rank); });
    return world.rank() == 0 ? finish(run, pcl::ibs::millisecondsSince(start), quiet) : 0;
  }
  pcl::ibs::SceneIndex index(args[0], pcl::ibs::SceneIndex::Mode::Create);
  const pcl::ibs::IndexRun run = pcl::ibs::indexScenes(
      index, paths, params, [quiet](const IndexOutcome& o) { printOutcome(o, quiet); });
  return finish(run, pcl::ibs::millisecondsSince(start), quiet);
}

int list(const Options& opt) {
  opt.requireOnly({}, "index list");
  if (opt.positional().size() != 1)
    throw UsageError("expected exactly one DB (see --help)");
  const pcl::ibs::SceneIndex index(opt.positional()[0], pcl::ibs::SceneIndex::Mode::Open);
  for (const auto& s : index.list())
    std::printf("%s %zu\n", s.name.c_str(), s.objects);
  return std::fflush(stdout) == 0 ? 0 : 1;
}

} // namespace

int runIndex(int argc, char** argv) {
  const pcl::ibs::RelationParameters relation =
      pcl::ibs::SceneContextParameters().hierarchy.description.relation;
  static const std::string usage = fillDefaults(
      sceneUsage(kUsage, false, pcl::ibs::PairDescriptionParameters().sceneIBS()),
      {{"tau", std::to_string(pcl::ibs::SceneHierarchyParameters().tau)},
       {"contact_spacings", std::to_string(pcl::ibs::InteractionParameters().contact_spacings)},
       {"max_depth", std::to_string(pcl::ibs::SceneContextParameters().max_depth)},
       {"local_profile", pcl::ibs::toString(pcl::ibs::SceneContextParameters().local_profile)},
       {"partner_ratio",
        std::to_string(pcl::ibs::SceneContextParameters().hierarchy.partner_ratio)},
       {"distance_range", relation.distance_from_reference ? "reference" : "pair"},
       {"importance_range", relation.importance_from_reference ? "reference" : "pair"}});
  const std::string sub = argc > 1 ? argv[1] : "";
  if (sub == "list")
    return runCommand("index list", usage, argc - 1, argv + 1, list);
  if (sub == "add") {
    // Under mpirun rank 0 speaks for every rank: the others' stderr (the same usage errors,
    // library diagnostics) would only repeat it.
    if (MpiWorld::launchedByMpirun() && std::getenv("OMPI_COMM_WORLD_RANK") &&
        std::strcmp(std::getenv("OMPI_COMM_WORLD_RANK"), "0") != 0)
      std::freopen("/dev/null", "w", stderr);
    return runCommand("index add", usage, argc - 1, argv + 1, add);
  }
  if (sub == "--help" || sub == "-h") {
    std::fputs(usage.c_str(), stdout);
    return 0;
  }
  std::fprintf(stderr, "pcl_ibs index: error: expected 'add' or 'list'%s (see --help)\n",
               sub.empty() ? "" : (", not '" + sub + "'").c_str());
  return 2;
}

} // namespace pcl_ibs_cli
