// pcl::ibs::insideClosedMeshes: the inside flags of SCF query points, on solids whose inside is
// known from their coordinates.
#include <pcl/ibs/filters/scene_inside.h>
#include <pcl/ibs/primitives.h>

#include "ibs_fixtures.h"

#include <gtest/gtest.h>

namespace {

using pcl_ibs_test::meshObject;

namespace prim = pcl::ibs::primitives;
using V = Eigen::Vector3f;
using Points = std::vector<V, Eigen::aligned_allocator<V>>;

TEST(SceneInside, PointsInsideClosedMeshesAreFlaggedAndNoOthers) {
  pcl::ibs::Scene scene;
  // A closed box [0,1]^3, a closed ball of radius 0.5 about (3, 0.5, 0.5), an open tube (no
  // caps: no inside) about (6, 0.5, 0) and a cloud (no inside).
  scene.objects = {
      meshObject("box", 1, prim::makeBox(V(0, 0, 0), V(1, 1, 1))),
      meshObject("ball", 2, prim::makeSphere(V(3, 0.5f, 0.5f), 0.5f, 3)),
      meshObject("tube", 3, prim::makeCylinder(V(6, 0.5f, 0), V(0, 0, 1), 0.5f, 1.f, 48, false))};
  pcl::ibs::SceneObject cloud;
  cloud.name = "cloud";
  cloud.label = 4;
  cloud.cloud.reset(new pcl::PointCloud<pcl::PointXYZ>);
  for (int i = 0; i < 10; ++i)
    cloud.cloud->push_back(pcl::PointXYZ(9.f + 0.1f * i, 0.5f, 0.5f));
  scene.objects.push_back(cloud);

  const Points points = {V(0.5f, 0.5f, 0.5f), V(0.9f, 0.1f, 0.2f), V(1.2f, 0.5f, 0.5f),
                         V(3.f, 0.5f, 0.5f),  V(3.3f, 0.5f, 0.5f), V(3.f, 0.5f, 1.1f),
                         V(6.f, 0.5f, 0.5f),  V(9.5f, 0.5f, 0.5f), V(-0.1f, 0.5f, 0.5f)};
  const std::vector<std::uint8_t> expected = {1, 1, 0, 1, 1, 0, 0, 0, 0};
  EXPECT_EQ(pcl::ibs::insideClosedMeshes(scene, points), expected);
  EXPECT_TRUE(pcl::ibs::insideClosedMeshes(scene, Points{}).empty());
}

} // namespace
