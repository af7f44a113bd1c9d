// Matching one new object to one side of an example IBS (thesis 6.4.1-6.4.2: open-space
// sampling and SCF, candidate points, geometric hashing, distance-field ICP), the step the thesis
// times at 661 s (table-chair) and 226 s (hook-bag) per object on an i7-2600. Each iteration
// matches a fresh CandidateObject, so its open space and SCF are computed, not cached. Counters:
// milliseconds per stage. The example's preparation (IBS, feature points, their SCF) is done once
// and not timed.
//   scripts/bench.sh synthesis
#include "test_paths.h"

#include <pcl/ibs/scene_io.h>
#include <pcl/ibs/synthesis/scene_synthesis.h>

#include <benchmark/benchmark.h>

#include <map>
#include <memory>

namespace {

pcl::ibs::SceneSynthesis& example(const std::string& scene) {
  static std::map<std::string, std::unique_ptr<pcl::ibs::SceneSynthesis>> cache;
  auto& s = cache[scene];
  if (!s) {
    s = std::make_unique<pcl::ibs::SceneSynthesis>();
    s->setExample(pcl::ibs::loadScene(pcl_ibs_test::sourceDir() + "/data/scenes/" + scene));
  }
  return *s;
}

/** One new mesh matched to example object `side`. */
void matchOneObject(benchmark::State& state, const std::string& scene, const std::string& side,
                    const std::string& mesh, const Eigen::Vector3f& up) {
  auto& synthesis = example(scene);
  const auto loaded = pcl::ibs::loadMesh(pcl_ibs_test::dataDir() + "/meshes/" + mesh);
  pcl::ibs::ObjectFitTimings sum;
  int accepted = 0;
  for (auto _ : state) {
    pcl::ibs::CandidateObject candidate(mesh, loaded, up);
    const pcl::ibs::ObjectFit fit = synthesis.fit(side, candidate);
    benchmark::DoNotOptimize(fit.distance_error);
    sum.open_space += fit.ms.open_space;
    sum.scf += fit.ms.scf;
    sum.candidates += fit.ms.candidates;
    sum.hashing += fit.ms.hashing;
    sum.icp += fit.ms.icp;
    accepted += fit.accepted;
  }
  const double n = static_cast<double>(state.iterations());
  state.counters["open_space_ms"] = sum.open_space / n;
  state.counters["scf_ms"] = sum.scf / n;
  state.counters["candidates_ms"] = sum.candidates / n;
  state.counters["hashing_ms"] = sum.hashing / n;
  state.counters["icp_ms"] = sum.icp / n;
  state.counters["accepted"] = accepted / n;
}

const Eigen::Vector3f kY = Eigen::Vector3f::UnitY();
BENCHMARK_CAPTURE(matchOneObject, chair_under_desk / armchair2_as_chair, "chair_under_desk.json",
                  "chair", "furniture/armchair2.obj", kY)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(matchOneObject, chair_under_desk / desk_as_desk, "chair_under_desk.json", "desk",
                  "furniture/desk.obj", kY)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(matchOneObject, bag_on_rack / bag0_10_as_bag, "bag_on_rack.json", "bag",
                  "hanging/bag0_10.obj", kY)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(matchOneObject, bag_on_rack / coatrack_as_rack, "bag_on_rack.json", "rack",
                  "household/homedecor_coatrack.obj", kY)
    ->Unit(benchmark::kMillisecond);

} // namespace

BENCHMARK_MAIN();
