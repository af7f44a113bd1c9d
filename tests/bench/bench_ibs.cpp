// IBS cost against its own lower bound: the bare Qhull Delaunay triangulation of exactly the
// points the IBS hands to Qhull (object samples + bounding-sphere samples), timed in the same run.
//
//   scripts/bench.sh                        # 5 repetitions, medians, ratio table at the end
//   scripts/bench.sh --benchmark_filter=2obj
//
// Benchmarks (scene after the first '/'):
//   IBS_reconstruct/<scene>  InteractionBisectorSurface<PointXYZL>::reconstruct(PolygonMesh&),
//                            no refinement (cup_table: refined against the meshes, defaults)
//   IBS_bisector/<scene>     computeVoronoiBisector on the xyz computeIBS would build
//   IBS_reconstruct_cgal/<scene>, IBS_bisector_cgal/<scene>
//                            the same with VoronoiEngine::CGAL (issue 20: IBS(CGAL) against
//                            bare Qhull and against IBS(Qhull), same points, same run)
//   IBS_reconstruct_cgal_2t/<scene>, IBS_bisector_cgal_2t/<scene>
//                            CGAL on 2 threads (the default sequential triangulation, the
//                            extraction in parallel)
//   IBS_reconstruct_cgal_2tp/<scene>, IBS_bisector_cgal_2tp/<scene>
//                            the same with CGAL's Parallel_tag triangulation (TBB); every
//                            other case runs on 1 thread, except
//   IBS_reconstruct_2t/cup_table  Qhull's refined IBS with its surface tests on 2 threads
// Wall time is the figure (UseRealTime); CPU time is the process's, all threads
// (MeasureProcessCPUTime), so a parallel case's CPU / wall says how much of it ran at once.
//   Delaunay/<scene>         delaunayBaseline on that same xyz (cup_table: the initial points)
//   Delaunay_refined/<scene> delaunayBaseline on the refined samples (cup_table only)
//
// Counters: samples (object samples), sites (given to Qhull), polygons, qhull_ms and extract_ms
// (BisectorStats, per iteration), other_ms (wall - qhull - extraction: input copy, bounding
// sphere, refinement, mesh conversion), peak_MB (VmHWM after the case; the peak is reset through
// /proc/self/clear_refs before it) and peak_delta_MB (that peak above the RSS at the reset).
#include "benchmark_baselines.h"
#include <pcl/PolygonMesh.h>
#include <pcl/conversions.h>

#include <pcl/ibs/filters/mesh_sampling.h>
#include <pcl/ibs/filters/scene_sampler.h>
#include <pcl/ibs/ibs_computation.h>
#include <pcl/ibs/interaction_bisector_surface.h>
#include <pcl/ibs/primitives.h>
#include <pcl/ibs/voronoi_bisector.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <benchmark/benchmark.h>
#include <malloc.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <iostream>
#include <map>
#include <memory>
#include <random>
#include <sstream>
#include <string>
#include <tuple>
#include <vector>

namespace {

using Cloud = pcl::PointCloud<pcl::PointXYZL>;
namespace prim = pcl::ibs::primitives;

// ---------------------------------------------------------------------------------------------
// Scenes

struct Scene {
  std::string name;
  Cloud::Ptr samples{new Cloud};
  Cloud::Ptr reference{new Cloud};   // empty: no refinement
  pcl::ibs::ObjectSurfaces surfaces; // the meshes, for the refinement's surface test
  // Exactly what computeIBS gives Qhull (before refinement): samples, then the bounding sphere.
  std::vector<double> xyz;
  std::vector<std::uint32_t> labels;
};

/** n samples of a mesh with one label, appended to out. */
void sampleInto(const pcl::PolygonMesh& mesh, std::size_t n, std::uint32_t label, unsigned seed,
                Cloud& out) {
  pcl::ibs::MeshSampling sampling;
  sampling.setInputMesh(std::make_shared<pcl::PolygonMesh>(mesh));
  sampling.setTargetSamples(n);
  sampling.setSeed(seed);
  pcl::PointCloud<pcl::PointXYZ> pts;
  if (!sampling.filter(pts) || pts.empty()) {
    std::fprintf(stderr, "bench_ibs: sampling label %u failed\n", label);
    std::exit(2);
  }
  pcl::ibs::appendLabelled(pts, label, out);
}

/** The xyz / labels computeIBS builds from these samples (default parameters). */
void qhullInput(const Cloud& samples, std::vector<double>& xyz,
                std::vector<std::uint32_t>& labels) {
  xyz = pcl::ibs::voronoiSites(samples, pcl::ibs::IBSParameters());
  labels.clear();
  for (const auto& p : samples)
    labels.push_back(p.label);
}

void finish(Scene& s) {
  s.samples->width = static_cast<std::uint32_t>(s.samples->size());
  s.samples->height = 1;
  s.reference->width = static_cast<std::uint32_t>(s.reference->size());
  s.reference->height = 1;
  qhullInput(*s.samples, s.xyz, s.labels);
}

Eigen::Affine3f pose(const Eigen::Vector3f& t, float angle, const Eigen::Vector3f& axis) {
  Eigen::Affine3f a = Eigen::Affine3f::Identity();
  a.translate(t);
  a.rotate(Eigen::AngleAxisf(angle, axis.normalized()));
  return a;
}

/** A rod through a torus (the thesis's "hanging" pair), near but not touching: both curved, so
 * the samples are in general position. n samples in total, split by area. */
Scene makeTwoObjects(std::size_t n) {
  Scene s;
  const auto torus = prim::makeTorus({0.f, 0.f, 0.f}, {0.f, 0.f, 1.f}, 0.30f, 0.08f, 64, 32);
  // Rod: radius 0.06, off the hole's centre by 0.07 (gap to the tube 0.09), tilted by 0.3 rad.
  const auto rod =
      prim::transform(prim::makeCylinder({0.f, 0.f, -0.6f}, {0.f, 0.f, 1.f}, 0.06f, 1.2f, 48, true),
                      pose({0.07f, 0.02f, 0.f}, 0.3f, {1.f, 0.4f, 0.f}));
  const double at = prim::surfaceArea(torus), ar = prim::surfaceArea(rod);
  const auto nt = static_cast<std::size_t>(std::lround(double(n) * at / (at + ar)));
  sampleInto(torus, nt, 1, 11, *s.samples);
  sampleInto(rod, n - nt, 2, 12, *s.samples);
  finish(s);
  return s;
}

/** 20 primitives of five kinds on a 5 x 4 grid, seeded sizes, poses and jitter, a few cm to a
 * decimetre apart; n samples in total, n / 20 each. */
Scene makeTwentyObjects(std::size_t n) {
  Scene s;
  std::mt19937 rng(20240611u);
  std::uniform_real_distribution<float> u(0.f, 1.f);
  const float pitch = 1.0f;
  for (int k = 0; k < 20; ++k) {
    const int gx = k % 5, gy = k / 5;
    const float r = 0.36f + 0.06f * u(rng); // half extent, <= 0.42 -> gaps >= ~0.16
    pcl::PolygonMesh m;
    switch (k % 5) {
    case 0:
      m = prim::makeSphere({0.f, 0.f, 0.f}, r, 3);
      break;
    case 1:
      m = prim::makeBox({-r, -0.8f * r, -0.6f * r}, {r, 0.8f * r, 0.6f * r});
      break;
    case 2:
      m = prim::makeCylinder({0.f, 0.f, -r}, {0.f, 0.f, 1.f}, 0.6f * r, 2.f * r, 48, true);
      break;
    case 3:
      m = prim::makeTorus({0.f, 0.f, 0.f}, {0.f, 0.f, 1.f}, 0.7f * r, 0.28f * r, 48, 24);
      break;
    default:
      m = prim::makeTube({0.f, 0.f, -r}, {0.f, 0.f, 1.f}, 0.45f * r, 0.6f * r, 2.f * r, 48);
      break;
    }
    const Eigen::Vector3f axis(u(rng) - 0.5f, u(rng) - 0.5f, u(rng) - 0.5f);
    const Eigen::Vector3f t(gx * pitch + 0.06f * (u(rng) - 0.5f),
                            gy * pitch + 0.06f * (u(rng) - 0.5f), 0.1f * (u(rng) - 0.5f));
    m = prim::transform(m, pose(t, 3.14159f * u(rng), axis));
    sampleInto(m, n / 20, static_cast<std::uint32_t>(k + 1), 100u + k, *s.samples);
  }
  finish(s);
  return s;
}

/** A mug (tube) standing on a tabletop (box), touching; coarse samples and an 8x reference. */
Scene makeCupTable(std::size_t per_object) {
  Scene s;
  const auto table = prim::makeBox({-0.40f, -0.30f, -0.03f}, {0.40f, 0.30f, 0.f});
  const auto cup = prim::makeTube({0.05f, -0.02f, 0.f}, {0.f, 0.f, 1.f}, 0.036f, 0.040f, 0.10f, 48);
  sampleInto(table, per_object, 1, 21, *s.samples);
  sampleInto(cup, per_object, 2, 22, *s.samples);
  sampleInto(table, 8 * per_object, 1, 31, *s.reference);
  sampleInto(cup, 8 * per_object, 2, 32, *s.reference);
  s.surfaces[1] = pcl::ibs::ObjectSurface::fromMesh(table);
  s.surfaces[2] = pcl::ibs::ObjectSurface::fromMesh(cup);
  finish(s);
  return s;
}

const Scene& scene(const std::string& name) {
  static std::map<std::string, std::unique_ptr<Scene>> cache;
  auto& slot = cache[name];
  if (!slot) {
    Scene s;
    if (name == "2obj/1k")
      s = makeTwoObjects(1000);
    else if (name == "2obj/4k")
      s = makeTwoObjects(4000);
    else if (name == "2obj/16k")
      s = makeTwoObjects(16000);
    else if (name == "20obj/100k")
      s = makeTwentyObjects(100000);
    else if (name == "20obj/1M")
      s = makeTwentyObjects(1000000);
    else if (name == "cup_table")
      s = makeCupTable(1000);
    else {
      std::fprintf(stderr, "bench_ibs: unknown scene %s\n", name.c_str());
      std::exit(2);
    }
    s.name = name;
    slot = std::make_unique<Scene>(std::move(s));
  }
  return *slot;
}

// ---------------------------------------------------------------------------------------------
// Peak memory: reset VmHWM to the current RSS, read it after the case.

double statusKB(const char* key) {
  std::ifstream f("/proc/self/status");
  std::string line;
  const std::string k = std::string(key) + ":";
  while (std::getline(f, line))
    if (line.compare(0, k.size(), k) == 0)
      return std::atof(line.c_str() + k.size());
  return 0.0;
}

class PeakMemory {
public:
  PeakMemory() {
    malloc_trim(0); // give back what earlier cases freed, so their peak does not stay resident
    std::ofstream("/proc/self/clear_refs") << "5";
    start_kb_ = statusKB("VmRSS");
  }
  void report(benchmark::State& st) const {
    const double hwm = statusKB("VmHWM");
    st.counters["peak_MB"] = hwm / 1024.0;
    st.counters["peak_delta_MB"] = std::max(0.0, hwm - start_kb_) / 1024.0;
  }

private:
  double start_kb_ = 0.0;
};

using Clock = std::chrono::steady_clock;
double msSince(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

benchmark::Counter perIteration(double sum) {
  return benchmark::Counter(sum, benchmark::Counter::kAvgIterations);
}

// ---------------------------------------------------------------------------------------------
// Cases

void BM_Reconstruct(benchmark::State& st, std::string name, bool refine,
                    pcl::ibs::VoronoiEngine engine, unsigned threads, bool parallel_triangulation) {
  const Scene& s = scene(name);
  pcl::ibs::InteractionBisectorSurface<pcl::PointXYZL> ibs;
  ibs.setInputCloud(s.samples);
  ibs.setBackend(engine);
  ibs.setNumberOfThreads(threads);
  ibs.setParallelTriangulation(parallel_triangulation);
  if (refine) { // default rounds and budget, as the CLI runs it
    ibs.setReferenceCloud(s.reference);
    ibs.setObjectSurfaces(s.surfaces);
  } else {
    ibs.setMaxRefinementRounds(0);
  }
  PeakMemory mem;
  double qhull = 0, extract = 0, wall = 0;
  std::size_t polygons = 0;
  for (auto _ : st) {
    const auto t0 = Clock::now();
    {
      pcl::PolygonMesh mesh;
      ibs.reconstruct(mesh);
      polygons = mesh.polygons.size();
      benchmark::DoNotOptimize(mesh.polygons.data());
    }
    wall += msSince(t0);
    qhull += ibs.getBisectorStats().qhull_ms;
    extract += ibs.getBisectorStats().extraction_ms;
  }
  mem.report(st);
  const auto& stats = ibs.getBisectorStats();
  if (polygons == 0) {
    st.SkipWithError("reconstruct gave no polygons");
    return;
  }
  if (!refine && stats.sites != s.xyz.size() / 3) {
    st.SkipWithError("IBS gave Qhull other points than the baseline");
    return;
  }
  st.counters["samples"] = double(s.samples->size());
  st.counters["sites"] = double(stats.sites);
  st.counters["polygons"] = double(polygons);
  st.counters["qhull_ms"] = perIteration(qhull);
  st.counters["extract_ms"] = perIteration(extract);
  st.counters["other_ms"] = perIteration(wall - qhull - extract);
  if (refine) {
    const auto& r = ibs.getRefinementReport();
    st.counters["rounds"] = double(r.rounds);
    st.counters["added"] = double(r.samples_added);
    st.counters["pen_init"] = double(r.penetrations_initial);
    st.counters["pen_left"] = double(r.penetrations_left);
  }
}

void BM_Bisector(benchmark::State& st, std::string name, pcl::ibs::VoronoiEngine engine,
                 unsigned threads, bool parallel_triangulation) {
  const Scene& s = scene(name);
  PeakMemory mem;
  double qhull = 0, extract = 0, wall = 0;
  pcl::ibs::BisectorStats stats;
  std::size_t polygons = 0;
  for (auto _ : st) {
    const auto t0 = Clock::now();
    {
      const pcl::ibs::BisectorResult out =
          pcl::ibs::computeBisector(engine, s.xyz, s.labels, threads, parallel_triangulation);
      if (!out.ok()) {
        st.SkipWithError(out.error.c_str());
        break;
      }
      stats = out.stats;
      polygons = out.mesh.size();
      benchmark::DoNotOptimize(out.mesh.polygons.data());
    }
    wall += msSince(t0);
    qhull += stats.qhull_ms;
    extract += stats.extraction_ms;
  }
  mem.report(st);
  st.counters["samples"] = double(s.labels.size());
  st.counters["sites"] = double(stats.sites);
  st.counters["polygons"] = double(polygons);
  st.counters["qhull_ms"] = perIteration(qhull);
  st.counters["extract_ms"] = perIteration(extract);
  st.counters["other_ms"] = perIteration(wall - qhull - extract);
}

void runDelaunay(benchmark::State& st, const std::vector<double>& xyz, std::size_t samples) {
  PeakMemory mem;
  long cells = 0;
  for (auto _ : st) {
    cells = pcl::ibs::delaunayBaseline(xyz);
    benchmark::DoNotOptimize(cells);
  }
  mem.report(st);
  if (cells < 0) {
    st.SkipWithError("Qhull failed");
    return;
  }
  st.counters["samples"] = double(samples);
  st.counters["sites"] = double(xyz.size() / 3);
  st.counters["cells"] = double(cells);
}

void BM_Delaunay(benchmark::State& st, std::string name) {
  const Scene& s = scene(name);
  runDelaunay(st, s.xyz, s.labels.size());
}

/** Delaunay of the samples refinement ends with: the lower bound of the refined IBS. The two
 * engines' refinements may end with other samples (CGAL tests the whole IBS every round), so
 * each has its own. */
void BM_DelaunayRefined(benchmark::State& st, std::string name, pcl::ibs::VoronoiEngine engine) {
  const Scene& s = scene(name);
  static std::map<std::string, std::pair<std::vector<double>, std::size_t>> cache;
  const std::string key = name + pcl::ibs::voronoiEngineName(engine);
  auto it = cache.find(key);
  if (it == cache.end()) {
    pcl::ibs::InteractionBisectorSurface<pcl::PointXYZL> ibs;
    ibs.setInputCloud(s.samples);
    ibs.setBackend(engine);
    ibs.setNumberOfThreads(1); // the samples are the same on any count (test_parallel_ibs)
    ibs.setReferenceCloud(s.reference);
    ibs.setObjectSurfaces(s.surfaces);
    pcl::PolygonMesh mesh;
    ibs.reconstruct(mesh);
    Cloud refined;
    for (const auto& p : *ibs.getSamples())
      refined.push_back(p);
    std::vector<double> xyz;
    std::vector<std::uint32_t> labels;
    qhullInput(refined, xyz, labels);
    it = cache.emplace(key, std::make_pair(std::move(xyz), refined.size())).first;
  }
  runDelaunay(st, it->second.first, it->second.second);
}

// ---------------------------------------------------------------------------------------------
// Ratio table: collects the median aggregates (or the plain runs without repetitions) and prints
// IBS / Delaunay per scene at the end.

class RatioReporter : public benchmark::ConsoleReporter {
public:
  using benchmark::ConsoleReporter::ConsoleReporter;

  void ReportRuns(const std::vector<Run>& runs) override {
    ConsoleReporter::ReportRuns(runs);
    for (const auto& r : runs) {
      if (r.error_occurred)
        continue;
      const bool median = r.run_type == Run::RT_Aggregate && r.aggregate_name == "median";
      const bool plain = r.run_type == Run::RT_Iteration;
      if (!median && !plain)
        continue;
      Entry& e = results_[r.run_name.function_name];
      if (median) {
        e.median = true;
      } else if (e.median) {
        continue; // a median beats single runs
      }
      if (median || e.n == 0) {
        e.ms = toMs(r);
        e.cpu = toMs(r, r.GetAdjustedCPUTime());
        e.counters = r.counters;
        e.n = 1;
      } else { // no repetitions requested: mean over the plain runs
        e.ms = (e.ms * e.n + toMs(r)) / (e.n + 1);
        e.cpu = (e.cpu * e.n + toMs(r, r.GetAdjustedCPUTime())) / (e.n + 1);
        ++e.n;
        e.counters = r.counters;
      }
    }
  }

  void Finalize() override {
    ConsoleReporter::Finalize();
    auto& out = GetOutputStream();
    std::vector<std::string> scenes;
    for (const auto& kv : results_) {
      const auto slash = kv.first.find('/');
      const std::string sc = kv.first.substr(slash + 1);
      if (std::find(scenes.begin(), scenes.end(), sc) == scenes.end())
        scenes.push_back(sc);
    }
    const std::vector<std::string> order = {"2obj/1k",    "2obj/4k",  "2obj/16k",
                                            "20obj/100k", "20obj/1M", "cup_table"};
    std::stable_sort(scenes.begin(), scenes.end(), [&](const auto& a, const auto& b) {
      return std::find(order.begin(), order.end(), a) < std::find(order.begin(), order.end(), b);
    });
    const char* stat = anyMedian() ? "median" : "mean";
    char line[512];
    out << "\n== IBS vs bare Qhull Delaunay on the same points (" << stat << " wall ms) ==\n";
    for (const auto& sc : scenes) {
      const Entry* d = find("Delaunay/" + sc);
      const Entry* rec = find("IBS_reconstruct/" + sc);
      const Entry* bis = find("IBS_bisector/" + sc);
      // The goals: 1.5x bare Delaunay without refinement; with refinement, 4x the Delaunay of
      // the samples refinement ends with (the IBS of those points cannot cost less).
      const Entry* dr = find("Delaunay_refined/" + sc);
      if (d && rec && !dr) {
        std::snprintf(line, sizeof line,
                      "ratio IBS/Delaunay  %-11s %s %5.2f   (goal <= 1.5)  IBS %9.2f ms  "
                      "Delaunay %9.2f ms  %s\n",
                      sc.c_str(), stat, rec->ms / d->ms, rec->ms, d->ms,
                      rec->ms / d->ms <= 1.5 ? "ok" : "ABOVE GOAL");
        out << line;
      }
      if (d && bis) {
        std::snprintf(line, sizeof line,
                      "ratio bisector/Delaunay  %-11s %s %5.2f   (computeVoronoiBisector alone)\n",
                      sc.c_str(), stat, bis->ms / d->ms);
        out << line;
      }
      // Issue 20's measures: the IBS on CGAL (1 and 2 threads) against bare Qhull (goal <= 0.5
      // at 16k and up) and against the IBS on Qhull, all on the same points in the same run;
      // wall (the figure) and the process's CPU time (all threads).
      const Entry* dr_cgal = find("Delaunay_refined_cgal/" + sc);
      for (const char* threads : {"", "_2t", "_2tp"}) {
        const Entry* rec_cgal = find(std::string("IBS_reconstruct_cgal") + threads + "/" + sc);
        if (!rec_cgal)
          continue;
        const char* t = !*threads ? "1 thread" : threads[3] ? "2 thr, Parallel_tag" : "2 threads";
        if (d) {
          const Entry* base = dr_cgal ? dr_cgal : d;
          std::snprintf(line, sizeof line,
                        "ratio IBS(CGAL, %s)/Delaunay  %-11s %s wall %5.2f  cpu %5.2f   "
                        "IBS(CGAL) wall %9.2f ms  cpu %9.2f ms%s\n",
                        t, sc.c_str(), stat, rec_cgal->ms / base->ms, rec_cgal->cpu / base->cpu,
                        rec_cgal->ms, rec_cgal->cpu,
                        dr_cgal ? "   (goal <= 1.5; of the Delaunay of CGAL's refined points)"
                                : "   (goal <= 0.5 at 16k and up)");
          out << line;
        }
        const Entry* q = find(std::string("IBS_reconstruct") + (*threads ? "_2t" : "") + "/" + sc);
        if (!q)
          q = rec; // Qhull's unrefined IBS has no parallel step: its one-thread case
        if (q) {
          std::snprintf(line, sizeof line,
                        "ratio IBS(CGAL, %s)/IBS(Qhull)  %-11s %s wall %5.2f  cpu %5.2f\n", t,
                        sc.c_str(), stat, rec_cgal->ms / q->ms, rec_cgal->cpu / q->cpu);
          out << line;
        }
      }
      if (dr && rec) {
        std::snprintf(line, sizeof line,
                      "ratio IBS/Delaunay(refined points)  %-11s %s %5.2f   (goal <= 4.0; Delaunay "
                      "of the %0.f refined samples: %.2f ms; of the initial ones: %.2f ms)  %s\n",
                      sc.c_str(), stat, rec->ms / dr->ms, counter(*dr, "samples"), dr->ms,
                      d ? d->ms : 0.0, rec->ms / dr->ms <= 4.0 ? "ok" : "ABOVE GOAL");
        out << line;
      }
    }
    out << "\n== where the IBS time goes (" << stat << " ms per call) ==\n";
    for (const auto& sc : scenes)
      for (const char* kind :
           {"IBS_reconstruct/", "IBS_reconstruct_2t/", "IBS_bisector/", "IBS_reconstruct_cgal/",
            "IBS_bisector_cgal/", "IBS_reconstruct_cgal_2t/", "IBS_bisector_cgal_2t/",
            "IBS_reconstruct_cgal_2tp/", "IBS_bisector_cgal_2tp/"})
        if (const Entry* e = find(kind + sc)) {
          const double q = counter(*e, "qhull_ms"), x = counter(*e, "extract_ms"),
                       o = counter(*e, "other_ms"), t = q + x + o;
          std::snprintf(line, sizeof line,
                        "split %-28s qhull %8.2f (%4.1f%%)  extraction %8.2f (%4.1f%%)  "
                        "%s %8.2f (%4.1f%%)  samples %6.0f  sites %6.0f  polygons %7.0f\n",
                        (kind + sc).c_str(), q, 100 * q / t, x, 100 * x / t,
                        sc == "cup_table" && std::string(kind).rfind("IBS_reconstruct", 0) == 0
                            ? "refine+other"
                            : "other",
                        o, 100 * o / t, counter(*e, "samples"), counter(*e, "sites"),
                        counter(*e, "polygons"));
          out << line;
        }
    for (const auto& sc : scenes)
      for (const char* kind : {"IBS_reconstruct/", "IBS_reconstruct_2t/", "IBS_reconstruct_cgal/",
                               "IBS_reconstruct_cgal_2t/", "IBS_reconstruct_cgal_2tp/"})
        if (const Entry* e = find(kind + sc); e && e->counters.count("rounds")) {
          std::snprintf(line, sizeof line,
                        "refinement %-32s rounds %.0f  samples added %.0f  penetrations %.0f -> "
                        "%.0f\n",
                        (kind + sc).c_str(), counter(*e, "rounds"), counter(*e, "added"),
                        counter(*e, "pen_init"), counter(*e, "pen_left"));
          out << line;
        }
    out << "\n== peak memory (VmHWM after the case, and above the RSS at its start) ==\n";
    for (const auto& sc : scenes)
      for (const char* kind :
           {"IBS_reconstruct/", "IBS_bisector/", "IBS_reconstruct_cgal/",
            "IBS_reconstruct_cgal_2t/", "Delaunay/", "Delaunay_refined/", "Delaunay_refined_cgal/"})
        if (const Entry* e = find(kind + sc)) {
          std::snprintf(line, sizeof line, "peak %-28s %8.1f MB   delta %8.1f MB\n",
                        (kind + sc).c_str(), counter(*e, "peak_MB"), counter(*e, "peak_delta_MB"));
          out << line;
        }
    out.flush();
  }

private:
  struct Entry {
    double ms = 0;  ///< wall
    double cpu = 0; ///< the process's CPU time, every thread
    bool median = false;
    int n = 0;
    benchmark::UserCounters counters;
  };

  static double toMs(const Run& r) { return toMs(r, r.GetAdjustedRealTime()); }
  static double toMs(const Run& r, double t) { // t in r.time_unit
    switch (r.time_unit) {
    case benchmark::kNanosecond:
      return t * 1e-6;
    case benchmark::kMicrosecond:
      return t * 1e-3;
    case benchmark::kMillisecond:
      return t;
    default:
      return t * 1e3;
    }
  }
  static double counter(const Entry& e, const char* key) {
    const auto it = e.counters.find(key);
    return it == e.counters.end() ? std::nan("") : it->second.value;
  }
  const Entry* find(const std::string& key) const {
    const auto it = results_.find(key);
    return it == results_.end() ? nullptr : &it->second;
  }
  bool anyMedian() const {
    for (const auto& kv : results_)
      if (kv.second.median)
        return true;
    return false;
  }

  std::map<std::string, Entry> results_;
};

void registerAll() {
  using pcl::ibs::VoronoiEngine;
  auto finishReg = [](benchmark::internal::Benchmark* b) {
    b->Unit(benchmark::kMillisecond)->UseRealTime()->MeasureProcessCPUTime();
  };
  for (const std::string sc : {"2obj/1k", "2obj/4k", "2obj/16k", "20obj/100k", "20obj/1M"}) {
    // A million samples: one iteration a repetition, 3 repetitions (a Qhull run is minutes).
    auto reg = [&](benchmark::internal::Benchmark* b) {
      finishReg(b);
      if (sc == "20obj/1M")
        b->Iterations(1)->Repetitions(3);
    };
    reg(benchmark::RegisterBenchmark(("Delaunay/" + sc).c_str(), BM_Delaunay, sc));
    // Qhull on one thread (its unrefined IBS has no parallel step); CGAL on one and two.
    for (const auto& [engine, threads, parallel, tag] :
         {std::make_tuple(VoronoiEngine::Qhull, 1u, false, "/"),
          std::make_tuple(VoronoiEngine::CGAL, 1u, false, "_cgal/"),
          std::make_tuple(VoronoiEngine::CGAL, 2u, false, "_cgal_2t/"),
          std::make_tuple(VoronoiEngine::CGAL, 2u, true, "_cgal_2tp/")}) {
      reg(benchmark::RegisterBenchmark((std::string("IBS_bisector") + tag + sc).c_str(),
                                       BM_Bisector, sc, engine, threads, parallel));
      reg(benchmark::RegisterBenchmark((std::string("IBS_reconstruct") + tag + sc).c_str(),
                                       BM_Reconstruct, sc, false, engine, threads, parallel));
    }
  }
  const std::string cup = "cup_table";
  finishReg(benchmark::RegisterBenchmark(("Delaunay/" + cup).c_str(), BM_Delaunay, cup));
  finishReg(benchmark::RegisterBenchmark(("Delaunay_refined/" + cup).c_str(), BM_DelaunayRefined,
                                         cup, VoronoiEngine::Qhull));
  finishReg(benchmark::RegisterBenchmark(("Delaunay_refined_cgal/" + cup).c_str(),
                                         BM_DelaunayRefined, cup, VoronoiEngine::CGAL));
  // The refined IBS: both engines on one and two threads (Qhull's surface tests run on them).
  for (const auto& [engine, threads, parallel, tag] :
       {std::make_tuple(VoronoiEngine::Qhull, 1u, false, "/"),
        std::make_tuple(VoronoiEngine::Qhull, 2u, false, "_2t/"),
        std::make_tuple(VoronoiEngine::CGAL, 1u, false, "_cgal/"),
        std::make_tuple(VoronoiEngine::CGAL, 2u, false, "_cgal_2t/"),
        std::make_tuple(VoronoiEngine::CGAL, 2u, true, "_cgal_2tp/")})
    finishReg(benchmark::RegisterBenchmark((std::string("IBS_reconstruct") + tag + cup).c_str(),
                                           BM_Reconstruct, cup, true, engine, threads, parallel));
}

} // namespace

int main(int argc, char** argv) {
  registerAll();
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv))
    return 1;
  // Tabular counters; colour only on a terminal (the ratio table is meant to be grepped).
  RatioReporter reporter(isatty(fileno(stdout)) ? benchmark::ConsoleReporter::OO_ColorTabular
                                                : benchmark::ConsoleReporter::OO_Tabular);
  benchmark::RunSpecifiedBenchmarks(&reporter);
  benchmark::Shutdown();
  return 0;
}
