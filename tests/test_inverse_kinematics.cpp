// Two-bone IK on CMU 01_01's skeleton: the right hand and the left foot reach targets around
// them (to float error) with the bones' lengths kept, the elbow or knee on the pole's side, the
// rest of the body where it was, the fingers carried rigidly with the hand, and the pose
// encodes to channel values whose forward kinematics is the same pose; out of reach, the chain
// stretches toward the target.
#include "test_paths.h"

#include <pcl/ibs/motion/bvh_reader.h>
#include <pcl/ibs/motion/inverse_kinematics.h>
#include <pcl/ibs/motion/pose_encoding.h>

#include <gtest/gtest.h>

#include <random>

namespace {

using namespace pcl::ibs;

bool below(const Skeleton& s, int j, int top) {
  for (; j >= 0; j = s.joints[j].parent)
    if (j == top)
      return true;
  return false;
}

TEST(TwoBoneIK, CMUArmAndLegReachTargets) {
  const Motion m = readBVH(pcl_ibs_test::dataDir() + "/motion/01_01.bvh");
  const Skeleton& s = m.skeleton;
  PoseParameters pose;
  pose.unit = 0.056444f;
  JointFrames start;
  jointFrames(m, 300, pose, start);
  const struct {
    const char *a, *b, *c, *leaf;
  } chains[] = {{"RightArm", "RightForeArm", "RightHand", "RFingers"},
                {"LeftUpLeg", "LeftLeg", "LeftFoot", "LeftToeBase"}};
  std::mt19937 rng(11);
  std::uniform_real_distribution<float> unit(-1.f, 1.f);
  for (const auto& chain : chains) {
    SCOPED_TRACE(chain.c);
    const int a = s.find(chain.a), b = s.find(chain.b), c = s.find(chain.c),
              leaf = s.find(chain.leaf);
    ASSERT_TRUE(a >= 0 && b >= 0 && c >= 0 && leaf >= 0);
    const Eigen::Vector3f pa = start[a].translation();
    const float l1 = (start[b].translation() - pa).norm();
    const float l2 = (start[c].translation() - start[b].translation()).norm();
    const float leaf_from_c = (start[leaf].translation() - start[c].translation()).norm();
    for (int trial = 0; trial < 30; ++trial) {
      // A target between 0.3 and 0.95 of the reach, and a pole off the line to it.
      Eigen::Vector3f dir(unit(rng), unit(rng), unit(rng));
      dir.normalize();
      const float r = (0.3f + 0.65f * (unit(rng) + 1.f) / 2.f) * (l1 + l2);
      const Eigen::Vector3f target = pa + r * dir;
      Eigen::Vector3f side = dir.unitOrthogonal();
      const Eigen::Vector3f pole = pa + 0.5f * r * dir + 0.4f * side;
      JointFrames frames = start;
      const float left = reachTwoBone(s, frames, a, b, c, target, pole);
      EXPECT_LT(left, 1e-4f) << "trial " << trial;
      EXPECT_LT((frames[c].translation() - target).norm(), 1e-4f);
      EXPECT_NEAR((frames[b].translation() - pa).norm(), l1, 1e-5f);
      EXPECT_NEAR((frames[c].translation() - frames[b].translation()).norm(), l2, 1e-5f);
      EXPECT_GT((frames[b].translation() - pa).dot(side), 0.f) << "the bend is on the pole's side";
      EXPECT_NEAR((frames[leaf].translation() - frames[c].translation()).norm(), leaf_from_c,
                  1e-5f);
      for (std::size_t j = 0; j < s.joints.size(); ++j)
        if (!below(s, static_cast<int>(j), a)) {
          EXPECT_TRUE(frames[j].isApprox(start[j], 1e-6f)) << s.joints[j].name;
        } else {
          EXPECT_TRUE(frames[j].linear().isUnitary(1e-4f)) << s.joints[j].name;
        }
      // The pose as channel values (file units and axes) gives the same joint frames.
      const Eigen::Isometry3f to_world = worldFromFile(pose);
      std::vector<Eigen::Isometry3f> local(frames.size());
      for (std::size_t j = 0; j < frames.size(); ++j) {
        const int parent = s.joints[j].parent;
        Eigen::Isometry3f l =
            parent < 0 ? to_world.inverse() * frames[j] : frames[parent].inverse() * frames[j];
        l.translation() /= pose.unit;
        local[j] = l;
      }
      const std::vector<float> values = encodePose(s, local);
      JointFrames again;
      jointFrames(s, values.data(), pose, again);
      EXPECT_LT((again[c].translation() - target).norm(), 1e-3f);
    }
    // Out of reach: stretched toward the target, the distance left is what the bones lack.
    JointFrames frames = start;
    const Eigen::Vector3f far = pa + 3.f * (l1 + l2) * Eigen::Vector3f::UnitX();
    const float left = reachTwoBone(s, frames, a, b, c, far, pa + Eigen::Vector3f(0.f, 0.f, 0.5f));
    EXPECT_NEAR(left, 3.f * (l1 + l2) - 0.999f * (l1 + l2), 1e-4f);
    EXPECT_GT((frames[c].translation() - pa).normalized().x(), 0.9999f);
    EXPECT_THROW(reachTwoBone(s, frames, a, c, b, far, far), std::invalid_argument);
    EXPECT_THROW(reachTwoBone(s, frames, a, b, c, far, pa + 2.f * (far - pa)),
                 std::invalid_argument);
  }
}

} // namespace
