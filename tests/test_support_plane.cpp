// Which plane of an organized scan is the support (support_plane.h, TabletopSegmentation with the
// camera's up): a scan with no plane, and PCL's office1 and milk scans against what a person
// sees in them.
#include "test_paths.h"

#include <pcl/ibs/camera_up.h>
#include <pcl/ibs/filters/scene_segmentation.h>
#include <pcl/ibs/filters/tabletop_segmentation.h>
#include <pcl/ibs/scene.h>
#include <pcl/ibs/scene_io.h>

#include <pcl/common/common.h>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <limits>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace {

TEST(SupportPlane, NoPlaneIsRefusedWithOneClearError) {
  // The camera inside a 1 m ball: every pixel sees the sphere, and no plane seen against the
  // camera's up covers a table's area (a 1 cm band of a plane touches a cap of about 0.1 m^2
  // of which a part is seen), so the dominant-plane fallback runs and finds nothing on its band.
  auto cloud = std::make_shared<pcl::PointCloud<pcl::PointXYZ>>(320, 240);
  for (int v = 0; v < 240; ++v)
    for (int u = 0; u < 320; ++u)
      (*cloud)(u, v).getVector3fMap() =
          Eigen::Vector3f((u - 160 + 0.5f) / 285.f, (v - 120 + 0.5f) / 285.f, 1.f).normalized();
  pcl::ibs::Scene scene;
  scene.source = "ball.pcd";
  scene.unlabelled = cloud;
  try {
    pcl::ibs::segmentUnlabelledScene(scene);
    ADD_FAILURE() << "no SceneError";
  } catch (const pcl::ibs::SceneError& e) {
    const std::string message = e.what();
    EXPECT_EQ(message.find('\n'), std::string::npos) << message;
    EXPECT_NE(message.find("ball.pcd"), std::string::npos) << message;
    // No plane against the camera's up, so the dominant plane (a band of the sphere) is tried,
    // as for an overhead camera, and nothing stands on it.
    EXPECT_NE(message.find("no objects on it"), std::string::npos) << message;
  }
}

TEST(SupportPlane, Office1IsTheDeskNotTheBackWallOrTheFloor) {
  // PCL's office1 (Kinect, camera about level): the back wall 5 m away holds the most points
  // of any plane and the floor 1.55 m under the camera (y grows down the image: the floor's
  // points have y = 1.45-1.6 m) is larger than the visible desk top. What a person sees: the
  // desk top at the left is about 0.8 m above the floor; nothing of the floor is an object.
  const pcl::ibs::Scene scan = pcl::ibs::loadScene(pcl_ibs_test::dataDir() + "/scans/office1.pcd");
  const pcl::ibs::Scene scene = pcl::ibs::segmentUnlabelledScene(scan);
  ASSERT_GE(scene.objects.size(), 2u);
  // Floor plane, read off the image by hand: y = 1.55 m below the camera, level within 7 deg.
  const auto above_floor = [](const pcl::PointXYZ& p) { return 1.55f - p.y; };
  for (const auto& o : scene.objects)
    for (const auto& p : *o.cloud)
      ASSERT_GT(above_floor(p), 0.3f) << o.name << " has a point on or near the floor";
  // The support is a level plane at desk height, left of the image's centre (x < 0) and not
  // the wall (z about 5 m): its normal is the camera's up.
  const auto& desk = *scene.objects[0].cloud;
  for (const auto& p : desk) {
    ASSERT_GT(above_floor(p), 0.6f);
    ASSERT_LT(above_floor(p), 1.0f);
    ASSERT_LT(p.z, 4.0f);
  }
  EXPECT_GT(scene.up.dot(Eigen::Vector3f(0.f, -1.f, 0.f)), 0.99f);
}

TEST(SupportPlane, MilkScanIsTheFloorAndItsObjectsApart) {
  // PCL's milk_cartoon_all_small_clorox: three bottles and a carton on a carpet, no table, the
  // far carpet seen warped. The carpet is the support (its normal the camera's up within the
  // camera's pitch), and the carton and the 'all' bottle 14 cm from it are two segments.
  const pcl::ibs::Scene scan =
      pcl::ibs::loadScene(pcl_ibs_test::dataDir() + "/scans/milk_cartoon_all_small_clorox.pcd");
  const pcl::ibs::Scene scene = pcl::ibs::segmentUnlabelledScene(scan);
  ASSERT_GE(scene.objects.size(), 4u);
  EXPECT_GT(scene.objects[0].cloud->size(), 150000u) << "the carpet";
  // The largest three objects (carton, Clorox, 'all') are each under 45 cm across (the carton
  // and the 'all' bottle merged, as before the up prior, span more than 50 cm).
  for (std::size_t k = 1; k <= 3; ++k) {
    Eigen::Vector4f lo, hi;
    pcl::getMinMax3D(*scene.objects[k].cloud, lo, hi);
    EXPECT_LT((hi - lo).head<3>().norm(), 0.45f) << scene.objects[k].name;
  }
}

TEST(CameraUp, IsNoneForAnUnorganizedCloud) {
  pcl::PointCloud<pcl::PointXYZ> cloud;
  cloud.resize(1000, pcl::PointXYZ(0, 0, 1));
  EXPECT_FALSE(pcl::ibs::cameraUpFromImage(cloud).has_value());
}

} // namespace
