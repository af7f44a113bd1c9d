// Clip files: a BVH motion with objects fixed in the world, on a track, or attached to a joint;
// poses in metres and z up like the skeleton's; every malformed clip one ClipError line.
#include "test_paths.h"

#include <pcl/ibs/motion/clip.h>

#include <pcl/conversions.h>
#include <pcl/io/pcd_io.h>

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>

namespace {

using namespace pcl::ibs;

const float kUnit = 0.056444f;

class ClipTest : public ::testing::Test {
protected:
  void SetUp() override {
    std::string pattern = ::testing::TempDir() + "clip_XXXXXX";
    ASSERT_NE(mkdtemp(pattern.data()), nullptr);
    dir_ = pattern + "/";
    write("cube.obj", "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0 0 1\nv 1 0 1\nv 1 1 1\nv 0 1 1\n"
                      "f 1 4 3 2\nf 5 6 7 8\nf 1 2 6 5\nf 2 3 7 6\nf 3 4 8 7\nf 4 1 5 8\n");
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  std::string write(const std::string& name, const std::string& text) const {
    std::ofstream(dir_ + name) << text;
    return dir_ + name;
  }
  /** A clip of 01_01 with the given objects (JSON array text). */
  std::string clip(const std::string& objects, const std::string& extra = "") const {
    return write("clip.json", "{\"skeleton\": \"" + pcl_ibs_test::dataDir() +
                                  "/motion/01_01.bvh\", \"unit\": 0.056444, \"up\": [0, 1, 0]" +
                                  extra + ", \"objects\": " + objects + "}");
  }
  std::string errorOf(const std::string& path) const {
    try {
      loadClip(path);
    } catch (const ClipError& e) {
      return e.what();
    }
    return "no error";
  }

  std::string dir_;
};

const char* kTranslate = "[1, 0, 0, 10,  0, 1, 0, 0,  0, 0, 1, 20,  0, 0, 0, 1]";

TEST_F(ClipTest, FixedObjectInMetresZUp) {
  const Clip c =
      loadClip(clip(std::string("[{\"name\": \"box\", \"mesh\": \"cube.obj\", \"transform\": ") +
                        kTranslate + "}]",
                    ", \"class\": \"stand by a box\""));
  EXPECT_EQ(c.motion.frameCount(), 2752u);
  EXPECT_FLOAT_EQ(c.pose.unit, kUnit);
  EXPECT_EQ(c.label, "stand by a box");
  ASSERT_EQ(c.objects.size(), 1u);
  ASSERT_TRUE(c.objects[0].mesh);
  pcl::PointCloud<pcl::PointXYZ> v;
  pcl::fromPCLPointCloud2(c.objects[0].mesh->cloud, v);
  Eigen::AlignedBox3f box;
  for (const auto& p : v)
    box.extend(p.getVector3fMap());
  EXPECT_NEAR(box.sizes().maxCoeff(), kUnit, 1e-6f); // the unit cube in metres
  // File (x, y, z) -> world unit * (x, -z, y): the corner (1, 1, 1) + (10, 0, 20).
  JointFrames frames;
  jointFrames(c.motion, 0, c.pose, frames);
  const Eigen::Vector3f corner =
      c.objectPose(0, 100, frames) * Eigen::Vector3f(kUnit, kUnit, kUnit);
  EXPECT_TRUE(corner.isApprox(kUnit * Eigen::Vector3f(11, -21, 1), 1e-5f));
}

// An object attached to the forearm at the hand joint's offset is where FK puts the hand joint,
// in every frame.
TEST_F(ClipTest, AttachedObjectFollowsItsJoint) {
  const Clip c = loadClip(clip("[{\"name\": \"ball\", \"mesh\": \"cube.obj\", \"attach\": "
                               "{\"joint\": \"LeftForeArm\", \"transform\": "
                               "[1,0,0,3.48356, 0,1,0,0, 0,0,1,0, 0,0,0,1]}}]"));
  const int hand = c.motion.skeleton.find("LeftHand");
  JointFrames frames;
  double worst = 0;
  for (std::size_t f = 0; f < c.motion.frameCount(); ++f) {
    jointFrames(c.motion, f, c.pose, frames);
    const Eigen::Isometry3f pose = c.objectPose(0, f, frames);
    worst = std::max<double>(worst, (pose.translation() - frames[hand].translation()).norm());
  }
  EXPECT_LT(worst, 1e-5);
}

// Keys at frames 0 and 10: frames 0-9 hold the first pose, 10 on the second; the file's +y is
// the world's +z.
TEST_F(ClipTest, TrackHoldsEachKey) {
  write("track.json", "{\"poses\": [{\"frame\": 0, \"transform\": [1,0,0,0, 0,1,0,0, 0,0,1,0, "
                      "0,0,0,1]}, {\"frame\": 10, \"transform\": [0,-1,0,0, 1,0,0,5, 0,0,1,0, "
                      "0,0,0,1]}]}");
  const Clip c = loadClip(clip("[{\"name\": \"hoop\", \"mesh\": \"cube.obj\", \"track\": "
                               "\"track.json\"}]"));
  JointFrames frames;
  jointFrames(c.motion, 0, c.pose, frames);
  for (std::size_t f : {0u, 9u})
    EXPECT_TRUE(c.objectPose(0, f, frames).translation().isZero(1e-6f)) << f;
  for (std::size_t f : {10u, 11u, 2751u}) {
    const Eigen::Isometry3f pose = c.objectPose(0, f, frames);
    EXPECT_TRUE(pose.translation().isApprox(Eigen::Vector3f(0, 0, 5 * kUnit), 1e-5f)) << f;
    // The key's rotation (file x -> file y) is kept: world x -> world z.
    EXPECT_TRUE(
        (pose.linear() * Eigen::Vector3f::UnitX()).isApprox(Eigen::Vector3f::UnitZ(), 1e-5f));
  }
}

// A cloud object: its finite points, in metres, posed like a mesh.
TEST_F(ClipTest, CloudObject) {
  pcl::PointCloud<pcl::PointXYZ> points;
  points.push_back(pcl::PointXYZ(1.f, 2.f, 3.f));
  points.push_back(pcl::PointXYZ(std::numeric_limits<float>::quiet_NaN(), 0.f, 0.f));
  points.push_back(pcl::PointXYZ(-1.f, 0.f, 0.f));
  points.is_dense = false;
  points.width = 3;
  points.height = 1;
  ASSERT_EQ(pcl::io::savePCDFileASCII(dir_ + "bag.pcd", points), 0);
  const Clip c = loadClip(clip("[{\"name\": \"bag\", \"cloud\": \"bag.pcd\"}]"));
  ASSERT_TRUE(c.objects[0].cloud);
  EXPECT_FALSE(c.objects[0].mesh);
  ASSERT_EQ(c.objects[0].cloud->size(), 2u);
  EXPECT_TRUE((*c.objects[0].cloud)[0].getVector3fMap().isApprox(kUnit * Eigen::Vector3f(1, 2, 3)));
  JointFrames frames;
  jointFrames(c.motion, 0, c.pose, frames);
  // No transform: the identity in the file's frame, i.e. y up -> z up in the world.
  EXPECT_TRUE((c.objectPose(0, 0, frames) * (*c.objects[0].cloud)[0].getVector3fMap())
                  .isApprox(kUnit * Eigen::Vector3f(1, -3, 2), 1e-5f));
  EXPECT_NE(
      errorOf(clip("[{\"name\": \"bag\", \"cloud\": \"none.pcd\"}]")).find("cannot read the cloud"),
      std::string::npos);
}

TEST_F(ClipTest, MalformedClips) {
  const std::string cube = "{\"name\": \"a\", \"mesh\": \"cube.obj\"";
  EXPECT_NE(errorOf(clip("[{\"name\": \"a\", \"mesh\": \"missing.obj\"}]")).find("missing.obj"),
            std::string::npos);
  EXPECT_NE(errorOf(clip("[{\"name\": \"a\"}]")).find("exactly one of \"mesh\" and \"cloud\""),
            std::string::npos);
  EXPECT_NE(errorOf(clip("[" + cube + ", \"transform\": " + kTranslate +
                         ", \"attach\": {\"joint\": \"Head\"}}]"))
                .find("at most one of"),
            std::string::npos);
  EXPECT_NE(errorOf(clip("[" + cube + ", \"transform\": [2,0,0,0, 0,2,0,0, 0,0,2,0, 0,0,0,1]}]"))
                .find("must be rigid"),
            std::string::npos);
  EXPECT_NE(errorOf(clip("[" + cube + ", \"attach\": {\"joint\": \"Tail\"}}]"))
                .find("the skeleton has no joint 'Tail'"),
            std::string::npos);
  EXPECT_NE(errorOf(clip("[" + cube + "}, " + cube + "}]")).find("'a' is used twice"),
            std::string::npos);
  EXPECT_NE(errorOf(write("clip.json", "{\"skeleton\": \"x.bvh\", \"unit\": -1}"))
                .find("unit must be a positive number"),
            std::string::npos);
  EXPECT_NE(errorOf(write("clip.json", "{\"skeleton\": ")).find("is not valid JSON"),
            std::string::npos);
  write("late.json", "{\"poses\": [{\"frame\": 3, \"transform\": [1,0,0,0, 0,1,0,0, 0,0,1,0, "
                     "0,0,0,1]}]}");
  EXPECT_NE(errorOf(clip("[" + cube + ", \"track\": \"late.json\"}]"))
                .find("the first pose must be at frame 0"),
            std::string::npos);
  write("back.json", "{\"poses\": [{\"frame\": 0, \"transform\": [1,0,0,0, 0,1,0,0, 0,0,1,0, "
                     "0,0,0,1]}, {\"frame\": 0, \"transform\": [1,0,0,0, 0,1,0,0, 0,0,1,0, "
                     "0,0,0,1]}]}");
  EXPECT_NE(errorOf(clip("[" + cube + ", \"track\": \"back.json\"}]")).find("frames must increase"),
            std::string::npos);
  write("beyond.json", "{\"poses\": [{\"frame\": 0, \"transform\": [1,0,0,0, 0,1,0,0, 0,0,1,0, "
                       "0,0,0,1]}, {\"frame\": 2752, \"transform\": [1,0,0,0, 0,1,0,0, 0,0,1,0, "
                       "0,0,0,1]}]}");
  EXPECT_NE(errorOf(clip("[" + cube + ", \"track\": \"beyond.json\"}]"))
                .find("beyond the motion's 2752 frames"),
            std::string::npos);
  // A broken BVH: the clip's error carries the BVH's file and line.
  write("bad.bvh", "HIERARCHY\nROOT Hips\n{\n  OFFSET 0 0 0\n  CHANNELS 1 Qrotation\n");
  const std::string bad = errorOf(write("clip.json", "{\"skeleton\": \"bad.bvh\"}"));
  EXPECT_NE(bad.find("skeleton: '" + dir_ + "bad.bvh':5: joint 'Hips': unknown channel"),
            std::string::npos)
      << bad;
  EXPECT_EQ(bad.find('\n'), std::string::npos);
}

} // namespace
