// The level rule (support_level.h) on a scene whose supports are known by construction: two
// boxes standing side by side on a table, touching, that a classifier could call one on the
// other, a box on a box, and the table under them.
#include "stacked_scenes.h"
#include <pcl/ibs/analysis/relation_metrics.h>
#include <pcl/ibs/analysis/scene_ibs.h>
#include <pcl/ibs/analysis/scene_interactions.h>
#include <pcl/ibs/analysis/support_level.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <memory>
#include <stdexcept>
#include <string>

namespace {

using pcl::ibs::PairLabels;
using V = Eigen::Vector3f;

/**
 * 1: a table at z = 0, 60 cm square, seen at 1 cm. 2: a box on it (1 mm above). 3: a lower box
 * beside box 2, 1 mm from its side, on the table. 4: a box on box 2 (1 mm above its top).
 */
pcl::ibs::Scene besideAndOnTop() {
  pcl::ibs::Scene scene;
  pcl::ibs::SceneObject table;
  table.label = 1;
  table.name = "table";
  table.cloud = std::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
  for (float x = -0.3f; x <= 0.3f; x += 0.01f)
    for (float y = -0.3f; y <= 0.3f; y += 0.01f)
      table.cloud->push_back(pcl::PointXYZ(x, y, 0.f));
  scene.objects = {table, pcl_ibs_test::seenBox(2, V(-0.1f, -0.05f, 0.001f), V(0.f, 0.05f, 0.06f)),
                   pcl_ibs_test::seenBox(3, V(0.001f, -0.04f, 0.001f), V(0.06f, 0.04f, 0.04f)),
                   pcl_ibs_test::seenBox(4, V(-0.07f, -0.02f, 0.061f), V(-0.03f, 0.02f, 0.09f))};
  scene.up = Eigen::Vector3f::UnitZ();
  return scene;
}

const std::string kOn = "on_top_of", kSupports = "supports";

TEST(SupportLevel, BoxesSideBySideAreNotOneOnTheOtherAndAStackIsKept) {
  const pcl::ibs::Scene scene = besideAndOnTop();
  const pcl::ibs::SceneIBS ibs = pcl::ibs::computeSceneIBS(scene, {});
  const auto samples = ibs.surface->getSamples();
  const pcl::ibs::SceneInteractions contacts = pcl::ibs::measureInteractions(
      std::make_shared<const pcl::ibs::IBSMesh>(ibs.surface->getIBS()), samples);
  // The side-by-side boxes touch, so the contact gate would keep a claim of one on the other.
  ASSERT_NE(contacts.contact(contacts.indexOf(2), contacts.indexOf(3)), 0);
  const PairLabels truth = {{{2, 1}, kOn},       {{1, 2}, kSupports}, {{3, 1}, kOn},
                            {{1, 3}, kSupports}, {{4, 2}, kOn},       {{2, 4}, kSupports}};
  PairLabels claims = truth;
  claims[{3, 2}] = kOn;       // box 3 claimed on box 2, beside which it stands
  claims[{2, 3}] = kSupports; // the same claim the other way
  EXPECT_DOUBLE_EQ(pcl::ibs::scoreRelations(truth, claims, {kOn, kSupports}).overall.precision(),
                   6.0 / 8.0);

  const auto changes = pcl::ibs::gateSupportByLevel(claims, *samples, contacts, 1, scene.up);
  // Exactly the false pair changes; the box on the box (6 cm up) and the supports by the table
  // (exempt: a plate whose lowest samples are its top) are kept.
  ASSERT_EQ(changes.size(), 2u);
  EXPECT_EQ(changes[0].pair, (pcl::ibs::DirectedPair{2, 3}));
  EXPECT_EQ(changes[0].to, "side_by_side_lower");
  EXPECT_EQ(changes[1].pair, (pcl::ibs::DirectedPair{3, 2}));
  EXPECT_EQ(changes[1].to, "side_by_side_higher");
  // Both feet are at z = 1 mm by construction: the rise is 0 up to float rounding, and the
  // tolerance is the gate's, 2 x the coarser spacing.
  EXPECT_NEAR(changes[1].rise, 0.0, 1e-6);
  const double spacing =
      std::max(contacts.spacing[contacts.indexOf(2)], contacts.spacing[contacts.indexOf(3)]);
  EXPECT_DOUBLE_EQ(changes[1].tolerance, 2.0 * spacing);
  const auto after = pcl::ibs::scoreRelations(truth, claims, {kOn, kSupports});
  EXPECT_DOUBLE_EQ(after.overall.precision(), 1.0);
  EXPECT_DOUBLE_EQ(after.overall.recall(), 1.0);
}

TEST(SupportLevel, SameAnswerWithTheSceneTurnedAndUpAlongIt) {
  // Heights are read along up, not z: the scene turned 90 degrees about x (up = -y).
  pcl::ibs::Scene scene = besideAndOnTop();
  const Eigen::Affine3f turn(
      Eigen::AngleAxisf(static_cast<float>(M_PI / 2), Eigen::Vector3f::UnitX()));
  pcl_ibs_test::turnScene(scene, turn);
  const pcl::ibs::SceneIBS ibs = pcl::ibs::computeSceneIBS(scene, {});
  const auto samples = ibs.surface->getSamples();
  const pcl::ibs::SceneInteractions contacts = pcl::ibs::measureInteractions(
      std::make_shared<const pcl::ibs::IBSMesh>(ibs.surface->getIBS()), samples);
  PairLabels claims = {{{3, 2}, kOn}, {{4, 2}, kOn}, {{2, 1}, kOn}};
  const auto changes = pcl::ibs::gateSupportByLevel(claims, *samples, contacts, 1, scene.up);
  ASSERT_EQ(changes.size(), 1u);
  EXPECT_EQ(changes[0].pair, (pcl::ibs::DirectedPair{3, 2}));
  EXPECT_EQ(claims.at({4, 2}), kOn);
  EXPECT_EQ(claims.at({2, 1}), kOn);
}

TEST(SupportLevel, BadUpOrToleranceIsOneError) {
  pcl::ibs::SceneInteractions contacts;
  pcl::PointCloud<pcl::PointXYZL> samples;
  PairLabels claims;
  EXPECT_THROW(pcl::ibs::gateSupportByLevel(claims, samples, contacts, 1, V::Zero()),
               std::runtime_error);
  pcl::ibs::InteractionParameters bad;
  bad.contact_spacings = -1.f;
  EXPECT_THROW(pcl::ibs::gateSupportByLevel(claims, samples, contacts, 1, V::UnitZ(), bad),
               std::runtime_error);
}

} // namespace
