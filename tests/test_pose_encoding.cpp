// Channel values from joint frames (the inverse of forward kinematics' local step): every frame
// of a CMU clip sampled, its joints' local frames encoded anew, gives the same joint frames (the
// angles may differ, an Euler triple being one of two); random rotations in every channel order;
// what a joint cannot hold is refused.
#include "test_paths.h"

#include <pcl/ibs/motion/bvh_reader.h>
#include <pcl/ibs/motion/forward_kinematics.h>
#include <pcl/ibs/motion/pose_encoding.h>

#include <gtest/gtest.h>

#include <random>

namespace {

using namespace pcl::ibs;

TEST(PoseEncoding, CMUFramesEncodeToTheSamePose) {
  for (const char* name : {"01_01.bvh", "Boxing_Toes.bvh"}) { // ZYX and ZXY joints
    SCOPED_TRACE(name);
    const Motion m = readBVH(pcl_ibs_test::dataDir() + "/motion/" + name);
    PoseParameters pose; // unit 1 and the file's axes: local frames are in file units
    pose.up = Eigen::Vector3f::UnitZ();
    JointFrames frames, again;
    for (std::size_t f = 0; f < m.frameCount(); f += m.frameCount() / 20) {
      jointFrames(m, f, pose, frames);
      std::vector<Eigen::Isometry3f> local(frames.size());
      for (std::size_t j = 0; j < frames.size(); ++j) {
        const int parent = m.skeleton.joints[j].parent;
        local[j] = parent < 0 ? frames[j] : frames[parent].inverse() * frames[j];
      }
      const std::vector<float> values = encodePose(m.skeleton, local);
      jointFrames(m.skeleton, values.data(), pose, again);
      for (std::size_t j = 0; j < frames.size(); ++j) {
        EXPECT_LT((again[j].translation() - frames[j].translation()).norm(), 1e-3f)
            << "frame " << f << " joint " << m.skeleton.joints[j].name;
        EXPECT_TRUE(again[j].linear().isApprox(frames[j].linear(), 1e-4f))
            << "frame " << f << " joint " << m.skeleton.joints[j].name;
      }
    }
  }
}

TEST(PoseEncoding, RandomRotationsInEveryOrder) {
  const Channel rotations[3] = {Channel::Xrotation, Channel::Yrotation, Channel::Zrotation};
  const int orders[6][3] = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};
  std::mt19937 rng(5);
  for (const auto& order : orders) {
    Skeleton s;
    Joint root;
    root.name = "root";
    root.offset = Eigen::Vector3f(1.f, 2.f, 3.f);
    root.channels = {Channel::Yposition, rotations[order[0]], rotations[order[1]],
                     rotations[order[2]]};
    root.has_end_site = true;
    s.joints.push_back(root);
    s.channel_count = 4;
    PoseParameters pose;
    pose.up = Eigen::Vector3f::UnitZ();
    for (int trial = 0; trial < 50; ++trial) {
      Eigen::Isometry3f t = Eigen::Isometry3f::Identity();
      t.linear() = Eigen::Quaternionf::UnitRandom().toRotationMatrix();
      t.translation() =
          root.offset +
          Eigen::Vector3f(0.f, std::uniform_real_distribution<float>(-5.f, 5.f)(rng), 0.f);
      const std::vector<float> values = encodePose(s, {t});
      JointFrames frames;
      jointFrames(s, values.data(), pose, frames);
      EXPECT_TRUE(frames[0].linear().isApprox(t.linear(), 1e-4f));
      EXPECT_TRUE(frames[0].translation().isApprox(t.translation(), 1e-5f));
    }
    // A move along x or z, which the joint has no channel for, is refused.
    Eigen::Isometry3f moved = Eigen::Isometry3f::Identity();
    moved.translation() = root.offset + Eigen::Vector3f(0.5f, 0.f, 0.f);
    EXPECT_THROW(encodePose(s, {moved}), std::invalid_argument);
  }
  Joint two;
  two.name = "two";
  two.channels = {Channel::Xrotation, Channel::Xrotation, Channel::Zrotation};
  float values[3];
  EXPECT_THROW(encodeJoint(two, Eigen::Isometry3f::Identity(), values), std::invalid_argument);
  two.channels = {};
  EXPECT_NO_THROW(encodeJoint(two, Eigen::Isometry3f::Identity(), values));
  Eigen::Isometry3f turned = Eigen::Isometry3f::Identity();
  turned.linear() = Eigen::AngleAxisf(0.3f, Eigen::Vector3f::UnitX()).toRotationMatrix();
  EXPECT_THROW(encodeJoint(two, turned, values), std::invalid_argument);
  EXPECT_THROW(encodePose(Skeleton{}, {turned}), std::invalid_argument);
}

} // namespace
