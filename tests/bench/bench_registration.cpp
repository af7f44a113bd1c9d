// Geometric hashing (pcl::ibs::GeometricHashingRegistration) on 200 target points against the
// brute-force baseline issue 11 names, RANSAC on triplets of feature-compatible points
// (triplet_ransac.h), on the same problems in the same run. The problem is the synthesis use:
// a source of ~200 or ~2000 points, part of the target's shape under an unknown similarity, with
// outliers and a feature per point: makeBunnyTrial, the problem of test_geometric_hashing (the
// bunny, 70 % overlap, 0.3 % noise, 20 % outliers, scale 0.5-2, FPFH), 10 seeded problems per
// source size. One benchmark iteration solves all 10, from the clouds and their features (hash
// table, compatibility table and kd-tree built inside the timing); the summary gives the time per
// problem, the success rate (placement error under 2.5 % of the diameter against the known
// similarity) and the ratio baseline / geometric hashing of the medians of this run. Geometric
// hashing runs twice: at its defaults, and verifying 32 basis pairs instead of 8, which the
// dense sources need (BM_GeometricHashing says why).
//   scripts/bench.sh registration
#include "median_reporter.h"
#include "triplet_ransac.h"

#include <pcl/ibs/registration/geometric_hashing.h>

#include "registration_fixtures.h"

#include <benchmark/benchmark.h>

#include <cstddef>
#include <cstdio>
#include <map>
#include <string>
#include <vector>

namespace {

using Cloud = pcl::PointCloud<pcl::PointXYZ>;
using Registration = pcl::ibs::GeometricHashingRegistration<pcl::PointXYZ, pcl::PointXYZ>;
using pcl_ibs_test::BunnyTrial;

constexpr int kProblems = 10;
constexpr unsigned kFirstSeed = 1000; // test_geometric_hashing uses seeds below 200
/// Success: the test's measure (RMS placement error of the source's surface points against the
/// known similarity), under this fraction of the target's diameter.
constexpr double kSuccessError = 0.025;
const std::vector<long> kSourceSamples = {220, 2200}; // ~190 and ~1900 source points
constexpr long kMoreVerified = 32; // a second run of geometric hashing: see BM_GeometricHashing

/** The problems for a source sampling size, built once (building them is not measured). */
const std::vector<BunnyTrial>& problems(long source_samples) {
  static std::map<long, std::vector<BunnyTrial>> cache;
  auto& trials = cache[source_samples];
  if (trials.empty())
    for (int k = 0; k < kProblems; ++k)
      trials.push_back(
          pcl_ibs_test::makeBunnyTrial(kFirstSeed + k, static_cast<std::size_t>(source_samples)));
  return trials;
}

std::vector<Eigen::Vector3f> positionsOf(const Cloud& cloud) {
  std::vector<Eigen::Vector3f> out;
  for (const auto& p : cloud)
    out.push_back(p.getVector3fMap());
  return out;
}

/** What one method did on the problems of one iteration (the same in every iteration: seeded). */
struct Tally {
  int succeeded = 0;
  double inliers = 0, iterations = 0, scored = 0, capped = 0;

  void add(const BunnyTrial& trial, bool found, const Eigen::Matrix4f& transform,
           std::size_t inlier_count) {
    succeeded +=
        found && pcl_ibs_test::placementError(trial, transform) < kSuccessError * trial.diameter;
    inliers += static_cast<double>(inlier_count);
  }
};

void setCounters(benchmark::State& st, const std::vector<BunnyTrial>& trials, const Tally& tally) {
  double source_points = 0;
  for (const auto& trial : trials)
    source_points += static_cast<double>(trial.source->size());
  st.counters["source_pts"] = source_points / kProblems;
  st.counters["success"] = static_cast<double>(tally.succeeded) / kProblems;
  st.counters["inliers"] = tally.inliers / kProblems;
  st.counters["iterations"] = tally.iterations / kProblems;
}

/** The library at its defaults, except the feature threshold (FPFH has no natural scale; the
 * one measured for these clouds, as the test uses) and, when range(1) is not 0, the number of
 * best-voted basis pairs verified (default 8): with a source 10 times denser than the target,
 * bases of 3 nearby source points rarely have a target twin, the right pair gets only 5-15 votes
 * and is often not among the best 8 (5 of these 10 problems fail at the default, 9 of 10 with
 * 32, measured on the ~1900-point sources). Iterations: source bases voted with. */
void BM_GeometricHashing(benchmark::State& st) {
  const auto& trials = problems(st.range(0));
  Tally tally;
  for (auto _ : st) {
    tally = Tally();
    for (const auto& trial : trials) {
      Registration reg;
      reg.setInputSource(trial.source);
      reg.setInputTarget(trial.target);
      reg.setSourceFeatures(trial.source_features);
      reg.setTargetFeatures(trial.target_features);
      reg.setFeatureDistanceThreshold(pcl_ibs_test::kBunnyFeatureDistance);
      if (st.range(1) != 0)
        reg.setVerifiedCandidates(static_cast<std::size_t>(st.range(1)));
      Cloud aligned;
      reg.align(aligned);
      benchmark::DoNotOptimize(aligned.data());
      tally.add(trial, reg.hasConverged(), reg.getFinalTransformation(), reg.getInliers().size());
      tally.iterations += static_cast<double>(reg.getMatch().source_bases);
    }
  }
  setCounters(st, trials, tally);
}

/** The baseline (triplet_ransac.h, its parameters at their defaults: confidence 0.99, at most
 * 10^6 triplets, edge ratios within 25 %, GH's inlier radius and refinement). Iterations:
 * triplets drawn; scored: those whose inliers were counted; capped: problems that stopped at
 * the cap rather than by the confidence rule. */
void BM_TripletRansac(benchmark::State& st) {
  const auto& trials = problems(st.range(0));
  pcl_ibs_bench::TripletRansacParameters params;
  params.feature_distance = pcl_ibs_test::kBunnyFeatureDistance;
  Tally tally;
  for (auto _ : st) {
    tally = Tally();
    for (const auto& trial : trials) {
      const auto result =
          pcl_ibs_bench::tripletRansac(positionsOf(*trial.source), positionsOf(*trial.target),
                                       pcl::ibs::FeatureVectors::of(trial.source_features),
                                       pcl::ibs::FeatureVectors::of(trial.target_features), params);
      benchmark::DoNotOptimize(result.transform.data());
      tally.add(trial, result.found, result.transform, result.inliers.size());
      tally.iterations += static_cast<double>(result.iterations);
      tally.scored += static_cast<double>(result.scored);
      tally.capped += result.iterations >= params.max_iterations;
    }
  }
  setCounters(st, trials, tally);
  st.counters["scored"] = tally.scored / kProblems;
  st.counters["capped"] = tally.capped;
}

/** Per problem: wall and CPU time (one thread each), success rate, and the ratios
 * baseline / geometric hashing of this run's figures. */
class RegistrationReporter : public pcl_ibs_bench::MedianReporter {
public:
  void Finalize() override {
    MedianReporter::Finalize();
    std::printf("\n== Registration on 200 target points, %d problems per source size, time per "
                "problem (%s) ==\n",
                kProblems, statistic());
    std::printf("%-8s %-18s %9s %9s %8s %8s %11s\n", "source", "method", "ms", "CPU ms", "success",
                "inliers", "iterations");
    for (const long samples : kSourceSamples) {
      const std::string arg = "/" + std::to_string(samples);
      const Result* gh = find("GeometricHashing" + arg + "/0");
      const Result* gh_more = find("GeometricHashing" + arg + "/" + std::to_string(kMoreVerified));
      const Result* ransac = find("TripletRansac" + arg);
      const std::string more = "GH, " + std::to_string(kMoreVerified) + " verified";
      for (const auto& [name, r] : {std::pair<const char*, const Result*>{"GH (defaults)", gh},
                                    {more.c_str(), gh_more},
                                    {"RANSAC triplets", ransac}})
        if (r)
          std::printf("%-8.0f %-18s %9.2f %9.2f %7.0f%% %8.1f %11.0f\n",
                      static_cast<double>(r->counters.at("source_pts")), name, r->ms / kProblems,
                      r->cpu_ms / kProblems, 100.0 * r->counters.at("success"),
                      static_cast<double>(r->counters.at("inliers")),
                      static_cast<double>(r->counters.at("iterations")));
      if (gh && ransac)
        std::printf("%-8s baseline / GH (defaults): %.1f x (wall), %.1f x (CPU); baseline stopped "
                    "at its cap on %.0f of %d\n",
                    "", ransac->ms / gh->ms, ransac->cpu_ms / gh->cpu_ms,
                    static_cast<double>(ransac->counters.at("capped")), kProblems);
      if (gh_more && ransac)
        std::printf("%-8s baseline / %s: %.1f x (wall), %.1f x (CPU)\n", "", more.c_str(),
                    ransac->ms / gh_more->ms, ransac->cpu_ms / gh_more->cpu_ms);
    }
  }
};

} // namespace

BENCHMARK(BM_GeometricHashing)
    ->Name("GeometricHashing")
    ->ArgsProduct({kSourceSamples, {0, kMoreVerified}}) // 0: the library's default
    ->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime()
    ->UseRealTime();
BENCHMARK(BM_TripletRansac)
    ->Name("TripletRansac")
    ->ArgsProduct({kSourceSamples})
    ->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime()
    ->UseRealTime();

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  RegistrationReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  benchmark::Shutdown();
  return 0;
}
