// The IBS as geometry: every vertex is a Voronoi vertex (equidistant from its polygon's two
// generating samples, and no sample nearer), polygons are proper cells with shared vertices,
// and degenerate input (grid-sampled boxes, coplanar or cospherical samples, duplicates,
// touching objects) still gives a valid surface with the topology the geometry dictates.
#include <pcl/ibs/betti_numbers.h>
#include <pcl/ibs/interaction_bisector_surface.h>
#include <pcl/kdtree/kdtree_flann.h>

#include "ibs_fixtures.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <map>
#include <random>
#include <set>
#include <string>

namespace {
using Cloud = pcl::PointCloud<pcl::PointXYZL>;

using pcl_ibs_test::addPoint;

/** Box surface sampled on a regular n x n grid per face: many exactly cospherical quadruples. */
void gridBox(Cloud& c, const Eigen::Vector3f& lo, float size, int n, std::uint32_t label) {
  std::set<std::array<int, 3>> seen; // edges and corners belong to several faces: keep each once
  for (int axis = 0; axis < 3; ++axis)
    for (int side = 0; side <= n; side += n)
      for (int i = 0; i <= n; ++i)
        for (int j = 0; j <= n; ++j) {
          std::array<int, 3> g;
          g[axis] = side;
          g[(axis + 1) % 3] = i;
          g[(axis + 2) % 3] = j;
          if (!seen.insert(g).second)
            continue;
          const float h = size / static_cast<float>(n);
          addPoint(c, lo.x() + h * g[0], lo.y() + h * g[1], lo.z() + h * g[2], label);
        }
}

void fibonacciSphere(Cloud& c, const Eigen::Vector3f& centre, float r, int n, std::uint32_t label) {
  const double g = M_PI * (3.0 - std::sqrt(5.0));
  for (int i = 0; i < n; ++i) {
    const double z = 1.0 - 2.0 * (i + 0.5) / n, rr = std::sqrt(1.0 - z * z);
    addPoint(c, centre.x() + r * float(rr * std::cos(g * i)),
             centre.y() + r * float(rr * std::sin(g * i)), centre.z() + r * float(z), label);
  }
}

struct Result {
  pcl::ibs::IBSMesh ibs;
  Cloud samples;
};

Result compute(const Cloud& cloud) {
  pcl::ibs::InteractionBisectorSurface<pcl::PointXYZL> ibs;
  ibs.setInputCloud(std::make_shared<Cloud>(cloud));
  pcl::PolygonMesh mesh;
  ibs.reconstruct(mesh);
  return {ibs.getIBS(), *ibs.getSamples()};
}

/** The Voronoi property, checked against the samples directly. */
void expectValidBisector(const Result& r) {
  const auto& ibs = r.ibs;
  ASSERT_FALSE(ibs.empty());
  auto xyz = std::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
  for (const auto& p : r.samples)
    xyz->push_back(pcl::PointXYZ(p.x, p.y, p.z));
  pcl::KdTreeFLANN<pcl::PointXYZ> tree;
  tree.setInputCloud(xyz);
  pcl::Indices nn(1);
  std::vector<float> d2(1);
  std::size_t checked = 0;
  for (std::size_t k = 0; k < ibs.size(); ++k) {
    const auto& poly = ibs.polygons[k].vertices;
    const auto& info = ibs.info[k];
    ASSERT_GE(poly.size(), 3u);
    ASSERT_EQ(std::set<std::uint32_t>(poly.begin(), poly.end()).size(), poly.size())
        << "a polygon repeats a vertex";
    ASSERT_NE(info.label_a, info.label_b);
    EXPECT_EQ(r.samples[info.sample_a].label, info.label_a);
    EXPECT_EQ(r.samples[info.sample_b].label, info.label_b);
    const Eigen::Vector3f sa = r.samples[info.sample_a].getVector3fMap();
    const Eigen::Vector3f sb = r.samples[info.sample_b].getVector3fMap();
    // The normal points from a toward b (slivers have no meaningful float normal).
    if (info.area > 1e-6f * (sb - sa).squaredNorm()) {
      EXPECT_GT(ibs.normal(k).dot(sb - sa), 0.f) << "area " << info.area;
    }
    for (const auto v : poly) {
      const Eigen::Vector3f p = ibs.vertices[v].getVector3fMap();
      ASSERT_TRUE(p.allFinite());
      const float da = (p - sa).norm(), db = (p - sb).norm();
      const float tol = 1e-3f * std::max(1.f, da);
      EXPECT_NEAR(da, db, tol);
      tree.nearestKSearch(ibs.vertices[v], 1, nn, d2);
      EXPECT_GE(da, std::sqrt(d2[0]) - tol);
      EXPECT_LE(da, std::sqrt(d2[0]) + tol) << "a sample is nearer the vertex than its sites";
      ++checked;
    }
  }
  EXPECT_GT(checked, 0u);
  // A mesh, not a soup: every vertex is used, and polygons share edges.
  std::vector<char> used(ibs.vertices.size(), 0);
  std::map<std::pair<std::uint32_t, std::uint32_t>, int> edge_use;
  for (const auto& p : ibs.polygons)
    for (std::size_t i = 0; i < p.vertices.size(); ++i) {
      const auto a = p.vertices[i], b = p.vertices[(i + 1) % p.vertices.size()];
      used[a] = 1;
      ++edge_use[{std::min(a, b), std::max(a, b)}];
    }
  EXPECT_EQ(std::count(used.begin(), used.end(), 1), static_cast<long>(used.size()));
  const auto shared =
      std::count_if(edge_use.begin(), edge_use.end(), [](const auto& e) { return e.second >= 2; });
  EXPECT_GT(shared, 0);
  for (const auto& e : edge_use)
    EXPECT_LE(e.second, 2 * static_cast<int>(ibs.pairs().size()))
        << "an edge is shared by more faces than the objects could produce";
}

/** n uniform random points in [-1, 1]^3, labelled 1..objects in turn: general position. */
Cloud randomPoints(unsigned seed, int n, int objects) {
  Cloud c;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u(-1.f, 1.f);
  for (int i = 0; i < n; ++i)
    addPoint(c, u(rng), u(rng), u(rng), static_cast<std::uint32_t>(1 + (i % objects)));
  return c;
}

TEST(IBSGeometry, RandomPointsSatisfyTheVoronoiProperty) {
  expectValidBisector(compute(randomPoints(5, 600, 3)));
}

// The suite runs this file under both engines (ctest's *_qhull entries set the environment);
// without it the default is CGAL, the faster (docs/speed.md).
TEST(IBSGeometry, TheDefaultEngineIsTheOneTheEnvironmentNames) {
  const char* value = std::getenv("PCL_IBS_VORONOI_ENGINE");
  const bool cgal = value == nullptr || std::string(value) != "qhull";
  EXPECT_EQ(pcl::ibs::IBSParameters().engine,
            cgal ? pcl::ibs::VoronoiEngine::CGAL : pcl::ibs::VoronoiEngine::Qhull);
  EXPECT_STREQ(pcl::ibs::voronoiEngineName(pcl::ibs::defaultVoronoiEngine()),
               cgal ? "cgal" : "qhull");
}

// Two programs, one diagram: in general position Qhull's and CGAL's IBS have the same polygon for
// every pair of neighbouring sites of different objects, with the same area.
TEST(IBSGeometry, BothEnginesGiveTheSameIBSInGeneralPosition) {
  const Cloud c = randomPoints(17, 800, 4);
  std::map<pcl::ibs::VoronoiEngine, std::map<std::pair<std::uint32_t, std::uint32_t>, double>>
      area_by_pair;
  for (const auto engine : {pcl::ibs::VoronoiEngine::Qhull, pcl::ibs::VoronoiEngine::CGAL}) {
    pcl::ibs::InteractionBisectorSurface<pcl::PointXYZL> ibs;
    ibs.setInputCloud(std::make_shared<Cloud>(c));
    ibs.setBackend(engine);
    ASSERT_EQ(ibs.getBackend(), engine);
    pcl::PolygonMesh mesh;
    ibs.reconstruct(mesh);
    ASSERT_FALSE(ibs.getIBS().empty());
    for (const auto& info : ibs.getIBS().info)
      area_by_pair[engine][{std::min(info.sample_a, info.sample_b),
                            std::max(info.sample_a, info.sample_b)}] += info.area;
  }
  const auto& q = area_by_pair[pcl::ibs::VoronoiEngine::Qhull];
  const auto& g = area_by_pair[pcl::ibs::VoronoiEngine::CGAL];
  ASSERT_EQ(q.size(), g.size());
  for (const auto& [pair, area] : q) {
    const auto it = g.find(pair);
    ASSERT_NE(it, g.end()) << "CGAL has no polygon between samples " << pair.first << ", "
                           << pair.second;
    EXPECT_NEAR(it->second, area, 1e-4 * std::max(1e-3, area));
  }
}

TEST(IBSGeometry, GridSampledBoxesGiveOneDisk) {
  Cloud c;
  gridBox(c, Eigen::Vector3f(0, 0, 0), 1.f, 10, 1);
  gridBox(c, Eigen::Vector3f(1.5f, 0, 0), 1.f, 10, 2);
  const auto r = compute(c);
  expectValidBisector(r);
  EXPECT_EQ(pcl::ibs::computeBettiNumbers(r.ibs), (pcl::ibs::BettiNumbers{1, 0, 0}));
  // Facing faces at x = 1 and x = 1.5: the bisector between them is the plane x = 1.25.
  for (std::size_t k = 0; k < r.ibs.size(); ++k) {
    const Eigen::Vector3f c0 = r.ibs.centroid(k);
    if (c0.y() > 0.2f && c0.y() < 0.8f && c0.z() > 0.2f && c0.z() < 0.8f) {
      EXPECT_NEAR(c0.x(), 1.25f, 1e-3f);
    }
  }
}

TEST(IBSGeometry, TouchingGridBoxesShareTheContactPlane) {
  // Face to face at x = 1: the two objects' samples coincide there, exact duplicates across
  // labels. The surface must still be one valid disk.
  Cloud c;
  gridBox(c, Eigen::Vector3f(0, 0, 0), 1.f, 8, 1);
  gridBox(c, Eigen::Vector3f(1, 0, 0), 1.f, 8, 2);
  const auto r = compute(c);
  ASSERT_FALSE(r.ibs.empty());
  const auto b = pcl::ibs::computeBettiNumbers(r.ibs);
  EXPECT_EQ(b.b0, 1);
  EXPECT_EQ(b.b2, 0);
  for (const auto& v : r.ibs.vertices)
    EXPECT_TRUE(v.getVector3fMap().allFinite());
}

TEST(IBSGeometry, DuplicateSamplesChangeNothing) {
  Cloud c;
  fibonacciSphere(c, Eigen::Vector3f(0, 0, 0), 1.f, 400, 1);
  for (int i = 0; i < 400; ++i) // perturbed so the sphere is not exactly cospherical
    c[i].z += 0.01f * std::sin(1.7f * i);
  fibonacciSphere(c, Eigen::Vector3f(2.5f, 0, 0), 1.f, 400, 2);
  Cloud doubled = c;
  doubled += c;
  const auto once = compute(c), twice = compute(doubled);
  EXPECT_EQ(once.ibs.size(), twice.ibs.size());
  EXPECT_NEAR(once.ibs.area(once.ibs.allPolygons()), twice.ibs.area(twice.ibs.allPolygons()), 1e-4);
  EXPECT_EQ(pcl::ibs::computeBettiNumbers(twice.ibs), (pcl::ibs::BettiNumbers{1, 0, 0}));
}

TEST(IBSGeometry, CoplanarObjectsGiveAVerticalDisk) {
  // All object samples in the plane z = 0; only the bounding sphere makes the input 3-D.
  Cloud c;
  for (int i = 0; i < 20; ++i)
    for (int j = 0; j < 20; ++j) {
      addPoint(c, 0.05f * i, 0.05f * j, 0.f, 1);
      addPoint(c, 1.5f + 0.05f * i, 0.05f * j, 0.f, 2);
    }
  const auto r = compute(c);
  expectValidBisector(r);
  EXPECT_EQ(pcl::ibs::computeBettiNumbers(r.ibs), (pcl::ibs::BettiNumbers{1, 0, 0}));
  for (std::size_t k = 0; k < r.ibs.size(); ++k) // the plane x = 0.95 + (1.5 - 0.95) / 2
    EXPECT_LT(std::abs(r.ibs.normal(k).z()), 1e-3f);
}

TEST(IBSGeometry, CosphericalNestedSpheresEncloseOneCavity) {
  // Every sample of each object lies exactly on its sphere: maximal cospherical degeneracy.
  Cloud c;
  fibonacciSphere(c, Eigen::Vector3f(0, 0, 0), 1.f, 300, 1);
  fibonacciSphere(c, Eigen::Vector3f(0, 0, 0), 2.f, 1200, 2);
  const auto r = compute(c);
  expectValidBisector(r);
  EXPECT_EQ(pcl::ibs::computeBettiNumbers(r.ibs), (pcl::ibs::BettiNumbers{1, 0, 1}));
  // The bisector of two concentric spheres is the sphere of radius 1.5.
  for (const auto& v : r.ibs.vertices)
    EXPECT_NEAR(v.getVector3fMap().norm(), 1.5f, 0.08f);
}

TEST(IBSGeometry, SubsetsNeedNoRecomputation) {
  // Three balls in a row: IBS(1,2) and IBS(2,3) are disks, IBS({1},{2,3}) their union.
  Cloud c;
  for (int k = 0; k < 3; ++k)
    fibonacciSphere(c, Eigen::Vector3f(2.5f * k, 0.01f * k, 0), 1.f, 300, k + 1);
  const auto r = compute(c);
  const auto p12 = r.ibs.polygonsOfPair(1, 2), p23 = r.ibs.polygonsOfPair(2, 3);
  EXPECT_EQ(pcl::ibs::computeBettiNumbers(r.ibs, p12), (pcl::ibs::BettiNumbers{1, 0, 0}));
  EXPECT_EQ(pcl::ibs::computeBettiNumbers(r.ibs, p23), (pcl::ibs::BettiNumbers{1, 0, 0}));
  const auto group = r.ibs.polygonsBetween({2}, {1, 3});
  std::size_t from_pairs = p12.size() + p23.size() + r.ibs.polygonsOfPair(1, 3).size();
  EXPECT_EQ(group.size(), from_pairs);
  EXPECT_NEAR(r.ibs.area(group),
              r.ibs.area(p12) + r.ibs.area(p23) + r.ibs.area(r.ibs.polygonsOfPair(1, 3)), 1e-6);
}

TEST(IBSGeometry, OneObjectIsAnErrorNotACrash) {
  Cloud c;
  fibonacciSphere(c, Eigen::Vector3f(0, 0, 0), 1.f, 100, 1);
  const auto r = compute(c);
  EXPECT_TRUE(r.ibs.empty());
}

TEST(IBSGeometry, NonFinitePointsAreIgnored) {
  Cloud c;
  fibonacciSphere(c, Eigen::Vector3f(0, 0, 0), 1.f, 200, 1);
  fibonacciSphere(c, Eigen::Vector3f(3, 0, 0), 1.f, 200, 2);
  const auto clean = compute(c);
  addPoint(c, NAN, 0, 0, 1);
  addPoint(c, 0, INFINITY, 0, 2);
  const auto dirty = compute(c);
  EXPECT_EQ(clean.ibs.size(), dirty.ibs.size());
}

} // namespace
