// pcl::ibs::prepareScene and findSceneObject, the scene preparation every command and
// SceneRelationPipeline share, on scenes whose answers follow from their construction: a
// table slab with a cube on it (up from the table is +z whatever the scene says), a synthetic
// unlabelled scan of a table with one box (two objects, the box's points), names and labels.
#include "ibs_fixtures.h"

#include <pcl/ibs/analysis/scene_ibs_json.h>
#include <pcl/ibs/analysis/scene_preparation.h>
#include <pcl/ibs/analysis/scene_relation_pipeline.h>
#include <pcl/ibs/betti_numbers.h>
#include <pcl/ibs/features/pair_summary.h>
#include <pcl/ibs/primitives.h>

#include <gtest/gtest.h>

#include <stdexcept>

namespace {

using V = Eigen::Vector3f;
namespace prim = pcl::ibs::primitives;

/** A 1 m table slab (top at z = 0) with a 10 cm cube on it; the scene claims y is up. */
pcl::ibs::Scene tableWithCube() {
  pcl::ibs::Scene scene;
  scene.up = V::UnitY();
  scene.objects = {
      pcl_ibs_test::meshObject("table", 1,
                               prim::makeBox(V(-0.5f, -0.5f, -0.04f), V(0.5f, 0.5f, 0))),
      pcl_ibs_test::meshObject("cube", 7, prim::makeBox(V(0, 0, 0), V(0.1f, 0.1f, 0.1f)))};
  return scene;
}

TEST(ScenePreparation, FindsObjectsByNameThenByLabel) {
  pcl::ibs::Scene scene = tableWithCube();
  EXPECT_EQ(pcl::ibs::findSceneObject(scene, "cube").label, 7u);
  EXPECT_EQ(pcl::ibs::findSceneObject(scene, "1").name, "table");
  scene.objects[1].name = "1"; // a name wins over a label
  EXPECT_EQ(pcl::ibs::findSceneObject(scene, "1").label, 7u);
  try {
    pcl::ibs::findSceneObject(scene, "lamp");
    FAIL() << "no lamp in the scene";
  } catch (const pcl::ibs::SceneError& e) {
    EXPECT_NE(std::string(e.what()).find("table (1)"), std::string::npos) << e.what();
  }
}

TEST(ScenePreparation, UpFromTheTableIsItsNormalTowardTheCube) {
  pcl::ibs::ScenePreparationParameters params;
  params.up_from = "table";
  const pcl::ibs::ScenePreparationResult p = pcl::ibs::prepareScene(tableWithCube(), params);
  EXPECT_GT(p.scene.up.dot(V::UnitZ()), 0.999f) << p.scene.up.transpose();
  EXPECT_EQ(p.scene.objects.size(), 2u);
  EXPECT_EQ(p.segment_ms, 0.0); // labelled: nothing to segment
}

TEST(ScenePreparation, GivenUpIsNormalisedAndLeftAloneOtherwise) {
  pcl::ibs::ScenePreparationParameters params;
  EXPECT_EQ(pcl::ibs::prepareScene(tableWithCube(), params).scene.up, V::UnitY());
  params.up = V(0, 0, -3);
  EXPECT_TRUE(pcl::ibs::prepareScene(tableWithCube(), params).scene.up.isApprox(-V::UnitZ()));
  params.up_from = "table";
  EXPECT_THROW(pcl::ibs::prepareScene(tableWithCube(), params), pcl::ibs::SceneError);
  params.up_from.clear();
  params.up = V::Zero();
  EXPECT_THROW(pcl::ibs::prepareScene(tableWithCube(), params), pcl::ibs::SceneError);
}

TEST(ScenePreparation, OneObjectIsNotAScene) {
  pcl::ibs::Scene scene = tableWithCube();
  scene.objects.pop_back();
  EXPECT_THROW(pcl::ibs::prepareScene(scene, {}), pcl::ibs::SceneError);
}

/** An unlabelled scan: a 1 m table plane on a 1 cm grid and a 10 cm box of points on it. */
pcl::ibs::Scene scannedTableWithBox(std::size_t& box_points) {
  pcl::ibs::Scene scene;
  scene.unlabelled.reset(new pcl::PointCloud<pcl::PointXYZ>);
  for (int i = 0; i < 100; ++i)
    for (int j = 0; j < 100; ++j)
      scene.unlabelled->push_back(pcl::PointXYZ(-0.5f + 0.01f * i, -0.5f + 0.01f * j, 0.f));
  box_points = 0;
  for (int i = 0; i < 10; ++i)
    for (int j = 0; j < 10; ++j)
      for (int k = 0; k < 10; ++k, ++box_points)
        scene.unlabelled->push_back(
            pcl::PointXYZ(0.1f + 0.01f * i, 0.1f + 0.01f * j, 0.015f + 0.01f * k));
  return scene;
}

TEST(ScenePreparation, AnUnlabelledScanIsSegmentedIntoTableAndBox) {
  std::size_t box_points = 0;
  const pcl::ibs::ScenePreparationResult p = pcl::ibs::prepareScene(
      scannedTableWithBox(box_points), pcl::ibs::ScenePreparationParameters{});
  ASSERT_EQ(p.scene.objects.size(), 2u);
  EXPECT_FALSE(p.scene.unlabelled);
  std::size_t largest = 0, smallest = SIZE_MAX;
  for (const auto& o : p.scene.objects) {
    ASSERT_TRUE(o.cloud);
    largest = std::max(largest, o.cloud->size());
    smallest = std::min(smallest, o.cloud->size());
  }
  EXPECT_EQ(smallest, box_points); // the box, every point of it
  EXPECT_GE(largest, 9000u);       // the table
  EXPECT_GT(p.min_relative_extent, 0.0);
}

TEST(ScenePreparation, TheRelationPipelinePreparesItsSceneTheSameWay) {
  pcl::ibs::SceneRelationPipeline pipeline;
  pipeline.setSupportCompletion(1);
  ASSERT_TRUE(pipeline.getPreparation().support_label);
  EXPECT_EQ(*pipeline.getPreparation().support_label, 1u);
  pipeline.clearSupportCompletion();
  EXPECT_FALSE(pipeline.getPreparation().support_label);
  // A one-object scene fails in preparation, before any IBS.
  pcl::ibs::Scene one = tableWithCube();
  one.objects.pop_back();
  EXPECT_THROW(pipeline.compute(one), pcl::ibs::SceneError);
  // The preparation's up axis is the up of the scene it describes.
  pcl::ibs::ScenePreparationParameters preparation;
  preparation.up_from = "table";
  pipeline.setPreparation(preparation);
  pcl::ibs::PairDescriptionParameters params;
  params.sampling.samples_per_object = 300;
  params.relation.ibs_samples = 200;
  pipeline.setParameters(params);
  const pcl::ibs::SceneRelations r = pipeline.compute(tableWithCube());
  EXPECT_GT(r.scene.up.dot(V::UnitZ()), 0.999f) << r.scene.up.transpose();
  EXPECT_FALSE(r.relations.empty()); // the cube rests on the table: they share IBS
}

TEST(SceneIBSJson, TheSummaryNamesTheTwoObjectsAndTheirOneTouchingSheet) {
  // The record `pcl_ibs compute --summary` writes, for a scene whose answer follows from its
  // construction: two meshes, one pair (table 1 < cube 7), touching (the cube stands on the
  // slab), and the IBS between a box and the slab under it one connected sheet.
  const pcl::ibs::Scene scene = tableWithCube();
  pcl::ibs::SceneIBSParameters params;
  params.sampling.samples_per_object = 400;
  const pcl::ibs::SceneIBS s = pcl::ibs::computeSceneIBS(scene, params);
  const pcl::ibs::IBSMesh& ibs = s.surface->getIBS();
  const nlohmann::json j = pcl::ibs::sceneIBSJson(scene, s, pcl::ibs::computeBettiNumbers(ibs),
                                                  pcl::ibs::summarisePairs(ibs));
  ASSERT_EQ(j["objects"].size(), 2u);
  EXPECT_EQ(j["objects"][0]["name"], "table");
  EXPECT_EQ(j["objects"][1]["label"], 7);
  EXPECT_EQ(j["objects"][1]["source"], "mesh");
  EXPECT_GE(j["objects"][1]["samples_after_refinement"].get<std::size_t>(),
            j["objects"][1]["samples"].get<std::size_t>()); // refinement only adds samples
  ASSERT_EQ(j["pairs"].size(), 1u);
  const nlohmann::json& pair = j["pairs"][0];
  EXPECT_EQ(pair["a"], "table");
  EXPECT_EQ(pair["b"], "cube");
  EXPECT_EQ(pair["polygons"], j["ibs"]["polygons"]);   // two objects: all of the IBS is theirs
  EXPECT_LT(pair["min_distance"].get<double>(), 0.01); // touching: the IBS reaches the contact
  EXPECT_EQ(pair["betti"]["b0"], 1);
  EXPECT_EQ(j["refinement"]["rounds"], s.surface->getRefinementReport().rounds);

  pcl::ibs::SmallCluster merged, dropped;
  merged.merged_into = 3;
  const nlohmann::json small = pcl::ibs::smallClustersJson({merged, dropped});
  EXPECT_EQ(small[0]["merged_into"], 3);
  EXPECT_TRUE(small[1]["merged_into"].is_null()); // dropped, not merged into label 0
}

} // namespace
