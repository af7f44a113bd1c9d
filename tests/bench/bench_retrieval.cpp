// Scene hierarchy and retrieval (thesis 4.2-4.3) on a generated room of 50 objects: the
// hierarchy (interaction matrices + Algorithm 1) and the profiles (community relations) against
// the scene's IBS they are read from, measured in the same run; and one query against 10, 100 and
// 1,000 indexed scenes (copies of the room's profiles, as an index holds them), the goal
// being under 100 ms at 1,000. The room is generated (seed 3, 50 objects) and its IBS computed
// once (timed once: it takes tens of seconds).
//   scripts/bench.sh retrieval
#include "median_reporter.h"
#include "scratch_dir.h"
#include "test_paths.h"

#include <pcl/ibs/analysis/relation_retrieval.h>
#include <pcl/ibs/analysis/scene_contexts.h>
#include <pcl/ibs/analysis/scene_hierarchy.h>
#include <pcl/ibs/generators/scene_dataset.h>
#include <pcl/ibs/scene_io.h>

#include <benchmark/benchmark.h>

#include <cstdio>
#include <memory>

namespace {

struct Room {
  pcl::ibs::Scene scene;
  pcl::ibs::SceneHierarchyResult hierarchy;
  pcl::ibs::SceneContexts contexts;
};

pcl::ibs::SceneHierarchyParameters hierarchyParameters() { return {}; }

/** The generated room, loaded back as a user would, with its IBS. */
Room& room() {
  static std::unique_ptr<Room> r;
  if (!r) {
    r = std::make_unique<Room>();
    pcl_ibs_test::ScratchDir dir("bench_retrieval");
    pcl::ibs::SceneDatasetParameters p;
    p.count = 1;
    p.seed = 3;
    p.min_objects = p.max_objects = 50;
    // The room the speed figures of docs/hierarchy_and_retrieval.md were measured on (the
    // earlier generator's sizes): the benchmark times the same scene as before.
    p.furniture_sizes = pcl::ibs::FurnitureSizes::Narrow;
    p.mesh_axes_file = pcl_ibs_test::sourceDir() + "/data/mesh_axes.json";
    p.mesh_dir = pcl::ibs::meshFolderOf(p.mesh_axes_file);
    const pcl::ibs::SceneDataset data = pcl::ibs::generateScenes(p);
    pcl::ibs::writeSceneDataset(data, dir.path().string(), false);
    r->scene = pcl::ibs::loadScene((dir.path() / (data.scenes[0].id + ".json")).string());
    pcl::ibs::SceneHierarchy builder;
    builder.setParameters(hierarchyParameters());
    r->hierarchy = builder.compute(r->scene);
    r->contexts = pcl::ibs::describeContexts(r->scene, r->hierarchy, "room", {});
  }
  return *r;
}

void SceneIBS(benchmark::State& state) {
  const pcl::ibs::Scene& scene = room().scene;
  for (auto _ : state) {
    const auto ibs = pcl::ibs::computeSceneIBS(scene, hierarchyParameters().description.sceneIBS());
    benchmark::DoNotOptimize(ibs.surface);
  }
  state.counters["objects"] = static_cast<double>(scene.objects.size());
}
BENCHMARK(SceneIBS)->Unit(benchmark::kMillisecond)->Iterations(1);

void Hierarchy(benchmark::State& state) {
  const auto& r = room().hierarchy;
  const auto ibs = std::make_shared<const pcl::ibs::IBSMesh>(r.ibs.surface->getIBS());
  std::size_t levels = 0;
  for (auto _ : state) {
    const auto in = pcl::ibs::measureInteractions(ibs, r.ibs.surface->getSamples());
    levels = pcl::ibs::buildHierarchy(in).levels.size();
  }
  state.counters["levels"] = static_cast<double>(levels);
}
BENCHMARK(Hierarchy)->Unit(benchmark::kMillisecond);

void Profiles(benchmark::State& state) {
  const Room& r = room();
  std::size_t relations = 0;
  for (auto _ : state)
    relations = pcl::ibs::describeContexts(r.scene, r.hierarchy, "room", {}).relations.size();
  state.counters["relations"] = static_cast<double>(relations);
}
BENCHMARK(Profiles)->Unit(benchmark::kMillisecond)->Iterations(1);

void Query(benchmark::State& state) {
  std::vector<pcl::ibs::SceneContexts> database(static_cast<std::size_t>(state.range(0)),
                                                room().contexts);
  for (std::size_t s = 0; s < database.size(); ++s)
    database[s].name = "room_" + std::to_string(s);
  const auto ranges = pcl::ibs::featureRanges(database);
  const pcl::ibs::RetrievalParameters params;
  for (auto _ : state)
    benchmark::DoNotOptimize(pcl::ibs::retrieve(database, 0, 0, params, ranges, 10));
  state.counters["objects"] =
      static_cast<double>(database.size() * room().contexts.objects.size());
}
BENCHMARK(Query)->Arg(10)->Arg(100)->Arg(1000)->Unit(benchmark::kMillisecond);

} // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  pcl_ibs_bench::MedianReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  benchmark::Shutdown();
  const auto* ibs = reporter.find("SceneIBS/iterations:1");
  const auto* hierarchy = reporter.find("Hierarchy");
  const auto* profiles = reporter.find("Profiles/iterations:1");
  if (ibs && hierarchy && profiles)
    std::printf("\n%s; the scene's IBS %.0f ms: hierarchy / IBS = %.3f, profiles / IBS = %.3f\n",
                reporter.statistic(), ibs->ms, hierarchy->ms / ibs->ms, profiles->ms / ibs->ms);
  for (const char* n : {"Query/10", "Query/100", "Query/1000"})
    if (const auto* q = reporter.find(n))
      std::printf("%s: %.1f ms (%.3f ms a scene)\n", n, q->ms,
                  q->ms / std::stod(std::string(n).substr(6)));
  return 0;
}
