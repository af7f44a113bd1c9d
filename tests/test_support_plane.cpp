// Which plane of an organized scan is the support (support_plane.h, TabletopSegmentation with the
// camera's up): scans ray-cast here from a pinhole camera into a room whose answer is known by
// construction (a table with two boxes on it, the floor below, larger than the table, and a wall
// behind it), under several camera pitches, rolls and cloud frames; and a scan with no plane.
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

constexpr float kPi = 3.14159265f;

/** World frame: z up, the floor z = 0, the wall y = 2.2 facing -y, a 5 mm table top at z = 0.75
 * over
 * [-0.6, 0.6] x [0.8, 1.6] (a thin top: its underside is not seen from above), two boxes on it. */
struct Room {
  float table_z = 0.75f;
  Eigen::AlignedBox3f table{Eigen::Vector3f(-0.6f, 0.8f, 0.745f),
                            Eigen::Vector3f(0.6f, 1.6f, 0.75f)};
  std::array<Eigen::AlignedBox3f, 2> boxes{
      Eigen::AlignedBox3f(Eigen::Vector3f(-0.35f, 1.0f, 0.75f),
                          Eigen::Vector3f(-0.15f, 1.2f, 0.95f)),
      Eigen::AlignedBox3f(Eigen::Vector3f(0.15f, 1.15f, 0.75f),
                          Eigen::Vector3f(0.3f, 1.3f, 0.87f))};
  float wall_y = 2.2f;

  enum Part { kNone, kFloor, kWall, kTable, kBox0, kBox1 };

  /** Nearest hit of the ray o + t d (t > 0): the part and t. */
  std::pair<Part, float> cast(const Eigen::Vector3f& o, const Eigen::Vector3f& d) const {
    Part part = kNone;
    float best = std::numeric_limits<float>::infinity();
    const auto take = [&](Part p, float t) {
      if (t > 1e-4f && t < best) {
        best = t;
        part = p;
      }
    };
    if (d.z() < 0.f)
      take(kFloor, -o.z() / d.z());
    if (d.y() > 0.f)
      take(kWall, (wall_y - o.y()) / d.y());
    const auto box = [&](const Eigen::AlignedBox3f& b, Part p) {
      float t0 = 0.f, t1 = std::numeric_limits<float>::infinity();
      for (int a = 0; a < 3; ++a) {
        if (std::abs(d[a]) < 1e-9f) {
          if (o[a] < b.min()[a] || o[a] > b.max()[a])
            return;
          continue;
        }
        float ta = (b.min()[a] - o[a]) / d[a], tb = (b.max()[a] - o[a]) / d[a];
        if (ta > tb)
          std::swap(ta, tb);
        t0 = std::max(t0, ta);
        t1 = std::min(t1, tb);
      }
      if (t0 <= t1)
        take(p, t0);
    };
    box(table, kTable);
    box(boxes[0], kBox0);
    box(boxes[1], kBox1);
    return {part, best};
  }
};

/** An organized scan of \a room: 320 x 240 pixels, focal 285 px, the camera at \a eye pitched
 * down by \a pitch and rolled by \a roll (radians) looking along +y; the points in the optical
 * frame (x right, y down, z forward) turned by \a frame. part[i] is what pixel i saw. */
struct Scan {
  pcl::PointCloud<pcl::PointXYZ>::Ptr cloud = std::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
  std::vector<Room::Part> part;
  Eigen::Affine3f world_from_cloud = Eigen::Affine3f::Identity();
};

Scan scanRoom(const Room& room, float pitch, float roll, const Eigen::Matrix3f& frame,
              const Eigen::Vector3f& eye = Eigen::Vector3f(0.f, -0.2f, 1.45f)) {
  // Optical axes in the world: forward along +y, right +x, down -z; then pitch about right,
  // roll about forward.
  Eigen::Matrix3f world_from_optical;
  world_from_optical.col(0) = Eigen::Vector3f::UnitX();
  world_from_optical.col(1) = -Eigen::Vector3f::UnitZ();
  world_from_optical.col(2) = Eigen::Vector3f::UnitY();
  world_from_optical = world_from_optical * Eigen::AngleAxisf(-pitch, Eigen::Vector3f::UnitX()) *
                       Eigen::AngleAxisf(roll, Eigen::Vector3f::UnitZ());
  const int w = 320, h = 240;
  const float f = 285.f;
  Scan scan;
  scan.cloud->width = w;
  scan.cloud->height = h;
  scan.cloud->is_dense = false;
  const float nan = std::numeric_limits<float>::quiet_NaN();
  scan.cloud->points.assign(static_cast<std::size_t>(w) * h, pcl::PointXYZ(nan, nan, nan));
  scan.part.assign(scan.cloud->size(), Room::kNone);
  for (int v = 0; v < h; ++v)
    for (int u = 0; u < w; ++u) {
      const Eigen::Vector3f ray_optical((u - w / 2 + 0.5f) / f, (v - h / 2 + 0.5f) / f, 1.f);
      const Eigen::Vector3f d = (world_from_optical * ray_optical).normalized();
      const auto [part, t] = room.cast(eye, d);
      if (part == Room::kNone)
        continue;
      const Eigen::Vector3f optical = world_from_optical.transpose() * (t * d);
      (*scan.cloud)(u, v).getVector3fMap() = frame * optical;
      scan.part[static_cast<std::size_t>(v) * w + u] = part;
    }
  scan.world_from_cloud = Eigen::Translation3f(eye) * world_from_optical * frame.transpose();
  return scan;
}

/** The part each output point is (found by its pixel), counted per label. */
std::map<std::uint32_t, std::map<Room::Part, std::size_t>>
partsByLabel(const Scan& scan, const pcl::PointCloud<pcl::PointXYZL>& out) {
  std::map<std::tuple<float, float, float>, Room::Part> of;
  for (std::size_t i = 0; i < scan.cloud->size(); ++i)
    if (scan.part[i] != Room::kNone) {
      const auto& p = (*scan.cloud)[i];
      of[{p.x, p.y, p.z}] = scan.part[i];
    }
  std::map<std::uint32_t, std::map<Room::Part, std::size_t>> counts;
  for (const auto& p : out)
    ++counts[p.label][of.at({p.x, p.y, p.z})];
  return counts;
}

std::size_t seen(const Scan& scan, Room::Part part) {
  return static_cast<std::size_t>(std::count(scan.part.begin(), scan.part.end(), part));
}

/** The segments are exactly the table (label 1) and the two boxes, whatever the camera. */
void expectTableAndTwoBoxes(const Scan& scan, const std::string& what) {
  SCOPED_TRACE(what);
  // The scene as built: the floor and the wall each hold more points than the table top.
  ASSERT_GT(seen(scan, Room::kFloor), seen(scan, Room::kTable));
  ASSERT_GT(seen(scan, Room::kWall), seen(scan, Room::kTable));
  pcl::ibs::TabletopSegmentation<pcl::PointXYZ> seg;
  seg.setInputCloud(scan.cloud);
  pcl::PointCloud<pcl::PointXYZL> out;
  seg.segment(out);
  ASSERT_TRUE(seg.getUpPrior().has_value());
  const Eigen::Vector3f up_world = scan.world_from_cloud.linear() * *seg.getUpPrior();
  EXPECT_GT(up_world.dot(Eigen::Vector3f::UnitZ()), std::cos(2.f * kPi / 180.f))
      << "the grid's up is the world's up: " << up_world.transpose();
  const auto counts = partsByLabel(scan, out);
  ASSERT_EQ(counts.size(), 3u) << "the table and the two boxes";
  // Label 1: nearly all of the table top, nothing of the floor or the wall (the boxes' lowest
  // centimetre, inside the RANSAC band, may join it).
  EXPECT_GE(counts.at(1).count(Room::kTable) ? counts.at(1).at(Room::kTable) : 0u,
            std::size_t(0.97 * seen(scan, Room::kTable)));
  EXPECT_EQ(counts.at(1).count(Room::kFloor), 0u);
  EXPECT_EQ(counts.at(1).count(Room::kWall), 0u);
  // Labels 2 and 3: one box each, the bigger first, each whole but for its lowest centimetre.
  std::array<Room::Part, 2> box_of{};
  for (std::uint32_t label : {2u, 3u}) {
    ASSERT_EQ(counts.at(label).size(), 1u) << "label " << label << " is one part";
    box_of[label - 2] = counts.at(label).begin()->first;
    EXPECT_GE(counts.at(label).begin()->second, std::size_t(0.85 * seen(scan, box_of[label - 2])));
  }
  EXPECT_EQ(box_of[0], Room::kBox0) << "the bigger box is label 2";
  EXPECT_EQ(box_of[1], Room::kBox1);
  // The support's normal is the world's up.
  const auto& c = seg.getPlaneCoefficients().values;
  ASSERT_EQ(c.size(), 4u);
  const Eigen::Vector3f n = scan.world_from_cloud.linear() * Eigen::Vector3f(c[0], c[1], c[2]);
  EXPECT_GT(n.dot(Eigen::Vector3f::UnitZ()), 0.999f);
}

TEST(SupportPlane, TheTableNotTheLargerFloorOrWall) {
  const Room room;
  expectTableAndTwoBoxes(scanRoom(room, 40.f * kPi / 180.f, 0.f, Eigen::Matrix3f::Identity()),
                         "pitch 40");
}

TEST(SupportPlane, TiltedCamerasAndTurnedCloudFrames) {
  const Room room;
  for (float pitch : {25.f, 55.f})
    for (float roll : {0.f, 12.f})
      expectTableAndTwoBoxes(
          scanRoom(room, pitch * kPi / 180.f, roll * kPi / 180.f, Eigen::Matrix3f::Identity()),
          "pitch " + std::to_string(pitch) + " roll " + std::to_string(roll));
  // The cloud's frame need not be the optical one (PCL's office1 says it is turned by 180
  // degrees about x in its header): the grid still gives the camera's up.
  const Eigen::Matrix3f turned =
      Eigen::AngleAxisf(0.9f, Eigen::Vector3f(0.3f, -1.f, 0.4f).normalized()).toRotationMatrix();
  expectTableAndTwoBoxes(scanRoom(room, 40.f * kPi / 180.f, 5.f * kPi / 180.f, turned),
                         "turned frame");
}

TEST(SupportPlane, ThroughTheSceneLoader) {
  // The unlabelled scene keeps its grid, so segmentUnlabelledScene finds the table too.
  const Room room;
  const Scan scan = scanRoom(room, 40.f * kPi / 180.f, 0.f, Eigen::Matrix3f::Identity());
  pcl::ibs::Scene scene;
  scene.source = "room";
  scene.unlabelled = scan.cloud;
  const pcl::ibs::Scene segmented = pcl::ibs::segmentUnlabelledScene(scene);
  ASSERT_EQ(segmented.objects.size(), 3u);
  const Eigen::Vector3f up = scan.world_from_cloud.linear() * segmented.up;
  EXPECT_GT(up.dot(Eigen::Vector3f::UnitZ()), 0.999f);
  // The table's points are the table top's height in the world.
  for (const auto& p : *segmented.objects[0].cloud)
    EXPECT_NEAR((scan.world_from_cloud * p.getVector3fMap()).z(), room.table_z, 1e-3f);
}

TEST(SupportPlane, TheFloorWhenThereIsNoTable) {
  // The boxes standing on the floor and no table: the floor is the support.
  Room room;
  room.table = Eigen::AlignedBox3f(Eigen::Vector3f(50, 50, 50), Eigen::Vector3f(51, 51, 51));
  for (auto& b : room.boxes)
    b.translate(Eigen::Vector3f(0.f, 0.f, -room.table_z));
  const Scan scan = scanRoom(room, 45.f * kPi / 180.f, 0.f, Eigen::Matrix3f::Identity());
  pcl::ibs::TabletopSegmentation<pcl::PointXYZ> seg;
  seg.setInputCloud(scan.cloud);
  pcl::PointCloud<pcl::PointXYZL> out;
  seg.segment(out);
  const auto counts = partsByLabel(scan, out);
  ASSERT_EQ(counts.size(), 3u);
  EXPECT_GE(counts.at(1).count(Room::kFloor) ? counts.at(1).at(Room::kFloor) : 0u,
            std::size_t(0.97 * seen(scan, Room::kFloor)));
  EXPECT_EQ(counts.at(1).count(Room::kWall), 0u);
  EXPECT_EQ(counts.at(2).begin()->first, Room::kBox0);
  EXPECT_EQ(counts.at(3).begin()->first, Room::kBox1);
}

TEST(SupportPlane, NoPlaneIsRefusedWithOneClearError) {
  // The camera inside a 1 m ball: every pixel sees the sphere, and no plane of it covers a
  // table's area (a 1 cm band of a plane touches a cap of 0.06 m^2).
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
    EXPECT_NE(message.find("no supporting plane"), std::string::npos) << message;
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
