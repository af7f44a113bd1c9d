// Contact with a scan's table where the camera cannot see the gap (hidden_contact.h), and an
// object on the table's plane told by geometry whatever the model's class (plane_rest.h), on
// scans ray-cast from a camera looking down 45 degrees at boxes whose placement is known by
// construction: the truth is the construction, not the rules.
#include <pcl/ibs/analysis/hidden_contact.h>
#include <pcl/ibs/analysis/plane_contact.h>
#include <pcl/ibs/analysis/plane_rest.h>
#include <pcl/ibs/analysis/relation_metrics.h>
#include <pcl/ibs/analysis/scene_ibs.h>
#include <pcl/ibs/analysis/scene_interactions.h>
#include <pcl/ibs/analysis/support_claims.h>

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <cmath>
#include <limits>
#include <map>
#include <memory>
#include <set>
#include <string>
#include <vector>

namespace {

using pcl::ibs::PairLabels;
using V = Eigen::Vector3f;

struct Box {
  std::uint32_t label;
  V lo, hi;
};

/** Where the ray from `o` along `d` enters the box (slab method), or infinity. */
float entry(const Box& b, const V& o, const V& d) {
  float t0 = 0.f, t1 = std::numeric_limits<float>::infinity();
  for (int k = 0; k < 3; ++k) {
    const float a = (b.lo[k] - o[k]) / d[k], c = (b.hi[k] - o[k]) / d[k];
    t0 = std::max(t0, std::min(a, c));
    t1 = std::min(t1, std::max(a, c));
  }
  return t0 <= t1 ? t0 : std::numeric_limits<float>::infinity();
}

/**
 * A scan of the boxes from `camera` looking at `target`: one ray every 3 mrad over +-0.3 rad
 * (a depth camera's pixels), the nearest box hit kept with its label. No noise: the camera
 * sees exactly the faces turned to it, so what is hidden is hidden by construction.
 */
pcl::ibs::Scene scan(const std::vector<Box>& boxes, const V& camera, const V& target,
                     pcl::PointCloud<pcl::PointXYZL>& seen) {
  const V f = (target - camera).normalized();
  const V r = f.cross(V::UnitZ()).normalized(), down = f.cross(r);
  std::map<std::uint32_t, pcl::PointCloud<pcl::PointXYZ>::Ptr> clouds;
  for (float a = -0.3f; a <= 0.3f; a += 0.003f)
    for (float b = -0.3f; b <= 0.3f; b += 0.003f) {
      const V d = (f + a * r + b * down).normalized();
      float best = std::numeric_limits<float>::infinity();
      std::uint32_t label = 0;
      for (const Box& box : boxes) {
        const float t = entry(box, camera, d);
        if (t < best) {
          best = t;
          label = box.label;
        }
      }
      if (!std::isfinite(best))
        continue;
      const V p = camera + best * d;
      auto& c = clouds[label];
      if (!c)
        c = std::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
      c->push_back(pcl::PointXYZ(p.x(), p.y(), p.z()));
      pcl::PointXYZL s;
      s.getVector3fMap() = p;
      s.label = label;
      seen.push_back(s);
    }
  pcl::ibs::Scene scene;
  for (const auto& [label, cloud] : clouds) {
    pcl::ibs::SceneObject o;
    o.label = label;
    o.name = label == 1 ? "table" : "box_" + std::to_string(label);
    o.cloud = cloud;
    scene.objects.push_back(o);
  }
  scene.up = V::UnitZ();
  return scene;
}

/**
 * Label 1: a table top (z <= 0). 2: a box standing on it, straight ahead of the camera, whose
 * foot a wider, lower box 3 in front of it (2 cm nearer the camera) hides. 4: a box 3 cm above
 * the table, seen clear. 5: a box on the table, seen clear; 6: a box on box 5 (the top of a
 * stack). The camera looks down 45 degrees from 1.2 m in front (-y).
 */
struct HiddenFootScan {
  pcl::PointCloud<pcl::PointXYZL> seen;
  pcl::ibs::Scene scene;
  V camera = V(0.f, -0.85f, 0.85f);
  HiddenFootScan() {
    const std::vector<Box> boxes = {{1, V(-0.5f, -0.5f, -0.03f), V(0.5f, 0.5f, 0.f)},
                                    {2, V(-0.04f, 0.04f, 0.f), V(0.04f, 0.12f, 0.08f)},
                                    {3, V(-0.07f, -0.05f, 0.f), V(0.07f, 0.02f, 0.06f)},
                                    {4, V(0.15f, 0.02f, 0.03f), V(0.23f, 0.10f, 0.11f)},
                                    {5, V(-0.28f, -0.04f, 0.f), V(-0.16f, 0.08f, 0.05f)},
                                    {6, V(-0.26f, -0.02f, 0.05f), V(-0.20f, 0.04f, 0.09f)}};
    scene = scan(boxes, camera, V(0.f, 0.02f, 0.04f), seen);
  }
};

bool touching(const pcl::ibs::SceneInteractions& s, std::uint32_t a, std::uint32_t b) {
  return s.contact(s.indexOf(a), s.indexOf(b)) != 0;
}

const std::string on = "on_top_of", sup = "supports";

TEST(HiddenContact, AFootHiddenBehindABoxTouchesTheTableAFloatingBoxAndAStackTopDoNot) {
  const HiddenFootScan s;
  ASSERT_EQ(s.scene.objects.size(), 6u);
  const pcl::ibs::SceneIBS ibs = pcl::ibs::computeSceneIBS(s.scene, {});
  const auto samples = ibs.surface->getSamples();
  pcl::ibs::SceneInteractions contacts = pcl::ibs::measureInteractions(
      std::make_shared<const pcl::ibs::IBSMesh>(ibs.surface->getIBS()), samples);
  pcl::ibs::addPlaneContacts(contacts, *samples, 1, s.scene.up);
  // What main's rules see: box 2's lowest seen points are on its front face above box 3's top
  // (the face below is hidden), so neither its samples nor the plane's height make it touch.
  ASSERT_FALSE(touching(contacts, 2, 1));
  ASSERT_TRUE(std::isfinite(contacts.gap(contacts.indexOf(2), contacts.indexOf(1))));
  ASSERT_TRUE(touching(contacts, 5, 1));
  ASSERT_TRUE(touching(contacts, 3, 1));
  ASSERT_FALSE(touching(contacts, 4, 1));
  ASSERT_FALSE(touching(contacts, 6, 1));
  ASSERT_TRUE(touching(contacts, 6, 5));

  // Claims holding every true support, the stack's shortcut (6 on the table) and the floating
  // box on the table: with main's contacts the gate drops box 2's true support too.
  const PairLabels truth = {{{2, 1}, on}, {{1, 2}, sup}, {{3, 1}, on}, {{1, 3}, sup},
                            {{5, 1}, on}, {{1, 5}, sup}, {{6, 5}, on}, {{5, 6}, sup}};
  PairLabels claims = truth;
  claims[{6, 1}] = on;
  claims[{1, 6}] = sup;
  claims[{4, 1}] = on;
  claims[{1, 4}] = sup;
  PairLabels before = claims;
  pcl::ibs::gateSupportByContact(before, contacts);
  const auto main_score = pcl::ibs::scoreRelations(truth, before, {on, sup});
  EXPECT_DOUBLE_EQ(main_score.overall.precision(), 1.0);
  EXPECT_DOUBLE_EQ(main_score.overall.recall(), 6.0 / 8.0);

  // The column under box 2's lowest seen points is hidden by box 3; under the floating box the
  // camera sees the table through the gap; under box 6 lies box 5.
  EXPECT_EQ(pcl::ibs::addHiddenPlaneContacts(contacts, *samples, s.seen, 1, s.scene.up, s.camera),
            1u);
  EXPECT_TRUE(touching(contacts, 2, 1));
  EXPECT_FALSE(touching(contacts, 4, 1));
  EXPECT_FALSE(touching(contacts, 6, 1));
  pcl::ibs::gateSupportByContact(claims, contacts);
  const auto score = pcl::ibs::scoreRelations(truth, claims, {on, sup});
  EXPECT_DOUBLE_EQ(score.overall.precision(), 1.0);
  EXPECT_DOUBLE_EQ(score.overall.recall(), 1.0);
}

TEST(HiddenContact, WithTheOccluderGoneTheFootIsSeenAndTouchesByThePlane) {
  // The control: the same box 2 without box 3 in front shows its foot, so it touches by the
  // plane's height already, and the hidden rule adds nothing (the floating box 4 included).
  pcl::PointCloud<pcl::PointXYZL> seen;
  const V camera(0.f, -0.85f, 0.85f);
  const pcl::ibs::Scene scene = scan({{1, V(-0.5f, -0.5f, -0.03f), V(0.5f, 0.5f, 0.f)},
                                      {2, V(-0.04f, 0.04f, 0.f), V(0.04f, 0.12f, 0.08f)},
                                      {4, V(0.15f, 0.02f, 0.03f), V(0.23f, 0.10f, 0.11f)}},
                                     camera, V(0.f, 0.02f, 0.04f), seen);
  const pcl::ibs::SceneIBS ibs = pcl::ibs::computeSceneIBS(scene, {});
  const auto samples = ibs.surface->getSamples();
  pcl::ibs::SceneInteractions contacts = pcl::ibs::measureInteractions(
      std::make_shared<const pcl::ibs::IBSMesh>(ibs.surface->getIBS()), samples);
  pcl::ibs::addPlaneContacts(contacts, *samples, 1, scene.up);
  EXPECT_TRUE(touching(contacts, 2, 1));
  EXPECT_EQ(pcl::ibs::addHiddenPlaneContacts(contacts, *samples, seen, 1, scene.up, camera), 0u);
}

TEST(PlaneRest, AnObjectOnThePlaneIsOnTheTableWhateverTheClassAStackTopAndAFloatingBoxAreNot) {
  const HiddenFootScan s;
  const pcl::ibs::SceneIBS ibs = pcl::ibs::computeSceneIBS(s.scene, {});
  const auto samples = ibs.surface->getSamples();
  pcl::ibs::SceneInteractions contacts = pcl::ibs::measureInteractions(
      std::make_shared<const pcl::ibs::IBSMesh>(ibs.surface->getIBS()), samples);
  // Box 6 lies on box 5 and nothing else is under any box.
  const std::set<std::uint32_t> over =
      pcl::ibs::objectsOverOthers(*samples, contacts, 1, s.scene.up);
  EXPECT_EQ(over, std::set<std::uint32_t>({6}));
  // The model's classes where a loop of the IBS or a gap misled it: box 5 (on the plane)
  // interlocked with the table, box 3 loosely above it; the stack top and the floating box,
  // whose lowest samples are far above the plane, keep their classes.
  PairLabels claims = {{{5, 1}, "interlocked"},   {{1, 5}, "interlocked"},
                       {{3, 1}, "loosely_above"}, {{1, 3}, "loosely_below"},
                       {{6, 1}, "loosely_above"}, {{1, 6}, "loosely_below"},
                       {{4, 1}, "loosely_above"}, {{1, 4}, "loosely_below"}};
  const auto changes = pcl::ibs::claimPlaneRests(claims, *samples, contacts, 1, s.scene.up);
  EXPECT_EQ(changes.size(), 4u);
  const PairLabels truth = {{{5, 1}, on}, {{1, 5}, sup}, {{3, 1}, on}, {{1, 3}, sup}};
  const auto score = pcl::ibs::scoreRelations(truth, claims, {on, sup});
  EXPECT_DOUBLE_EQ(score.overall.precision(), 1.0);
  EXPECT_DOUBLE_EQ(score.overall.recall(), 1.0);
  EXPECT_EQ(claims.at({6, 1}), "loosely_above");
  EXPECT_EQ(claims.at({4, 1}), "loosely_above");
}

/**
 * A box resting on an object whose top is not level (a two-level stand: a slab with a taller
 * block at its left end, one object, label 7), its foot and the slab in front of it hidden by a
 * tall box 3 in front. Box 2 stands on the slab, 4 cm right of the block; 3 and 7 stand on the
 * table. Box 2's lowest seen points (its front face above box 3's shadow line) are 5 cm above
 * the slab and far from its seen points, and the block is higher than them: neither the
 * samples nor objectsOverOthers tell that 2 rests on 7, and the column under its foot is hidden
 * (by box 3), as under a foot on the table behind a neighbour. What the camera does see is the
 * slab's top on both sides of box 2 and the block's face beside it: the stand is under 2's foot.
 */
struct StandScan {
  pcl::PointCloud<pcl::PointXYZL> seen;
  pcl::ibs::Scene scene;
  V camera = V(0.f, -0.85f, 0.85f);
  StandScan() {
    const std::vector<Box> boxes = {{1, V(-0.5f, -0.5f, -0.03f), V(0.5f, 0.5f, 0.f)},
                                    {7, V(-0.12f, 0.02f, 0.f), V(0.12f, 0.16f, 0.03f)},
                                    {7, V(-0.12f, 0.02f, 0.03f), V(-0.08f, 0.16f, 0.12f)},
                                    {2, V(-0.04f, 0.05f, 0.03f), V(0.04f, 0.13f, 0.11f)},
                                    {3, V(-0.06f, -0.02f, 0.f), V(0.06f, 0.03f, 0.10f)}};
    scene = scan(boxes, camera, V(0.f, 0.05f, 0.05f), seen);
  }
};

TEST(HiddenContact, ABoxOnAStandWithItsFootHiddenRestsOnTheStandNotOnTheTable) {
  const StandScan s;
  ASSERT_EQ(s.scene.objects.size(), 4u);
  const pcl::ibs::SceneIBS ibs = pcl::ibs::computeSceneIBS(s.scene, {});
  const auto samples = ibs.surface->getSamples();
  pcl::ibs::SceneInteractions contacts = pcl::ibs::measureInteractions(
      std::make_shared<const pcl::ibs::IBSMesh>(ibs.surface->getIBS()), samples);
  pcl::ibs::addPlaneContacts(contacts, *samples, 1, s.scene.up);
  // The scene is the case objectsOverOthers cannot tell: 2 touches neither 7 nor the table
  // by its samples or the plane, and is not found over another object.
  ASSERT_FALSE(touching(contacts, 2, 7));
  ASSERT_FALSE(touching(contacts, 2, 1));
  ASSERT_TRUE(std::isfinite(contacts.gap(contacts.indexOf(2), contacts.indexOf(1))));
  ASSERT_TRUE(touching(contacts, 7, 1));
  ASSERT_TRUE(touching(contacts, 3, 1));
  ASSERT_EQ(pcl::ibs::objectsOverOthers(*samples, contacts, 1, s.scene.up).count(2), 0u);

  // Without the guard the hidden column under 2's foot makes it touch the table.
  pcl::ibs::HiddenContactParameters unguarded;
  unguarded.seen_under_guard = false;
  pcl::ibs::SceneInteractions without_guard = contacts;
  EXPECT_EQ(pcl::ibs::addHiddenPlaneContacts(without_guard, *samples, s.seen, 1, s.scene.up,
                                             s.camera, {}, unguarded),
            1u);
  EXPECT_TRUE(touching(without_guard, 2, 1));
  // With it (the default), the stand's seen points in the gap under 2 keep it off the table.
  EXPECT_EQ(pcl::ibs::addHiddenPlaneContacts(contacts, *samples, s.seen, 1, s.scene.up, s.camera),
            0u);
  EXPECT_FALSE(touching(contacts, 2, 1));

  // Claims holding every true support and the model's mistake, box 2 on the table. The
  // unchained gate keeps an untouching object's only support unless it is a chain's shortcut:
  // with the guard exactly the truth is left (the stand supports 2, the table does not);
  // without it the false contact keeps 2 on the table and drops the stand.
  const PairLabels truth = {{{2, 7}, on},  {{7, 2}, sup}, {{7, 1}, on},
                            {{1, 7}, sup}, {{3, 1}, on},  {{1, 3}, sup}};
  PairLabels claims = truth;
  claims[{2, 1}] = on;
  claims[{1, 2}] = sup;
  PairLabels guarded = claims, unguarded_claims = claims;
  pcl::ibs::gateSupportByContact(guarded, contacts, {}, pcl::ibs::SupportGate::TouchingOrUnchained);
  pcl::ibs::gateSupportByContact(unguarded_claims, without_guard, {},
                                 pcl::ibs::SupportGate::TouchingOrUnchained);
  const auto score = pcl::ibs::scoreRelations(truth, guarded, {on, sup});
  EXPECT_DOUBLE_EQ(score.overall.precision(), 1.0);
  EXPECT_DOUBLE_EQ(score.overall.recall(), 1.0);
  const auto before = pcl::ibs::scoreRelations(truth, unguarded_claims, {on, sup});
  EXPECT_DOUBLE_EQ(before.overall.precision(), 4.0 / 6.0);
  EXPECT_DOUBLE_EQ(before.overall.recall(), 4.0 / 6.0);
}

TEST(HiddenContact, BadInputIsOneClearError) {
  pcl::ibs::SceneInteractions s;
  s.labels = {1, 2};
  s.gap = Eigen::MatrixXd::Constant(2, 2, 0.05);
  s.contact = Eigen::MatrixXi::Zero(2, 2);
  s.weight = Eigen::MatrixXd::Zero(2, 2);
  s.spacing = {0.01, 0.01};
  pcl::PointCloud<pcl::PointXYZL> samples;
  pcl::PointXYZL p;
  p.getVector3fMap() = V::Zero();
  p.label = 1;
  samples.push_back(p);
  p.label = 2;
  p.z = 0.05f;
  samples.push_back(p);
  const V up = V::UnitZ(), camera(0.f, -1.f, 1.f);
  EXPECT_THROW(pcl::ibs::addHiddenPlaneContacts(s, samples, samples, 1, V::Zero(), camera),
               std::runtime_error);
  EXPECT_THROW(
      pcl::ibs::addHiddenPlaneContacts(s, samples, samples, 1, up, V(std::nanf(""), 0.f, 0.f)),
      std::runtime_error);
  pcl::ibs::HiddenContactParameters bad;
  bad.seen_share = 1.5f;
  EXPECT_THROW(pcl::ibs::addHiddenPlaneContacts(s, samples, samples, 1, up, camera, {}, bad),
               std::runtime_error);
  bad = {};
  bad.depth_noise = -1.f;
  EXPECT_THROW(pcl::ibs::addHiddenPlaneContacts(s, samples, samples, 1, up, camera, {}, bad),
               std::runtime_error);
  PairLabels claims;
  EXPECT_THROW(pcl::ibs::claimPlaneRests(claims, samples, s, 1, V::Zero()), std::runtime_error);
  // No such plane: nothing changes.
  EXPECT_EQ(pcl::ibs::addHiddenPlaneContacts(s, samples, samples, 7, up, camera), 0u);
  EXPECT_EQ(s.contact.sum(), 0);
}

} // namespace
