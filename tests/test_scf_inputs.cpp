// pcl::ibs's SCF inputs (analysis/scf_inputs.h): a mesh file read as a one-object scene, query
// points read from a .pcd (and refused when not finite), open-space points around a box (all
// outside it), ray casters that hit the box where its faces are, and the SCF of a scene's
// query points (computeSceneSCF): a point inside the box flagged inside and seeing it all round,
// two outside it not, each point's signature computed.
#include "scratch_dir.h"
#include "test_paths.h"

#include <pcl/ibs/analysis/scene_scf.h>
#include <pcl/ibs/analysis/scf_inputs.h>
#include <pcl/ibs/primitives.h>
#include <pcl/io/pcd_io.h>

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace {

using V = Eigen::Vector3f;

pcl::ibs::Scene unitBox() {
  pcl::ibs::Scene scene;
  pcl::ibs::SceneObject o;
  o.name = "box";
  o.label = 1;
  o.mesh.reset(new pcl::PolygonMesh(pcl::ibs::primitives::makeBox(V(0, 0, 0), V(1, 1, 1))));
  scene.objects.push_back(o);
  return scene;
}

TEST(SCFInputs, AMeshFileIsASceneOfOneObjectNamedByTheFile) {
  const pcl::ibs::Scene scene =
      pcl::ibs::loadObjectScene(pcl_ibs_test::dataDir() + "/meshes/furniture/chair.obj");
  ASSERT_EQ(scene.objects.size(), 1u);
  EXPECT_EQ(scene.objects[0].name, "chair");
  EXPECT_EQ(scene.objects[0].label, 1u);
  ASSERT_TRUE(scene.objects[0].mesh);
  EXPECT_FALSE(scene.objects[0].mesh->polygons.empty());
}

TEST(SCFInputs, QueryPointsAreReadAsWrittenAndRefusedWhenNotFinite) {
  pcl_ibs_test::ScratchDir dir("scf_inputs");
  pcl::PointCloud<pcl::PointXYZ> cloud;
  cloud.push_back(pcl::PointXYZ(1, 2, 3));
  cloud.push_back(pcl::PointXYZ(-0.5f, 0, 4));
  const std::string good = (dir.path() / "good.pcd").string();
  ASSERT_EQ(pcl::io::savePCDFileBinary(good, cloud), 0);
  const auto points = pcl::ibs::loadQueryPoints(good);
  ASSERT_EQ(points.size(), 2u);
  EXPECT_EQ(points[1], V(-0.5f, 0, 4));

  cloud.push_back(pcl::PointXYZ(std::numeric_limits<float>::quiet_NaN(), 0, 0));
  cloud.is_dense = false;
  const std::string bad = (dir.path() / "bad.pcd").string();
  ASSERT_EQ(pcl::io::savePCDFileASCII(bad, cloud), 0);
  EXPECT_THROW(pcl::ibs::loadQueryPoints(bad), pcl::ibs::SceneError);
  EXPECT_THROW(pcl::ibs::loadQueryPoints((dir.path() / "none.pcd").string()), pcl::ibs::SceneError);
}

TEST(SCFInputs, OpenSpacePointsLieOutsideTheBox) {
  const auto points = pcl::ibs::openSpaceQueryPoints(unitBox(), 200, 3);
  ASSERT_EQ(points.size(), 200u);
  const Eigen::AlignedBox3f box(V(0, 0, 0), V(1, 1, 1));
  for (const auto& p : points)
    EXPECT_FALSE(box.contains(p)) << p.transpose();
}

TEST(SCFInputs, RayCastersHitTheBoxAtItsFaces) {
  std::size_t bytes = 0;
  const auto casters = pcl::ibs::objectRayCasters(unitBox(), bytes);
  ASSERT_EQ(casters.size(), 1u);
  EXPECT_GT(bytes, 0u);
  // From (0.5, 0.5, 3) straight down the top face (z = 1) is 2 away; sideways nothing.
  EXPECT_NEAR(casters[0]->cast(V(0.5f, 0.5f, 3), -V::UnitZ()), 2.f, 1e-4f);
  EXPECT_FALSE(std::isfinite(casters[0]->cast(V(0.5f, 0.5f, 3), V::UnitX())));
}

TEST(SCFInputs, SceneSCFFlagsThePointInsideTheClosedBoxAndNotThoseOutside) {
  pcl::ibs::ShapeCoverage engine;
  pcl::ibs::SCFParameters params;
  params.bandwidth = 8;
  ASSERT_TRUE(engine.setParameters(params));
  const pcl::ibs::ShapeCoverage::Points points = {V(0.5f, 0.5f, 0.5f), V(3, 0.5f, 0.5f),
                                                  V(0.5f, 0.5f, -2)};
  const pcl::ibs::SceneSCF scf = pcl::ibs::computeSceneSCF(engine, unitBox(), points);
  ASSERT_EQ(scf.signatures.cols(), 3);
  ASSERT_EQ(scf.status.size(), 3u);
  EXPECT_EQ(scf.signatures.rows(), engine.signatureSize());
  EXPECT_EQ(scf.inside, (std::vector<std::uint8_t>{1, 0, 0}));
  // Every point sees the box (the centre all round, the others toward it): all valid, finite.
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(scf.status[i], pcl::ibs::SCFPointStatus::Valid) << i;
    EXPECT_TRUE(scf.signatures.col(i).allFinite()) << i;
  }
  // The two outside points, both 2 from the box on different sides, see it differently.
  EXPECT_GT((scf.signatures.col(1) - scf.signatures.col(2)).norm(), 0.f);
  EXPECT_GT(scf.embree_bytes, 0u);
  // A scene whose object has nothing to hit cannot give casters: one line naming it.
  pcl::ibs::Scene empty = unitBox();
  empty.objects[0].mesh.reset(new pcl::PolygonMesh);
  EXPECT_THROW(pcl::ibs::computeSceneSCF(engine, empty, points), pcl::ibs::SceneError);
}

} // namespace
