// Costs of the motion input (thesis ch. 5) on CMU 01_01: reading the BVH, forward kinematics of
// one frame, posing the 3,000 body samples, and the IBS + V^r of one frame with a 1,000-sample
// ball attached to the right hand (refined, as MotionIBS does by default, and plain).
//
//   build/tests/bench/bench_motion --benchmark_repetitions=5 --benchmark_report_aggregates_only
//
// Per-frame benchmarks walk the clip (frame k of iteration k), so they time real poses, not one.
#include "test_paths.h"

#include <pcl/ibs/motion/bvh_reader.h>
#include <pcl/ibs/motion/motion_ibs.h>

#include <pcl/conversions.h>

#include <benchmark/benchmark.h>

namespace {

using namespace pcl::ibs;

const std::string& clipPath() {
  static const std::string path = pcl_ibs_test::dataDir() + "/motion/01_01.bvh";
  return path;
}

PoseParameters cmuPose() {
  PoseParameters p;
  p.unit = 0.056444f;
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

pcl::PolygonMesh::Ptr cube(float size) {
  pcl::PointCloud<pcl::PointXYZ> v;
  for (int i = 0; i < 8; ++i)
    v.push_back(pcl::PointXYZ((i & 1 ? 0.5f : -0.5f) * size, (i & 2 ? 0.5f : -0.5f) * size,
                              (i & 4 ? 0.5f : -0.5f) * size));
  auto mesh = std::make_shared<pcl::PolygonMesh>();
  pcl::toPCLPointCloud2(v, mesh->cloud);
  const std::uint32_t faces[12][3] = {{0, 2, 3}, {0, 3, 1}, {4, 5, 7}, {4, 7, 6},
                                      {0, 1, 5}, {0, 5, 4}, {2, 6, 7}, {2, 7, 3},
                                      {0, 4, 6}, {0, 6, 2}, {1, 3, 7}, {1, 7, 5}};
  for (const auto& f : faces) {
    pcl::Vertices p;
    p.vertices = {f[0], f[1], f[2]};
    mesh->polygons.push_back(p);
  }
  return mesh;
}

/** range(0): refinement rounds (0: the plain IBS of the samples). */
void BM_FrameIBS(benchmark::State& state) {
  auto clip = std::make_shared<Clip>();
  clip->motion = readBVH(clipPath());
  clip->pose = cmuPose();
  ClipObject ball;
  ball.name = "ball";
  ball.mesh = cube(0.12f);
  ball.placement = ClipObject::Placement::Attached;
  ball.joint = clip->motion.skeleton.find("RightHand");
  ball.transform = Eigen::Translation3f(-0.16f, 0.f, 0.f) * Eigen::Isometry3f::Identity();
  clip->objects.push_back(ball);
  const auto body = std::make_shared<BodyModel>(clip->motion.skeleton, clip->pose);
  MotionIBSParameters params;
  params.ibs.max_refinement_rounds = static_cast<unsigned>(state.range(0));
  const MotionIBS ibs(clip, body, params);
  std::size_t f = 0, polygons = 0, samples = 0;
  for (auto _ : state) {
    const FrameIBS out = ibs.compute(f);
    polygons += out.ibs->size();
    samples += out.samples->size();
    f = (f + 97) % clip->motion.frameCount(); // poses far apart
  }
  state.counters["polygons"] =
      benchmark::Counter(static_cast<double>(polygons), benchmark::Counter::kAvgIterations);
  state.counters["samples"] =
      benchmark::Counter(static_cast<double>(samples), benchmark::Counter::kAvgIterations);
  state.counters["fps"] = benchmark::Counter(1.0, benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_FrameIBS)->Arg(8)->Arg(0)->Unit(benchmark::kMillisecond)->MinTime(3.0);

} // namespace

BENCHMARK_MAIN();
