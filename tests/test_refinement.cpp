// Penetration refinement (thesis 3.2): a cup standing just above a table (3 cm gap), sampled too
// coarsely for the gap, has an IBS that cuts through the objects; refinement must remove every
// penetration within its bounds and bring the bisector to the middle of the gap, where geometry
// puts it. Contact itself is test_contact's subject.
#include <pcl/ibs/filters/scene_sampler.h>
#include <pcl/ibs/interaction_bisector_surface.h>
#include <pcl/ibs/primitives.h>

#include "analytic_solids.h"
#include "ibs_fixtures.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace {
namespace prim = pcl::ibs::primitives;
using V = Eigen::Vector3f;
constexpr float kGap = 0.03f;

pcl::ibs::Scene cupOnTable() {
  pcl::ibs::Scene s;
  s.objects.resize(2);
  s.objects[0].name = "table";
  s.objects[0].label = 1;
  s.objects[0].mesh.reset(new pcl::PolygonMesh(prim::makeBox(V(-1, -1, -0.05f), V(1, 1, 0))));
  s.objects[1].name = "cup";
  s.objects[1].label = 2;
  s.objects[1].mesh.reset(
      new pcl::PolygonMesh(prim::makeTube(V(0, 0, kGap), V(0, 0, 1), 0.12f, 0.15f, 0.3f, 48)));
  return s;
}

struct RefinedIBS {
  pcl::ibs::IBSMesh ibs;
  pcl::ibs::RefinementReport report;
  std::size_t samples_in = 0, samples_out = 0;
  pcl::PointCloud<pcl::PointXYZL> samples, reference;
};

RefinedIBS run(unsigned rounds) {
  const auto r = pcl_ibs_test::sceneIBS(cupOnTable(), 600, 5, rounds);
  return {r.ibs,
          r.report,
          r.sampled.samples->size(),
          r.samples->size(),
          *r.samples,
          *r.sampled.reference};
}

TEST(Refinement, CoarseContactPenetratesWithoutRefinement) {
  const RefinedIBS r = run(0);
  EXPECT_TRUE(r.report.checked);
  EXPECT_GT(r.report.penetrations_initial, 0u) << "600 samples on a 2 m table cannot resolve it";
  EXPECT_EQ(r.report.penetrations_left, r.report.penetrations_initial);
  EXPECT_EQ(r.report.rounds, 0u);
  EXPECT_EQ(r.samples_out, r.samples_in);
}

TEST(Refinement, RemovesEveryPenetrationInBoundedRounds) {
  const RefinedIBS r = run(6);
  EXPECT_GT(r.report.penetrations_initial, 0u);
  EXPECT_EQ(r.report.penetrations_left, 0u) << pcl_ibs_test::describeRefinement(r.report);
  EXPECT_GE(r.report.rounds, 1u);
  EXPECT_LE(r.report.rounds, 6u);
  EXPECT_EQ(r.samples_out, r.samples_in + r.report.samples_added);
  EXPECT_LE(r.report.samples_added, 2 * r.samples_in) << "the default budget";
  // One test per round that added samples, plus the first; the first and last see the whole IBS.
  ASSERT_GE(r.report.per_round.size(), r.report.rounds + 1u);
  EXPECT_TRUE(r.report.per_round.front().whole_ibs);
  EXPECT_TRUE(r.report.per_round.back().whole_ibs);
  EXPECT_EQ(r.report.per_round.back().offending_vertices, r.report.penetrations_left);
  // And by a second method: no IBS vertex or centroid deeper inside the table or the cup (as
  // analytic solids) than twice the contact distance. (Issue 7 measured this scene, refined
  // by the old reference-point rule, with vertices 8.7 mm inside the table.)
  const auto c = pcl_ibs_test::deepestInside(
      r.ibs, {pcl_ibs_test::boxDepth(V(-1, -1, -0.05f), V(1, 1, 0)),
              pcl_ibs_test::tubeDepth(V(0, 0, kGap), 0.12f, 0.15f, 0.3f)});
  EXPECT_LE(c.deepest, 2.f * r.report.contact_distance)
      << c.inside << " of " << c.points << " inside; deepest " << c.deepest;
}

TEST(Refinement, BisectorSitsOnTheContactAfterRefinement) {
  // Under the cup's rim (radius 0.12..0.15) the table top (z = 0) and the rim (z = kGap) face
  // each other: the IBS between them is the plane z = kGap / 2. Measure how far the polygons
  // under the rim stray from it.
  auto rimError = [](const pcl::ibs::IBSMesh& ibs) {
    float worst = 0.f;
    for (const auto k : ibs.polygonsOfPair(1, 2)) {
      const Eigen::Vector3f c = ibs.centroid(k);
      const float r = c.head<2>().norm();
      if (r > 0.125f && r < 0.145f && c.z() < kGap)
        worst = std::max(worst, std::abs(c.z() - 0.5f * kGap));
    }
    return worst;
  };
  const RefinedIBS coarse = run(0), refined = run(6);
  const float before = rimError(coarse.ibs), after = rimError(refined.ibs);
  // The reference stands in for the table's surface only at its points; between them the
  // bisector may sag into the surface by a fraction of their spacing.
  std::size_t table_refs = 0;
  for (const auto& q : refined.reference)
    table_refs += q.label == 1;
  const float table_area = 2 * 2 * 2 + 4 * 2 * 0.05f;
  const float spacing = std::sqrt(table_area / static_cast<float>(table_refs));
  EXPECT_LT(after, 0.5f * before);
  EXPECT_LT(after, 0.5f * kGap + 0.25f * spacing) << "reference spacing " << spacing;
}

} // namespace
