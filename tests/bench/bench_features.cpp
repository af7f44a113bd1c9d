// Descriptor extraction per object pair (issue: IBS + importance sampling + the four descriptors
// at 1,000 samples; goal <= 100 ms per pair), timed beside two baselines in the same run: bare
// Qhull Delaunay on the same points, and the DIS feature. Not a test: it asserts nothing.
#include "benchmark_baselines.h"

#include <pcl/ibs/analysis/relation_extraction.h>
#include <pcl/ibs/features/dis.h>
#include <pcl/ibs/features/relation_descriptor.h>
#include <pcl/ibs/filters/ibs_importance_sampling.h>
#include <pcl/ibs/filters/mesh_sampling.h>
#include <pcl/ibs/filters/scene_sampler.h>
#include <pcl/ibs/ibs_computation.h>
#include <pcl/ibs/interaction_bisector_surface.h>
#include <pcl/ibs/primitives.h>
#include <pcl/ibs/voronoi_bisector.h>

#include <benchmark/benchmark.h>

#include <chrono>
#include <cstdio>
#include <map>
#include <string>

namespace {
namespace prim = pcl::ibs::primitives;
using Cloud = pcl::PointCloud<pcl::PointXYZL>;
constexpr std::size_t kIBSSamples = 1000;

/** A cup standing on a table, 1000 samples each (the thesis's "cup and table" of fig. 3.2). */
const Cloud::Ptr& pairSamples() {
  static const Cloud::Ptr samples = [] {
    auto c = std::make_shared<Cloud>();
    const std::pair<pcl::PolygonMesh, std::uint32_t> objects[] = {
        {prim::makeBox(Eigen::Vector3f(-0.6f, -0.4f, -0.04f), Eigen::Vector3f(0.6f, 0.4f, 0.f)), 1},
        {prim::makeTube(Eigen::Vector3f(0, 0, 0.01f), Eigen::Vector3f::UnitZ(), 0.04f, 0.05f,
                        0.12f),
         2}};
    for (const auto& [mesh, label] : objects) {
      pcl::ibs::MeshSampling sampling;
      sampling.setInputMesh(std::make_shared<pcl::PolygonMesh>(mesh));
      sampling.setTargetSamples(1000);
      sampling.setSeed(label);
      pcl::PointCloud<pcl::PointXYZ> pts;
      sampling.filter(pts);
      pcl::ibs::appendLabelled(pts, label, *c);
    }
    return c;
  }();
  return samples;
}

pcl::PointCloud<pcl::PointXYZ>::Ptr objectPoints(std::uint32_t label) {
  return pcl::ibs::pointsWithLabel(*pairSamples(), label);
}

void BM_Delaunay(benchmark::State& state) {
  const auto xyz = pcl::ibs::voronoiSites(*pairSamples(), pcl::ibs::IBSParameters());
  for (auto _ : state)
    benchmark::DoNotOptimize(pcl::ibs::delaunayBaseline(xyz));
}

void BM_DIS(benchmark::State& state) {
  const auto a = objectPoints(2), b = objectPoints(1);
  for (auto _ : state) {
    pcl::ibs::DISEstimation<pcl::PointXYZ> dis;
    dis.setInputObjects(a, b);
    pcl::PointCloud<pcl::ibs::DISSignature2> out;
    dis.compute(out);
    benchmark::DoNotOptimize(out.points.data());
  }
}

void BM_PairDescriptors(benchmark::State& state) {
  const auto a = objectPoints(2), b = objectPoints(1);
  double ibs_ms = 0, sampling_ms = 0, descriptor_ms = 0;
  using Clock = std::chrono::steady_clock;
  auto ms = [](Clock::time_point t0) {
    return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
  };
  for (auto _ : state) {
    auto t0 = Clock::now();
    pcl::ibs::InteractionBisectorSurface<pcl::PointXYZL> ibs;
    ibs.setInputCloud(pairSamples());
    ibs.setMaxRefinementRounds(0);
    pcl::PolygonMesh mesh;
    ibs.reconstruct(mesh);
    const auto surface = std::make_shared<const pcl::ibs::IBSMesh>(ibs.getIBS());
    ibs_ms += ms(t0);
    t0 = Clock::now();
    pcl::ibs::IBSImportanceSampling sampler;
    sampler.setInputIBS(surface);
    sampler.setInputSamples(ibs.getSamples());
    sampler.setReferenceObject(2);
    sampler.setOtherObject(1);
    sampler.setTargetSamples(kIBSSamples);
    auto samples = std::make_shared<pcl::PointCloud<pcl::ibs::IBSSample>>();
    sampler.filter(*samples);
    sampling_ms += ms(t0);
    t0 = Clock::now();
    pcl::ibs::RelationDescriptorEstimation estimation;
    estimation.setInputCloud(samples);
    estimation.setIBS(surface);
    estimation.setObjects(a, b);
    estimation.setLabels(2, 1);
    pcl::ibs::RelationDescriptor d;
    benchmark::DoNotOptimize(estimation.compute(d));
    descriptor_ms += ms(t0);
  }
  const double n = static_cast<double>(state.iterations());
  state.counters["ibs_ms"] = ibs_ms / n;
  state.counters["sampling_ms"] = sampling_ms / n;
  state.counters["descriptors_ms"] = descriptor_ms / n;
}

/** Prints, after the console table, each case's median against the baselines. */
class RatioReporter : public benchmark::ConsoleReporter {
public:
  void ReportRuns(const std::vector<Run>& runs) override {
    ConsoleReporter::ReportRuns(runs);
    for (const auto& r : runs)
      if (r.run_type == Run::RT_Aggregate && r.aggregate_name == "median")
        median_ms_[r.run_name.function_name] =
            r.GetAdjustedRealTime() * (r.time_unit == benchmark::kMillisecond ? 1.0 : 1e-3);
  }
  void Finalize() override {
    ConsoleReporter::Finalize();
    const double pair = median_ms_["PairDescriptors"], delaunay = median_ms_["Delaunay"],
                 dis = median_ms_["DIS"];
    if (pair <= 0 || delaunay <= 0)
      return;
    std::printf("\n== descriptor extraction per pair, %zu IBS samples (medians) ==\n", kIBSSamples);
    std::printf("pair descriptors %.2f ms (goal <= 100 ms)  = %.2f x bare Delaunay (%.2f ms)"
                "  = %.0f x DIS (%.4f ms)\n",
                pair, pair / delaunay, delaunay, dis > 0 ? pair / dis : 0.0, dis);
  }

private:
  std::map<std::string, double> median_ms_;
};

} // namespace

BENCHMARK(BM_Delaunay)->Name("Delaunay")->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_DIS)->Name("DIS")->Unit(benchmark::kMicrosecond)->UseRealTime();
BENCHMARK(BM_PairDescriptors)
    ->Name("PairDescriptors")
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  RatioReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  benchmark::Shutdown();
  return 0;
}
