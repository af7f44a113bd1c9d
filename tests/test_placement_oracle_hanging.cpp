// The oracle's hanging test on constructed geometry whose answer is known without the oracle: a
// mug-tree rack of real size (a 6 cm base, a 1.5 cm post, a 5-6 mm peg 11.5 cm long, rising 0,
// 30 or 45 degrees), sampled as the oracle samples every object (20,000 samples), and a closed
// ring or a bag with a real handle placed on it by hand: round the peg (linked), hooked over the
// peg's free end (the ring's plane past the tip: it slides off), beside it (6 cm aside). The
// distances that make each placement clear of the peg are worked out in the comments.
#include "hanging_scenes.h"

#include <pcl/ibs/primitives.h>
#include <pcl/ibs/synthesis/placement_oracle.h>

#include <gtest/gtest.h>

#include <cmath>

namespace {

using pcl::ibs::PlacementVerdict;
using pcl::ibs::Scene;
using V = Eigen::Vector3f;
namespace prim = pcl::ibs::primitives;

constexpr float kPegRoot = 0.25f, kPegLength = 0.115f;

/** The peg's direction: along +x, rising `degrees`. */
V pegDirection(float degrees) {
  const float e = degrees * float(M_PI) / 180.f;
  return {std::cos(e), 0.f, std::sin(e)};
}

/** The peg's axis point `s` along it from the post's axis. */
V onPeg(float degrees, float s) {
  return V(0.f, 0.f, kPegRoot) + s * pegDirection(degrees);
}

pcl::PolygonMesh rack(float degrees, float peg_radius) {
  return prim::merge({prim::makeCylinder(V::Zero(), V::UnitZ(), 0.06f, 0.01f, 32),
                      prim::makeCylinder(V(0.f, 0.f, 0.01f), V::UnitZ(), 0.015f, 0.35f, 24),
                      prim::makeCylinder(V(0.f, 0.f, kPegRoot), pegDirection(degrees), peg_radius,
                                         kPegLength, 16)});
}

/** A ring in an upright plane across x (its hole 2.4 cm, its tube 1.2 cm thick). */
pcl::PolygonMesh ring(const V& centre) {
  return prim::makeTorus(centre, V::UnitX(), 0.03f, 0.006f, 48, 12);
}

/** A bag: a body `depth` (along x) x `width` (y) x `height`, and a handle (a torus across x,
 * its lower half in the body, as generated bags have it) centred on the body's top at `top`. */
pcl::PolygonMesh bag(const V& top, float depth, float width, float height, float major,
                     float minor) {
  return prim::merge(
      {prim::makeBox(top - V(depth / 2, width / 2, height), top + V(depth / 2, width / 2, 0.f)),
       prim::makeTorus(top, V::UnitX(), major, minor, 48, 12)});
}

Scene scene(const pcl::PolygonMesh& rack_mesh, const pcl::PolygonMesh& hung) {
  return pcl_ibs_test::hangingScene(rack_mesh, hung);
}

PlacementVerdict judge(const Scene& s) {
  return pcl_ibs_test::judgeHanging(s);
}

/** A ring round the peg rising `degrees`, 7.5 cm out, its centre `drop` under the axis: it
 * hangs. The same ring with its centre at `hooked` from the peg's tip: its plane past the tip, it
 * slides off. Moved 6 cm aside: it is beside the peg. */
void expectRingVerdicts(float degrees, float drop, const V& hooked) {
  const pcl::PolygonMesh holder = rack(degrees, 0.006f);
  const V q = onPeg(degrees, 0.075f);
  const auto round = judge(scene(holder, ring(q - V(0.f, 0.f, drop))));
  EXPECT_TRUE(round.valid) << round.reason << " gap " << round.hanging_gap_deg;
  EXPECT_LT(round.penetration_depth, 1e-4f);
  const auto hook = judge(scene(holder, ring(onPeg(degrees, kPegLength) + hooked)));
  EXPECT_FALSE(hook.valid);
  EXPECT_EQ(hook.reason, "handle not round the peg");
  EXPECT_FALSE(judge(scene(holder, ring(q + V(0.f, 0.06f, -drop)))).valid);
}

// A horizontal 6 mm rod: the ring's hole's top (2.4 cm over its centre) is 1 mm over the rod's
// top with the centre 1.6 cm under the axis. Hooked: its plane 4 mm past the rod's end (its tube
// reaches back over the rod's last 2 mm, the hole round nothing of the rod's axis).
TEST(HangingOracle, RingOnAHorizontalRod) {
  expectRingVerdicts(0.f, 0.016f, V(0.004f, 0.f, -0.016f));
}

// A 45-degree 6 mm peg: its section in the ring's plane is 8.5 mm high (6 / cos 45) and rises
// 6 mm over the tube's 6 mm half thickness; with the centre 1.2 cm under the axis the hole clears
// it by 1 mm or more at every offset across the tube (worked at 0, 4 and 6 mm). Hooked: the
// plane 6 mm past the tip, only the end cap's lower lip (within 4.2 mm of the tip along x) in
// the hole.
TEST(HangingOracle, RingOnASlopingPeg) {
  expectRingVerdicts(45.f, 0.012f, V(0.006f, 0.f, -0.010f));
}

// A bag of real thickness (a 1.6 cm handle tube, a 3.2 cm hole) round a thin 5 mm peg at 45
// degrees, its body 2 cm deep: body top 2 cm under the peg's axis, which over the body's depth
// (+-1 cm) comes down to 1.71 cm (1 cm x tan 45 + 5 / cos 45 mm); the hole's top clears the peg
// by 2 mm at the handle's middle (3.2 - 2 vs 0.71 cm) and more across the tube.
TEST(HangingOracle, BagWithAThickHandleOnAThinPegHangs) {
  const V q = onPeg(45.f, 0.075f);
  const auto v = judge(
      scene(rack(45.f, 0.005f), bag(q - V(0.f, 0.f, 0.02f), 0.02f, 0.12f, 0.10f, 0.04f, 0.008f)));
  EXPECT_TRUE(v.valid) << v.reason << " gap " << v.hanging_gap_deg;
  EXPECT_LT(v.penetration_depth, 1e-4f);
  // Slid 5 cm past the peg's end along it: off the peg.
  const V off = onPeg(45.f, kPegLength + 0.05f);
  const auto slid = judge(
      scene(rack(45.f, 0.005f), bag(off - V(0.f, 0.f, 0.02f), 0.02f, 0.12f, 0.10f, 0.04f, 0.008f)));
  EXPECT_FALSE(slid.valid);
}

// A tall bag (16 cm) with a small handle (3 cm, tube 6 mm) on a 30-degree 5 mm peg: the top
// quarter of its height holds the whole handle and the body's top 1.3 cm, a loop closed round the
// peg in that quarter. Clearances: the body's top 1.5 cm under the axis, the peg's underside over
// the body's +-1 cm depth at most 1.15 cm down; the hole's top 0.9 cm over the axis against the
// peg's 0.58 cm (and 1 mm or more across the tube).
TEST(HangingOracle, TallBagWithASmallClosedHandleHangs) {
  const V q = onPeg(30.f, 0.075f);
  const auto v = judge(
      scene(rack(30.f, 0.005f), bag(q - V(0.f, 0.f, 0.015f), 0.02f, 0.10f, 0.16f, 0.03f, 0.006f)));
  EXPECT_TRUE(v.valid) << v.reason << " gap " << v.hanging_gap_deg;
  EXPECT_LT(v.penetration_depth, 1e-4f);
}

/** A strapped bag on the horizontal 6 mm rod (its axis y = 0, z = kPegRoot, along x): a box
 * body 6 cm along the rod (x 4-10 cm, clear of the 1.5 cm post), its back panel facing the rod
 * at y = -1.2 cm (6 mm from the rod's surface), and a flat strap 2.5 cm wide, 2 mm thick, on
 * the panel's side: a top tab over the rod (underside `top` above its axis), a strip on the
 * rod's far side (inner face at y = `strip`) and a bottom tab 5 cm under the axis. Sewn on
 * (`gap` 0) both tabs reach the panel; with `gap` > 0 they stop that far short of it (a strap
 * not joined to the body). `shift` moves the whole bag along y. */
pcl::PolygonMesh strappedBag(float top, float strip, float gap, float shift) {
  const float panel = -0.012f, x0 = 0.06f, x1 = 0.085f, t = 0.002f;
  const float ztop = kPegRoot + top, zlow = kPegRoot - 0.05f, end = panel + gap;
  const V s(0.f, shift, 0.f);
  return prim::merge(
      {prim::makeBox(V(0.04f, -0.07f, 0.10f) + s, V(0.10f, panel, ztop + 0.005f) + s),
       prim::makeBox(V(x0, end, ztop) + s, V(x1, strip + t, ztop + t) + s),
       prim::makeBox(V(x0, strip, zlow) + s, V(x1, strip + t, ztop + t) + s),
       prim::makeBox(V(x0, end, zlow - t) + s, V(x1, strip + t, zlow) + s)});
}

// A strap sewn on at both ends is a loop with the back panel: the rod through the gap between
// them holds the bag (its centre of mass 4 cm behind and 7 cm under the rod: it swings under it
// and stays). The strap with room (top tab 1 mm over the rod, strip 6 mm from it) and lying
// flat against the panel and the rod (0.5 mm clearances) both hang.
TEST(HangingOracle, StrapSewnToTheBodyIsALoopRoundTheRod) {
  const pcl::PolygonMesh holder = rack(0.f, 0.006f);
  for (const auto& [top, strip] : {std::pair<float, float>{0.007f, 0.012f}, {0.0065f, 0.0065f}}) {
    const auto v = judge(scene(holder, strappedBag(top, strip, 0.f, 0.f)));
    EXPECT_TRUE(v.valid) << "strip at " << strip << ": " << v.reason << " gap "
                         << v.hanging_gap_deg;
    EXPECT_NE(v.linking_number, 0);
    EXPECT_LT(v.penetration_depth, 1e-4f);
  }
}

// The same strap with its tabs stopping 1.5 cm short of the panel is a ribbon in front of the
// bag, not joined to it: the rod holds the ribbon, not the bag. Seen along the rod, the gaps
// between the tabs' ends and the panel open over the body's top (the top tab's end and the
// panel's top edge 30 degrees apart from the axis) and under it.
TEST(HangingOracle, StrapNotJoinedToTheBodyDoesNotHoldIt) {
  const auto v = judge(scene(rack(0.f, 0.006f), strappedBag(0.007f, 0.012f, 0.015f, 0.f)));
  EXPECT_FALSE(v.valid);
  EXPECT_EQ(v.reason, "handle not round the peg");
  EXPECT_EQ(v.linking_number, 0);
}

// The bag moved 2.2 cm back: the rod passes beside the strap (2 mm in front of its strip),
// through nothing of the bag.
TEST(HangingOracle, RodBesideTheStrapDoesNotHoldIt) {
  const auto v = judge(scene(rack(0.f, 0.006f), strappedBag(0.007f, 0.012f, 0.f, -0.022f)));
  EXPECT_FALSE(v.valid);
  EXPECT_EQ(v.reason, "handle not round the peg");
  EXPECT_EQ(v.linking_number, 0);
}

} // namespace
