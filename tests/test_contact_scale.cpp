// Contact at every scale, checked against analytic signed distances (issue 23, item 1). Each
// object is also an exact solid (box, triangular prism, hollow cylinder) with a signed distance
// computed here, independently of the meshes and of the IBS code: negative inside. For every IBS
// vertex of a pair near both objects, the distances to the two solids must agree (the vertex is on
// their bisector) within an absolute tolerance, and no vertex may lie inside a solid except in
// the overlap of the two it separates (a sunk box), where it must be on the overlap's middle.
// Where the answer is known in closed form (parallel faces: the midplane), the vertices above the
// face's interior must lie on it. The same scenes at 0.1x and 10x give the same answer relative
// to their size, because the contact distance follows the sample spacing, not the scene.
#include <pcl/conversions.h>
#include <pcl/ibs/primitives.h>

#include "ibs_fixtures.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <string>
#include <vector>

namespace {

using pcl_ibs_test::meshObject;
namespace prim = pcl::ibs::primitives;
using V = Eigen::Vector3f;
using Signed = std::function<float(const V&)>;

constexpr std::size_t kSamples = 2000; // the CLI's default per object
constexpr unsigned kRounds = 8;        // the CLI's default

/** Exact signed distance of the box [lo, hi]. */
Signed boxSigned(const V& lo, const V& hi) {
  return [=](const V& p) {
    const V q = (lo - p).cwiseMax(p - hi);
    return q.cwiseMax(0.f).norm() + std::min(q.maxCoeff(), 0.f);
  };
}

/** Signed distance of a 2D convex polygon (counter-clockwise corners). */
float polygonSigned(const std::vector<Eigen::Vector2f>& c, const Eigen::Vector2f& p) {
  float edge = std::numeric_limits<float>::infinity();
  bool inside = true;
  for (std::size_t i = 0; i < c.size(); ++i) {
    const Eigen::Vector2f a = c[i], b = c[(i + 1) % c.size()], ab = b - a;
    const float t = std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.f, 1.f);
    edge = std::min(edge, (a + t * ab - p).norm());
    inside = inside && (ab.x() * (p - a).y() - ab.y() * (p - a).x()) >= 0.f;
  }
  return inside ? -edge : edge;
}

/** Exact signed distance of a prism: a convex polygon in (x, z) swept over y in [y0, y1]. */
Signed prismSigned(std::vector<Eigen::Vector2f> xz, float y0, float y1) {
  return [=](const V& p) {
    const float d2 = polygonSigned(xz, {p.x(), p.z()});
    const float dy = std::max(y0 - p.y(), p.y() - y1);
    if (d2 > 0.f || dy > 0.f)
      return std::hypot(std::max(d2, 0.f), std::max(dy, 0.f));
    return std::max(d2, dy);
  };
}

/** Exact signed distance of a hollow cylinder along z from base (inner <= rho <= outer). */
Signed tubeSigned(const V& base, float inner, float outer, float height) {
  return [=](const V& p) {
    const Eigen::Vector2f q((p - base).head<2>().norm(), p.z() - base.z());
    const Eigen::Vector2f d =
        (Eigen::Vector2f(inner, 0.f) - q).cwiseMax(q - Eigen::Vector2f(outer, height));
    return d.cwiseMax(0.f).norm() + std::min(d.maxCoeff(), 0.f);
  };
}

/** A triangular prism along y, its apex edge down at z = apex, its top face 2 half_width wide. */
pcl::PolygonMesh makeWedge(float half_width, float apex, float top, float y0, float y1) {
  pcl::PointCloud<pcl::PointXYZ> v;
  for (const float y : {y0, y1})
    for (const auto& [x, z] : {std::make_pair(-half_width, top), std::make_pair(half_width, top),
                               std::make_pair(0.f, apex)})
      v.push_back(pcl::PointXYZ(x, y, z));
  pcl::PolygonMesh m;
  pcl::toPCLPointCloud2(v, m.cloud);
  for (const auto& t : std::vector<std::vector<std::uint32_t>>{{0, 1, 2},
                                                               {3, 5, 4},
                                                               {0, 3, 4},
                                                               {0, 4, 1},
                                                               {0, 2, 5},
                                                               {0, 5, 3},
                                                               {1, 4, 5},
                                                               {1, 5, 2}}) {
    pcl::Vertices poly;
    poly.vertices.assign(t.begin(), t.end());
    m.polygons.push_back(poly);
  }
  return m;
}

struct Scene {
  std::string name;
  pcl::ibs::Scene scene;
  std::vector<Signed> solids; ///< by label - 1
  float scale = 1.f;
};

/** A 20 cm box on a 1 m table 10 cm thick, its base `gap` above the top (negative: sunk), all
 * lengths times `scale`. Labels: table 1, box 2. */
Scene boxOnTable(float gap, float scale) {
  const V lo1 = scale * V(-0.5f, -0.5f, -0.1f), hi1 = scale * V(0.5f, 0.5f, 0.f);
  const V lo2 = scale * V(-0.1f, -0.1f, 0.f) + V(0, 0, gap), hi2 = scale * V(0.1f, 0.1f, 0.2f);
  Scene s{"box on a table", {}, {boxSigned(lo1, hi1), boxSigned(lo2, hi2)}, scale};
  s.scene.objects = {meshObject("table", 1, prim::makeBox(lo1, hi1)),
                     meshObject("box", 2, prim::makeBox(lo2, hi2))};
  return s;
}

/** A 10 cm cube `gap` above a 2 m plate 2 cm thick (the scene), times `scale`. */
Scene cubeOverPlate(float gap, float scale) {
  const V lo1 = scale * V(-1.f, -1.f, -0.02f), hi1 = scale * V(1.f, 1.f, 0.f);
  const V lo2 = scale * V(-0.05f, -0.05f, 0.f) + V(0, 0, gap * scale);
  const V hi2 = scale * V(0.05f, 0.05f, 0.1f) + V(0, 0, gap * scale);
  Scene s{"cube over a plate", {}, {boxSigned(lo1, hi1), boxSigned(lo2, hi2)}, scale};
  s.scene.objects = {meshObject("plate", 1, prim::makeBox(lo1, hi1)),
                     meshObject("cube", 2, prim::makeBox(lo2, hi2))};
  return s;
}

/** A wedge (apex edge down, 90 degrees) `gap` above a 1 m plate, times `scale`. */
Scene wedgeOverPlate(float gap, float scale) {
  const V lo1 = scale * V(-0.5f, -0.5f, -0.02f), hi1 = scale * V(0.5f, 0.5f, 0.f);
  const float apex = gap * scale, top = apex + 0.06f * scale, w = 0.06f * scale;
  const float y0 = -0.08f * scale, y1 = 0.08f * scale;
  Scene s{"wedge over a plate",
          {},
          {boxSigned(lo1, hi1), prismSigned({{0.f, apex}, {w, top}, {-w, top}}, y0, y1)},
          scale};
  s.scene.objects = {meshObject("plate", 1, prim::makeBox(lo1, hi1)),
                     meshObject("wedge", 2, makeWedge(w, apex, top, y0, y1))};
  return s;
}

struct Check {
  std::size_t near = 0;   ///< vertices of pair (1, 2) within `reach` of both solids
  std::size_t off = 0;    ///< ... whose |d_1 - d_2| exceeds the tolerance
  float worst = 0.f;      ///< the largest |d_1 - d_2| - allowed among them
  std::size_t inside = 0; ///< any IBS vertex deeper than `depth` inside a solid (no overlap)
  float deepest = 0.f;
  std::size_t bad = 0;       ///< distinct vertices off the bisector or inside
  std::size_t midplane = 0;  ///< vertices checked against a known plane
  std::size_t off_plane = 0; ///< ... farther than the tolerance from it
  float worst_plane = 0.f;
};

/** The bisector and inside checks of every IBS vertex of pair (1, 2); `plane` (z = plane_z over the
 * box |x|, |y| <= half) is optional. Tolerances: |d_1 - d_2| <= tol + 0.1 max(d_1, d_2) (the
 * Voronoi diagram of samples bends by about spacing^2 / (8 d) away from the surfaces); depth
 * inside a solid <= tol / 2. */
Check check(const pcl_ibs_test::SceneIBS& r, const Scene& s, float tol, float reach,
            float plane_half = 0.f, float plane_z = 0.f) {
  Check c;
  const auto& ibs = r.ibs;
  std::vector<char> of_pair(ibs.vertices.size(), 0);
  for (const auto k : ibs.polygonsOfPair(1, 2))
    for (const auto v : ibs.polygons[k].vertices)
      of_pair[v] = 1;
  for (std::size_t v = 0; v < ibs.vertices.size(); ++v) {
    const V p = ibs.vertices[v].getVector3fMap();
    std::vector<float> d;
    for (const auto& solid : s.solids)
      d.push_back(solid(p));
    if (!of_pair[v])
      continue; // other pairs (a shelf on the floor) have their own contact distance
    // Inside: any solid, unless the vertex is inside both of the pair (their overlap).
    const bool overlap = d[0] < 0.f && d[1] < 0.f;
    bool bad = false;
    for (const float di : d)
      if (!overlap && -di > 0.5f * tol)
        ++c.inside, c.deepest = std::max(c.deepest, -di), bad = true;
    c.bad += bad;
    if (std::max(d[0], d[1]) > reach)
      continue;
    ++c.near;
    const float excess = std::abs(d[0] - d[1]) - (tol + 0.1f * std::max({d[0], d[1], 0.f}));
    if (excess > 0.f)
      ++c.off, c.worst = std::max(c.worst, excess), c.bad += !bad;
    if (plane_half > 0.f && std::abs(p.x()) <= plane_half && std::abs(p.y()) <= plane_half) {
      ++c.midplane;
      const float e = std::abs(p.z() - plane_z) - 0.5f * tol;
      if (e > 0.f)
        ++c.off_plane, c.worst_plane = std::max(c.worst_plane, e);
    }
  }
  return c;
}

/** What the core says of itself must cover what the analytic check finds: it counts (nearly)
 * every vertex off the bisector or inside a solid (its tolerance is the pair's contact distance,
 * the test's the flush scene's: they differ by a few per cent, hence 90 %). */
void expectReported(const Check& c, const pcl_ibs_test::SceneIBS& r) {
  EXPECT_GE(double(r.report.penetrations_left), 0.9 * double(c.bad))
      << c.off << " off the bisector and " << c.inside << " inside by the analytic check";
  EXPECT_GE(double(r.report.inside_solid_left), 0.9 * double(c.inside))
      << c.inside << " inside a solid by the analytic check";
}

/** The geometry holds: at most 0.1 % of the vertices near both objects off the bisector (what
 * refinement leaves at its spacing floor; the core reports them, see expectReported) and none
 * inside a solid. */
void expectClean(const Check& c, const pcl_ibs_test::SceneIBS& r, float tol) {
  EXPECT_GT(c.near, 50u) << "too few vertices near both objects to test anything";
  expectReported(c, r);
  EXPECT_LE(double(c.off), 1e-3 * double(c.near))
      << c.off << " of " << c.near << " vertices near both objects off the "
      << "bisector, worst by " << c.worst << " beyond tolerance " << tol << "\n"
      << pcl_ibs_test::describeRefinement(r.report);
  EXPECT_EQ(c.inside, 0u) << c.inside << " vertices inside a solid, deepest " << c.deepest
                          << " (allowed " << 0.5f * tol << ")\n"
                          << pcl_ibs_test::describeRefinement(r.report);
}

/** The contact distance the core uses for these scenes at scale 1, read from a flush run: the
 * gaps below are multiples of it. Its value is itself checked: a fraction of the box's sample
 * spacing (20 cm box, 2000 samples: about 1 cm), not of the scene. */
float contactAtScale(float scale) {
  const auto r = pcl_ibs_test::sceneIBS(boxOnTable(0.f, scale).scene, kSamples, 3, 0);
  return r.report.contact_distance;
}

TEST(ContactScale, ContactDistanceFollowsTheSpacingNotTheScene) {
  const float c1 = contactAtScale(1.f);
  // The same box on a 20 m table: the scene is 20 times larger, the box's spacing the same.
  Scene big = boxOnTable(0.f, 1.f);
  big.scene.objects[0].mesh.reset(
      new pcl::PolygonMesh(prim::makeBox(V(-10.f, -10.f, -0.1f), V(10.f, 10.f, 0.f))));
  const auto r = pcl_ibs_test::sceneIBS(big.scene, kSamples, 3, 0);
  EXPECT_NEAR(r.report.contact_distance / c1, 1.f, 0.05f)
      << "contact " << r.report.contact_distance << " on a 20 m table, " << c1 << " on 1 m";
  // 20 cm box with 2000 samples: spacing about 1 cm; half of it is 3-8 mm (independent of the
  // 1 m table, whose spacing is about 3.5 cm).
  EXPECT_GT(c1, 0.002f);
  EXPECT_LT(c1, 0.008f);
  EXPECT_NEAR(contactAtScale(0.1f) / c1, 0.1f, 0.005f);
  EXPECT_NEAR(contactAtScale(10.f) / c1, 10.f, 0.5f);
}

struct GapCase {
  const char* name;
  float gap_in_contacts; ///< positive: above; negative: sunk
  float scale;
};

class BoxGap : public ::testing::TestWithParam<GapCase> {};

// Parallel faces: the IBS over the box's base is the midplane of the gap (or, sunk, of the
// overlap), within half the contact distance; everywhere near both objects it is their bisector.
TEST_P(BoxGap, IBSIsTheMidplaneAndTheBisector) {
  const float scale = GetParam().scale;
  const float c = contactAtScale(scale);
  const float gap = GetParam().gap_in_contacts * c;
  const Scene s = boxOnTable(gap, scale);
  const auto r = pcl_ibs_test::sceneIBS(s.scene, kSamples, 3, kRounds);
  ASSERT_FALSE(r.ibs.empty());
  const float tol = c; // the tests' own absolute tolerance: one contact distance at this scale
  // Over the base's interior, away from its rim by the sinking depth and two contacts.
  const float half = 0.1f * scale - std::abs(std::min(gap, 0.f)) - 2.f * c;
  const Check k = check(r, s, tol, 3.f * c + std::abs(gap), half, 0.5f * gap);
  EXPECT_GT(k.midplane, 20u);
  EXPECT_EQ(k.off_plane, 0u) << k.off_plane << " of " << k.midplane
                             << " vertices over the base off the midplane, worst by "
                             << k.worst_plane << " beyond " << 0.5f * tol;
  if (gap >= 0.f) {
    expectClean(k, r, tol);
    EXPECT_EQ(r.report.inside_solid_left, 0u);
  } else {
    // Sunk: the IBS over the base is the overlap's midplane (above), but along the rim it is
    // not yet the bisector of the two solids (docs/contact.md, "what is left"); what must hold
    // there is that the core reports it.
    expectReported(k, r);
  }
}

INSTANTIATE_TEST_SUITE_P(
    AllScales, BoxGap,
    ::testing::Values(GapCase{"flush", 0.f, 1.f}, GapCase{"gap_half_contact", 0.5f, 1.f},
                      GapCase{"gap_one_contact", 1.f, 1.f}, GapCase{"gap_two_contacts", 2.f, 1.f},
                      GapCase{"sunk_one_contact", -1.f, 1.f},
                      GapCase{"sunk_three_contacts", -3.f, 1.f},
                      GapCase{"sunk_ten_contacts", -10.f, 1.f}, GapCase{"flush_x0_1", 0.f, 0.1f},
                      GapCase{"gap_one_contact_x0_1", 1.f, 0.1f},
                      GapCase{"sunk_three_contacts_x0_1", -3.f, 0.1f},
                      GapCase{"flush_x10", 0.f, 10.f}, GapCase{"gap_one_contact_x10", 1.f, 10.f},
                      GapCase{"sunk_three_contacts_x10", -3.f, 10.f}),
    [](const ::testing::TestParamInfo<GapCase>& info) { return std::string(info.param.name); });

struct EdgeCase {
  const char* name;
  std::function<Scene()> make;
};

class EdgesOverPlate : public ::testing::TestWithParam<EdgeCase> {};

// A cube's bottom edges and a wedge's apex a few millimetres above a plate: the faces are not
// parallel, mirroring cannot make the answer, and the IBS along the edges must still be the
// bisector of the two solids with no vertex inside either.
TEST_P(EdgesOverPlate, IBSIsTheBisectorWithNoVertexInside) {
  const Scene s = GetParam().make();
  SCOPED_TRACE(s.name);
  const auto r = pcl_ibs_test::sceneIBS(s.scene, kSamples, 3, kRounds);
  ASSERT_FALSE(r.ibs.empty());
  // An absolute tolerance: 2 mm at scale 1 (the cube's sample spacing is about 5 mm).
  const float tol = 0.002f * s.scale;
  expectClean(check(r, s, tol, 0.02f * s.scale), r, tol);
  EXPECT_EQ(r.report.inside_solid_left, 0u);
}

INSTANTIATE_TEST_SUITE_P(
    AllScales, EdgesOverPlate,
    ::testing::Values(EdgeCase{"cube_3mm", [] { return cubeOverPlate(0.003f, 1.f); }},
                      EdgeCase{"cube_5mm", [] { return cubeOverPlate(0.005f, 1.f); }},
                      EdgeCase{"wedge_5mm", [] { return wedgeOverPlate(0.005f, 1.f); }},
                      EdgeCase{"cube_5mm_x0_1", [] { return cubeOverPlate(0.005f, 0.1f); }},
                      EdgeCase{"wedge_5mm_x0_1", [] { return wedgeOverPlate(0.005f, 0.1f); }},
                      EdgeCase{"cube_5mm_x10", [] { return cubeOverPlate(0.005f, 10.f); }},
                      EdgeCase{"wedge_5mm_x10", [] { return wedgeOverPlate(0.005f, 10.f); }}),
    [](const ::testing::TestParamInfo<EdgeCase>& info) { return std::string(info.param.name); });

// A cup 3 cm above a shelf in a 20 m room: the room's size must not make them touch. The IBS
// under the cup is midway (within 3 mm), and the pair's contact distance is below the gap.
TEST(ContactScale, CupAboveAShelfInALargeRoomIsNotInContact) {
  const V floor_lo(-10.f, -10.f, -0.1f), floor_hi(10.f, 10.f, 0.f);
  const V shelf_lo(-0.5f, -0.15f, 0.f), shelf_hi(0.5f, 0.15f, 1.f);
  const V base(0.f, 0.f, 1.03f);
  Scene s{"cup above a shelf in a room",
          {},
          {boxSigned(shelf_lo, shelf_hi), tubeSigned(base, 0.035f, 0.04f, 0.09f),
           boxSigned(floor_lo, floor_hi)},
          1.f};
  // Labels: shelf 1, cup 2 (the pair checked), floor 3.
  s.scene.objects = {
      meshObject("shelf", 1, prim::makeBox(shelf_lo, shelf_hi)),
      meshObject("cup", 2, prim::makeTube(base, V(0, 0, 1), 0.035f, 0.04f, 0.09f, 64)),
      meshObject("floor", 3, prim::makeBox(floor_lo, floor_hi))};
  const auto r = pcl_ibs_test::sceneIBS(s.scene, kSamples, 3, kRounds);
  ASSERT_FALSE(r.ibs.empty());
  float cup_shelf = -1.f;
  for (const auto& p : r.report.contact_pairs)
    if (p.label_a == 1 && p.label_b == 2)
      cup_shelf = p.contact_distance;
  EXPECT_GT(cup_shelf, 0.f);
  EXPECT_LT(cup_shelf, 0.015f) << "a 3 cm gap must not be a contact";
  EXPECT_LT(r.report.contact_distance, 0.015f);
  const float tol = 0.003f;
  const Check k = check(r, s, tol, 0.03f);
  expectClean(k, r, tol);
  // Directly under the cup's wall the IBS is the midplane of the gap.
  std::size_t under = 0, off = 0;
  for (const auto kk : r.ibs.polygonsOfPair(1, 2))
    for (const auto v : r.ibs.polygons[kk].vertices) {
      const V p = r.ibs.vertices[v].getVector3fMap();
      const float rho = p.head<2>().norm();
      if (rho >= 0.036f && rho <= 0.039f && p.z() > 1.f && p.z() < 1.03f)
        ++under, off += std::abs(p.z() - 1.015f) > tol;
    }
  EXPECT_GT(under, 10u);
  EXPECT_EQ(off, 0u) << off << " of " << under << " vertices under the cup's wall off midway";
}

} // namespace
