// Registration on the features a user has (issue 22): pcl::SampleConsensusPrerejective,
// pcl::SampleConsensusInitialAlignment and pcl::ibs::GeometricHashingRegistration given the same
// FPFH, computed on each cloud itself (view_trials.h: a partial view of 60 % of the surface,
// noise 1 % of the diagonal per axis, 5 % outliers, random rotation and translation, voxel grid
// at 1/40 of the diagonal, normals and FPFH at 2 and 5 leaves), 20 seeded problems per shape
// (the Stanford bunny, the teapot, the Sweet Home 3D chair), at scale 1 and at a scale drawn in
// 0.5-2. Success: rotation within 10 degrees, scale within 5 %, the seen part's centroid within
// 2 target leaves of where the truth puts it (PoseError::success).
//
// The same time budget: PCL's two run for the number of iterations that takes them
// kBudgetMs on calibration problems of the shape (3 seeds not among the 20; the median time per
// iteration, measured in this run, on this machine); geometric hashing runs at its settings below
// and its time is printed beside theirs (it must stay within the budget for the comparison to be
// fair).
//
// Each benchmark is one pass over the 20 problems (the features are computed before, outside
// the timing); the table at the end gives successes / 20 with a 95 % Wilson interval, the median
// time per problem and the ratio of each median to that of the best PCL method of the same run.
//   scripts/bench.sh registration_real
//   scripts/bench.sh registration_real --benchmark_filter=bunny   # one shape
//
// The figures of a run, and what each hashing variant below showed while its settings were
// chosen, are in registration/README.md ("On features computed on each cloud").
#include "registration_fixtures.h"
#include "view_trials.h"

#include <pcl/ibs/registration/geometric_hashing.h>
#include <pcl/ibs/registration/hashing_presets.h>
#include <pcl/registration/ia_ransac.h>
#include <pcl/registration/sample_consensus_prerejective.h>

#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <map>
#include <string>
#include <vector>

namespace {

using Point = pcl::PointNormal;
using Cloud = pcl::PointCloud<Point>;
using Feature = pcl::FPFHSignature33;
using pcl_ibs_test::ViewTrial;

// 20 problems from seed 5000: the table of registration/README.md. Settings were chosen on other
// seeds (PCL_IBS_BENCH_FIRST_SEED=6000, PCL_IBS_BENCH_PROBLEMS=8: a quicker run for development).
int envOr(const char* name, int fallback) {
  const char* v = std::getenv(name);
  return v && *v ? std::atoi(v) : fallback;
}
const int kProblems = std::max(1, envOr("PCL_IBS_BENCH_PROBLEMS", 20));
const bool kVerbose = envOr("PCL_IBS_BENCH_VERBOSE", 0) != 0;
// 2: each hashing problem is also run with the truth as the guess (scored as a first hypothesis),
// to tell a failure of recognition (the truth outscores what was found) from one of the score.
const bool kDiagnose = envOr("PCL_IBS_BENCH_VERBOSE", 0) >= 2;
// 3: only the truth, refined alone (no recognition): where the refinement settles from it (the
// row's successes are then those of the refinement from the truth).
const bool kTruthAlone = envOr("PCL_IBS_BENCH_VERBOSE", 0) >= 3;
const unsigned kFirstSeed = static_cast<unsigned>(envOr("PCL_IBS_BENCH_FIRST_SEED", 5000));
constexpr unsigned kCalibrationSeed = 4999;
constexpr double kBudgetMs = 1000.0; // per problem, for every method
constexpr int kCalibrationIterations = 2000;
constexpr int kCalibrationProblems = 3; // seeds kCalibrationSeed, kCalibrationSeed - 1, ...

struct Shape {
  const char* name;
  const char* mesh; // under ../shared/data/meshes
};
const std::vector<Shape> kShapes = {
    {"bunny", "classic/stanford-bunny.obj"},
    {"teapot", "classic/teapot.obj"},
    {"chair", "furniture/chair.obj"},
};
struct ScaleMode {
  const char* name;
  float min_scale, max_scale;
};
const std::vector<ScaleMode> kScales = {{"scale1", 1.f, 1.f}, {"scale0.5-2", 0.5f, 2.f}};

pcl_ibs_test::ViewTrialOptions optionsFor(const ScaleMode& mode) {
  pcl_ibs_test::ViewTrialOptions o;
  o.min_scale = mode.min_scale;
  o.max_scale = mode.max_scale;
  return o;
}

/** The problems of a shape and scale mode, built once (not timed). */
const std::vector<ViewTrial>& problems(std::size_t shape, std::size_t mode) {
  static std::map<std::pair<std::size_t, std::size_t>, std::vector<ViewTrial>> cache;
  auto& trials = cache[{shape, mode}];
  if (trials.empty())
    for (int k = 0; k < kProblems; ++k)
      trials.push_back(pcl_ibs_test::makeViewTrial(pcl_ibs_test::sharedMesh(kShapes[shape].mesh),
                                                   kFirstSeed + k, optionsFor(kScales[mode])));
  return trials;
}

/** One registration: the found similarity (source -> target) and whether it converged. */
struct Outcome {
  bool converged = false;
  Eigen::Matrix4f transform = Eigen::Matrix4f::Identity();
};
using Method = std::function<Outcome(const ViewTrial&, int iterations)>;

/** The clouds, features and iterations, the same for both PCL methods. */
template <typename Align>
void setUpSampleConsensus(Align& align, const ViewTrial& trial, int iterations) {
  align.setInputSource(trial.source.points);
  align.setSourceFeatures(trial.source.features);
  align.setInputTarget(trial.target.points);
  align.setTargetFeatures(trial.target.features);
  align.setMaximumIterations(iterations);
  align.setNumberOfSamples(3);
  align.setCorrespondenceRandomness(5);
  align.setMaxCorrespondenceDistance(2.5f * trial.target.leaf);
}

// PCL's alignment tutorial ("Robust pose estimation of rigid objects"): 3 samples, each drawn
// among the 5 nearest features, polygon similarity 0.9, inlier distance 2.5 leaves, 25 % inliers.
Outcome prerejective(const ViewTrial& trial, int iterations) {
  pcl::SampleConsensusPrerejective<Point, Point, Feature> align;
  setUpSampleConsensus(align, trial, iterations);
  align.setSimilarityThreshold(0.9f);
  align.setInlierFraction(0.25f);
  Cloud out;
  align.align(out);
  return {align.hasConverged(), align.getFinalTransformation()};
}

// SAC-IA as its tutorial sets it up: samples at least 5 source leaves apart, among the 5 nearest
// features, the truncated error at 2.5 target leaves.
Outcome initialAlignment(const ViewTrial& trial, int iterations) {
  pcl::SampleConsensusInitialAlignment<Point, Point, Feature> align;
  setUpSampleConsensus(align, trial, iterations);
  align.setMinSampleDistance(5.f * trial.source.leaf);
  Cloud out;
  align.align(out);
  return {align.hasConverged(), align.getFinalTransformation()};
}

/** Geometric hashing as a user sets it up for these clouds: the features, and the scale range
 * they know (scale 1: within 5 %; unknown unit: a factor 4 either way, or, for the variants
 * marked `extents`, pcl::ibs::scaleRangeFromExtents: the scan shows 0.7-1.2 of the model's RMS
 * radius). */
using HashingSetup = std::function<void(pcl::ibs::GeometricHashingRegistration<Point, Point>&)>;
struct HashingVariant {
  std::string name;
  HashingSetup setup;
  bool extents = false;
};
Outcome hashing(const ViewTrial& trial, const HashingVariant& variant,
                const Eigen::Matrix4f* guess = nullptr) {
  pcl::ibs::GeometricHashingRegistration<Point, Point> reg;
  reg.setInputSource(trial.source.points);
  reg.setInputTarget(trial.target.points);
  reg.setSourceFeatures(*trial.source.features);
  reg.setTargetFeatures(*trial.target.features);
  if (trial.known_unit)
    reg.setScaleRange(0.95f, 1.05f);
  else if (variant.extents) {
    const auto [lo, hi] =
        pcl::ibs::scaleRangeFromExtents(*trial.source.points, *trial.target.points);
    reg.setScaleRange(lo, hi);
  } else
    reg.setScaleRange(0.25f, 4.f);
  reg.setSeed(7);
  variant.setup(reg);
  if (guess && kTruthAlone)
    reg.setMaximumIterations(0);
  Cloud out;
  if (guess)
    reg.align(out, *guess);
  else
    reg.align(out);
  if (kDiagnose) {
    const auto e = pcl_ibs_test::poseError(trial, reg.getFinalTransformation());
    std::printf("    %s: %zu inliers, votes %d, from guess %d, rotation %.1f deg, scale ratio "
                "%.3f\n",
                guess ? "truth as guess" : "found", reg.getMatch().inliers.size(),
                reg.getMatch().votes, reg.getMatch().from_guess, e.rotation_deg, e.scale_ratio);
  }
  return {reg.hasConverged(), reg.getFinalTransformation()};
}

/** Geometric hashing variants (registration/README.md): the library's defaults (appendix G's
 * table); seeded recognition from triangles (pcl_ibs_test::setUpForFeaturesOfEachCloud, the
 * previous run's best), with a blind and with an extent-derived scale range; oriented pairs
 * (pcl::ibs::setUpForScanToModel), with the partner found by features instead of distance,
 * with a blind scale range, without the half turns, with 32 voted candidates verified instead
 * of the half turns, with the normals' signs trusted (the preset before unsigned normals), and
 * without distinct poses, the reverse polish or both (the preset before them).
 * Variants measured in earlier runs and dropped are in the README. */
const std::vector<HashingVariant>& hashingVariants() {
  static const std::vector<HashingVariant> variants = {
      {"GH_defaults", [](auto&) {}},
      {"GH_seeded", [](auto& reg) { pcl_ibs_test::setUpForFeaturesOfEachCloud(reg); }},
      {"GH_seeded_extents", [](auto& reg) { pcl_ibs_test::setUpForFeaturesOfEachCloud(reg); },
       true},
      {"GH_pairs", [](auto& reg) { pcl::ibs::setUpForScanToModel(reg); }, true},
      {"GH_pairs_featpartner",
       [](auto& reg) {
         pcl::ibs::setUpForScanToModel(reg);
         reg.setPairPartnerByDistance(false);
       },
       true},
      {"GH_pairs_blindscale", [](auto& reg) { pcl::ibs::setUpForScanToModel(reg); }},
      {"GH_pairs_noturns", // the preset before the half turns (the README's previous table)
       [](auto& reg) {
         pcl::ibs::setUpForScanToModel(reg);
         reg.setTurnedFits(0);
       },
       true},
      {"GH_pairs_verify32", // more voted candidates verified instead of the half turns
       [](auto& reg) {
         pcl::ibs::setUpForScanToModel(reg);
         reg.setTurnedFits(0);
         reg.setVerifiedCandidates(32);
       },
       true},
      {"GH_pairs_signed", // the preset before unsigned normals (the normals' signs trusted)
       [](auto& reg) {
         pcl::ibs::setUpForScanToModel(reg);
         reg.setPairUnsignedNormals(false);
       },
       true},
      {"GH_pairs_previous", // the preset before distinct poses and the reverse polish
       [](auto& reg) {
         pcl::ibs::setUpForScanToModel(reg);
         reg.setDistinctPoses(false);
         reg.setReverseRefinement(0);
       },
       true},
      {"GH_pairs_norev", // without the reverse polish (the one-way refinement's scale)
       [](auto& reg) {
         pcl::ibs::setUpForScanToModel(reg);
         reg.setReverseRefinement(0);
       },
       true},
      {"GH_pairs_nodistinct", // without distinct poses among the verified candidates
       [](auto& reg) {
         pcl::ibs::setUpForScanToModel(reg);
         reg.setDistinctPoses(false);
       },
       true},
      {"GH_pairs_turns12", // the half turns of all 12 verified fits
       [](auto& reg) {
         pcl::ibs::setUpForScanToModel(reg);
         reg.setTurnedFits(12);
       },
       true},
      {"GH_pairs_nosym", // without the target's near-symmetries (the preset before them)
       [](auto& reg) {
         pcl::ibs::setUpForScanToModel(reg);
         reg.setSymmetryTurns(0);
       },
       true},
      {"GH_pairs_sym2", // its 2 best near-symmetries instead of 4
       [](auto& reg) {
         pcl::ibs::setUpForScanToModel(reg);
         reg.setSymmetryTurns(2);
       },
       true},
      {"GH_pairs_250", // a quarter of the pairs: about PCL's CPU time per problem
       [](auto& reg) {
         pcl::ibs::setUpForScanToModel(reg);
         reg.setMaximumIterations(250);
       },
       true},
  };
  return variants;
}

struct Figures {
  int succeeded = 0, converged = 0;
  double median_ms = 0.;
  int iterations = 0;
};
std::map<std::string, Figures>& figures() {
  static std::map<std::string, Figures> f;
  return f;
}

double medianOf(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n == 0 ? 0. : (n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]));
}

/** Iterations of a PCL method that take it kBudgetMs on the shape's calibration problems: the
 * median time per iteration over kCalibrationProblems seeds not among the measured ones (the
 * cost of an iteration varies from problem to problem, e.g. with how many samples
 * SampleConsensusPrerejective's polygon test rejects). */
int budgetIterations(const std::string& method, std::size_t shape, std::size_t mode,
                     const Method& run) {
  static std::map<std::string, int> cache;
  const std::string key = method + "/" + kShapes[shape].name + "/" + kScales[mode].name;
  auto it = cache.find(key);
  if (it != cache.end())
    return it->second;
  std::vector<double> ms_per_iteration;
  const auto msOf = [&](const ViewTrial& trial, int iterations) {
    const auto t0 = std::chrono::steady_clock::now();
    run(trial, iterations);
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  };
  for (int k = 0; k < kCalibrationProblems; ++k) {
    const ViewTrial calibration =
        pcl_ibs_test::makeViewTrial(pcl_ibs_test::sharedMesh(kShapes[shape].mesh),
                                    kCalibrationSeed - k, optionsFor(kScales[mode]));
    // The slope between two iteration counts: an align() also builds the feature kd-tree and
    // the correspondences, once, which a per-iteration average of one run would charge to
    // every iteration (measured: Prerejective then stopped at 0.1-0.3 of the budget).
    ms_per_iteration.push_back(std::max(1e-6, (msOf(calibration, 5 * kCalibrationIterations) -
                                               msOf(calibration, kCalibrationIterations)) /
                                                  (4 * kCalibrationIterations)));
  }
  const int n = std::max(1, static_cast<int>(kBudgetMs / medianOf(ms_per_iteration)));
  return cache[key] = n;
}

void runMethod(benchmark::State& st, const std::string& name, std::size_t shape, std::size_t mode,
               const Method& run, bool budgeted) {
  const auto& trials = problems(shape, mode);
  const int iterations = budgeted ? budgetIterations(name, shape, mode, run) : 0;
  Figures f;
  for (auto _ : st) {
    f = Figures();
    std::vector<double> ms;
    for (const auto& trial : trials) {
      const auto t0 = std::chrono::steady_clock::now();
      const Outcome o = run(trial, iterations);
      ms.push_back(
          std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
      const auto e = pcl_ibs_test::poseError(trial, o.transform);
      f.converged += o.converged;
      f.succeeded += o.converged && e.success();
      if (kVerbose && !trial.known_unit)
        std::printf("  extent ratio %.3f\n", pcl_ibs_test::scaleOf(trial.truth) *
                                                 pcl::ibs::rmsRadius(*trial.source.points) /
                                                 pcl::ibs::rmsRadius(*trial.target.points));
      if (kVerbose) // each problem's errors, for development
        std::printf("  %s %s/%s problem %zu: %s rotation %.1f deg, scale ratio %.3f, %.1f leaves\n",
                    name.c_str(), kShapes[shape].name, kScales[mode].name, ms.size() - 1,
                    o.converged ? "converged" : "failed", e.rotation_deg, e.scale_ratio,
                    e.translation);
    }
    f.median_ms = medianOf(ms);
  }
  f.iterations = iterations;
  figures()[name + "/" + kShapes[shape].name + "/" + kScales[mode].name] = f;
  st.counters["success"] = f.succeeded;
  st.counters["median_ms"] = f.median_ms;
  st.counters["iterations"] = iterations;
}

/** 95 % Wilson score interval of k successes in n. */
std::pair<double, double> wilson(int k, int n) {
  const double z = 1.959964, p = static_cast<double>(k) / n, z2n = z * z / n;
  const double centre = (p + z2n / 2.) / (1. + z2n);
  const double half = z / (1. + z2n) * std::sqrt(p * (1. - p) / n + z2n / (4. * n));
  return {std::max(0., centre - half), std::min(1., centre + half)};
}

void printTable() {
  std::printf("\n== Registration on FPFH computed on each cloud, %d problems per row; budget "
              "%.0f ms per problem ==\n",
              kProblems, kBudgetMs);
  std::printf("%-8s %-11s %-16s %8s %14s %10s %9s %10s\n", "shape", "scale", "method", "success",
              "95% interval", "median ms", "vs best", "iterations");
  for (const auto& shape : kShapes)
    for (const auto& mode : kScales) {
      const std::string suffix = std::string("/") + shape.name + "/" + mode.name;
      // PCL's best: most successes, then the faster.
      const Figures* best = nullptr;
      for (const char* pcl_method : {"SAC-Prerejective", "SAC-IA"}) {
        const auto it = figures().find(pcl_method + suffix);
        if (it != figures().end() &&
            (!best || it->second.succeeded > best->succeeded ||
             (it->second.succeeded == best->succeeded && it->second.median_ms < best->median_ms)))
          best = &it->second;
      }
      for (const auto& [name, f] : figures()) {
        if (name.size() < suffix.size() ||
            name.compare(name.size() - suffix.size(), suffix.size(), suffix) != 0)
          continue;
        const auto [lo, hi] = wilson(f.succeeded, kProblems);
        char ratio[32] = "-";
        if (best && best->median_ms > 0.)
          std::snprintf(ratio, sizeof ratio, "%.2f x", f.median_ms / best->median_ms);
        std::printf("%-8s %-11s %-16s %5d/%d %6.0f-%3.0f %% %10.1f %9s %10d\n", shape.name,
                    mode.name, name.substr(0, name.size() - suffix.size()).c_str(), f.succeeded,
                    kProblems, 100. * lo, 100. * hi, f.median_ms, ratio, f.iterations);
      }
    }
  std::printf("(vs best: median time over that of the PCL method with most successes in the "
              "row's shape and scale; iterations: PCL's, set by the budget)\n");
}

} // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  for (std::size_t shape = 0; shape < kShapes.size(); ++shape)
    for (std::size_t mode = 0; mode < kScales.size(); ++mode) {
      const std::string suffix = std::string("/") + kShapes[shape].name + "/" + kScales[mode].name;
      const std::vector<std::pair<std::string, Method>> pcl_methods = {
          {"SAC-Prerejective", prerejective}, {"SAC-IA", initialAlignment}};
      for (const auto& [name, method] : pcl_methods)
        benchmark::RegisterBenchmark(
            (name + suffix).c_str(),
            [name = name, method = method, shape, mode](benchmark::State& st) {
              runMethod(st, name, shape, mode, method, true);
            })
            ->Iterations(1)
            ->Unit(benchmark::kMillisecond)
            ->UseRealTime();
      for (const auto& variant : hashingVariants())
        benchmark::RegisterBenchmark((variant.name + suffix).c_str(),
                                     [variant, shape, mode](benchmark::State& st) {
                                       runMethod(
                                           st, variant.name, shape, mode,
                                           [variant](const ViewTrial& t, int) {
                                             if (kTruthAlone)
                                               return hashing(t, variant, &t.truth);
                                             if (kDiagnose)
                                               hashing(t, variant, &t.truth);
                                             return hashing(t, variant);
                                           },
                                           false);
                                     })
            ->Iterations(1)
            ->Unit(benchmark::kMillisecond)
            ->UseRealTime();
    }
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  printTable();
  return 0;
}
