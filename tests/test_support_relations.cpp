// Who rests on whom, read from a labelled scan's segmentation and geometry (support_relations.h):
// on point clouds built so (known by construction) and on a real mOSD scan.
#include "test_paths.h"

#include <pcl/ibs/analysis/support_relations.h>
#include <pcl/ibs/filters/scene_segmentation.h>
#include <pcl/ibs/scene_io.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <set>
#include <utility>

namespace {

using Cloud = pcl::PointCloud<pcl::PointXYZ>;
using Pairs = std::set<std::pair<std::uint32_t, std::uint32_t>>;

/** The surface of the box [lo, hi] that a camera above sees (top and the four sides), 5 mm grid;
 * the bottom, on whatever it stands, is hidden. */
void addVisibleBox(Cloud& cloud, const Eigen::Vector3f& lo, const Eigen::Vector3f& hi) {
  const float step = 0.005f;
  for (float x = lo.x(); x <= hi.x() + 1e-6f; x += step)
    for (float y = lo.y(); y <= hi.y() + 1e-6f; y += step)
      for (float z = lo.z(); z <= hi.z() + 1e-6f; z += step) {
        const bool side = x < lo.x() + step / 2 || x > hi.x() - step / 2 || y < lo.y() + step / 2 ||
                          y > hi.y() - step / 2;
        if (side || z > hi.z() - step / 2)
          cloud.push_back(pcl::PointXYZ(x, y, z));
      }
}

pcl::ibs::SceneObject cloudObject(std::uint32_t label, const Cloud& cloud) {
  pcl::ibs::SceneObject o;
  o.label = label;
  o.name = "object_" + std::to_string(label);
  o.cloud = std::make_shared<Cloud>(cloud);
  return o;
}

Pairs restsOn(const pcl::ibs::Scene& scene, const Eigen::Vector3f& up) {
  Pairs pairs;
  for (const auto& r : pcl::ibs::findSupportRelations(scene, up))
    pairs.insert({r.supported, r.support});
  return pairs;
}

TEST(SupportRelations, ABoxOnABoxOnATableBesideAnother) {
  // Table top z = 0 (1 x 1 m, visible where nothing stands on it: the footprints are holes);
  // box 2 on it, box 3 on box 2 (smaller, on its top at 8 cm), box 4 beside box 2, 1 cm away
  // and as tall (their feet share plan cells, their tops do not rest on each other).
  Cloud table;
  for (float x = -0.5f; x <= 0.5f; x += 0.005f)
    for (float y = -0.5f; y <= 0.5f; y += 0.005f)
      if (!(x > -0.1f && x < 0.1f && y > -0.1f && y < 0.1f) &&
          !(x > 0.11f && x < 0.25f && y > -0.1f && y < 0.1f))
        table.push_back(pcl::PointXYZ(x, y, 0.f));
  Cloud lower, upper, beside;
  addVisibleBox(lower, {-0.1f, -0.1f, 0.f}, {0.1f, 0.1f, 0.08f});
  addVisibleBox(upper, {-0.05f, -0.05f, 0.08f}, {0.05f, 0.05f, 0.14f});
  addVisibleBox(beside, {0.11f, -0.1f, 0.f}, {0.25f, 0.1f, 0.08f});
  pcl::ibs::Scene scene;
  scene.objects = {cloudObject(1, table), cloudObject(2, lower), cloudObject(3, upper),
                   cloudObject(4, beside)};
  const Eigen::Vector3f up = Eigen::Vector3f::UnitZ();
  EXPECT_EQ(restsOn(scene, up), (Pairs{{2, 1}, {3, 2}, {4, 1}}));

  // Turned upside down with the up axis: the same answer (heights are along up, not z).
  pcl::ibs::Scene turned = scene;
  for (auto& o : turned.objects) {
    auto flipped = std::make_shared<Cloud>(*o.cloud);
    for (auto& p : *flipped)
      p.z = -p.z;
    o.cloud = flipped;
  }
  EXPECT_EQ(restsOn(turned, -up), (Pairs{{2, 1}, {3, 2}, {4, 1}}));

  // Lifted 4 cm above box 2, box 3 rests on nothing.
  for (auto& p : *scene.objects[2].cloud)
    p.z += 0.04f;
  EXPECT_EQ(restsOn(scene, up), (Pairs{{2, 1}, {4, 1}}));
}

TEST(SupportRelations, StackedBoxesOfAKinectScan) {
  // mosd_learn17 (mOSD "stacked boxes"): two boxes, one on the other, on the table. In the data:
  // box 2 (label 20 in the file) has its lowest points at the table plane and its top 6 cm up;
  // box 3 (label 30) has its lowest points 6 cm up, over box 2, and nothing of it reaches the
  // table.
  pcl::ibs::SceneLoadOptions options;
  options.label_scheme = pcl::ibs::LabelScheme::MOSD;
  const pcl::ibs::Scene scene =
      pcl::ibs::loadScene(pcl_ibs_test::dataDir() + "/scans/mosd_learn17.pcd", options);
  ASSERT_EQ(scene.objects.size(), 3u);
  const Eigen::Vector3f up = pcl::ibs::supportPlaneUp(scene, 1);
  auto heights = [&](std::uint32_t label) {
    std::vector<float> h;
    for (const auto& o : scene.objects)
      if (o.label == label)
        for (const auto& p : *o.cloud)
          h.push_back(p.getVector3fMap().dot(up));
    std::sort(h.begin(), h.end());
    return h;
  };
  const auto table = heights(1), box2 = heights(2), box3 = heights(3);
  const float table_height = table[table.size() / 2];
  EXPECT_NEAR(box2[box2.size() / 50], table_height, 0.01f) << "box 2 stands on the table";
  EXPECT_NEAR(box3[box3.size() / 50], box2[box2.size() * 49 / 50], 0.01f)
      << "box 3's bottom at box 2's top";
  EXPECT_EQ(restsOn(scene, up), (Pairs{{2, 1}, {3, 2}}));
}

} // namespace
