// Which plane of an organized scan is the support (support_plane.h, TabletopSegmentation with the
// camera's up), on constructed truth (test_support_plane.cpp holds the shipped scans' checks and
// the no-plane refusal): scans ray-cast here from a pinhole camera into a room whose answer is
// known by construction (a table with two boxes on it, the floor below, larger than the table, and
// a wall behind it), under several camera pitches, rolls and cloud frames; and a scan with no
// plane.
#include <pcl/ibs/camera_up.h>
#include <pcl/ibs/filters/scene_segmentation.h>
#include <pcl/ibs/filters/tabletop_segmentation.h>
#include <pcl/ibs/scene.h>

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

/** World frame: z up, the floor z = 0, the wall y = 2.2 facing -y, the table top z = 0.75 over
 * [-0.6, 0.6] x [0.8, 1.6] (a thin top: its underside is not seen from above), two boxes on it. */
struct Room {
  float table_z = 0.75f;
  Eigen::AlignedBox3f table{Eigen::Vector3f(-0.6f, 0.8f, 0.72f),
                            Eigen::Vector3f(0.6f, 1.6f, 0.75f)};
  std::array<Eigen::AlignedBox3f, 2> boxes{
      Eigen::AlignedBox3f(Eigen::Vector3f(-0.35f, 1.0f, 0.75f),
                          Eigen::Vector3f(-0.15f, 1.2f, 0.95f)),
      Eigen::AlignedBox3f(Eigen::Vector3f(0.15f, 1.15f, 0.75f),
                          Eigen::Vector3f(0.3f, 1.3f, 0.87f))};
  float wall_y = 2.2f;
  bool has_table = true; ///< false: no table, the boxes stand on the floor (floorRoom)

  /** kTable: the table's top; kTableSide: its 3 cm front and side faces. */
  enum Part { kNone, kFloor, kWall, kTable, kTableSide, kBox0, kBox1 };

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
    if (has_table)
      box(table, kTable);
    box(boxes[0], kBox0);
    box(boxes[1], kBox1);
    return {part, best};
  }
};

/** The same room without the table: the two boxes stand on the floor where the table was. */
Room floorRoom() {
  Room room;
  room.has_table = false;
  for (auto& b : room.boxes)
    b = Eigen::AlignedBox3f(b.min() - room.table_z * Eigen::Vector3f::UnitZ(),
                            b.max() - room.table_z * Eigen::Vector3f::UnitZ());
  return room;
}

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
      auto [part, t] = room.cast(eye, d);
      if (part == Room::kNone)
        continue;
      if (part == Room::kTable && (eye + t * d).z() < room.table.max().z() - 1e-3f)
        part = Room::kTableSide;
      const Eigen::Vector3f optical = world_from_optical.transpose() * (t * d);
      (*scan.cloud)(u, v).getVector3fMap() = frame * optical;
      scan.part[static_cast<std::size_t>(v) * w + u] = part;
    }
  // Affine3f(...) round the rotation: Affine3f * Matrix3f would transform the matrix's columns
  // as points (a Matrix3f, not a transform).
  scan.world_from_cloud = Eigen::Translation3f(eye) *
                          Eigen::Affine3f(Eigen::Matrix3f(world_from_optical * frame.transpose()));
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

/** The points of \a part the scan saw below world height \a z. */
std::size_t seenBelow(const Scan& scan, Room::Part part, float z) {
  std::size_t n = 0;
  for (std::size_t i = 0; i < scan.part.size(); ++i)
    if (scan.part[i] == part && (scan.world_from_cloud * (*scan.cloud)[i].getVector3fMap()).z() < z)
      ++n;
  return n;
}

/** The segments are exactly the support (label 1: the table, or the floor of a room without
 * one) and the two boxes, whatever the camera; nothing of the wall is an object. */
void expectSupportAndTwoBoxes(const Scan& scan, Room::Part support, const std::string& what) {
  SCOPED_TRACE(what);
  // The scene as built: the wall is seen, and with a table the floor holds more points than
  // the table top (the largest plane is not the support).
  ASSERT_GT(seen(scan, Room::kWall), 1000u);
  if (support == Room::kTable) {
    ASSERT_GT(seen(scan, Room::kFloor), seen(scan, Room::kTable));
  }
  pcl::ibs::TabletopSegmentation<pcl::PointXYZ> seg;
  seg.setInputCloud(scan.cloud);
  pcl::PointCloud<pcl::PointXYZL> out;
  seg.segment(out);
  // The grid's up is the camera's image up (the pitch away from the world's), so it only
  // gates which planes are horizontal; the support's normal below is checked against the world.
  ASSERT_TRUE(seg.getUpPrior().has_value());
  const auto counts = partsByLabel(scan, out);
  ASSERT_EQ(counts.size(), 3u) << "the support and the two boxes";
  // Label 1: the support, nearly all of it, and nothing but the support: the top centimetre
  // of the table's 3 cm faces lies within the plane fit's 1 cm band and may join it, and a
  // box's lowest centimetre may (1-1.5 % of the label here); the wall never, nor the floor
  // under a table.
  std::size_t label1 = 0, support1 = 0;
  for (const auto& [part, n] : counts.at(1)) {
    label1 += n;
    if (part == support || (support == Room::kTable && part == Room::kTableSide))
      support1 += n;
  }
  ASSERT_TRUE(counts.at(1).count(support));
  EXPECT_GE(counts.at(1).at(support), std::size_t(0.97 * seen(scan, support)));
  EXPECT_GE(support1, std::size_t(0.98 * label1)) << "label 1 is the support";
  // The wall never with the table; with the floor only its foot, within the plane fit's 1 cm
  // band of the floor.
  const std::size_t wall1 = counts.at(1).count(Room::kWall) ? counts.at(1).at(Room::kWall) : 0;
  if (support == Room::kTable) {
    EXPECT_EQ(wall1, 0u);
    EXPECT_FALSE(counts.at(1).count(Room::kFloor));
  } else {
    EXPECT_LE(wall1, seenBelow(scan, Room::kWall, 0.01f));
  }
  // Labels 2 and 3: one box each, the bigger first, each whole but for what lies within one
  // depth step of the support (background, with the support's band).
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
  expectSupportAndTwoBoxes(scanRoom(room, 40.f * kPi / 180.f, 0.f, Eigen::Matrix3f::Identity()),
                           Room::kTable, "pitch 40");
}

TEST(SupportPlane, TiltedCamerasAndTurnedCloudFrames) {
  const Room room;
  for (float pitch : {25.f, 45.f})
    for (float roll : {0.f, 12.f})
      expectSupportAndTwoBoxes(
          scanRoom(room, pitch * kPi / 180.f, roll * kPi / 180.f, Eigen::Matrix3f::Identity()),
          Room::kTable, "pitch " + std::to_string(pitch) + " roll " + std::to_string(roll));
  // The cloud's frame need not be the optical one (PCL's office1 says it is turned by 180
  // degrees about x in its header): the grid still gives the camera's up.
  const Eigen::Matrix3f turned =
      Eigen::AngleAxisf(0.9f, Eigen::Vector3f(0.3f, -1.f, 0.4f).normalized()).toRotationMatrix();
  expectSupportAndTwoBoxes(scanRoom(room, 40.f * kPi / 180.f, 5.f * kPi / 180.f, turned),
                           Room::kTable, "turned frame");
}

TEST(SupportPlane, WithoutATableTheFloorAndNotTheWall) {
  // Boxes on the floor before a wall: the floor is the support, the wall (a vertical plane
  // rising out of the prism over the floor) is background, not an object the boxes merge into.
  const Room room = floorRoom();
  for (float pitch : {30.f, 45.f})
    expectSupportAndTwoBoxes(scanRoom(room, pitch * kPi / 180.f, 0.f, Eigen::Matrix3f::Identity()),
                             Room::kFloor, "no table, pitch " + std::to_string(pitch));
}

TEST(SupportPlane, ALargeBoxsFaceOnTheFloorIsNoWall) {
  // A vertical plane as large as a wall's piece (the bigger box's front: 0.5 x 0.4 m, 0.2 m^2,
  // over min_area) with the floor going on behind and beside it: the box is an object. (Its
  // top, 0.5 x 0.1 m, is under min_area: a larger top would be the highest support.)
  Room room = floorRoom();
  room.boxes[0] =
      Eigen::AlignedBox3f(Eigen::Vector3f(-0.6f, 1.0f, 0.f), Eigen::Vector3f(-0.1f, 1.1f, 0.4f));
  expectSupportAndTwoBoxes(scanRoom(room, 40.f * kPi / 180.f, 0.f, Eigen::Matrix3f::Identity()),
                           Room::kFloor, "a large box on the floor");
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
    EXPECT_NEAR((scan.world_from_cloud * p.getVector3fMap()).z(), room.table_z, 0.011f)
        << "within the plane fit's 1 cm band (the top's front face is in it)";
}

} // namespace
