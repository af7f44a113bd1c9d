// The IBS of objects resting on each other: in contact, nearly in contact, mildly sunk into each
// other, sampled as the CLI samples them. What must hold is geometry, checked here by a second
// method: every object is also an analytic solid (box, ball, tube), and no IBS vertex or polygon
// centroid may lie deeper inside one than a stated tolerance -- whatever the refinement's own
// rule (site distance against mesh distance) says. And the topology of a resting pair is that
// of the same pair lifted apart: IBS(a, b) one sheet, b1 = b2 = 0.
#include <pcl/ibs/betti_numbers.h>
#include <pcl/ibs/primitives.h>

#include "analytic_solids.h"
#include "ibs_fixtures.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <string>

namespace {

using pcl_ibs_test::meshObject;
namespace prim = pcl::ibs::primitives;
using V = Eigen::Vector3f;

using pcl_ibs_test::ballDepth;
using pcl_ibs_test::boxDepth;
using pcl_ibs_test::Depth;
using pcl_ibs_test::DepthCheck;
using pcl_ibs_test::tubeDepth;

struct ContactScene {
  std::string name;
  pcl::ibs::Scene scene;
  Depth depth_a, depth_b;
};

ContactScene cupOnPlate(float gap) {
  const V lo(-0.12f, -0.12f, -0.015f), hi(0.12f, 0.12f, 0.f), base(0, 0, gap);
  ContactScene s{"cup " + std::to_string(gap * 1000) + " mm above a plate",
                 {},
                 boxDepth(lo, hi),
                 tubeDepth(base, 0.035f, 0.04f, 0.09f)};
  s.scene.objects = {
      meshObject("plate", 1, prim::makeBox(lo, hi)),
      meshObject("cup", 2, prim::makeTube(base, V(0, 0, 1), 0.035f, 0.04f, 0.09f, 64))};
  return s;
}

ContactScene ballOnPlane(float gap) {
  const V lo(-0.3f, -0.3f, -0.02f), hi(0.3f, 0.3f, 0.f), c(0, 0, 0.1f + gap);
  ContactScene s{"ball touching a plane", {}, boxDepth(lo, hi), ballDepth(c, 0.1f)};
  s.scene.objects = {meshObject("plane", 1, prim::makeBox(lo, hi)),
                     meshObject("ball", 2, prim::makeSphere(c, 0.1f, 4))};
  return s;
}

ContactScene boxOnBox(float gap) {
  const V lo1(-0.1f, -0.1f, -0.1f), hi1(0.1f, 0.1f, 0.f);
  const V lo2(-0.06f, -0.03f, gap), hi2(0.04f, 0.07f, 0.08f + gap);
  ContactScene s{"box on a box", {}, boxDepth(lo1, hi1), boxDepth(lo2, hi2)};
  s.scene.objects = {meshObject("lower", 1, prim::makeBox(lo1, hi1)),
                     meshObject("upper", 2, prim::makeBox(lo2, hi2))};
  return s;
}

/** A box standing on a table, its base `gap` above the top (negative: sunk into it). */
ContactScene boxOnTable(float gap) {
  const V lo1(-0.5f, -0.5f, -0.03f), hi1(0.5f, 0.5f, 0.f);
  const V lo2(-0.1f, -0.1f, gap), hi2(0.1f, 0.1f, 0.2f);
  ContactScene s{"box on a table", {}, boxDepth(lo1, hi1), boxDepth(lo2, hi2)};
  s.scene.objects = {meshObject("table", 1, prim::makeBox(lo1, hi1)),
                     meshObject("box", 2, prim::makeBox(lo2, hi2))};
  return s;
}

DepthCheck deepest(const pcl::ibs::IBSMesh& ibs, const ContactScene& s) {
  return pcl_ibs_test::deepestInside(ibs, {s.depth_a, s.depth_b});
}

constexpr std::size_t kSamples = 2000; // the CLI's default per object
constexpr unsigned kRounds = 8;        // the CLI's default

/** The tolerance this test holds the IBS to: twice the contact distance (IBSParameters::
 * contact_distance: nearer than that to both objects, a vertex is on their contact), plus half
 * of any overlap of the solids, whose middle the IBS runs through. */
float tolerance(const pcl_ibs_test::SceneIBS& r, float overlap = 0.f) {
  return 2.f * r.report.contact_distance + 0.5f * overlap;
}

void expectOutsideSolids(const ContactScene& s, float overlap = 0.f) {
  SCOPED_TRACE(s.name);
  const auto r = pcl_ibs_test::sceneIBS(s.scene, kSamples, 3, kRounds);
  ASSERT_FALSE(r.ibs.empty());
  const DepthCheck c = deepest(r.ibs, s);
  const float tol = tolerance(r, overlap);
  EXPECT_LE(c.deepest, tol) << c.inside << " of " << c.points << " IBS points inside a solid; "
                            << "deepest " << c.deepest * 1000 << " mm, tolerance " << tol * 1000
                            << " mm\n"
                            << pcl_ibs_test::describeRefinement(r.report);
  // What the refinement says of itself must agree: nothing left beyond the surfaces. A sunk
  // box is the exception: the band is verified now, and along the rim of the overlap the IBS is
  // not yet the bisector of the two solids (docs/contact.md, "what is left"), which the report
  // says; tests/test_contact_scale.cpp checks that it says so.
  if (overlap == 0.f) {
    EXPECT_EQ(r.report.penetrations_left, 0u);
  }
  EXPECT_EQ(r.report.inside_solid_left, 0u) << "1 mm is within half a contact distance";
  // The pair's IBS is one sheet without loops or cavities.
  const auto b = pcl::ibs::computeBettiNumbers(r.ibs, r.ibs.polygonsOfPair(1, 2));
  EXPECT_EQ(b, (pcl::ibs::BettiNumbers{1, 0, 0}))
      << "b0 " << b.b0 << " b1 " << b.b1 << " b2 " << b.b2;
}

struct Case {
  const char* name;
  std::function<ContactScene()> make;
  float overlap; ///< how deep the solids overlap
};

class ContactCase : public ::testing::TestWithParam<Case> {};

TEST_P(ContactCase, IBSStaysOutOfBothSolidsAndIsOneSheet) {
  expectOutsideSolids(GetParam().make(), GetParam().overlap);
}

INSTANTIATE_TEST_SUITE_P(
    Resting, ContactCase,
    ::testing::Values(Case{"cup_resting_on_plate", [] { return cupOnPlate(0.f); }, 0.f},
                      Case{"cup_2mm_above_plate", [] { return cupOnPlate(0.002f); }, 0.f},
                      Case{"cup_1cm_above_plate", [] { return cupOnPlate(0.01f); }, 0.f},
                      Case{"ball_touching_plane", [] { return ballOnPlane(0.f); }, 0.f},
                      Case{"box_on_box", [] { return boxOnBox(0.f); }, 0.f},
                      Case{"box_flush_on_table", [] { return boxOnTable(0.f); }, 0.f},
                      Case{"box_1cm_above_table", [] { return boxOnTable(0.01f); }, 0.f},
                      Case{"box_sunk_1mm_into_table", [] { return boxOnTable(-0.001f); }, 0.001f}),
    [](const ::testing::TestParamInfo<Case>& info) { return std::string(info.param.name); });

// The checker can fail: the thesis's IBS of the same samples, without refinement, passes
// through both solids at a contact.
TEST(Contact, WithoutRefinementTheIBSPassesThroughTheSolids) {
  const ContactScene s = cupOnPlate(0.f);
  const auto r = pcl_ibs_test::sceneIBS(s.scene, kSamples, 3, 0);
  const DepthCheck c = deepest(r.ibs, s);
  EXPECT_GT(c.inside, c.points / 20) << "deepest " << c.deepest;
  // Deeper than five contact distances (the contact distance follows the sample spacing:
  // about 1.2 mm here; the IBS of the raw samples reaches 7 mm into the solids).
  EXPECT_GT(c.deepest, 5.f * r.report.contact_distance);
  EXPECT_GT(r.report.penetrations_left, 0u) << "the surface test must see it too";
}

// Contact must not change the topology: resting and lifted pairs have the same Betti numbers.
TEST(Contact, RestingAndLiftedHaveTheSameTopology) {
  for (const auto& [resting, lifted] : {std::make_pair(boxOnTable(0.f), boxOnTable(0.01f)),
                                        std::make_pair(cupOnPlate(0.f), cupOnPlate(0.01f)),
                                        std::make_pair(boxOnBox(0.f), boxOnBox(0.01f))}) {
    SCOPED_TRACE(resting.name);
    const auto a = pcl_ibs_test::sceneIBS(resting.scene, kSamples, 7, kRounds);
    const auto b = pcl_ibs_test::sceneIBS(lifted.scene, kSamples, 7, kRounds);
    EXPECT_EQ(pcl::ibs::computeBettiNumbers(a.ibs), pcl::ibs::computeBettiNumbers(b.ibs));
  }
}

} // namespace
