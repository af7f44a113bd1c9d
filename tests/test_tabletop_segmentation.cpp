// TabletopSegmentation on a synthetic table with two boxes (known answer) and on a real PCL scan.
#include "test_paths.h"

#include <pcl/common/centroid.h>
#include <pcl/common/common.h>
#include <pcl/ibs/filters/scene_segmentation.h>
#include <pcl/ibs/filters/tabletop_segmentation.h>
#include <pcl/ibs/primitives.h>
#include <pcl/ibs/scene_io.h>
#include <pcl/io/pcd_io.h>

#include <gtest/gtest.h>

#include <map>
#include <random>

namespace {

using Cloud = pcl::PointCloud<pcl::PointXYZ>;

struct Box {
  Eigen::Vector3f centre, size;
};

/** Solid grid of points filling \a box at \a step, offset half a step from its faces. */
void addBox(Cloud& cloud, const Box& box, float step) {
  const Eigen::Vector3f lo = box.centre - box.size / 2;
  const Eigen::Vector3i n = (box.size / step).array().round().cast<int>();
  for (int i = 0; i < n.x(); ++i)
    for (int j = 0; j < n.y(); ++j)
      for (int k = 0; k < n.z(); ++k)
        cloud.push_back(pcl::PointXYZ(lo.x() + (i + 0.5f) * step, lo.y() + (j + 0.5f) * step,
                                      lo.z() + (k + 0.5f) * step));
}

/** 1 m x 1 m table at z = 0 (1 cm grid, 1 mm Gaussian noise) with two boxes standing on it. */
struct TableScene {
  Cloud::Ptr cloud = std::make_shared<Cloud>();
  std::size_t plane_points = 0;
  Box big{{-0.2f, 0.1f, 0.05f}, {0.1f, 0.1f, 0.1f}};       // 10 x 10 x 10 grid points
  Box small{{0.25f, -0.2f, 0.06f}, {0.08f, 0.06f, 0.12f}}; // 8 x 6 x 12 grid points

  TableScene() {
    std::mt19937 rng(42);
    std::normal_distribution<float> noise(0.0f, 0.001f);
    for (int i = 0; i < 100; ++i)
      for (int j = 0; j < 100; ++j)
        cloud->push_back(pcl::PointXYZ(-0.5f + 0.01f * i, -0.5f + 0.01f * j, noise(rng)));
    plane_points = cloud->size();
    addBox(*cloud, big, 0.01f);
    addBox(*cloud, small, 0.01f);
  }
};

std::map<std::uint32_t, Cloud> byLabel(const pcl::PointCloud<pcl::PointXYZL>& labelled) {
  std::map<std::uint32_t, Cloud> groups;
  for (const auto& p : labelled)
    groups[p.label].push_back(pcl::PointXYZ(p.x, p.y, p.z));
  return groups;
}

Eigen::Vector3f centroidOf(const Cloud& cloud) {
  Eigen::Vector4f c;
  pcl::compute3DCentroid(cloud, c);
  return c.head<3>();
}

TEST(TabletopSegmentation, DefaultsAreTheDocumentedOnes) {
  pcl::ibs::TabletopSegmentation<pcl::PointXYZ> seg;
  EXPECT_DOUBLE_EQ(seg.getDistanceThreshold(), 0.01);
  EXPECT_DOUBLE_EQ(seg.getMinHeight(), 0.005);
  EXPECT_DOUBLE_EQ(seg.getMaxHeight(), 0.5);
  EXPECT_DOUBLE_EQ(seg.getClusterTolerance(), 0.02);
  EXPECT_EQ(seg.getMinClusterSize(), 100);
  EXPECT_EQ(seg.getMaxClusterSize(), 10000000);
  seg.setHeightLimits(0.01, 0.3);
  EXPECT_DOUBLE_EQ(seg.getMinHeight(), 0.01);
  EXPECT_DOUBLE_EQ(seg.getMaxHeight(), 0.3);
}

TEST(TabletopSegmentation, SyntheticTableWithTwoBoxes) {
  const TableScene scene;
  pcl::ibs::TabletopSegmentation<pcl::PointXYZ> seg;
  seg.setInputCloud(scene.cloud);
  pcl::PointCloud<pcl::PointXYZL> out;
  seg.segment(out);
  const auto groups = byLabel(out);
  ASSERT_EQ(groups.size(), 3u);
  ASSERT_EQ(groups.begin()->first, 1u);
  ASSERT_EQ(groups.rbegin()->first, 3u);

  // The plane takes the table points (plus at most the boxes' bottom layers, 5 mm up).
  const std::size_t plane = groups.at(1).size();
  EXPECT_GE(plane, std::size_t(0.99 * scene.plane_points));
  EXPECT_LE(plane, scene.plane_points + 100 + 48);
  // Object side is +z, where the boxes are.
  ASSERT_EQ(seg.getPlaneCoefficients().values.size(), 4u);
  EXPECT_GT(seg.getPlaneCoefficients().values[2], 0.99f);

  // Label 2 is the bigger box; each centroid lies within 1 cm of its box centre (the bottom
  // layer going to the plane moves it up by 5 mm).
  EXPECT_GT(groups.at(2).size(), groups.at(3).size());
  EXPECT_LT((centroidOf(groups.at(2)) - scene.big.centre).norm(), 0.01f);
  EXPECT_LT((centroidOf(groups.at(3)) - scene.small.centre).norm(), 0.01f);
  EXPECT_EQ(seg.getClusters().size(), 2u);
}

TEST(TabletopSegmentation, ClustersTooSmallForTheSceneAreMergedOrDropped) {
  // Two 2 cm cubes of points (5 x 5 x 5 at 5 mm, 3.5 cm across; more than PCL's 100-point
  // floor, less than a quarter of the big box's 15 cm): one 3 cm beside the big box (beyond
  // the 2 cm cluster tolerance, within its own extent: a cut-off piece), one 20 cm from anything.
  TableScene scene;
  addBox(*scene.cloud, Box{{-0.115f, 0.1f, 0.03f}, {0.025f, 0.025f, 0.025f}}, 0.005f);
  addBox(*scene.cloud, Box{{0.2f, 0.3f, 0.03f}, {0.025f, 0.025f, 0.025f}}, 0.005f);
  pcl::ibs::TabletopSegmentation<pcl::PointXYZ> seg;
  seg.setInputCloud(scene.cloud);
  pcl::PointCloud<pcl::PointXYZL> out;

  seg.setMinRelativeExtent(0.0); // every cluster an object: the two boxes and the two pieces
  seg.segment(out);
  EXPECT_EQ(seg.getClusters().size(), 4u);
  EXPECT_TRUE(seg.getSmallClusters().empty());

  seg.setMinRelativeExtent(0.25);
  seg.segment(out);
  const auto groups = byLabel(out);
  ASSERT_EQ(groups.size(), 3u) << "table and the two boxes";
  // The boxes less their bottom layers, 5 mm up, which the plane takes.
  EXPECT_EQ(groups.at(2).size(), 900u + 125u) << "the big box with the piece beside it";
  EXPECT_EQ(groups.at(3).size(), 8u * 6u * 11u) << "the small box as it was";
  const auto& small = seg.getSmallClusters();
  ASSERT_EQ(small.size(), 2u);
  for (const auto& c : small) {
    EXPECT_EQ(c.points, 125u);
    EXPECT_NEAR(c.extent, 0.02f * std::sqrt(3.f), 1e-4f);
    EXPECT_NEAR(c.largest_extent, Eigen::Vector3f(0.09f, 0.09f, 0.08f).norm(), 1e-4f);
  }
  const auto near = small[0].merged_into ? small[0] : small[1];
  const auto far = small[0].merged_into ? small[1] : small[0];
  EXPECT_EQ(near.merged_into, 2u);
  EXPECT_NEAR(near.gap, 0.03f, 1e-3f);
  EXPECT_EQ(far.merged_into, 0u) << "dropped";
  EXPECT_GT(far.gap, 0.15f);
}

TEST(TabletopSegmentation, SensorSideWinsOverClutterBelowTheTable) {
  // Under a real table there is often more (floor, chair) than on it: a big blob 30 cm below
  // must not be mistaken for the objects when the sensor looks down from above.
  TableScene scene;
  addBox(*scene.cloud, Box{{0.0f, 0.0f, -0.3f}, {0.3f, 0.3f, 0.2f}}, 0.01f);
  scene.cloud->sensor_origin_ = Eigen::Vector4f(0, 0, 1.5f, 0);
  pcl::ibs::TabletopSegmentation<pcl::PointXYZ> seg;
  seg.setInputCloud(scene.cloud);
  pcl::PointCloud<pcl::PointXYZL> out;
  seg.segment(out);
  const auto groups = byLabel(out);
  ASSERT_EQ(groups.size(), 3u);
  EXPECT_LT((centroidOf(groups.at(2)) - scene.big.centre).norm(), 0.01f);
  EXPECT_LT((centroidOf(groups.at(3)) - scene.small.centre).norm(), 0.01f);
}

TEST(TabletopSegmentation, ColouredPointsAndNaNs) {
  const TableScene scene;
  auto cloud = std::make_shared<pcl::PointCloud<pcl::PointXYZRGBA>>();
  for (const auto& p : *scene.cloud) {
    pcl::PointXYZRGBA q;
    q.getVector3fMap() = p.getVector3fMap();
    q.rgba = 0xff808080u;
    cloud->push_back(q);
  }
  pcl::PointXYZRGBA invalid;
  invalid.x = invalid.y = invalid.z = std::numeric_limits<float>::quiet_NaN();
  cloud->insert(cloud->begin() + 10, 50, invalid);
  cloud->is_dense = false;
  pcl::ibs::TabletopSegmentation<pcl::PointXYZRGBA> seg;
  seg.setInputCloud(cloud);
  pcl::PointCloud<pcl::PointXYZL> out;
  seg.segment(out);
  EXPECT_EQ(byLabel(out).size(), 3u);
  for (const auto& p : out)
    EXPECT_TRUE(std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z));
}

TEST(TabletopSegmentation, FailuresLeaveOutputEmpty) {
  pcl::ibs::TabletopSegmentation<pcl::PointXYZ> seg;
  pcl::PointCloud<pcl::PointXYZL> out;
  out.push_back(pcl::PointXYZL(1, 2, 3, 4));

  // A bare table: a plane but nothing on it.
  auto table = std::make_shared<Cloud>();
  for (int i = 0; i < 50; ++i)
    for (int j = 0; j < 50; ++j)
      table->push_back(pcl::PointXYZ(0.01f * i, 0.01f * j, 0));
  seg.setInputCloud(table);
  seg.segment(out);
  EXPECT_TRUE(out.empty());
  EXPECT_EQ(seg.getPlaneInliers().indices.size(), table->size());

  // Nothing finite at all.
  auto nans = std::make_shared<Cloud>();
  nans->resize(10, pcl::PointXYZ(std::numeric_limits<float>::quiet_NaN(), 0, 0));
  seg.setInputCloud(nans);
  seg.segment(out);
  EXPECT_TRUE(out.empty());
  EXPECT_TRUE(seg.getPlaneInliers().indices.empty());
}

TEST(TabletopSegmentation, RealMugScanIsTheTableTheMugAndADroppedFragment) {
  // PCL's stereo scan of a mug on a table: Euclidean clustering finds the table, the mug
  // (15,596 points, 20 cm across its bounds' diagonal) and a 238-point fragment 2.7 cm across,
  // 3.5 cm in front of the mug's foot: at the scan's scale no object, and too far from the mug
  // to be a piece of it.
  const std::string path = pcl_ibs_test::dataDir() + "/scans/table_scene_mug_stereo_textured.pcd";
  auto cloud = std::make_shared<pcl::PointCloud<pcl::PointXYZRGBA>>();
  ASSERT_EQ(pcl::io::loadPCDFile(path, *cloud), 0);
  pcl::ibs::TabletopSegmentation<pcl::PointXYZRGBA> seg;
  seg.setInputCloud(cloud);
  pcl::PointCloud<pcl::PointXYZL> out;
  seg.setMinRelativeExtent(0.0);
  seg.segment(out);
  ASSERT_EQ(seg.getClusters().size(), 2u) << "the mug and the fragment";
  EXPECT_EQ(seg.getClusters()[1].indices.size(), 238u);

  seg.setMinRelativeExtent(0.25);
  seg.segment(out);
  const auto groups = byLabel(out);
  ASSERT_EQ(groups.size(), 2u) << "the table and the mug";
  Eigen::Vector4f lo, hi;
  pcl::getMinMax3D(groups.at(2), lo, hi);
  const Eigen::Vector3f size = (hi - lo).head<3>();
  // A mug: about 13 x 12 x 9 cm in the camera's frame (handle included).
  EXPECT_GT(size.minCoeff(), 0.05f);
  EXPECT_LT(size.maxCoeff(), 0.2f);
  ASSERT_EQ(seg.getSmallClusters().size(), 1u);
  const auto& fragment = seg.getSmallClusters()[0];
  EXPECT_EQ(fragment.points, 238u);
  EXPECT_EQ(fragment.merged_into, 0u) << "dropped";
  EXPECT_LT(fragment.extent, 0.25f * fragment.largest_extent);
  EXPECT_GT(fragment.gap, fragment.extent);
}

TEST(SceneSegmentation, UnlabelledScanBecomesTableAndObjects) {
  const std::string path = pcl_ibs_test::dataDir() + "/scans/table_scene_mug_stereo_textured.pcd";
  const pcl::ibs::Scene scan = pcl::ibs::loadScene(path);
  ASSERT_TRUE(scan.unlabelled);
  const pcl::ibs::Scene scene = pcl::ibs::segmentUnlabelledScene(scan);
  EXPECT_FALSE(scene.unlabelled);
  EXPECT_EQ(scene.source, path);
  ASSERT_EQ(scene.objects.size(), 2u) << "the table and the mug (the fragment dropped)";
  EXPECT_EQ(scene.objects[0].name, "table");
  EXPECT_EQ(scene.objects[0].label, 1u);
  EXPECT_EQ(scene.objects[1].name, "object_1");
  EXPECT_EQ(scene.objects[1].label, 2u);
  for (std::size_t i = 2; i < scene.objects.size(); ++i) // objects by decreasing size
    EXPECT_GE(scene.objects[i - 1].cloud->size(), scene.objects[i].cloud->size());
  EXPECT_NO_THROW(pcl::ibs::requireAtLeastTwoObjects(scene));
  // The scan's frame is the camera's; the segmented scene's up is the table's normal, toward
  // the mug: the mug's points lie above the table plane along it.
  EXPECT_NEAR(scene.up.norm(), 1.0f, 1e-5f);
  const Eigen::Vector3f up_from_table = pcl::ibs::supportPlaneUp(scene, 1);
  EXPECT_GT(up_from_table.dot(scene.up), 0.99f);
}

/** A 1 x 1 m table top, 4 cm thick, and a 10 cm cube on it, turned by `pose`. */
pcl::ibs::Scene slabAndCube(const Eigen::Affine3f& pose) {
  pcl::ibs::Scene scene;
  const std::pair<pcl::PolygonMesh, const char*> parts[] = {
      {pcl::ibs::primitives::makeBox({-0.5f, -0.5f, -0.04f}, {0.5f, 0.5f, 0.f}), "table"},
      {pcl::ibs::primitives::makeBox({-0.05f, -0.05f, 0.005f}, {0.05f, 0.05f, 0.105f}), "cube"}};
  std::uint32_t label = 1;
  for (const auto& [mesh, name] : parts) {
    pcl::ibs::SceneObject o;
    o.name = name;
    o.label = label++;
    o.mesh = std::make_shared<pcl::PolygonMesh>(pcl::ibs::primitives::transform(mesh, pose));
    scene.objects.push_back(o);
  }
  return scene;
}

TEST(SupportPlane, UpIsTheTableTopNormalTowardTheObjectsInAnyPose) {
  // The table top's normal is +z before the pose, whatever the pose.
  for (const Eigen::Vector3f& axis : {Eigen::Vector3f(1, 0, 0), Eigen::Vector3f(0.3f, 1, 0.2f)})
    for (float angle : {0.0f, 0.7f, 2.5f, 3.1f}) {
      const Eigen::Affine3f pose(Eigen::AngleAxisf(angle, axis.normalized()));
      const Eigen::Vector3f expected = pose.linear() * Eigen::Vector3f::UnitZ();
      const Eigen::Vector3f up = pcl::ibs::supportPlaneUp(slabAndCube(pose), 1);
      EXPECT_GT(up.dot(expected), 0.999f) << "angle " << angle << ": " << up.transpose();
    }
  EXPECT_THROW(pcl::ibs::supportPlaneUp(slabAndCube(Eigen::Affine3f::Identity()), 7),
               pcl::ibs::SceneError);
}

TEST(SupportPlane, CompletionFillsTheHolesAScanLeavesInTheTable) {
  // A 1 x 1 m table top at z = 0 sampled every 5 mm (cell centres), with a 20 x 20 cm hole
  // where a box stands (its footprint) and a 20 x 20 cm one behind it (its shadow); the box
  // (label 2) is seen from above. Completion puts one point in each empty 5 mm cell of the
  // table, on its plane: 40 x 80 = 3200 points, all in the holes, none elsewhere.
  const float step = 0.005f;
  auto inHole = [](float x, float y) { return x > -0.1f && x < 0.1f && y > -0.1f && y < 0.3f; };
  auto table = std::make_shared<Cloud>();
  for (int i = 0; i < 200; ++i)
    for (int j = 0; j < 200; ++j) {
      const float x = -0.5f + (i + 0.5f) * step, y = -0.5f + (j + 0.5f) * step;
      if (!inHole(x, y))
        table->push_back(pcl::PointXYZ(x, y, 0.f));
    }
  auto box = std::make_shared<Cloud>();
  addBox(*box, Box{{0.f, 0.f, 0.06f}, {0.2f, 0.2f, 0.1f}}, 0.01f);
  pcl::ibs::Scene scene;
  scene.source = "holes";
  scene.objects.resize(2);
  scene.objects[0].label = 1;
  scene.objects[0].name = "table";
  scene.objects[0].cloud = table;
  scene.objects[1].label = 2;
  scene.objects[1].name = "box";
  scene.objects[1].cloud = box;
  const std::size_t before = table->size();

  // The plane's origin and axes are the completion's own; its cells need not align with the
  // sampling grid, so a hole's border cells may or may not hold a table point: 3200 +- a row.
  const std::size_t added = pcl::ibs::completeSupportPlane(scene, 1);
  EXPECT_NEAR(static_cast<double>(added), 3200.0, 2 * (80.0 + 40.0));
  const Cloud& completed = *scene.objects[0].cloud;
  ASSERT_EQ(completed.size(), before + added);
  std::size_t in_holes = 0;
  for (std::size_t k = before; k < completed.size(); ++k) {
    const auto& p = completed[k];
    EXPECT_NEAR(p.z, 0.f, 1e-4f);
    in_holes += inHole(p.x, p.y) ? 1 : 0;
  }
  EXPECT_GE(in_holes + 2 * (80 + 40), added) << "the added points lie in the holes";
  EXPECT_EQ(pcl::ibs::completeSupportPlane(scene, 1), 0u) << "nothing left to fill";
  EXPECT_EQ(scene.objects[1].cloud, box) << "the box is untouched";
}

TEST(SceneSegmentation, ErrorsAreSceneErrors) {
  pcl::ibs::Scene labelled; // no unlabelled cloud
  labelled.source = "labelled.pcd";
  EXPECT_THROW(pcl::ibs::segmentUnlabelledScene(labelled), pcl::ibs::SceneError);

  pcl::ibs::Scene bare;
  bare.source = "bare.pcd";
  bare.unlabelled = std::make_shared<Cloud>();
  for (int i = 0; i < 50; ++i)
    for (int j = 0; j < 50; ++j)
      bare.unlabelled->push_back(pcl::PointXYZ(0.01f * i, 0.01f * j, 0));
  try {
    pcl::ibs::segmentUnlabelledScene(bare);
    ADD_FAILURE() << "no SceneError";
  } catch (const pcl::ibs::SceneError& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("bare.pcd"), std::string::npos) << message;
    EXPECT_NE(message.find("no objects"), std::string::npos) << message;
  }
}

} // namespace
