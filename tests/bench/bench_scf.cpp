// The shape coverage feature per query point (B = 10, 400 rays), against the baseline the
// issue names: one rtcIntersect1 per ray (RayCaster's single-ray cast) and the spherical
// harmonics by per-point trigonometry, in the same run. Objects: the teapot (6k triangles),
// the Stanford bunny (70k) and a Kinect object cloud (mOSD test scan 43, its largest object,
// as Embree spheres). Query points: a shell 10-40 % of the object's size around its box.
//   scripts/bench.sh scf
#include "median_reporter.h"

#include <pcl/ibs/features/shape_coverage.h>
#include <pcl/ibs/features/spherical_harmonic_transform.h>
#include <pcl/ibs/scene_io.h>

#include "query_points.h"
#include "test_paths.h"

#include <pcl/common/common.h>
#include <pcl/conversions.h>

#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdio>
#include <map>
#include <memory>

namespace {

using pcl::ibs::RayCaster;
using pcl::ibs::ShapeCoverage;
constexpr std::size_t kQueryPoints = 2000;
constexpr int kBandwidth = 10;

struct Object {
  RayCaster::Ptr caster = std::make_shared<RayCaster>();
  ShapeCoverage::Points queries;
};

/** The objects, built once (the build is not what is measured). */
const Object& object(const std::string& name) {
  static std::map<std::string, Object> cache;
  auto it = cache.find(name);
  if (it != cache.end())
    return it->second;
  Object o;
  pcl::PointCloud<pcl::PointXYZ> points;
  if (name == "kinect") {
    pcl::ibs::SceneLoadOptions options;
    options.label_scheme = pcl::ibs::LabelScheme::MOSD;
    const auto scene =
        pcl::ibs::loadScene(pcl_ibs_test::dataDir() + "/scans/mosd_test43.pcd", options);
    const pcl::ibs::SceneObject* largest = nullptr;
    for (const auto& obj : scene.objects) // the largest object that is not the table (label 1)
      if (obj.label != 1 && (!largest || obj.cloud->size() > largest->cloud->size()))
        largest = &obj;
    points = *largest->cloud;
    o.caster->setPoints(points);
  } else {
    const auto mesh = pcl::ibs::loadMesh(pcl_ibs_test::dataDir() + "/meshes/classic/" + name);
    pcl::fromPCLPointCloud2(mesh->cloud, points);
    o.caster->setMesh(*mesh);
  }
  Eigen::Vector4f lo, hi;
  pcl::getMinMax3D(points, lo, hi);
  o.queries = pcl_ibs_test::shellAround(lo.head<3>(), hi.head<3>(), kQueryPoints);
  return cache.emplace(name, std::move(o)).first->second;
}

const char* fileOf(int which) {
  return which == 0 ? "teapot.obj" : which == 1 ? "stanford-bunny.obj" : "kinect";
}

void setObjectCounters(benchmark::State& st, const Object& o) {
  st.counters["points"] = static_cast<double>(o.queries.size());
  st.counters["object_MB"] = static_cast<double>(o.caster->getMemoryBytes()) / (1 << 20);
}

/** The library: ShapeCoverage (ray streams, one GEMM per batch), on `threads` threads. */
void BM_SCF(benchmark::State& st) {
  const Object& o = object(fileOf(static_cast<int>(st.range(0))));
  ShapeCoverage scf;
  pcl::ibs::SCFParameters p;
  p.bandwidth = kBandwidth;
  p.threads = static_cast<unsigned>(st.range(1));
  scf.setParameters(p);
  scf.setObjects({o.caster});
  Eigen::MatrixXf signatures;
  double cast = 0, transform = 0;
  for (auto _ : st) {
    scf.compute(o.queries, signatures);
    benchmark::DoNotOptimize(signatures.data());
    cast += scf.getTimings().cast_ms;
    transform += scf.getTimings().transform_ms;
  }
  setObjectCounters(st, o);
  st.counters["threads"] = static_cast<double>(p.threads);
  st.counters["cast_ms"] = benchmark::Counter(cast, benchmark::Counter::kAvgIterations);
  st.counters["transform_ms"] = benchmark::Counter(transform, benchmark::Counter::kAvgIterations);
}

/** The baseline: per point, 400 single rtcIntersect1 calls along directions computed by
 * trigonometry, then a_lm summed ray by ray with std::sph_legendre, cos and sin; one thread. */
void BM_Baseline(benchmark::State& st) {
  const Object& o = object(fileOf(static_cast<int>(st.range(0))));
  const pcl::ibs::SphericalHarmonicTransform grid(kBandwidth, 4); // for its weights only
  const int side = 2 * kBandwidth;
  const double pi = 3.14159265358979323846;
  std::vector<float> d(side * side);
  Eigen::MatrixXf signatures(10, static_cast<Eigen::Index>(o.queries.size()));
  for (auto _ : st) {
    for (std::size_t q = 0; q < o.queries.size(); ++q) {
      float nearest = INFINITY;
      for (int j = 0; j < side; ++j)
        for (int k = 0; k < side; ++k) {
          const double theta = pi * (2 * j + 1) / (4.0 * kBandwidth), phi = pi * k / kBandwidth;
          const Eigen::Vector3f dir(std::sin(theta) * std::cos(phi),
                                    std::sin(theta) * std::sin(phi), std::cos(theta));
          d[j * side + k] = o.caster->cast(o.queries[q], dir);
          nearest = std::min(nearest, d[j * side + k]);
        }
      for (int l = 0, c = 0; l < 4; ++l)
        for (int m = 0; m <= l; ++m, ++c) {
          double re = 0, im = 0;
          for (int j = 0; j < side; ++j)
            for (int k = 0; k < side; ++k) {
              const double theta = pi * (2 * j + 1) / (4.0 * kBandwidth), phi = pi * k / kBandwidth;
              const double f = nearest / d[j * side + k];
              const double y = grid.weight(j) * pi / kBandwidth * std::sph_legendre(l, m, theta);
              re += f * y * std::cos(m * phi);
              im -= f * y * std::sin(m * phi);
            }
          signatures(c, static_cast<Eigen::Index>(q)) = static_cast<float>(std::hypot(re, im));
        }
    }
    benchmark::DoNotOptimize(signatures.data());
  }
  setObjectCounters(st, o);
}

/** Per query point: CPU time (all threads) is the "per core" figure, wall time shows the
 * scaling with threads; the ratio to the baseline is of CPU time, both measured here. */
class SCFReporter : public pcl_ibs_bench::MedianReporter {
public:
  void Finalize() override {
    MedianReporter::Finalize();
    std::printf("\n== SCF per query point, B = %d (%d rays), %zu points (%s) ==\n", kBandwidth,
                4 * kBandwidth * kBandwidth, kQueryPoints, statistic());
    for (int which = 0; which < 3; ++which) {
      const char* name = which == 0 ? "teapot" : which == 1 ? "bunny" : "kinect";
      const Result* base = find("Baseline/" + std::to_string(which));
      const Result* one = find("SCF/" + std::to_string(which) + "/1");
      const Result* two = find("SCF/" + std::to_string(which) + "/2");
      if (!one)
        continue;
      const double us = 1000.0 * one->cpu_ms / kQueryPoints;
      std::printf("%-7s SCF %6.2f us CPU/point (cast %2.0f %%)", name, us,
                  100.0 * one->counters.at("cast_ms") / one->ms);
      if (which == 0)
        std::printf(" goal <= 20: %s", us <= 20.0 ? "ok   " : "ABOVE");
      if (base)
        std::printf("  baseline %7.2f us CPU/point = %5.1f x SCF",
                    1000.0 * base->cpu_ms / kQueryPoints, base->cpu_ms / one->cpu_ms);
      if (two)
        std::printf("  wall 1 thread %6.2f, 2 threads %6.2f us/point (x%.2f)",
                    1000.0 * one->ms / kQueryPoints, 1000.0 * two->ms / kQueryPoints,
                    one->ms / two->ms);
      std::printf("  object %.2f MB\n", static_cast<double>(one->counters.at("object_MB")));
    }
  }
};

} // namespace

BENCHMARK(BM_SCF)
    ->Name("SCF")
    ->ArgsProduct({{0, 1, 2}, {1, 2}})
    ->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime() // the CPU time of every thread: "per point per core"
    ->UseRealTime();
BENCHMARK(BM_Baseline)
    ->Name("Baseline")
    ->DenseRange(0, 2)
    ->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime()
    ->UseRealTime();

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  SCFReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  benchmark::Shutdown();
  return 0;
}
