// Open-space sampling (thesis 6.3) and the closure / inside tests under it, against answers
// known without them: analytic solids (box, ball, torus, tube) and their distance functions, the
// generalized winding number of a real mesh, brute-force distances to a cloud.
#include <pcl/ibs/filters/mesh_closure.h>
#include <pcl/ibs/filters/mesh_inside_test.h>
#include <pcl/ibs/filters/open_space_sampling.h>
#include <pcl/ibs/primitives.h>
#include <pcl/ibs/ray_caster.h>
#include <pcl/ibs/scene_io.h>

#include <pcl/conversions.h>

#include <gtest/gtest.h>

#include "analytic_solids.h"
#include "scratch_dir.h"
#include "test_paths.h"

#include <chrono>
#include <cmath>
#include <ctime>
#include <fstream>
#include <iostream>
#include <limits>
#include <random>

namespace {

using pcl::ibs::OpenSpaceSampling;
using Cloud = pcl::PointCloud<pcl::PointXYZ>;
using V = Eigen::Vector3f;
namespace prim = pcl::ibs::primitives;

pcl::PolygonMesh::Ptr shared(const pcl::PolygonMesh& mesh) {
  return std::make_shared<pcl::PolygonMesh>(mesh);
}

/** Distance from p to the box [lo, hi] (0 inside). */
float boxDistance(const V& p, const V& lo, const V& hi) {
  return (lo - p).cwiseMax(p - hi).cwiseMax(0.f).norm();
}

/** Distance from p to the axis-aligned rectangle {x_axis = c} x [lo, hi] on the other two. */
float rectangleDistance(const V& p, int axis, float c, const V& lo, const V& hi) {
  V q = p.cwiseMax(lo).cwiseMin(hi);
  q[axis] = c;
  return (p - q).norm();
}

/** Distance from p to the torus around z through the origin (major R, minor r). */
float torusSurfaceDistance(const V& p, float R, float r) {
  return std::abs(std::hypot(p.head<2>().norm() - R, p.z()) - r);
}

/** Exact distance from p to triangle abc: to its plane if the foot lies inside, else to the
 * nearest edge segment. */
float triangleDistance(const V& p, const V& a, const V& b, const V& c) {
  const V n = (b - a).cross(c - a).normalized();
  const V foot = p - n * n.dot(p - a);
  const bool inside = (b - a).cross(foot - a).dot(n) >= 0.f &&
                      (c - b).cross(foot - b).dot(n) >= 0.f &&
                      (a - c).cross(foot - c).dot(n) >= 0.f;
  if (inside)
    return (p - foot).norm();
  auto segment = [&](const V& u, const V& v) {
    const float t = std::clamp((p - u).dot(v - u) / (v - u).squaredNorm(), 0.f, 1.f);
    return (p - (u + t * (v - u))).norm();
  };
  return std::min({segment(a, b), segment(b, c), segment(c, a)});
}

struct Triangles {
  std::vector<std::array<V, 3>> t;
};

Triangles fanTriangles(const pcl::PolygonMesh& mesh) {
  Cloud v;
  pcl::fromPCLPointCloud2(mesh.cloud, v);
  Triangles out;
  for (const auto& poly : mesh.polygons)
    for (std::size_t k = 1; k + 1 < poly.vertices.size(); ++k)
      out.t.push_back({v[poly.vertices[0]].getVector3fMap(), v[poly.vertices[k]].getVector3fMap(),
                       v[poly.vertices[k + 1]].getVector3fMap()});
  return out;
}

/** Generalized winding number (Jacobson et al. 2013): the triangles' signed solid angles at p
 * (Van Oosterom and Strackee) over 4 pi; about 1 inside a closed outward mesh, 0 outside, 2 in
 * the overlap of two closed parts. */
double windingNumber(const Triangles& mesh, const V& p) {
  double total = 0.0;
  for (const auto& tri : mesh.t) {
    const Eigen::Vector3d a = (tri[0] - p).cast<double>(), b = (tri[1] - p).cast<double>(),
                          c = (tri[2] - p).cast<double>();
    const double la = a.norm(), lb = b.norm(), lc = c.norm();
    const double num = a.dot(b.cross(c));
    const double den = la * lb * lc + a.dot(b) * lc + a.dot(c) * lb + b.dot(c) * la;
    total += 2.0 * std::atan2(num, den);
  }
  return total / (4.0 * M_PI);
}

float minPairDistance(const Cloud& c) {
  float best = std::numeric_limits<float>::infinity();
  for (std::size_t i = 0; i < c.size(); ++i)
    for (std::size_t j = i + 1; j < c.size(); ++j)
      best = std::min(best, (c[i].getVector3fMap() - c[j].getVector3fMap()).norm());
  return best;
}

bool samePoints(const Cloud& a, const Cloud& b) {
  if (a.size() != b.size())
    return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (a[i].getVector3fMap() != b[i].getVector3fMap())
      return false;
  return true;
}

/** The box mesh without the two triangles of its +z face: an open box (a crate). */
pcl::PolygonMesh openBox(const V& lo, const V& hi) {
  pcl::PolygonMesh box = prim::makeBox(lo, hi), open = box;
  open.polygons.clear();
  Cloud v;
  pcl::fromPCLPointCloud2(box.cloud, v);
  for (const auto& poly : box.polygons) {
    bool top = true;
    for (const auto i : poly.vertices)
      top = top && v[i].z == hi.z();
    if (!top)
      open.polygons.push_back(poly);
  }
  return open;
}

/** The box as a triangle soup: three fresh vertices per triangle, as an STL file gives it. */
pcl::PolygonMesh soup(const pcl::PolygonMesh& mesh) {
  Cloud v, out;
  pcl::fromPCLPointCloud2(mesh.cloud, v);
  pcl::PolygonMesh s;
  for (const auto& poly : mesh.polygons) {
    pcl::Vertices t;
    for (const auto i : poly.vertices) {
      t.vertices.push_back(static_cast<std::uint32_t>(out.size()));
      out.push_back(v[i]);
    }
    s.polygons.push_back(t);
  }
  pcl::toPCLPointCloud2(out, s.cloud);
  return s;
}

pcl::PolygonMesh flipFirstTriangle(pcl::PolygonMesh mesh) {
  std::swap(mesh.polygons[0].vertices[1], mesh.polygons[0].vertices[2]);
  return mesh;
}

/* ---- RayCaster::crossings -------------------------------------------------------------------- */

TEST(RayCasterCrossings, ThroughABoxEntersThenLeaves) {
  pcl::ibs::RayCaster caster;
  ASSERT_TRUE(caster.setMesh(prim::makeBox({-1, -1, -1}, {1, 1, 1})));
  std::vector<pcl::ibs::RayCaster::Crossing> c;
  caster.crossings({5.f, 0.1f, 0.2f}, {-2.f, 0.f, 0.f}, c);
  ASSERT_EQ(c.size(), 2u);
  EXPECT_NEAR(c[0].distance, 4.f, 1e-5f);
  EXPECT_TRUE(c[0].front) << "the box winds outward: the ray enters at its front";
  EXPECT_NEAR(c[1].distance, 6.f, 1e-5f);
  EXPECT_FALSE(c[1].front);
  caster.crossings({0.f, 0.f, 0.f}, {0.3f, 0.2f, 0.1f}, c);
  ASSERT_EQ(c.size(), 1u) << "from inside, one exit";
  EXPECT_FALSE(c[0].front);
  caster.crossings({5.f, 3.f, 0.f}, {-1.f, 0.f, 0.f}, c);
  EXPECT_TRUE(c.empty());
}

TEST(RayCasterCrossings, NestedSpheresAreAllCounted) {
  pcl::ibs::RayCaster caster;
  ASSERT_TRUE(caster.setMesh(
      prim::merge({prim::makeSphere({0, 0, 0}, 1.f, 3), prim::makeSphere({0, 0, 0}, 2.f, 3),
                   prim::makeSphere({0, 0, 0}, 3.f, 3)})));
  std::vector<pcl::ibs::RayCaster::Crossing> c;
  caster.crossings({0.01f, 0.02f, 0.03f}, {0.2f, 0.7f, -0.4f}, c);
  ASSERT_EQ(c.size(), 3u);
  for (int k = 0; k < 3; ++k)
    EXPECT_NEAR(c[k].distance, k + 1.f, 0.02f * (k + 1)) << "icosphere faces lie within 2 %";
}

TEST(RayCasterCrossings, NoneForPoints) {
  pcl::ibs::RayCaster caster;
  Cloud cloud;
  for (int i = 0; i < 10; ++i)
    cloud.push_back(pcl::PointXYZ(0.1f * i, 0.f, 0.f));
  ASSERT_TRUE(caster.setPoints(cloud));
  std::vector<pcl::ibs::RayCaster::Crossing> c;
  caster.crossings({0.5f, 0.f, 5.f}, {0.f, 0.f, -1.f}, c);
  EXPECT_TRUE(c.empty());
}

/* ---- Closure --------------------------------------------------------------------------------- */

TEST(MeshClosure, PrimitivesAreClosedAndOriented) {
  for (const auto& mesh : {prim::makeBox({0, 0, 0}, {1, 2, 3}), prim::makeSphere({0, 0, 0}, 1.f),
                           prim::makeTorus({0, 0, 0}, {0, 0, 1}, 1.f, 0.3f),
                           prim::makeBoxShell({0, 0, 0}, {2, 2, 2}, 0.2f)}) {
    const auto c = pcl::ibs::analyseClosure(mesh);
    EXPECT_TRUE(c.closed());
    EXPECT_TRUE(c.oriented());
  }
  const auto box = pcl::ibs::analyseClosure(prim::makeBox({0, 0, 0}, {1, 1, 1}));
  EXPECT_EQ(box.vertices, 8u);
  EXPECT_EQ(box.triangles, 12u);
}

TEST(MeshClosure, OpenBoxHasTheRimAsBoundary) {
  const auto c = pcl::ibs::analyseClosure(openBox({0, 0, 0}, {1, 1, 1}));
  EXPECT_FALSE(c.closed());
  EXPECT_EQ(c.boundary_edges, 4u) << "the rim of the missing lid";
  EXPECT_EQ(c.nonmanifold_edges, 0u);
  const auto tube = pcl::ibs::analyseClosure(
      prim::makeCylinder({0, 0, 0}, {0, 0, 1}, 1.f, 1.f, 16, /*capped=*/false));
  EXPECT_EQ(tube.boundary_edges, 32u) << "two rims of 16 edges";
}

TEST(MeshClosure, TriangleSoupIsClosedOnceWelded) {
  const auto s = soup(prim::makeBox({0, 0, 0}, {1, 1, 1}));
  EXPECT_EQ(s.cloud.width * s.cloud.height, 36u);
  const auto c = pcl::ibs::analyseClosure(s);
  EXPECT_EQ(c.vertices, 8u);
  EXPECT_TRUE(c.oriented());
  EXPECT_FALSE(pcl::ibs::analyseClosure(s, 0.0).closed()) << "no welding: every edge is a rim";
}

TEST(MeshClosure, FlippedTriangleIsClosedButNotOriented) {
  const auto c = pcl::ibs::analyseClosure(flipFirstTriangle(prim::makeBox({0, 0, 0}, {1, 1, 1})));
  EXPECT_TRUE(c.closed());
  EXPECT_FALSE(c.oriented());
  EXPECT_EQ(c.misoriented_edges, 3u);
}

TEST(MeshClosure, TwoBoxesSharingAnEdgeAreNonManifold) {
  const auto c = pcl::ibs::analyseClosure(
      prim::merge({prim::makeBox({0, 0, 0}, {1, 1, 1}), prim::makeBox({1, 1, 0}, {2, 2, 1})}));
  EXPECT_FALSE(c.closed());
  EXPECT_GT(c.nonmanifold_edges, 0u);
}

/* ---- Inside test ----------------------------------------------------------------------------- */

/** isInside agrees with an analytic solid at random points not within `band` of its surface. */
void expectInsideAgrees(const pcl::ibs::MeshInsideTest& test, const pcl_ibs_test::Depth& depth,
                        const V& lo, const V& hi, float band, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u(0.f, 1.f);
  int checked = 0, inside = 0;
  for (int i = 0; i < 4000; ++i) {
    const V p = lo + V(u(rng), u(rng), u(rng)).cwiseProduct(hi - lo);
    const float d = depth(p);
    if (std::abs(d) < band)
      continue;
    ++checked;
    inside += d > 0.f;
    ASSERT_EQ(test.isInside(p), d > 0.f) << "at " << p.transpose() << ", depth " << d;
  }
  EXPECT_GT(checked, 2000);
  EXPECT_GT(inside, 100);
}

TEST(MeshInsideTest, BoxBallTorusAgreeWithTheirSolids) {
  pcl::ibs::MeshInsideTest box, ball, torus;
  ASSERT_TRUE(box.setMesh(prim::makeBox({-1, -1, -1}, {1, 2, 1})));
  expectInsideAgrees(box, pcl_ibs_test::boxDepth({-1, -1, -1}, {1, 2, 1}), {-2, -2, -2}, {2, 3, 2},
                     1e-4f, 1);
  ASSERT_TRUE(ball.setMesh(prim::makeSphere({0, 0, 0}, 1.f, 4)));
  expectInsideAgrees(ball, pcl_ibs_test::ballDepth({0, 0, 0}, 1.f), {-1.5f, -1.5f, -1.5f},
                     {1.5f, 1.5f, 1.5f}, 0.01f, 2); // the icosphere is within 0.3 % of the ball
  ASSERT_TRUE(torus.setMesh(prim::makeTorus({0, 0, 0}, {0, 0, 1}, 1.f, 0.3f, 96, 48)));
  const pcl_ibs_test::Depth torus_depth = [](const V& p) {
    return 0.3f - std::hypot(p.head<2>().norm() - 1.f, p.z());
  };
  expectInsideAgrees(torus, torus_depth, {-1.5f, -1.5f, -0.5f}, {1.5f, 1.5f, 0.5f}, 0.01f, 3);
  EXPECT_FALSE(torus.isInside({0, 0, 0})) << "the hole is open space";
}

TEST(MeshInsideTest, WatertightNonManifoldMeshHasAnInsideOnlyWhenAccepted) {
  // Two unit boxes meeting along an edge: watertight, but that edge has four triangles.
  const auto mesh =
      prim::merge({prim::makeBox({0, 0, 0}, {1, 1, 1}), prim::makeBox({1, 1, 0}, {2, 2, 1})});
  pcl::ibs::MeshInsideTest strict, accepting;
  accepting.setAcceptNonManifold(true);
  ASSERT_TRUE(strict.setMesh(mesh));
  ASSERT_TRUE(accepting.setMesh(mesh));
  EXPECT_FALSE(strict.hasInside());
  EXPECT_TRUE(accepting.hasInside());
  EXPECT_FALSE(strict.isInside(V(0.5f, 0.5f, 0.5f)));
  for (const V& p : {V(0.5f, 0.5f, 0.5f), V(1.5f, 1.5f, 0.5f), V(0.9f, 0.2f, 0.7f)})
    EXPECT_TRUE(accepting.isInside(p)) << p.transpose();
  for (const V& p : {V(1.5f, 0.5f, 0.5f), V(0.5f, 1.5f, 0.5f), V(2.5f, 1.5f, 0.5f)})
    EXPECT_FALSE(accepting.isInside(p)) << p.transpose();
  // A box with its top removed keeps no inside, accepted or not.
  pcl::ibs::MeshInsideTest open;
  open.setAcceptNonManifold(true);
  auto box = prim::makeBox({0, 0, 0}, {1, 1, 1});
  box.polygons.pop_back();
  ASSERT_TRUE(open.setMesh(box));
  EXPECT_FALSE(open.hasInside());
  EXPECT_FALSE(open.isInside(V(0.5f, 0.5f, 0.5f)));
}

TEST(MeshInsideTest, OverlappingPartsAreOneSolidAndUnorientedMeshesUseParity) {
  // Two closed boxes overlapping in [0.5, 1]^3: parity would call the overlap outside.
  pcl::ibs::MeshInsideTest overlap;
  ASSERT_TRUE(
      overlap.setMesh(prim::merge({prim::makeBox({0, 0, 0}, {1, 1, 1}),
                                   prim::makeBox({0.5f, 0.5f, 0.5f}, {1.5f, 1.5f, 1.5f})})));
  ASSERT_TRUE(overlap.getClosure().oriented());
  EXPECT_TRUE(overlap.isInside({0.75f, 0.75f, 0.75f}));
  EXPECT_TRUE(overlap.isInside({0.25f, 0.25f, 0.25f}));
  EXPECT_FALSE(overlap.isInside({1.25f, 0.25f, 0.25f}));

  pcl::ibs::MeshInsideTest flipped;
  ASSERT_TRUE(flipped.setMesh(flipFirstTriangle(prim::makeBox({-1, -1, -1}, {1, 1, 1}))));
  ASSERT_TRUE(flipped.isClosed());
  ASSERT_FALSE(flipped.getClosure().oriented());
  expectInsideAgrees(flipped, pcl_ibs_test::boxDepth({-1, -1, -1}, {1, 1, 1}), {-2, -2, -2},
                     {2, 2, 2}, 1e-4f, 4);
}

TEST(MeshInsideTest, OpenMeshHasNoInsideAndBadMeshIsRefused) {
  pcl::ibs::MeshInsideTest open;
  ASSERT_TRUE(open.setMesh(openBox({-1, -1, -1}, {1, 1, 1})));
  EXPECT_FALSE(open.isClosed());
  EXPECT_FALSE(open.isInside({0, 0, 0}));
  pcl::ibs::MeshInsideTest empty;
  EXPECT_FALSE(empty.setMesh(pcl::PolygonMesh()));
  EXPECT_FALSE(empty.getLastError().empty());
  EXPECT_FALSE(empty.isInside({0, 0, 0}));
}

/* ---- Open-space sampling --------------------------------------------------------------------- */

/** Every sample outside the box, between the clearance and the margin (analytic distance). */
void expectBoxOpenSpace(const Cloud& points, const OpenSpaceSampling& s, const V& lo, const V& hi) {
  const float tol = 1e-5f * s.getDiagonal();
  for (const auto& p : points) {
    const float d = boxDistance(p.getVector3fMap(), lo, hi);
    ASSERT_GT(d, 0.f) << "inside the box at " << p.getVector3fMap().transpose();
    ASSERT_GE(d, s.getEffectiveClearance() - tol);
    ASSERT_LE(d, s.getEffectiveMargin() + tol);
  }
}

TEST(OpenSpaceSampling, BoxBlueNoiseExactlyNOutsideBetweenClearanceAndMargin) {
  const V lo(-1, -2, -0.5f), hi(1, 2, 0.5f);
  OpenSpaceSampling s;
  s.setInputMesh(shared(prim::makeBox(lo, hi)));
  s.setTargetSamples(700);
  Cloud points;
  ASSERT_TRUE(s.filter(points)) << s.getLastError();
  EXPECT_EQ(points.size(), 700u);
  EXPECT_EQ(points.width, 700u);
  EXPECT_NEAR(s.getDiagonal(), (hi - lo).norm(), 1e-5f);
  EXPECT_NEAR(s.getEffectiveMargin(), OpenSpaceSampling::kDefaultMarginFactor * s.getDiagonal(),
              1e-5f);
  EXPECT_NEAR(s.getEffectiveClearance(),
              OpenSpaceSampling::kDefaultClearanceFactor * s.getDiagonal(), 1e-5f);
  ASSERT_EQ(s.getClosedInputs(), std::vector<bool>{true});
  expectBoxOpenSpace(points, s, lo, hi);
  // Blue noise, not clumps: no two samples much closer than the packing radius (independent
  // uniform points at this density would have pairs 20x closer).
  EXPECT_GT(minPairDistance(points), 0.4f * s.getEffectiveSpacing());
}

TEST(OpenSpaceSampling, SphereSamplesStayOffTheBall) {
  const float r = 1.f;
  OpenSpaceSampling s;
  s.setInputMesh(shared(prim::makeSphere({0, 0, 0}, r, 4)));
  s.setTargetSamples(1000);
  s.setClearance(0.1f);
  s.setMargin(0.5f);
  Cloud points;
  ASSERT_TRUE(s.filter(points)) << s.getLastError();
  ASSERT_EQ(points.size(), 1000u);
  // The icosphere's faces lie inside the ball by at most 0.3 % of r: its distance and the
  // ball's differ by no more.
  const float approx = 0.003f * r;
  for (const auto& p : points) {
    const float d = p.getVector3fMap().norm() - r;
    ASSERT_GE(d, 0.1f - approx);
    ASSERT_LE(d, 0.5f + approx);
  }
}

TEST(OpenSpaceSampling, SameSeedSamePointsDifferentSeedDifferentPoints) {
  for (const auto layout :
       {OpenSpaceSampling::Layout::BlueNoise, OpenSpaceSampling::Layout::Grid}) {
    OpenSpaceSampling s;
    s.setInputMesh(shared(prim::makeBox({0, 0, 0}, {1, 1, 1})));
    s.setLayout(layout);
    s.setTargetSamples(300);
    Cloud a, b, c, d;
    s.setSeed(7);
    ASSERT_TRUE(s.filter(a));
    s.setNumberOfThreads(1);
    ASSERT_TRUE(s.filter(b));
    s.setSeed(8);
    s.setNumberOfThreads(0);
    ASSERT_TRUE(s.filter(c));
    EXPECT_EQ(a.size(), 300u);
    EXPECT_EQ(c.size(), 300u);
    EXPECT_TRUE(samePoints(a, b)) << "same seed, one thread or all";
    EXPECT_FALSE(samePoints(a, c));
    std::size_t shared_points = 0;
    for (const auto& p : a)
      for (const auto& q : c)
        shared_points += p.getVector3fMap() == q.getVector3fMap();
    EXPECT_LT(shared_points, 3u);
  }
}

TEST(OpenSpaceSampling, GridBySpacingGivesLatticeNodes) {
  const V lo(0, 0, 0), hi(2, 1, 1);
  OpenSpaceSampling s;
  s.setInputMesh(shared(prim::makeBox(lo, hi)));
  s.setLayout(OpenSpaceSampling::Layout::Grid);
  const float h = 0.1f;
  s.setSpacing(h);
  Cloud points;
  ASSERT_TRUE(s.filter(points)) << s.getLastError();
  ASSERT_GT(points.size(), 500u);
  EXPECT_FLOAT_EQ(s.getEffectiveSpacing(), h);
  expectBoxOpenSpace(points, s, lo, hi);
  const V origin = points[0].getVector3fMap();
  for (const auto& p : points) {
    const V steps = (p.getVector3fMap() - origin) / h;
    ASSERT_LT((steps - steps.array().round().matrix()).cwiseAbs().maxCoeff(), 1e-3f);
  }
  // The whole shell, not a part of it: a cubic lattice of step h fills the shell's volume
  // (box grown by the margin minus box grown by the clearance, edges rounded) at 1 / h^3.
  const double m = s.getEffectiveMargin(), c = s.getEffectiveClearance();
  auto grown = [&](double t) {
    const double a = 2, b = 1, d = 1;
    return a * b * d + 2 * t * (a * b + b * d + a * d) + M_PI * t * t * (a + b + d) +
           4.0 / 3.0 * M_PI * t * t * t;
  };
  const double expected = (grown(m) - grown(c)) / (h * h * h);
  EXPECT_NEAR(points.size(), expected, 0.03 * expected);
}

TEST(OpenSpaceSampling, GridExactlyNAndBlueNoiseBySpacing) {
  const V lo(0, 0, 0), hi(1, 1, 1);
  OpenSpaceSampling grid;
  grid.setInputMesh(shared(prim::makeBox(lo, hi)));
  grid.setLayout(OpenSpaceSampling::Layout::Grid);
  grid.setTargetSamples(555);
  Cloud g;
  ASSERT_TRUE(grid.filter(g)) << grid.getLastError();
  EXPECT_EQ(g.size(), 555u);
  expectBoxOpenSpace(g, grid, lo, hi);
  EXPECT_GE(minPairDistance(g), grid.getEffectiveSpacing() * 0.999f) << "lattice nodes";

  OpenSpaceSampling blue;
  blue.setInputMesh(shared(prim::makeBox(lo, hi)));
  blue.setSpacing(0.12f);
  Cloud b;
  ASSERT_TRUE(blue.filter(b)) << blue.getLastError();
  ASSERT_GT(b.size(), 100u);
  expectBoxOpenSpace(b, blue, lo, hi);
  EXPECT_GE(minPairDistance(b), 0.12f) << "Poisson-disk: no two closer than the spacing";
}

TEST(OpenSpaceSampling, TorusHoleIsOpenSpace) {
  const float R = 1.f, r = 0.3f;
  OpenSpaceSampling s;
  s.setInputMesh(shared(prim::makeTorus({0, 0, 0}, {0, 0, 1}, R, r, 96, 48)));
  s.setTargetSamples(2000);
  Cloud points;
  ASSERT_TRUE(s.filter(points)) << s.getLastError();
  ASSERT_EQ(points.size(), 2000u);
  // The mesh's inscribed polygons of 96 and 48 sides sag from the analytic torus by at most
  // (R + r)(1 - cos(pi / 96)) + r (1 - cos(pi / 48)) < 0.0014 R.
  const float approx = 0.002f * R;
  std::size_t in_hole = 0;
  for (const auto& p : points) {
    const V q = p.getVector3fMap();
    const float tube = std::hypot(q.head<2>().norm() - R, q.z());
    ASSERT_GT(tube, r) << "inside the torus at " << q.transpose();
    const float d = torusSurfaceDistance(q, R, r);
    ASSERT_GE(d, s.getEffectiveClearance() - approx);
    ASSERT_LE(d, s.getEffectiveMargin() + approx);
    in_hole += q.head<2>().norm() < R - r && std::abs(q.z()) < r;
  }
  EXPECT_GT(in_hole, 20u) << "points in the hole, through which the torus is open";
}

TEST(OpenSpaceSampling, TubeBoreIsOpenSpace) {
  // A toilet roll (a mug without its bottom): the bore is open space, the wall is not.
  const float inner = 0.6f, outer = 1.f, height = 2.f;
  OpenSpaceSampling s;
  s.setInputMesh(shared(prim::makeTube({0, 0, 0}, {0, 0, 1}, inner, outer, height, 96)));
  s.setTargetSamples(1500);
  Cloud points;
  ASSERT_TRUE(s.filter(points)) << s.getLastError();
  const auto wall = pcl_ibs_test::tubeDepth({0, 0, 0}, inner, outer, height);
  std::size_t in_bore = 0;
  for (const auto& p : points) {
    ASSERT_LE(wall(p.getVector3fMap()), 0.f) << "in the wall at " << p.getVector3fMap().transpose();
    in_bore += p.getVector3fMap().head<2>().norm() < inner && p.z > 0.2f && p.z < height - 0.2f;
  }
  EXPECT_GT(in_bore, 20u);
}

TEST(OpenSpaceSampling, OpenMeshIsKeptOffByClearanceOnly) {
  const V lo(-1, -1, -1), hi(1, 1, 1);
  OpenSpaceSampling s;
  s.setInputMesh(shared(openBox(lo, hi)));
  s.setTargetSamples(1500);
  Cloud points;
  ASSERT_TRUE(s.filter(points)) << s.getLastError();
  ASSERT_EQ(s.getClosedInputs(), std::vector<bool>{false});
  const float tol = 1e-5f;
  std::size_t inside_crate = 0;
  for (const auto& p : points) {
    const V q = p.getVector3fMap();
    float d = std::numeric_limits<float>::infinity();
    for (int axis = 0; axis < 3; ++axis) {
      d = std::min(d, rectangleDistance(q, axis, lo[axis], lo, hi));
      if (axis != 2) // no lid
        d = std::min(d, rectangleDistance(q, axis, hi[axis], lo, hi));
    }
    ASSERT_GE(d, s.getEffectiveClearance() - tol);
    ASSERT_LE(d, s.getEffectiveMargin() + tol);
    inside_crate += boxDistance(q, lo, hi) == 0.f;
  }
  EXPECT_GT(inside_crate, 50u) << "an open mesh has no inside: the crate's interior is open space";
}

TEST(OpenSpaceSampling, OpenMeshByWindingNumberHasItsInsideKeptOut) {
  // The crate without its lid: its winding number is 1 - asin(1 / (1 + 4 d^2)) / pi at depth
  // d (in crate widths) under the opening's centre, 5/6 at mid-height, more toward the walls
  // and the floor: the lower half is inside (|w| > 1/2). By default it is open space.
  const V lo(-1, -1, -1), hi(1, 1, 1);
  for (const bool winding : {false, true}) {
    OpenSpaceSampling s;
    s.setInputMesh(shared(openBox(lo, hi)));
    s.setTargetSamples(1500);
    s.setOpenMeshesByWindingNumber(winding);
    Cloud points;
    ASSERT_TRUE(s.filter(points)) << s.getLastError();
    std::size_t lower_half = 0;
    for (const auto& p : points)
      lower_half += boxDistance(p.getVector3fMap(), lo, hi) == 0.f && p.z < 0.f;
    if (winding)
      EXPECT_EQ(lower_half, 0u) << "samples in the crate's lower half, inside its winding number";
    else
      EXPECT_GT(lower_half, 20u) << "no inside by default";
  }
}

TEST(OpenSpaceSampling, HouseholdDeskPedestalIsNotOpenSpace) {
  // homedecor_desk.obj (y up, 2 x 1 x 1 units): a drawer pedestal x in [-0.375, 0.5], walled at
  // x = -0.375 and 0.5, y = -0.5 (floor) and 0.438-0.5 (the top), z = 0.5 (back) and -0.437
  // (front, its drawers separate open boxes: the mesh has 58 boundary edges). Inside by its
  // winding number (0.83 at its centre), a hollow for the clearance test alone.
  const auto desk =
      pcl::ibs::loadMesh(pcl_ibs_test::dataDir() + "/meshes/household/homedecor_desk.obj");
  const Eigen::AlignedBox3f core(V(-0.325f, -0.45f, -0.387f), V(0.45f, 0.388f, 0.45f));
  for (const bool winding : {false, true}) {
    OpenSpaceSampling s;
    s.setInputMesh(desk);
    s.setTargetSamples(4000);
    s.setLayout(OpenSpaceSampling::Layout::Grid);
    s.setClearanceFactor(0.005f); // the synthesis's
    s.setOpenMeshesByWindingNumber(winding);
    Cloud points;
    ASSERT_TRUE(s.filter(points)) << s.getLastError();
    std::size_t in_pedestal = 0;
    for (const auto& p : points)
      in_pedestal += core.contains(p.getVector3fMap());
    if (winding)
      EXPECT_EQ(in_pedestal, 0u);
    else
      EXPECT_GT(in_pedestal, 100u) << "of 4000: the pedestal's hollow was open space";
  }
}

TEST(OpenSpaceSampling, CloudIsKeptOffByClearanceToItsPoints) {
  std::mt19937 rng(5);
  std::normal_distribution<float> g;
  auto sphere = std::make_shared<Cloud>();
  while (sphere->size() < 3000) {
    const V d(g(rng), g(rng), g(rng));
    if (d.norm() > 1e-3f) {
      const V p = d.normalized();
      sphere->push_back(pcl::PointXYZ(p.x(), p.y(), p.z()));
    }
  }
  OpenSpaceSampling s;
  s.setInputCloud(sphere);
  s.setTargetSamples(800);
  Cloud points;
  ASSERT_TRUE(s.filter(points)) << s.getLastError();
  ASSERT_EQ(points.size(), 800u);
  ASSERT_EQ(s.getClosedInputs(), std::vector<bool>{false});
  std::size_t inside_ball = 0;
  for (const auto& p : points) {
    float nearest = std::numeric_limits<float>::infinity();
    for (const auto& q : *sphere)
      nearest = std::min(nearest, (p.getVector3fMap() - q.getVector3fMap()).norm());
    ASSERT_GE(nearest, s.getEffectiveClearance());
    ASSERT_LE(nearest, s.getEffectiveMargin());
    inside_ball += p.getVector3fMap().norm() < 1.f;
  }
  EXPECT_GT(inside_ball, 50u) << "a cloud has no inside";
}

TEST(OpenSpaceSampling, SetOfObjectsMeshAndCloud) {
  auto cloud = std::make_shared<Cloud>();
  for (int i = 0; i <= 40; ++i)
    for (int j = 0; j <= 40; ++j)
      cloud->push_back(pcl::PointXYZ(-2.f + 0.1f * i, -2.f + 0.1f * j, 0.f)); // a floor, z = 0
  const V lo(-0.5f, -0.5f, 0.5f), hi(0.5f, 0.5f, 1.f); // a box floating above it
  OpenSpaceSampling s;
  s.addInputCloud(cloud);
  s.addInputMesh(shared(prim::makeBox(lo, hi)));
  s.setTargetSamples(1000);
  s.setClearance(0.1f);
  s.setMargin(0.5f); // the gap below the box is then about 2 % of the open space
  Cloud points;
  ASSERT_TRUE(s.filter(points)) << s.getLastError();
  ASSERT_EQ(points.size(), 1000u);
  EXPECT_EQ(s.getClosedInputs(), (std::vector<bool>{false, true}));
  std::size_t between = 0;
  for (const auto& p : points) {
    const V q = p.getVector3fMap();
    ASSERT_GE(boxDistance(q, lo, hi), 0.1f - 1e-5f);
    float floor = std::numeric_limits<float>::infinity();
    for (const auto& f : *cloud)
      floor = std::min(floor, (q - f.getVector3fMap()).norm());
    ASSERT_GE(floor, 0.1f);
    between += std::abs(q.x()) < 0.5f && std::abs(q.y()) < 0.5f && q.z() > 0.f && q.z() < 0.5f;
  }
  EXPECT_GT(between, 5u) << "the gap between the box and the floor";
}

TEST(OpenSpaceSampling, BadInputGivesAnErrorAndNoPoints) {
  auto box = shared(prim::makeBox({0, 0, 0}, {1, 1, 1}));
  auto expectFailure = [](OpenSpaceSampling& s, const char* what) {
    Cloud out;
    out.push_back(pcl::PointXYZ(1, 2, 3));
    EXPECT_FALSE(s.filter(out)) << what;
    EXPECT_TRUE(out.empty()) << what;
    EXPECT_FALSE(s.getLastError().empty()) << what;
    EXPECT_EQ(s.getEffectiveMargin(), 0.f) << what;
  };
  OpenSpaceSampling none;
  expectFailure(none, "no input");
  OpenSpaceSampling empty;
  empty.setInputMesh(shared(pcl::PolygonMesh()));
  expectFailure(empty, "empty mesh");
  OpenSpaceSampling null_mesh;
  null_mesh.setInputMesh(nullptr);
  expectFailure(null_mesh, "null mesh");
  OpenSpaceSampling no_cloud;
  no_cloud.setInputCloud(std::make_shared<Cloud>());
  expectFailure(no_cloud, "empty cloud");
  OpenSpaceSampling zero;
  zero.setInputMesh(box);
  zero.setTargetSamples(0);
  expectFailure(zero, "N = 0");
  OpenSpaceSampling negative;
  negative.setInputMesh(box);
  negative.setClearance(-0.1f);
  expectFailure(negative, "negative clearance");
  OpenSpaceSampling squeezed;
  squeezed.setInputMesh(box);
  squeezed.setClearance(0.5f);
  squeezed.setMargin(0.4f);
  expectFailure(squeezed, "clearance above the margin");
  OpenSpaceSampling bad_spacing;
  bad_spacing.setInputMesh(box);
  bad_spacing.setSpacing(std::numeric_limits<float>::quiet_NaN());
  expectFailure(bad_spacing, "NaN spacing");
  OpenSpaceSampling tiny_spacing;
  tiny_spacing.setInputMesh(box);
  tiny_spacing.setSpacing(1e-4f);
  expectFailure(tiny_spacing, "a spacing giving billions of points");
  // After a failure the same object works once the settings are fixed.
  zero.setTargetSamples(10);
  Cloud out;
  EXPECT_TRUE(zero.filter(out));
  EXPECT_EQ(out.size(), 10u);
  EXPECT_TRUE(zero.getLastError().empty());
}

/* ---- Real data ------------------------------------------------------------------------------- */

TEST(OpenSpaceSampling, ChairSamplesAreOutsideByWindingNumber) {
  pcl_ibs_test::ScratchDir dir("open_space_chair");
  const auto json = dir.path() / "chair.json";
  std::ofstream(json) << R"({"objects": [{"name": "chair", "mesh": ")" << pcl_ibs_test::dataDir()
                      << R"(/meshes/furniture/chair.obj"}]})";
  const pcl::ibs::Scene scene = pcl::ibs::loadScene(json.string());
  ASSERT_EQ(scene.objects.size(), 1u);
  const auto& chair = scene.objects[0].mesh;
  ASSERT_TRUE(chair);
  const auto closure = pcl::ibs::analyseClosure(*chair);
  std::cout << "chair.obj: " << closure.triangles << " triangles, closed " << closure.closed()
            << ", oriented " << closure.oriented() << "\n";
  ASSERT_TRUE(closure.closed()) << "nine closed boxes (legs, seat, back, uprights)";

  OpenSpaceSampling s;
  s.setInputMesh(chair);
  s.setTargetSamples(2000);
  Cloud points;
  const auto start = std::chrono::steady_clock::now();
  const std::clock_t cpu_start = std::clock();
  ASSERT_TRUE(s.filter(points)) << s.getLastError();
  const double cpu_ms = 1000.0 * static_cast<double>(std::clock() - cpu_start) / CLOCKS_PER_SEC;
  const double ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  std::cout << "chair.obj, N = 2000: " << ms << " ms wall, " << cpu_ms
            << " ms CPU over all threads (diagonal " << s.getDiagonal() << ", margin "
            << s.getEffectiveMargin() << ", clearance " << s.getEffectiveClearance() << ")\n";
  ASSERT_EQ(points.size(), 2000u);
  EXPECT_EQ(s.getClosedInputs(), std::vector<bool>{true});

  const Triangles triangles = fanTriangles(*chair);
  std::size_t under_seat = 0;
  for (const auto& p : points) {
    const V q = p.getVector3fMap();
    ASSERT_LT(std::abs(windingNumber(triangles, q)), 0.5)
        << "inside the chair at " << q.transpose();
    float d = std::numeric_limits<float>::infinity();
    for (const auto& t : triangles.t)
      d = std::min(d, triangleDistance(q, t[0], t[1], t[2]));
    ASSERT_GE(d, s.getEffectiveClearance() * (1.f - 1e-4f));
    ASSERT_LE(d, s.getEffectiveMargin() * (1.f + 1e-4f));
    under_seat += std::abs(q.x()) < 1.4f && std::abs(q.z() + 0.2f) < 1.4f && q.y() < -0.5f;
  }
  EXPECT_GT(under_seat, 20u) << "the space between the legs is open space";
  // And the winding number does see the chair: a point in the seat is inside.
  EXPECT_NEAR(windingNumber(triangles, {0.f, 0.f, 0.f}), 1.0, 1e-3);
}

} // namespace
