// pcl::ibs::pairPolygons: an IBS read back as a plain mesh, each polygon given the two objects
// nearest it and its distance to them, checked on three boxes in a row whose bisectors and
// distances follow from their coordinates.
#include "ibs_fixtures.h"

#include <pcl/ibs/analysis/paired_ibs.h>
#include <pcl/ibs/primitives.h>

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <stdexcept>

namespace {

namespace prim = pcl::ibs::primitives;
using V = Eigen::Vector3f;

pcl::ibs::SceneObject box(const char* name, std::uint32_t label, const V& lo, const V& hi) {
  pcl::ibs::SceneObject o;
  o.name = name;
  o.label = label;
  o.mesh.reset(new pcl::PolygonMesh(prim::makeBox(lo, hi)));
  return o;
}

// Boxes [0,1]^3, [2,3]x[0,1]^2 and [4,5]x[0,1]^2: between neighbours the IBS is the mid plane
// (x = 1.5 and x = 3.5), and a point there with y, z inside the unit square is 0.5 from both.
pcl::ibs::Scene threeBoxes() {
  pcl::ibs::Scene scene;
  scene.objects = {box("left", 1, V(0, 0, 0), V(1, 1, 1)), box("middle", 2, V(2, 0, 0), V(3, 1, 1)),
                   box("right", 3, V(4, 0, 0), V(5, 1, 1))};
  return scene;
}

TEST(PairedIBS, PolygonsBetweenNeighboursArePairedWithThemAtTheirDistance) {
  const pcl::ibs::Scene scene = threeBoxes();
  const auto computed = pcl_ibs_test::sceneIBS(scene, 600, 1, 0);
  ASSERT_FALSE(computed.ibs.empty());
  const pcl::ibs::PairedIBS paired = pcl::ibs::pairPolygons(computed.ibs.toPolygonMesh(), scene);
  ASSERT_EQ(paired.polygons.size(), computed.ibs.size());
  ASSERT_EQ(paired.pair.size(), paired.polygons.size());

  std::size_t checked = 0;
  std::map<pcl::ibs::ObjectPair, std::size_t> seen;
  for (std::size_t k = 0; k < paired.polygons.size(); ++k) {
    Eigen::Vector3f c = Eigen::Vector3f::Zero();
    for (const auto v : paired.polygons[k].vertices)
      c += paired.vertices[v].getVector3fMap();
    c /= static_cast<float>(paired.polygons[k].vertices.size());
    // Only the part between facing faces, where the answer is plain.
    if (c.y() < 0.1f || c.y() > 0.9f || c.z() < 0.1f || c.z() > 0.9f)
      continue;
    ++seen[paired.pair[k]];
    if (std::abs(c.x() - 1.5f) < 0.05f) {
      EXPECT_EQ(paired.pair[k], (pcl::ibs::ObjectPair{1, 2})) << "x " << c.x();
      EXPECT_NEAR(paired.distance[k], 0.5f, 0.02f);
      ++checked;
    } else if (std::abs(c.x() - 3.5f) < 0.05f) {
      EXPECT_EQ(paired.pair[k], (pcl::ibs::ObjectPair{2, 3})) << "x " << c.x();
      EXPECT_NEAR(paired.distance[k], 0.5f, 0.02f);
      ++checked;
    }
  }
  EXPECT_GT(checked, 20u);
  // The left and right boxes share no IBS between the facing faces: the middle one is between.
  EXPECT_EQ(seen.count(pcl::ibs::ObjectPair{1, 3}), 0u);
}

TEST(PairedIBS, DistanceWeightIsTheThesisFalloff) {
  // (1 - d/D)^20, thesis eq. 3.3: 1 at the objects, 0 from D on, (1/2)^20 half way.
  EXPECT_DOUBLE_EQ(pcl::ibs::distanceWeight(0.0, 2.0), 1.0);
  EXPECT_DOUBLE_EQ(pcl::ibs::distanceWeight(1.0, 2.0), std::pow(0.5, 20));
  EXPECT_DOUBLE_EQ(pcl::ibs::distanceWeight(3.0, 2.0), 0.0);
}

TEST(PairedIBS, BadInputIsOneLineError) {
  pcl::PolygonMesh no_xyz;
  EXPECT_THROW(pcl::ibs::pairPolygons(no_xyz, threeBoxes()), std::runtime_error);
  pcl::ibs::Scene one;
  one.objects = {box("only", 1, V(0, 0, 0), V(1, 1, 1))};
  const auto computed = pcl_ibs_test::sceneIBS(threeBoxes(), 200, 1, 0);
  EXPECT_THROW(pcl::ibs::pairPolygons(computed.ibs.toPolygonMesh(), one), std::runtime_error);
}

} // namespace
