// The oracle's hanging test on a strapped bag (a backpack) on the coat rack's lower hook (issue
// 22, tenth pass), on constructed geometry whose answer is known without the oracle: the J the
// shipped coat rack's hooks end in (homedecor_coatrack.obj at the 0.15 the synthesis fits it at:
// six-sided 4.2 mm pieces, out of the post 63 and 33 degrees down, flat, 33 and 63 degrees up
// to the tip), and a bag whose only loop is a strap sewn to its body's top at both ends (the
// strap with the body's top panel is the loop; shipped backpack_0.obj has two such straps and no
// grab handle). Placed by hand: the strap round the J's flat bottom or round its kink with the
// rising piece (linked: it cannot come off without passing over the tip), the strap's ends
// short of the body (the hook holds a ribbon, not the bag), the hook beside the strap over the
// body's top. The clearances are in comments.
#include "hanging_scenes.h"

#include <pcl/ibs/primitives.h>
#include <pcl/ibs/synthesis/placement_oracle.h>

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <cmath>
#include <string>
#include <vector>

namespace {

using pcl::ibs::PlacementVerdict;
using V = Eigen::Vector3f;
namespace prim = pcl::ibs::primitives;

constexpr float kRoot = 0.25f, kPiece = 0.025f, kRadius = 0.0042f;

/** Along +x, rising `degrees`. */
V rising(float degrees) {
  const float e = degrees * float(M_PI) / 180.f;
  return {std::cos(e), 0.f, std::sin(e)};
}

/** The J from the post's axis at kRoot: pieces kPiece long at -63, -33, 0, 33 and 63 degrees
 * (2.5 cm, longer than the coat rack's 1.2-1.9 so that a 3 cm body under the flat piece stays
 * clear of the 1.5 cm post). */
std::vector<V> hookJ() {
  std::vector<V> p = {V(0.f, 0.f, kRoot)};
  for (const float slope : {-63.f, -33.f, 0.f, 33.f, 63.f})
    p.push_back(p.back() + kPiece * rising(slope));
  return p;
}

/** A base, a 1.5 cm post and the hook along `points`, each piece a six-sided prism running one
 * radius past an inner kink (a bent rod is solid through its bend). */
pcl::PolygonMesh rack(const std::vector<V>& points) {
  std::vector<pcl::PolygonMesh> parts = {
      prim::makeCylinder(V::Zero(), V::UnitZ(), 0.06f, 0.01f, 32),
      prim::makeCylinder(V(0.f, 0.f, 0.01f), V::UnitZ(), 0.015f, 0.35f, 24)};
  for (std::size_t i = 0; i + 1 < points.size(); ++i) {
    const V d = (points[i + 1] - points[i]).normalized();
    const float past = i + 2 < points.size() ? kRadius : 0.f;
    parts.push_back(
        prim::makeCylinder(points[i], d, kRadius, (points[i + 1] - points[i]).norm() + past, 6));
  }
  return prim::merge(parts);
}

/** A flat strap's band: a 1.2 cm x 2 mm bar from `a` to `b` (a square prism, its faces turned
 * any way round its axis: the band's section is the square's 2.8 mm diagonal at most). */
pcl::PolygonMesh band(const V& a, const V& b) {
  return prim::makeCylinder(a, (b - a).normalized(), 0.0014f, (b - a).norm(), 4);
}

/** A backpack: a box body 3 cm (x) x 6 cm (y) x 6 cm under `top` (its top's centre), and a
 * strap standing on the body's top: in the plane through `centre` across `normal` (its side
 * `side` = normal x up, made level), two legs 4 cm apart from the body's top (`gap` 0: 2 mm
 * into it, sewn on; `gap` > 0: stopping that far over it) up to a top bar `rise` over the
 * body's top; the strap's legs and bar are three bands 1.2 cm wide (three bars each, 4 mm
 * apart across the strap's width). */
pcl::PolygonMesh backpack(const V& top, const V& centre, const V& normal, float rise, float gap) {
  std::vector<pcl::PolygonMesh> parts = {
      prim::makeBox(top - V(0.015f, 0.03f, 0.06f), top + V(0.015f, 0.03f, 0.f))};
  const V side = normal.cross(V::UnitZ()).normalized();
  const V along = side.cross(V::UnitZ()).normalized(); // the strap's width, level
  for (const float w : {-0.004f, 0.f, 0.004f}) {
    const V c = centre + w * along;
    auto at = [&](float s, float h) {
      V p = c + s * side;
      p.z() = top.z() + h;
      return p;
    };
    const float foot = gap > 0.f ? gap : -0.002f;
    parts.push_back(band(at(-0.02f, foot), at(-0.02f, rise)));
    parts.push_back(band(at(0.02f, foot), at(0.02f, rise)));
    parts.push_back(band(at(-0.0214f, rise), at(0.0214f, rise)));
  }
  return prim::merge(parts);
}

PlacementVerdict judge(const pcl::PolygonMesh& holder, const pcl::PolygonMesh& hung) {
  return pcl_ibs_test::judgeHanging(pcl_ibs_test::hangingScene(holder, hung));
}

std::string said(const PlacementVerdict& v) {
  return v.reason + " (link " + std::to_string(v.linking_number) + ", gap " +
         std::to_string(v.hanging_gap_deg) + ", depth " + std::to_string(v.penetration_depth) + ")";
}

// The strap round the J's flat bottom (2.5 cm, from x 3.6 to 6.1 cm, its axis 4 cm under the
// root), across it at its middle: the body's top 1 cm under the axis (5.8 mm under the hook),
// the strap's bar 7.3 mm over the axis (its underside 1.7 mm at most over the hook's top, the
// square bars' diagonal half 1.4 mm), its legs 2 cm either side of the axis. The body (x
// 3.4-6.4 cm) is under the flat piece and the first 2.6 mm of the rising one, which there is
// still 6 mm over the body's top. It hangs.
TEST(StrapOracle, StrapRoundTheJsFlatBottomHangs) {
  const auto j = hookJ();
  const V middle = 0.5f * (j[2] + j[3]);
  const V top = middle - V(0.f, 0.f, 0.01f);
  const auto v = judge(rack(j), backpack(top, middle, V::UnitX(), 0.0173f, 0.f));
  EXPECT_TRUE(v.valid) << said(v);
  EXPECT_NE(v.linking_number, 0);
  EXPECT_LT(v.penetration_depth, 1e-4f) << said(v);
}

// The strap round the kink of the flat bottom and the rising piece, across their bisector (16.5
// degrees from the flat's axis), its centre 4 mm past the kink along the flat's line: the body
// (x 4.5-7.5 cm) 1 cm under the flat's axis, the rising piece over it rising to 1.2 cm over the
// body's top 1.4 cm past the kink (the body's end); the bar 2.2 cm over the body's top, 7.8 mm
// over the rising piece's axis where it crosses the strap's plane (its centre line, tilted 16.5
// degrees, passes 4 mm past the kink 1.2 mm over the axis; the bar's width and tilt add at most
// 2.3 mm of height either side). It hangs.
TEST(StrapOracle, StrapRoundTheJsKinkHangs) {
  const auto j = hookJ();
  const V kink = j[3], normal = (V::UnitX() + rising(33.f)).normalized();
  const V centre = kink + V(0.004f, 0.f, 0.f);
  const V top = V(kink.x() + 0.0011f, 0.f, kink.z() - 0.01f);
  const auto v = judge(rack(j), backpack(top, centre, normal, 0.022f, 0.f));
  EXPECT_TRUE(v.valid) << said(v);
  EXPECT_NE(v.linking_number, 0);
  EXPECT_LT(v.penetration_depth, 1e-4f) << said(v);
}

// The strap of StrapRoundTheJsFlatBottomHangs with its legs stopping 1.5 cm over the body's top
// (5 mm over the flat piece's underside): the hook holds a ribbon beside the body, not the bag.
TEST(StrapOracle, StrapShortOfTheBodyOnTheJDoesNotHoldIt) {
  const auto j = hookJ();
  const V middle = 0.5f * (j[2] + j[3]);
  const auto v =
      judge(rack(j), backpack(middle - V(0.f, 0.f, 0.01f), middle, V::UnitX(), 0.0173f, 0.015f));
  EXPECT_FALSE(v.valid) << said(v);
  EXPECT_EQ(v.reason, "handle not round the peg");
}

// The bag of StrapRoundTheJsFlatBottomHangs moved 3 cm aside (+y): the J's flat piece now runs
// over the body's top edge beside the strap's near leg (its axis 1 cm from the leg's centre
// line, 4.4 mm clear of it), round nothing of the bag, as main's shipped results of seeds 2 and
// 5 have a hook between the backpack's straps over its body. It does not hang.
TEST(StrapOracle, HookBesideTheStrapDoesNotHoldIt) {
  const auto j = hookJ();
  const V middle = 0.5f * (j[2] + j[3]), aside(0.f, 0.03f, 0.f);
  const auto v = judge(rack(j), backpack(middle - V(0.f, 0.f, 0.01f) + aside, middle + aside,
                                         V::UnitX(), 0.0173f, 0.f));
  EXPECT_FALSE(v.valid) << said(v);
  EXPECT_EQ(v.reason, "handle not round the peg") << said(v);
}

} // namespace
