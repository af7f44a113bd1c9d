// Costs of the motion input (thesis ch. 5) on CMU 01_01: reading the BVH, forward kinematics of
// one frame, posing the 3,000 body samples, and the IBS + V^r of one frame with a 1,000-sample
// ball attached to the right hand (refined, as MotionIBS does by default, and plain); then the
// stream (issue 19, items 7-8): MotionIBSStream against recomputing every frame from scratch
// (MotionIBS with Qhull, one frame after another), the CGAL engine alone, the offline describe
// of a 1,000-frame clip against from-scratch frames, and resident memory over a 10,000-frame
// stream.
//
//   scripts/bench.sh motion          (the ratio table at the end)
//
// Per-frame benchmarks walk the clip, so they time real poses, not one. Times are wall (the
// machine is shared: the CPU column, every thread of the process, says what the frames cost).
#include "motion_fixtures.h"
#include "test_paths.h"

#include "median_reporter.h"
#include <pcl/ibs/motion/bvh_reader.h>

#include <pcl/ibs/motion/clip_description.h>
#include <pcl/ibs/motion/motion_ibs.h>
#include <pcl/ibs/motion/motion_ibs_stream.h>

#include <benchmark/benchmark.h>

#include <cstdio>
#include <fstream>
#include <unistd.h>

namespace {

using namespace pcl::ibs;

const std::string& clipPath() {
  static const std::string path = pcl_ibs_test::dataDir() + "/motion/01_01.bvh";
  return path;
}

PoseParameters cmuPose() {
  PoseParameters p;
  p.unit = pcl_ibs_test::kCmuUnit;
  return p;
}

void BM_ReadBVH(benchmark::State& state) {
  std::size_t frames = 0;
  for (auto _ : state) {
    const Motion m = readBVH(clipPath());
    frames = m.frameCount();
    benchmark::DoNotOptimize(m.values.data());
  }
  state.counters["frames"] = static_cast<double>(frames);
}
BENCHMARK(BM_ReadBVH)->Unit(benchmark::kMillisecond);

void BM_ForwardKinematics(benchmark::State& state) {
  const Motion m = readBVH(clipPath());
  JointFrames frames;
  std::size_t f = 0;
  for (auto _ : state) {
    jointFrames(m, f, cmuPose(), frames);
    benchmark::DoNotOptimize(frames.data());
    f = (f + 1) % m.frameCount();
  }
  state.counters["joints"] = static_cast<double>(m.skeleton.joints.size());
}
BENCHMARK(BM_ForwardKinematics)->Unit(benchmark::kMicrosecond);

void BM_PoseBody(benchmark::State& state) {
  const Motion m = readBVH(clipPath());
  BodyModelParameters params;
  params.samples = static_cast<std::size_t>(state.range(0));
  const BodyModel body(m.skeleton, cmuPose(), params);
  JointFrames frames;
  pcl::PointCloud<pcl::PointNormal> cloud;
  std::size_t f = 0;
  for (auto _ : state) {
    jointFrames(m, f, cmuPose(), frames);
    body.pose(frames, cloud);
    benchmark::DoNotOptimize(cloud.data());
    f = (f + 1) % m.frameCount();
  }
  state.counters["samples"] = static_cast<double>(body.samples().size());
}
BENCHMARK(BM_PoseBody)->Arg(3000)->Unit(benchmark::kMicrosecond);

/** 01_01 with a 12 cm cube held 16 cm beyond the right hand (1,000 samples on it). */
std::shared_ptr<const Clip> ballClip() {
  static const std::shared_ptr<const Clip> clip = pcl_ibs_test::cmuClipWithCubeInRightHand();
  return clip;
}

BodyModel::ConstPtr bodyOf(std::size_t samples) {
  BodyModelParameters p;
  p.samples = samples;
  return std::make_shared<const BodyModel>(ballClip()->motion.skeleton, ballClip()->pose, p);
}

MotionIBS::ConstPtr motionIBS(unsigned rounds, VoronoiEngine engine, std::size_t body = 3000,
                              std::size_t object = 1000) {
  MotionIBSParameters params;
  params.ibs.max_refinement_rounds = rounds;
  params.ibs.engine = engine;
  params.object_samples = object;
  return std::make_shared<const MotionIBS>(ballClip(), bodyOf(body), params);
}

void frameCounters(benchmark::State& state, std::size_t frames, std::size_t polygons,
                   std::size_t samples) {
  state.counters["polygons"] =
      benchmark::Counter(static_cast<double>(polygons) / static_cast<double>(frames));
  state.counters["samples"] =
      benchmark::Counter(static_cast<double>(samples) / static_cast<double>(frames));
  state.counters["frames"] = static_cast<double>(frames);
}

/** range(0): refinement rounds (0: the plain IBS of the samples); range(1): 0 Qhull, 1 CGAL. */
void BM_FrameIBS(benchmark::State& state) {
  const auto ibs = motionIBS(static_cast<unsigned>(state.range(0)),
                             state.range(1) ? VoronoiEngine::CGAL : VoronoiEngine::Qhull);
  std::size_t f = 0, polygons = 0, samples = 0, frames = 0;
  for (auto _ : state) {
    const FrameIBS out = ibs->compute(f);
    polygons += out.ibs->size();
    samples += out.samples->size();
    ++frames;
    f = (f + 97) % ballClip()->motion.frameCount(); // poses far apart
  }
  frameCounters(state, frames, polygons, samples);
}
BENCHMARK(BM_FrameIBS)
    ->Args({8, 0})
    ->Args({0, 0})
    ->Args({8, 1})
    ->Args({0, 1})
    ->Unit(benchmark::kMillisecond)
    ->MinTime(2.0)
    ->UseRealTime()
    ->MeasureProcessCPUTime();

constexpr std::size_t kBatch = 32; // consecutive frames an iteration (a repetition)

/** From scratch, the baseline: every consecutive frame computed on its own, one after another.
 * range(0): refinement rounds; range(1): 0 Qhull, 1 CGAL (the default). */
void BM_Scratch(benchmark::State& state) {
  const auto ibs = motionIBS(static_cast<unsigned>(state.range(0)),
                             state.range(1) ? VoronoiEngine::CGAL : VoronoiEngine::Qhull);
  std::size_t f = 0, polygons = 0, samples = 0, frames = 0;
  for (auto _ : state)
    for (std::size_t k = 0; k < kBatch; ++k, ++frames) {
      const FrameIBS out = ibs->compute(f);
      polygons += out.ibs->size();
      samples += out.samples->size();
      f = (f + 1) % ballClip()->motion.frameCount();
    }
  frameCounters(state, frames, polygons, samples);
}
BENCHMARK(BM_Scratch)
    ->Args({0, 0})
    ->Args({0, 1})
    ->Args({8, 0})
    ->Args({8, 1})
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1)
    ->Repetitions(5)
    ->UseRealTime()
    ->MeasureProcessCPUTime();

/** The stream: consecutive frames pushed one by one, popped in order as they come, the queue
 * kept full across iterations. range(0): refinement rounds; range(1): worker threads; range(2):
 * 1 reuse (each frame's diagram from the body samples of the last frame's IBS, checked), 0 each
 * frame on its own. */
void BM_Stream(benchmark::State& state) {
  MotionIBSStream stream(motionIBS(static_cast<unsigned>(state.range(0)), VoronoiEngine::CGAL),
                         static_cast<unsigned>(state.range(1)), 0, state.range(2) != 0);
  FrameIBS out;
  std::size_t f = 0, polygons = 0, samples = 0, frames = 0, sites = 0, diagrams = 0, popped = 0;
  const std::size_t lag = 2 * stream.threads(); // the stream's queue
  for (auto _ : state)
    for (std::size_t k = 0; k < kBatch; ++k, ++frames) {
      if (stream.pending() >= lag && stream.pop(out)) {
        polygons += out.ibs->size();
        samples += out.samples->size();
        sites += out.body_sites;
        diagrams += out.diagrams;
        ++popped;
      }
      stream.push(f);
      f = (f + 1) % ballClip()->motion.frameCount();
    }
  while (stream.pop(out)) { // after the timed loop: the frames still in flight
  }
  frameCounters(state, frames - lag, polygons, samples);
  state.counters["body_sites"] = static_cast<double>(sites) / static_cast<double>(popped);
  state.counters["diagrams"] = static_cast<double>(diagrams) / static_cast<double>(popped);
}
BENCHMARK(BM_Stream)
    ->Args({0, 2, 1})
    ->Args({0, 2, 0})
    ->Args({0, 1, 1})
    ->Args({8, 2, 1})
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1)
    ->Repetitions(5)
    ->UseRealTime()
    ->MeasureProcessCPUTime();

/** Offline: describeClip (V^r, shape, POS+OBJ, Betti numbers) of the first range(0) frames,
 * unrefined; range(1): 0 from scratch (Qhull, one frame after another), 1 CGAL on every core. */
void BM_Describe(benchmark::State& state) {
  const bool fast = state.range(1) != 0;
  const auto ibs = motionIBS(0, fast ? VoronoiEngine::CGAL : VoronoiEngine::Qhull);
  ClipDescriptionParameters params;
  params.last = static_cast<std::size_t>(state.range(0));
  params.threads = fast ? 0 : 1;
  std::size_t frames = 0;
  for (auto _ : state)
    frames = describeClip(*ibs, ballClip()->motion.frameCount(), params).size();
  state.counters["frames"] = static_cast<double>(frames);
}
BENCHMARK(BM_Describe)
    ->Args({1000, 1})
    ->Args({1000, 0})
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1)
    ->Repetitions(1)
    ->UseRealTime()
    ->MeasureProcessCPUTime();

double residentMB() {
  std::ifstream statm("/proc/self/statm");
  long pages = 0, resident = 0;
  statm >> pages >> resident;
  return static_cast<double>(resident) * static_cast<double>(sysconf(_SC_PAGESIZE)) / 1048576.0;
}

/** Resident memory over a stream of range(0) frames (the clip looped), refined as MotionIBS
 * does by default, on a lighter body (range(1) samples, a 300-sample object) so 10,000 frames
 * take minutes: after the first 100 frames, the largest seen later, and at the end. */
void BM_StreamMemory(benchmark::State& state) {
  const std::size_t total = static_cast<std::size_t>(state.range(0));
  double first = 0.0, peak = 0.0, last = 0.0;
  for (auto _ : state) {
    MotionIBSStream stream(
        motionIBS(8, VoronoiEngine::CGAL, static_cast<std::size_t>(state.range(1)), 300), 0);
    FrameIBS out;
    for (std::size_t f = 0; f < total; ++f) {
      if (stream.pending() >= 2 * stream.threads())
        stream.pop(out);
      stream.push(f % ballClip()->motion.frameCount());
      if (f == 100)
        first = peak = residentMB();
      if (f > 100 && f % 500 == 0)
        peak = std::max(peak, residentMB());
    }
    while (stream.pop(out)) {
    }
    last = residentMB();
  }
  state.counters["rss_at_100_MB"] = first;
  state.counters["rss_peak_MB"] = peak;
  state.counters["rss_end_MB"] = last;
  state.counters["frames"] = static_cast<double>(total);
}
BENCHMARK(BM_StreamMemory)
    ->Args({10000, 600})
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1)
    ->Repetitions(1)
    ->UseRealTime()
    ->MeasureProcessCPUTime();

class StreamReporter : public pcl_ibs_bench::MedianReporter {
public:
  void Finalize() override {
    MedianReporter::Finalize();
    std::printf("\n== motion stream, 01_01, 3,000 body + 1,000 object samples (%s; wall, CPU of "
                "all threads) ==\n",
                statistic());
    const auto perFrame = [&](const Result* r, double frames) {
      return std::make_pair(r->ms / frames, r->cpu_ms / frames);
    };
    for (const int rounds : {0, 8}) {
      const std::string tail = "/" + std::to_string(rounds);
      // Google Benchmark names a run with fixed iterations and repetitions by them too.
      const std::string five = "/iterations:1/repeats:5";
      const Result* qhull = find("BM_Scratch" + tail + "/0" + five);
      const Result* cgal = find("BM_Scratch" + tail + "/1" + five);
      const Result* s2r = find("BM_Stream" + tail + "/2/1" + five);
      const Result* s2 = find("BM_Stream" + tail + "/2/0" + five);
      const Result* s1r = find("BM_Stream" + tail + "/1/1" + five);
      if (!qhull)
        continue;
      const auto [qw, qc] = perFrame(qhull, kBatch);
      std::printf("%s: from scratch (Qhull) %.1f ms wall, %.1f ms CPU a frame = %.1f fps",
                  rounds ? "refined (8 rounds)" : "unrefined", qw, qc, 1000.0 / qw);
      if (cgal) {
        const auto [cw, cc] = perFrame(cgal, kBatch);
        std::printf("; CGAL one by one %.1f ms wall, %.1f ms CPU (x%.1f CPU)", cw, cc, qc / cc);
      }
      std::printf("\n");
      const std::pair<const Result*, const char*> streams[] = {
          {s2, "2 workers, each frame on its own"},
          {s2r, "2 workers, reusing the last frame's body samples"},
          {s1r, "1 worker, reusing"}};
      for (const auto& [s, what] : streams) {
        if (!s)
          continue;
        const auto [sw, sc] = perFrame(s, kBatch);
        std::printf("  stream, %s: %.1f ms wall, %.1f ms CPU a frame = %.1f fps (x%.1f the "
                    "from-scratch fps; CPU-bound on 2 idle cores: %.0f fps)",
                    what, sw, sc, 1000.0 / sw, qw / sw, (s == s1r ? 1.0 : 2.0) * 1000.0 / sc);
        if (s->counters.count("body_sites"))
          std::printf("; %.0f body samples a diagram, %.2f diagrams a frame",
                      static_cast<double>(s->counters.at("body_sites")),
                      static_cast<double>(s->counters.at("diagrams")));
        std::printf("\n");
      }
    }
    const std::string one = "/iterations:1/repeats:1";
    const Result* fast = find("BM_Describe/1000/1" + one);
    const Result* slow = find("BM_Describe/1000/0" + one);
    if (fast && slow)
      std::printf("describe 1,000 frames (unrefined): from scratch %.1f s wall (%.1f fps), "
                  "CGAL on every core %.1f s wall (%.1f fps): x%.1f wall, x%.1f CPU\n",
                  slow->ms / 1000.0, 1000.0 * 1000.0 / slow->ms, fast->ms / 1000.0,
                  1000.0 * 1000.0 / fast->ms, slow->ms / fast->ms, slow->cpu_ms / fast->cpu_ms);
    if (const Result* m = find("BM_StreamMemory/10000/600" + one))
      std::printf("memory over a 10,000-frame refined stream (600 + 300 samples): resident %.1f "
                  "MB after 100 frames, at most %.1f MB later, %.1f MB at the end\n",
                  static_cast<double>(m->counters.at("rss_at_100_MB")),
                  static_cast<double>(m->counters.at("rss_peak_MB")),
                  static_cast<double>(m->counters.at("rss_end_MB")));
  }
};

} // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  StreamReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  benchmark::Shutdown();
  return 0;
}
