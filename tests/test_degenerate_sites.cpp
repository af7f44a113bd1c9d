// Degenerate sites on both Voronoi engines (issue 20, item 3). Qhull decides in floating point:
// it merges facets whose circumspheres agree within its round-off ('Qbb', no 'Qt'/'QJ'), and
// the trimming sphere's samples are jittered off the sphere because exactly cospherical input
// makes it merge one huge facet. CGAL decides exactly: cells whose circumspheres coincide
// exactly are one Voronoi vertex (the exact in-sphere test), so exactly degenerate input needs
// neither jitter nor a tolerance. The inputs below are exactly degenerate in float (integer
// and dyadic coordinates), so their answers are known: every site on one sphere has its
// centre as the one Voronoi vertex all ridges share; a grid's cospherical cubes are one vertex
// each, never a cluster; and samples of two objects at the same place have no bisector.
#include <pcl/ibs/betti_numbers.h>
#include <pcl/ibs/ibs_computation.h>

#include "ibs_fixtures.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <map>
#include <set>
#include <utility>

namespace {
using Cloud = pcl::PointCloud<pcl::PointXYZL>;
using pcl::ibs::VoronoiEngine;
using pcl_ibs_test::addPoint;
using pcl_ibs_test::dyadicGridBox;

constexpr VoronoiEngine kEngines[] = {VoronoiEngine::Qhull, VoronoiEngine::CGAL};

pcl::ibs::IBSResult computeOn(VoronoiEngine engine, const Cloud& cloud) {
  pcl::ibs::IBSParameters params;
  params.engine = engine;
  return pcl::ibs::computeIBS(cloud, nullptr, nullptr, params);
}

/** IBS area per site pair (lower index first). */
std::map<std::pair<std::uint32_t, std::uint32_t>, double> areaByPair(const pcl::ibs::IBSMesh& m) {
  std::map<std::pair<std::uint32_t, std::uint32_t>, double> out;
  for (const auto& info : m.info)
    out[{std::min(info.sample_a, info.sample_b), std::max(info.sample_a, info.sample_b)}] +=
        info.area;
  return out;
}

/** The closest two mesh vertices in the lattice's slab 0 <= y, z <= 1 (a cluster of unmerged
 * Voronoi vertices makes it ~0; near the trimming sphere vertices may legitimately be close). */
double closestVertexPair(const pcl::ibs::IBSMesh& m) {
  std::vector<Eigen::Vector3f> in;
  for (const auto& v : m.vertices)
    if (v.y >= 0.f && v.y <= 1.f && v.z >= 0.f && v.z <= 1.f)
      in.push_back(v.getVector3fMap());
  double best = INFINITY;
  for (std::size_t i = 0; i < in.size(); ++i)
    for (std::size_t j = i + 1; j < in.size(); ++j)
      best = std::min(best, double((in[i] - in[j]).norm()));
  return best;
}

void expectSameIBS(const pcl::ibs::IBSMesh& qhull, const pcl::ibs::IBSMesh& cgal) {
  const auto q = areaByPair(qhull), g = areaByPair(cgal);
  EXPECT_EQ(q.size(), g.size());
  for (const auto& [pair, area] : q) {
    const auto it = g.find(pair);
    ASSERT_NE(it, g.end()) << "CGAL has no polygon between samples " << pair.first << ", "
                           << pair.second;
    EXPECT_NEAR(it->second, area, 1e-4 * std::max(1e-3, area));
  }
}

/** Computes the IBS of c on both engines, checks each, and expects the two to be the same. */
void onBothEngines(const Cloud& c, const std::function<void(const pcl::ibs::IBSResult&)>& check) {
  std::map<VoronoiEngine, pcl::ibs::IBSMesh> meshes;
  for (const auto engine : kEngines) {
    SCOPED_TRACE(pcl::ibs::voronoiEngineName(engine));
    const auto r = computeOn(engine, c);
    ASSERT_TRUE(r.ok()) << r.error;
    check(r);
    meshes[engine] = r.mesh;
  }
  expectSameIBS(meshes[VoronoiEngine::Qhull], meshes[VoronoiEngine::CGAL]);
}

} // namespace

// The 30 integer points of the sphere x^2 + y^2 + z^2 = 25, split into two objects by a plane
// through the centre: the centre is equidistant from all 30 sites, so it is the one Voronoi
// vertex every ridge between them passes through (each ridge is a wedge from it), and the IBS
// is a fan about it: one disk.
TEST(DegenerateSites, CosphericalSitesShareTheCentreAsOneVertex) {
  Cloud c;
  for (int x = -5; x <= 5; ++x)
    for (int y = -5; y <= 5; ++y)
      for (int z = -5; z <= 5; ++z)
        if (x * x + y * y + z * z == 25) {
          const bool upper = z > 0 || (z == 0 && (y > 0 || (y == 0 && x > 0)));
          addPoint(c, float(x), float(y), float(z), upper ? 1 : 2);
        }
  ASSERT_EQ(c.size(), 30u);
  onBothEngines(c, [](const pcl::ibs::IBSResult& r) {
    std::vector<std::uint32_t> at_centre;
    for (std::uint32_t v = 0; v < r.mesh.vertices.size(); ++v)
      if (r.mesh.vertices[v].getVector3fMap().norm() < 1e-5f)
        at_centre.push_back(v);
    ASSERT_EQ(at_centre.size(), 1u) << "the centre must be one Voronoi vertex, not a cluster";
    for (const auto& poly : r.mesh.polygons)
      EXPECT_NE(std::find(poly.vertices.begin(), poly.vertices.end(), at_centre[0]),
                poly.vertices.end())
          << "every ridge between two of the sites passes through the centre";
    EXPECT_EQ(pcl::ibs::computeBettiNumbers(r.mesh), (pcl::ibs::BettiNumbers{1, 0, 0}));
  });
}

// Two boxes on one exact lattice, 0.5 apart: every lattice cube is 8 cospherical sites. Their
// bisector between the facing faces is the plane x = 1.25, one disk, and both engines give the
// same polygons (same site pairs and areas) with no cluster of coincident vertices.
TEST(DegenerateSites, AnExactGridGivesTheSameIBSOnBothEngines) {
  Cloud c;
  dyadicGridBox(c, 0.f, 8, 1);
  dyadicGridBox(c, 1.5f, 8, 2);
  onBothEngines(c, [](const pcl::ibs::IBSResult& r) {
    EXPECT_EQ(pcl::ibs::computeBettiNumbers(r.mesh), (pcl::ibs::BettiNumbers{1, 0, 0}));
    EXPECT_GT(closestVertexPair(r.mesh), 1e-4) << "cospherical cells left unmerged";
    std::size_t between = 0;
    for (std::size_t k = 0; k < r.mesh.size(); ++k) {
      const Eigen::Vector3f m = r.mesh.centroid(k);
      if (m.y() > 0.1f && m.y() < 0.9f && m.z() > 0.1f && m.z() < 0.9f) {
        EXPECT_NEAR(m.x(), 1.25f, 1e-5f);
        ++between;
      }
    }
    EXPECT_GT(between, 0u);
  });
}

// Two boxes touching along x = 1, both sampled on it: the shared face's samples coincide
// exactly. Two coincident sites have no bisector (Qhull keeps one at random, CGAL the one
// of lowest index), so on both engines computeIBS's coincidence rule keeps one per place first; the
// rest of the IBS is the lattice's, the same on both.
TEST(DegenerateSites, CoincidentSamplesOfTwoObjectsAreResolvedTheSameWay) {
  Cloud c;
  dyadicGridBox(c, 0.f, 8, 1);
  dyadicGridBox(c, 1.f, 8, 2);
  onBothEngines(c, [&c](const pcl::ibs::IBSResult& r) {
    EXPECT_EQ(r.refinement.coincident_removed, 81u) << "the 9 x 9 shared face samples";
    EXPECT_EQ(r.samples.size(), c.size() - 81u);
    EXPECT_GT(closestVertexPair(r.mesh), 1e-4);
  });
}

// A grid of spacing 0.1 is not exact in float: its cubes are only nearly cospherical. Qhull
// merges them within its round-off; CGAL's exact test sees the tiny differences and could split
// a cube into Voronoi vertices a hair apart, with tiny ridges between them. The surface must be
// the same: ridges only one engine has may carry next to no area, and the totals agree. (Here
// both gave the same 121 site pairs: nothing only one engine has.)
TEST(DegenerateSites, ANearlyDegenerateGridGivesTheSameSurface) {
  Cloud c;
  for (const float x0 : {0.f, 1.5f}) {
    Cloud box;
    dyadicGridBox(box, 0.f, 10, x0 == 0.f ? 1 : 2);
    for (auto p : box) { // lattice 1/8 -> 0.1: not representable in float
      p.x = x0 + p.x * 0.8f;
      p.y *= 0.8f;
      p.z *= 0.8f;
      c.push_back(p);
    }
  }
  const auto q = areaByPair(computeOn(VoronoiEngine::Qhull, c).mesh);
  const auto g = areaByPair(computeOn(VoronoiEngine::CGAL, c).mesh);
  double total = 0, only_one = 0, differ = 0;
  std::size_t only_q = 0, only_g = 0;
  for (const auto& [pair, area] : q) {
    total += area;
    const auto it = g.find(pair);
    if (it == g.end()) {
      only_one += area;
      ++only_q;
    } else {
      differ += std::abs(it->second - area);
    }
  }
  for (const auto& [pair, area] : g)
    if (!q.count(pair)) {
      only_one += area;
      ++only_g;
    }
  std::printf("0.1 grid: %zu pairs on Qhull, %zu on CGAL; only on Qhull %zu, only on CGAL %zu, "
              "their area %.3g of %.3g\n",
              q.size(), g.size(), only_q, only_g, only_one, total);
  EXPECT_GT(total, 0.);
  EXPECT_LT(only_one, 1e-5 * total);
  EXPECT_LT(differ, 1e-4 * total);
}
