// Incremental refinement on CGAL (issue 20, item 2): the refinement rounds insert their new
// samples into the triangulation of the previous round. The Delaunay triangulation of a point
// set does not depend on the order the points went in, so the IBS extracted after each insertion
// must be the one a new triangulation of the same sites gives: the same polygon for every pair
// of sites, with the same corners and area, and the same regions of space. Checked on the
// sample sets a real refinement produces (a cup standing 3 cm above a table; a box sunk 1 mm
// into one), inserted in the batches the rounds would use, and end to end: the refinement on
// CGAL leaves no penetration, as on Qhull.
#include "../pcl_ibs/src/delaunay_bisector.h"

#include <pcl/ibs/analysis/scene_ibs.h>
#include <pcl/ibs/betti_numbers.h>
#include <pcl/ibs/ibs_computation.h>
#include <pcl/ibs/primitives.h>

#include "ibs_fixtures.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <utility>
#include <vector>

namespace {
namespace prim = pcl::ibs::primitives;
using V = Eigen::Vector3f;
using pcl::ibs::VoronoiEngine;
using pcl_ibs_test::meshObject;

pcl::ibs::Scene cupOnTable() {
  pcl::ibs::Scene s;
  s.objects = {
      meshObject("table", 1, prim::makeBox(V(-1, -1, -0.05f), V(1, 1, 0))),
      meshObject("cup", 2, prim::makeTube(V(0, 0, 0.03f), V(0, 0, 1), 0.12f, 0.15f, 0.3f, 48))};
  return s;
}

pcl::ibs::Scene boxSunkIntoTable() {
  pcl::ibs::Scene s;
  s.objects = {meshObject("table", 1, prim::makeBox(V(-0.5f, -0.5f, -0.03f), V(0.5f, 0.5f, 0))),
               meshObject("box", 2, prim::makeBox(V(-0.1f, -0.1f, -0.001f), V(0.1f, 0.1f, 0.2f)))};
  return s;
}

pcl::ibs::SceneIBS refineOn(VoronoiEngine engine, const pcl::ibs::Scene& scene) {
  pcl::ibs::SceneIBSParameters params;
  params.sampling.samples_per_object = 1000;
  params.sampling.seed = 3;
  params.ibs.engine = engine;
  return pcl::ibs::computeSceneIBS(scene, params);
}

/** Per site pair: area and corner positions (the mesh's own order may differ). */
struct Ridge {
  double area = 0;
  std::vector<Eigen::Vector3f> corners;
};
std::map<std::pair<std::uint32_t, std::uint32_t>, Ridge> ridges(const pcl::ibs::IBSMesh& m) {
  std::map<std::pair<std::uint32_t, std::uint32_t>, Ridge> out;
  for (std::size_t k = 0; k < m.size(); ++k) {
    const auto& info = m.info[k];
    Ridge& r =
        out[{std::min(info.sample_a, info.sample_b), std::max(info.sample_a, info.sample_b)}];
    r.area += info.area;
    for (const auto v : m.polygons[k].vertices)
      r.corners.push_back(m.vertices[v].getVector3fMap());
  }
  return out;
}

void expectSameBisector(const pcl::ibs::BisectorResult& grown,
                        const pcl::ibs::BisectorResult& scratch) {
  ASSERT_TRUE(grown.ok()) << grown.error;
  ASSERT_TRUE(scratch.ok()) << scratch.error;
  const auto g = ridges(grown.mesh), s = ridges(scratch.mesh);
  ASSERT_EQ(g.size(), s.size());
  for (const auto& [pair, ridge] : s) {
    const auto it = g.find(pair);
    ASSERT_NE(it, g.end()) << "no polygon between sites " << pair.first << ", " << pair.second;
    // A corner is a circumcentre (inexact construction) of one cell of its group, stored in
    // float: another triangulation may take it from another cell of the group, 1e-7 away, so a
    // tiny polygon's area may differ by about perimeter x 1e-7 (sqrt(area) x 1e-6 bounds it).
    EXPECT_NEAR(it->second.area, ridge.area, 1e-5 * ridge.area + 1e-6 * std::sqrt(ridge.area));
    ASSERT_EQ(it->second.corners.size(), ridge.corners.size());
    for (const auto& c : ridge.corners) {
      float nearest = INFINITY;
      for (const auto& d : it->second.corners)
        nearest = std::min(nearest, (c - d).norm());
      EXPECT_LE(nearest, 1e-6f) << "a corner of the new triangulation's polygon is missing";
    }
  }
  // Vertex for vertex: a grown triangulation keeps its cells in another order than a new one
  // (the order of the insertions), and the mesh must not show it. Each polygon's corners in the
  // same order from the same first corner, which is what a fan or a per-triangle weight sees.
  ASSERT_EQ(grown.mesh.polygons.size(), scratch.mesh.polygons.size());
  ASSERT_EQ(grown.mesh.vertices.size(), scratch.mesh.vertices.size());
  std::size_t other_order = 0, first_other = 0;
  for (std::size_t k = 0; k < scratch.mesh.polygons.size(); ++k)
    if (grown.mesh.polygons[k].vertices != scratch.mesh.polygons[k].vertices && !other_order++)
      first_other = k;
  EXPECT_EQ(other_order, 0u) << "polygons listed otherwise, the first: " << first_other;
  float moved = 0.f;
  for (std::size_t v = 0; v < scratch.mesh.vertices.size(); ++v)
    moved = std::max(
        moved, (grown.mesh.vertices[v].getVector3fMap() - scratch.mesh.vertices[v].getVector3fMap())
                   .norm());
  EXPECT_LE(moved, 1e-6f) << "a vertex of the grown mesh is not the new mesh's of its index";
  EXPECT_EQ(grown.mesh.num_regions, scratch.mesh.num_regions);
  EXPECT_EQ(grown.mesh.sample_region, scratch.mesh.sample_region);
  EXPECT_EQ(grown.stats.voronoi_vertices, scratch.stats.voronoi_vertices);
  EXPECT_EQ(grown.stats.interface_sites, scratch.stats.interface_sites);
}

/** A real refinement's final samples, the first `initial` of them triangulated first and the
 * rest inserted in three batches; after every batch the grown triangulation's IBS must be a new
 * triangulation's. */
void expectInsertionEqualsScratch(const pcl::ibs::Scene& scene) {
  const auto refined = refineOn(VoronoiEngine::CGAL, scene);
  ASSERT_TRUE(refined.surface);
  const auto& samples = *refined.surface->getSamples();
  const std::size_t initial = refined.sampled.samples->size();
  ASSERT_GT(samples.size(), initial + 30) << "the refinement must have added samples";
  const std::size_t added = samples.size() - initial;
  // The trimming sphere of the first diagram stays for every round, as computeIBS keeps it.
  const auto sphere = pcl::ibs::boundingSphereSamples(samples, 1.5f, 512);
  pcl::ibs::detail::IncrementalDelaunayBisector grown;
  for (int batch = 0; batch <= 3; ++batch) {
    SCOPED_TRACE("batch " + std::to_string(batch));
    const std::size_t n = initial + added * static_cast<std::size_t>(batch) / 3;
    std::vector<double> xyz;
    std::vector<std::uint32_t> labels;
    for (std::size_t i = 0; i < n; ++i) {
      xyz.insert(xyz.end(), {double(samples[i].x), double(samples[i].y), double(samples[i].z)});
      labels.push_back(samples[i].label);
    }
    for (const auto& p : sphere)
      xyz.insert(xyz.end(), {p.x(), p.y(), p.z()});
    const auto g = batch == 0 ? grown.build(xyz, labels) : grown.insert(xyz, labels);
    EXPECT_EQ(grown.objectSites(), n);
    expectSameBisector(g, pcl::ibs::computeDelaunayBisector(xyz, labels));
  }
}

/** The refinement on either engine (CGAL: the grown triangulation, its whole IBS tested every
 * round) leaves no IBS vertex inside a solid and one sheet between the two objects, as the
 * geometry dictates; off a sunk box's overlap rim (docs/contact.md), no penetration at all. */
void expectRefinedOnBothEngines(const pcl::ibs::Scene& scene, bool sunk) {
  for (const auto engine : {VoronoiEngine::CGAL, VoronoiEngine::Qhull}) {
    SCOPED_TRACE(pcl::ibs::voronoiEngineName(engine));
    const auto r = refineOn(engine, scene);
    ASSERT_TRUE(r.surface);
    const auto& report = r.surface->getRefinementReport();
    EXPECT_GT(report.penetrations_initial, 0u);
    EXPECT_EQ(report.inside_solid_left, 0u) << pcl_ibs_test::describeRefinement(report);
    if (!sunk) {
      EXPECT_EQ(report.penetrations_left, 0u) << pcl_ibs_test::describeRefinement(report);
    }
    const auto& ibs = r.surface->getIBS();
    EXPECT_EQ(pcl::ibs::computeBettiNumbers(ibs, ibs.polygonsOfPair(1, 2)),
              (pcl::ibs::BettiNumbers{1, 0, 0}));
    if (engine == VoronoiEngine::CGAL) {
      for (const auto& round : report.per_round) {
        EXPECT_TRUE(round.whole_ibs) << "CGAL tests the whole grown IBS every round";
      }
    }
  }
}

} // namespace

TEST(IncrementalRefinement, InsertingIntoTheCupOnTableTriangulationEqualsANewOne) {
  expectInsertionEqualsScratch(cupOnTable());
}

TEST(IncrementalRefinement, InsertingIntoTheSunkBoxTriangulationEqualsANewOne) {
  expectInsertionEqualsScratch(boxSunkIntoTable());
}

TEST(IncrementalRefinement, TheCupOnTableRefinesToNoPenetrationOnBothEngines) {
  expectRefinedOnBothEngines(cupOnTable(), false);
}

TEST(IncrementalRefinement, TheSunkBoxRefinesToNoPenetrationOnBothEngines) {
  expectRefinedOnBothEngines(boxSunkIntoTable(), true);
}
