// Contact with a scan's table read from its plane (plane_contact.h), on a scan-like scene whose
// contacts are known by construction: clouds without the faces a camera above cannot see, a
// table with holes where the camera does not see it round an object's foot.
#include "stacked_scenes.h"
#include <pcl/ibs/analysis/plane_contact.h>
#include <pcl/ibs/analysis/relation_metrics.h>
#include <pcl/ibs/analysis/scene_ibs.h>
#include <pcl/ibs/analysis/scene_interactions.h>
#include <pcl/ibs/analysis/support_claims.h>

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <string>

namespace {

using pcl::ibs::PairLabels;
using pcl_ibs_test::seenBox;

/**
 * Label 1: a table at z = 0, 80 cm square, seen at 1 cm except in two discs (15 and 12 cm
 * radius) the camera does not see. 2: a box standing on the table (1 mm above it) in the
 * middle of the first disc. 3: a box on the table where the table is seen all round. 4: a box on
 * box 3 (the top of a stack). 5: a box floating 3 cm above the table over the second disc.
 */
pcl::ibs::Scene hiddenFeet() {
  pcl::ibs::Scene scene;
  pcl::ibs::SceneObject table;
  table.label = 1;
  table.name = "table";
  table.cloud = std::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
  const Eigen::Vector2f hole_a(0.2f, 0.f), hole_b(0.f, 0.25f);
  for (float x = -0.4f; x <= 0.4f; x += 0.01f)
    for (float y = -0.4f; y <= 0.4f; y += 0.01f) {
      const Eigen::Vector2f p(x, y);
      if ((p - hole_a).norm() > 0.15f && (p - hole_b).norm() > 0.12f)
        table.cloud->push_back(pcl::PointXYZ(x, y, 0.f));
    }
  using V = Eigen::Vector3f;
  scene.objects = {table, seenBox(2, V(0.18f, -0.02f, 0.001f), V(0.22f, 0.02f, 0.06f)),
                   seenBox(3, V(-0.25f, -0.05f, 0.001f), V(-0.15f, 0.05f, 0.05f)),
                   seenBox(4, V(-0.22f, -0.02f, 0.051f), V(-0.18f, 0.02f, 0.09f)),
                   seenBox(5, V(-0.02f, 0.23f, 0.03f), V(0.02f, 0.27f, 0.07f))};
  scene.up = Eigen::Vector3f::UnitZ();
  return scene;
}

bool touching(const pcl::ibs::SceneInteractions& s, std::uint32_t a, std::uint32_t b) {
  return s.contact(s.indexOf(a), s.indexOf(b)) != 0;
}

TEST(PlaneContact, AFootTheCameraHidesTouchesTheTablePlaneAndAStackTopDoesNot) {
  const pcl::ibs::Scene scene = hiddenFeet();
  const pcl::ibs::SceneIBS ibs = pcl::ibs::computeSceneIBS(scene, {});
  pcl::ibs::SceneInteractions contacts = pcl::ibs::measureInteractions(
      std::make_shared<const pcl::ibs::IBSMesh>(ibs.surface->getIBS()), ibs.surface->getSamples());
  // What the samples see: box 3 on the seen table touches; box 2's foot is 13 cm from the
  // nearest table sample, so by the samples it does not, though it shares IBS with the table.
  ASSERT_TRUE(touching(contacts, 3, 1));
  ASSERT_FALSE(touching(contacts, 2, 1));
  ASSERT_TRUE(std::isfinite(contacts.gap(contacts.indexOf(2), contacts.indexOf(1))));
  ASSERT_FALSE(touching(contacts, 4, 1));
  ASSERT_FALSE(touching(contacts, 5, 1));
  const Eigen::MatrixXi before = contacts.contact;

  EXPECT_EQ(pcl::ibs::addPlaneContacts(contacts, *ibs.surface->getSamples(), 1, scene.up), 1u);
  EXPECT_TRUE(touching(contacts, 2, 1));
  EXPECT_TRUE(touching(contacts, 1, 2));
  // The top of the stack is a box height above the plane, the floating box 3 cm: neither
  // touches; every other entry is as the samples had it.
  EXPECT_FALSE(touching(contacts, 4, 1));
  EXPECT_FALSE(touching(contacts, 5, 1));
  Eigen::MatrixXi changed = contacts.contact - before;
  const std::size_t i = contacts.indexOf(2), t = contacts.indexOf(1);
  changed(i, t) = changed(t, i) = 0;
  EXPECT_EQ(changed.cwiseAbs().sum(), 0);

  // The gate with these contacts: the model's claims hold every true support, the stack's
  // shortcut (4 on the table) and the floating box on the table; what is left is the truth.
  const std::string on = "on_top_of", sup = "supports";
  const PairLabels truth = {{{2, 1}, on},  {{1, 2}, sup}, {{3, 1}, on},
                            {{1, 3}, sup}, {{4, 3}, on},  {{3, 4}, sup}};
  PairLabels claims = truth;
  claims[{4, 1}] = on;
  claims[{5, 1}] = on;
  pcl::ibs::gateSupportByContact(claims, contacts);
  const auto score = pcl::ibs::scoreRelations(truth, claims, {on, sup});
  EXPECT_DOUBLE_EQ(score.overall.precision(), 1.0);
  EXPECT_DOUBLE_EQ(score.overall.recall(), 1.0);
}

TEST(PlaneContact, SameAnswerWithTheSceneTurnedAndUpAlongIt) {
  // The rule reads heights along up, not z: the scene turned 90 degrees about x (up = -y).
  pcl::ibs::Scene scene = hiddenFeet();
  const Eigen::Affine3f turn(
      Eigen::AngleAxisf(static_cast<float>(M_PI / 2), Eigen::Vector3f::UnitX()));
  pcl_ibs_test::turnScene(scene, turn);
  const pcl::ibs::SceneIBS ibs = pcl::ibs::computeSceneIBS(scene, {});
  pcl::ibs::SceneInteractions contacts = pcl::ibs::measureInteractions(
      std::make_shared<const pcl::ibs::IBSMesh>(ibs.surface->getIBS()), ibs.surface->getSamples());
  ASSERT_FALSE(touching(contacts, 2, 1));
  pcl::ibs::addPlaneContacts(contacts, *ibs.surface->getSamples(), 1, scene.up);
  EXPECT_TRUE(touching(contacts, 2, 1));
  EXPECT_FALSE(touching(contacts, 4, 1));
  EXPECT_FALSE(touching(contacts, 5, 1));
}

TEST(PlaneContact, BadInputIsOneClearError) {
  pcl::ibs::SceneInteractions s;
  s.labels = {1, 2};
  s.gap = Eigen::MatrixXd::Constant(2, 2, 0.01);
  s.contact = Eigen::MatrixXi::Zero(2, 2);
  s.weight = Eigen::MatrixXd::Zero(2, 2);
  s.spacing = {0.01, 0.01};
  pcl::PointCloud<pcl::PointXYZL> samples;
  pcl::PointXYZL p;
  p.getVector3fMap() = Eigen::Vector3f::Zero();
  p.label = 1;
  samples.push_back(p);
  p.label = 2;
  p.z = 0.005f; // within 2 spacings of the plane
  samples.push_back(p);
  EXPECT_THROW(pcl::ibs::addPlaneContacts(s, samples, 1, Eigen::Vector3f::Zero()),
               std::runtime_error);
  pcl::ibs::InteractionParameters bad;
  bad.contact_spacings = -1.f;
  EXPECT_THROW(pcl::ibs::addPlaneContacts(s, samples, 1, Eigen::Vector3f::UnitZ(), bad),
               std::runtime_error);
  // No such plane: nothing changes.
  EXPECT_EQ(pcl::ibs::addPlaneContacts(s, samples, 7, Eigen::Vector3f::UnitZ()), 0u);
  EXPECT_EQ(s.contact.sum(), 0);
  EXPECT_EQ(pcl::ibs::addPlaneContacts(s, samples, 1, Eigen::Vector3f::UnitZ()), 1u);
  // An absolute tolerance, when set, is used instead of the spacings.
  s.contact.setZero();
  pcl::ibs::InteractionParameters absolute;
  absolute.contact_distance = 0.004f;
  EXPECT_EQ(pcl::ibs::addPlaneContacts(s, samples, 1, Eigen::Vector3f::UnitZ(), absolute), 0u);
}

} // namespace
