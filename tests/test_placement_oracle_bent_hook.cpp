// The oracle's hanging test on bent hooks made of straight prisms (issue 22, ninth pass), on
// constructed geometry whose answer is known without the oracle: a post with a hook of straight
// 8-sided pieces meeting at kinks (an arm out of the post, a tip bent up 30-60 degrees; and an
// arm like the coat rack's, six 6-sided pieces curving up), sampled as the oracle samples every
// object, and a ring or a bag (a body and a handle) placed on it by hand: round the arm or in the
// kink (linked with the hook: it cannot come off without passing over the tip's end), slid past
// the tip's end (it slides off) or beside the hook. The clearances are worked out in comments.
#include "hanging_scenes.h"

#include <pcl/ibs/primitives.h>
#include <pcl/ibs/synthesis/placement_oracle.h>

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

namespace {

using pcl::ibs::PlacementVerdict;
using V = Eigen::Vector3f;
namespace prim = pcl::ibs::primitives;

constexpr float kArmHeight = 0.25f, kArmLength = 0.09f, kTipLength = 0.04f, kHookRadius = 0.005f;

/** Along +x, rising `degrees`. */
V rising(float degrees) {
  const float e = degrees * float(M_PI) / 180.f;
  return {std::cos(e), 0.f, std::sin(e)};
}

/** A base, a 1.5 cm post and a hook along `points` (from the post's axis out to the tip): a
 * prism of `sides` per piece, each running one radius past an inner kink so that the kink is
 * inside both pieces it joins (as a bent rod is solid through its bend). */
pcl::PolygonMesh rack(const std::vector<V>& points, float radius, int sides) {
  std::vector<pcl::PolygonMesh> parts = {
      prim::makeCylinder(V::Zero(), V::UnitZ(), 0.06f, 0.01f, 32),
      prim::makeCylinder(V(0.f, 0.f, 0.01f), V::UnitZ(), 0.015f, 0.35f, 24)};
  for (std::size_t i = 0; i + 1 < points.size(); ++i) {
    const V d = (points[i + 1] - points[i]).normalized();
    const float past = i + 2 < points.size() ? radius : 0.f;
    parts.push_back(
        prim::makeCylinder(points[i], d, radius, (points[i + 1] - points[i]).norm() + past, sides));
  }
  return prim::merge(parts);
}

/** The bent hook: a level arm 9 cm out of the post at 25 cm, a 4 cm tip bent up `bend`. */
std::vector<V> bentHook(float bend) {
  const V kink(kArmLength, 0.f, kArmHeight);
  return {V(0.f, 0.f, kArmHeight), kink, kink + kTipLength * rising(bend)};
}

/** The coat rack's upper arm (homedecor_coatrack.obj at the 0.15 the synthesis fits it at):
 * out of the post rising 63 degrees, then 33, 0, 33 and 63, each piece 1.9 cm. */
std::vector<V> coatRackArm() {
  std::vector<V> p = {V(0.f, 0.f, kArmHeight)};
  for (const float slope : {63.f, 33.f, 0.f, 33.f, 63.f})
    p.push_back(p.back() + 0.019f * rising(slope));
  return p;
}

/** A ring (its hole 2.4 cm, its tube 1.2 cm thick) across `normal`. */
pcl::PolygonMesh ring(const V& centre, const V& normal) {
  return prim::makeTorus(centre, normal, 0.03f, 0.006f, 48, 12);
}

/** A bag: a box body `depth` (x) x 12 cm (y) x 10 cm under `top`, and a handle (a torus across
 * `normal`, the radius of its hole `hole`, its tube 1.2 cm thick, its lower half in the body). */
pcl::PolygonMesh bag(const V& top, const V& normal, float hole, float depth) {
  const V half(0.5f * depth, 0.06f, 0.f);
  return prim::merge({prim::makeBox(top - half - V(0.f, 0.f, 0.10f), top + half),
                      prim::makeTorus(top, normal, hole + 0.006f, 0.006f, 48, 12)});
}

PlacementVerdict judge(const pcl::PolygonMesh& holder, const pcl::PolygonMesh& hung) {
  return pcl_ibs_test::judgeHanging(pcl_ibs_test::hangingScene(holder, hung));
}

/** Unit, in the xz plane, square to `normal` (in that plane too) and pointing down. */
V downAcross(const V& normal) {
  return (V::UnitZ().dot(normal) * normal - V::UnitZ()).normalized();
}

void expectHangs(const PlacementVerdict& v, const std::string& what) {
  EXPECT_TRUE(v.valid) << what << ": " << v.reason << " (link " << v.linking_number << ", gap "
                       << v.hanging_gap_deg << ")";
  EXPECT_NE(v.linking_number, 0) << what;
  EXPECT_LT(v.penetration_depth, 1e-4f) << what;
}

void expectOff(const PlacementVerdict& v, const std::string& what) {
  EXPECT_FALSE(v.valid) << what;
  EXPECT_EQ(v.reason, "handle not round the peg") << what;
}

// A ring round the level arm 6 cm out, its centre 1.6 cm under the axis: the hole's top 8 mm
// over the axis, 3 mm over the 5 mm hook. It hangs, whatever the tip's bend.
TEST(BentHookOracle, RingOnTheArmHangs) {
  for (const float bend : {30.f, 45.f, 60.f})
    expectHangs(judge(rack(bentHook(bend), kHookRadius, 8),
                      ring(V(0.06f, 0.f, kArmHeight - 0.016f), V::UnitX())),
                "bend " + std::to_string(bend));
}

// A ring in the kink, across the bisector of arm and tip, its centre 1.2 cm under the kink: the
// two pieces cross its plane within 1.2 cm of the kink (their sections 5.8 mm at most from
// their axes in that plane, tilted at most 30 degrees, shifted at most 3.5 mm across the tube's
// 6 mm half thickness), inside the 2.4 cm hole with 3 mm or more to spare.
TEST(BentHookOracle, RingInTheKinkHangs) {
  for (const float bend : {30.f, 45.f, 60.f}) {
    const V normal = (V::UnitX() + rising(bend)).normalized();
    const V kink(kArmLength, 0.f, kArmHeight);
    expectHangs(judge(rack(bentHook(bend), kHookRadius, 8),
                      ring(kink + 0.012f * downAcross(normal), normal)),
                "bend " + std::to_string(bend));
  }
}

// The ring slid off past the tip's end: across the tip, its plane 1.2 cm past the end cap (the
// tube's near side 6 mm past it), its centre 1.2 cm under the tip's line: round nothing of the
// hook. And the ring of RingOnTheArmHangs moved 6 cm aside: beside the hook.
TEST(BentHookOracle, RingPastTheTipOrBesideTheHookDoesNotHang) {
  for (const float bend : {30.f, 45.f, 60.f}) {
    const auto hook = bentHook(bend);
    const V tip = rising(bend);
    const pcl::PolygonMesh holder = rack(hook, kHookRadius, 8);
    const std::string what = "bend " + std::to_string(bend);
    expectOff(judge(holder, ring(hook.back() + 0.012f * tip + 0.012f * downAcross(tip), tip)),
              what + ", past the tip");
    const auto beside = judge(holder, ring(V(0.06f, 0.06f, kArmHeight - 0.016f), V::UnitX()));
    EXPECT_FALSE(beside.valid) << what << ", beside";
  }
}

/** A tote: a box body 12 cm along the arm (x 3.5-15.5 cm) x 12 cm x 10 cm, its top 1.6 cm
 * under the arm's axis, and two handles across x standing on it: the front one at x = 5 cm
 * (its hole 2.4 cm in radius, its top 8 mm over the axis), the back one at 14 cm (its hole
 * 2 cm, 4 mm over the axis), both tubes 1.2 cm thick. */
pcl::PolygonMesh tote() {
  const float top = kArmHeight - 0.016f;
  return prim::merge({prim::makeBox(V(0.035f, -0.06f, top - 0.10f), V(0.155f, 0.06f, top)),
                      prim::makeTorus(V(0.05f, 0.f, top), V::UnitX(), 0.030f, 0.006f, 48, 12),
                      prim::makeTorus(V(0.14f, 0.f, top), V::UnitX(), 0.026f, 0.006f, 48, 12)});
}

// A tote hung by its front handle on the arm: the tip, bent up at the kink (x = 9 cm), ends
// over the body before the back handle's tube (x 13.4-14.6 cm; at 30 degrees the tip's end is
// at 12.7 cm, 2 cm over the axis, the tube's top 1.6 cm), so the back handle is round the
// arm's line run on past the kink but round nothing of the hook. Seen along the arm, the back
// handle is nearer the line than the front one: it hangs by the front handle.
TEST(BentHookOracle, ToteByItsFrontHandleHangs) {
  for (const float bend : {30.f, 45.f, 60.f})
    expectHangs(judge(rack(bentHook(bend), kHookRadius, 8), tote()),
                "bend " + std::to_string(bend));
}

// A bag in the kink (its hole 3 cm in radius, body top 1.2 cm under the kink): the tip's line, run
// back past the kink, goes into the bag's body 1.2 cm / sin(bend) from the kink; the hole's top is
// 1.8 cm over the kink. The arm over the body (6 cm deep) stays 7 mm over its top. It hangs.
TEST(BentHookOracle, BagInTheKinkHangs) {
  for (const float bend : {30.f, 45.f, 60.f}) {
    const V normal = (V::UnitX() + rising(bend)).normalized();
    const V kink(kArmLength, 0.f, kArmHeight);
    expectHangs(judge(rack(bentHook(bend), kHookRadius, 8),
                      bag(kink - V(0.f, 0.f, 0.012f), normal, 0.030f, 0.06f)),
                "bend " + std::to_string(bend));
  }
}

// The coat rack's arm (six-sided, 4.2 mm), a bag round the kink between its 33- and 63-degree
// pieces: its hole 3 cm in radius across their bisector, the body's top 2 cm under the kink,
// 8 cm deep (from 1.95 cm off the post's axis, clear of its 1.5 cm). The arm run back towards
// the post is at most 1.4 cm under the kink over the body (its underside 1.9 cm, over the top),
// the hole's top 1 cm over the kink; both pieces' lines run on into the body (the 33-degree one
// 3.1 cm back, the 63-degree one 1 cm). It hangs (the post stops it sliding down the arm);
// moved 16 cm aside it is beside the arm. A ring past the tip's end (as above) does not hang.
TEST(BentHookOracle, BagOnTheCoatRacksArm) {
  const auto arm = coatRackArm();
  const pcl::PolygonMesh holder = rack(arm, 0.0042f, 6);
  const V kink = arm[4], normal = (rising(33.f) + rising(63.f)).normalized();
  expectHangs(judge(holder, bag(kink - V(0.f, 0.f, 0.02f), normal, 0.030f, 0.08f)), "in the kink");
  EXPECT_FALSE(judge(holder, bag(kink + V(0.f, 0.16f, -0.02f), normal, 0.030f, 0.08f)).valid)
      << "beside";
  const V tip = rising(63.f);
  expectOff(judge(holder, ring(arm.back() + 0.012f * tip + 0.012f * downAcross(tip), tip)),
            "ring past the tip");
}

} // namespace
