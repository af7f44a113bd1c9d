// The IBS on CGAL at one and at two threads (issue 20, item 4). Two threads triangulate with
// CGAL's Parallel_tag (range insertion under a lock grid, when the library was built with TBB)
// and extract the polygons in parallel; one thread uses the Sequential_tag triangulation. The
// Delaunay triangulation of a point set is unique (exact predicates, symbolic perturbation of
// cospherical sites), so the IBS must not depend on the thread count: the same vertices (bit
// for bit: each is the circumcentre of its four sites in the order of their indices), the same
// polygons with the same corners from the same first corner, the same provenance and the same
// regions of space. Checked on samples of two curved surfaces (general position), on an exact
// lattice (every cube cospherical), on duplicated sites (the lowest index must stand for its
// place whichever thread inserts last), and on a refined IBS (a triangulation grown over the
// rounds, its surface tests on the same threads).
#include "../pcl_ibs/src/benchmark_baselines.h"

#include <pcl/ibs/analysis/scene_ibs.h>
#include <pcl/ibs/ibs_computation.h>
#include <pcl/ibs/primitives.h>
#include <pcl/ibs/voronoi_bisector.h>

#include "ibs_fixtures.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <random>
#include <vector>

namespace {
namespace prim = pcl::ibs::primitives;
using Cloud = pcl::PointCloud<pcl::PointXYZL>;
using pcl::ibs::VoronoiEngine;
using pcl_ibs_test::addPoint;
using pcl_ibs_test::dyadicGridBox;

/** Bitwise equality of two floats (a vertex must be the same number, not a near one). */
bool same(float a, float b) {
  return std::memcmp(&a, &b, sizeof a) == 0;
}

/** The two meshes are one: vertex for vertex, polygon for polygon, region for region. */
void expectSameMesh(const pcl::ibs::IBSMesh& one, const pcl::ibs::IBSMesh& two) {
  ASSERT_GT(one.size(), 0u);
  ASSERT_EQ(one.vertices.size(), two.vertices.size());
  std::size_t moved = 0;
  for (std::size_t v = 0; v < one.vertices.size(); ++v) {
    const auto &a = one.vertices[v], &b = two.vertices[v];
    moved += !(same(a.x, b.x) && same(a.y, b.y) && same(a.z, b.z));
  }
  EXPECT_EQ(moved, 0u) << "vertices at another place or index on two threads";
  ASSERT_EQ(one.polygons.size(), two.polygons.size());
  std::size_t other = 0;
  for (std::size_t k = 0; k < one.polygons.size(); ++k) {
    const auto &a = one.info[k], &b = two.info[k];
    other += one.polygons[k].vertices != two.polygons[k].vertices || a.label_a != b.label_a ||
             a.label_b != b.label_b || a.sample_a != b.sample_a || a.sample_b != b.sample_b ||
             !same(a.area, b.area) || !same(a.distance, b.distance);
  }
  EXPECT_EQ(other, 0u) << "polygons (corners, sites, area) differ on two threads";
  EXPECT_EQ(one.num_regions, two.num_regions);
  EXPECT_EQ(one.sample_region, two.sample_region);
}

/** The sites computeIBS would triangulate for these samples (default trimming sphere). */
void sitesOf(const Cloud& samples, std::vector<double>& xyz, std::vector<std::uint32_t>& labels) {
  xyz = pcl::ibs::voronoiSites(samples, pcl::ibs::IBSParameters());
  labels.clear();
  for (const auto& p : samples)
    labels.push_back(p.label);
}

/** The bisector at 1 thread and at 2 (the sequential triangulation, then CGAL's parallel one);
 * the 2-thread ones must have run as asked. */
void expectSameOnOneAndTwoThreads(const std::vector<double>& xyz,
                                  const std::vector<std::uint32_t>& labels,
                                  pcl::ibs::BisectorResult* one_out = nullptr) {
  const auto one = pcl::ibs::computeDelaunayBisector(xyz, labels, 1);
  ASSERT_TRUE(one.ok()) << one.error;
  EXPECT_EQ(one.stats.threads, 1u);
  EXPECT_FALSE(one.stats.parallel_triangulation);
  for (const bool parallel_triangulation : {false, true}) {
    SCOPED_TRACE(parallel_triangulation ? "Parallel_tag" : "Sequential_tag");
    const auto two = pcl::ibs::computeDelaunayBisector(xyz, labels, 2, parallel_triangulation);
    ASSERT_TRUE(two.ok()) << two.error;
    EXPECT_EQ(two.stats.threads, 2u);
#ifdef PCL_IBS_EXPECT_PARALLEL_TRIANGULATION
    EXPECT_EQ(two.stats.parallel_triangulation, parallel_triangulation) << "built with TBB";
#endif
    expectSameMesh(one.mesh, two.mesh);
    EXPECT_EQ(one.stats.voronoi_vertices, two.stats.voronoi_vertices);
    EXPECT_EQ(one.stats.interface_sites, two.stats.interface_sites);
    EXPECT_EQ(one.stats.unbounded_dropped, two.stats.unbounded_dropped);
  }
  if (one_out)
    *one_out = one;
}

} // namespace

// A ball inside a torus's hole (gap 0.2), 6,000 random samples each: general position.
TEST(ParallelIBS, CurvedSurfacesGiveTheSameIBSOnOneAndTwoThreads) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> u(0.f, 1.f);
  Cloud c;
  for (int i = 0; i < 6000; ++i) {
    const float z = 2.f * u(rng) - 1.f, phi = 6.2831853f * u(rng), r = std::sqrt(1.f - z * z);
    addPoint(c, r * std::cos(phi), r * std::sin(phi), z, 1);
  }
  for (int i = 0; i < 6000; ++i) {
    const float a = 6.2831853f * u(rng), b = 6.2831853f * u(rng);
    const float w = 1.6f + 0.4f * std::cos(b);
    addPoint(c, w * std::cos(a), w * std::sin(a), 0.4f * std::sin(b), 2);
  }
  std::vector<double> xyz;
  std::vector<std::uint32_t> labels;
  sitesOf(c, xyz, labels);
  expectSameOnOneAndTwoThreads(xyz, labels);
}

// Two lattice boxes 0.5 apart (1,538 sites each): every lattice cube is 8 cospherical sites,
// the case where only a unique triangulation (symbolic perturbation) keeps the two equal.
TEST(ParallelIBS, AnExactGridGivesTheSameIBSOnOneAndTwoThreads) {
  Cloud c;
  dyadicGridBox(c, 0.f, 16, 1);
  dyadicGridBox(c, 2.5f, 16, 2);
  std::vector<double> xyz;
  std::vector<std::uint32_t> labels;
  sitesOf(c, xyz, labels);
  expectSameOnOneAndTwoThreads(xyz, labels);
}

// The same lattice with each site of one box listed twice (the copy after all originals): a
// place stands for its lowest index, as on one thread, so every copy is no Voronoi site
// (region -1) and every original is one.
TEST(ParallelIBS, DuplicatedSitesKeepTheLowestIndexOnTwoThreads) {
  Cloud c;
  dyadicGridBox(c, 0.f, 16, 1);
  const std::size_t originals = c.size();
  dyadicGridBox(c, 2.5f, 16, 2);
  for (std::size_t i = 0; i < originals; ++i)
    c.push_back(c[i]);
  std::vector<double> xyz;
  std::vector<std::uint32_t> labels;
  sitesOf(c, xyz, labels);
  pcl::ibs::BisectorResult one;
  expectSameOnOneAndTwoThreads(xyz, labels, &one);
  ASSERT_EQ(one.mesh.sample_region.size(), c.size());
  for (std::size_t i = 0; i < c.size(); ++i) {
    if (i >= c.size() - originals)
      EXPECT_EQ(one.mesh.sample_region[i], -1) << "copy " << i << " stands for its place";
    else
      EXPECT_GE(one.mesh.sample_region[i], 0) << "original " << i << " is not a site";
  }
}

// A cup 3 cm above a table refined against its meshes: the same samples added in the same
// rounds and the same final IBS on one and two threads (the grown triangulation, its parallel
// insertions, and the surface tests all on those threads).
TEST(ParallelIBS, ARefinedIBSIsTheSameOnOneAndTwoThreads) {
  using V = Eigen::Vector3f;
  pcl::ibs::Scene scene;
  scene.objects = {
      pcl_ibs_test::meshObject("table", 1, prim::makeBox(V(-1, -1, -0.05f), V(1, 1, 0))),
      pcl_ibs_test::meshObject("cup", 2,
                               prim::makeTube(V(0, 0, 0.03f), V(0, 0, 1), 0.12f, 0.15f, 0.3f, 48))};
  pcl::ibs::SceneIBS runs[2];
  for (unsigned t = 1; t <= 2; ++t) {
    pcl::ibs::SceneIBSParameters params;
    params.sampling.samples_per_object = 1000;
    params.sampling.seed = 3;
    params.ibs.engine = VoronoiEngine::CGAL;
    params.ibs.threads = t;
    params.ibs.parallel_triangulation = t > 1;
    runs[t - 1] = pcl::ibs::computeSceneIBS(scene, params);
    ASSERT_TRUE(runs[t - 1].surface);
  }
  const auto &one = *runs[0].surface, &two = *runs[1].surface;
  EXPECT_GT(one.getRefinementReport().rounds, 0u);
  EXPECT_EQ(one.getRefinementReport().rounds, two.getRefinementReport().rounds);
  EXPECT_EQ(two.getBisectorStats().threads, 2u);
#ifdef PCL_IBS_EXPECT_PARALLEL_TRIANGULATION
  EXPECT_TRUE(two.getBisectorStats().parallel_triangulation);
#endif
  const auto &a = *one.getSamples(), &b = *two.getSamples();
  ASSERT_EQ(a.size(), b.size());
  std::size_t other = 0;
  for (std::size_t i = 0; i < a.size(); ++i)
    other += !(same(a[i].x, b[i].x) && same(a[i].y, b[i].y) && same(a[i].z, b[i].z) &&
               a[i].label == b[i].label);
  EXPECT_EQ(other, 0u) << "refinement added other samples on two threads";
  expectSameMesh(one.getIBS(), two.getIBS());
}
