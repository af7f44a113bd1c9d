// Per-frame IBS of body and objects and the correspondence vectors V^r of thesis 5.3.2: a hand
// touching a box puts the weight on the hand and arm; a mirror-symmetric character facing a box on
// its plane of symmetry gives mirrored V^r; d_multi (eq. 5.2) is a distance that tells the two
// apart.
#include "test_paths.h"

#include <pcl/ibs/motion/bvh_reader.h>
#include <pcl/ibs/motion/clip_description.h>
#include <pcl/ibs/motion/motion_ibs.h>

#include <pcl/conversions.h>

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <regex>

namespace {

using namespace pcl::ibs;

const float kUnit = 0.056444f;

/** An axis-aligned box centred at the origin (metres), 12 triangles. */
pcl::PolygonMesh::Ptr box(const Eigen::Vector3f& size) {
  pcl::PointCloud<pcl::PointXYZ> v;
  for (int i = 0; i < 8; ++i)
    v.push_back(pcl::PointXYZ(((i & 1) ? 0.5f : -0.5f) * size.x(),
                              ((i & 2) ? 0.5f : -0.5f) * size.y(),
                              ((i & 4) ? 0.5f : -0.5f) * size.z()));
  auto mesh = std::make_shared<pcl::PolygonMesh>();
  pcl::toPCLPointCloud2(v, mesh->cloud);
  const int faces[12][3] = {{0, 2, 3}, {0, 3, 1}, {4, 5, 7}, {4, 7, 6}, {0, 1, 5}, {0, 5, 4},
                            {2, 6, 7}, {2, 7, 3}, {0, 4, 6}, {0, 6, 2}, {1, 3, 7}, {1, 7, 5}};
  for (const auto& f : faces) {
    pcl::Vertices p;
    p.vertices = {f[0], f[1], f[2]};
    mesh->polygons.push_back(p);
  }
  return mesh;
}

/** 01_01's skeleton made mirror-symmetric in the file's x (right = mirrored left, the spine and
 * head on x = 0), one frame in the rest pose (a T pose) with the hips at standing height. */
Motion symmetricRestPose() {
  Motion m = readBVH(pcl_ibs_test::dataDir() + "/motion/01_01.bvh");
  Skeleton& s = m.skeleton;
  const auto mirrorName = [](const std::string& name) {
    std::string n = std::regex_replace(name, std::regex("^Right"), "Left");
    return std::regex_replace(n, std::regex("^R(HipJoint|Fingers|Thumb)"), "L$1");
  };
  for (Joint& j : s.joints) {
    const bool right = j.name.rfind("Right", 0) == 0 || j.name == "RHipJoint" ||
                       j.name == "RFingers" || j.name == "RThumb";
    const bool left = j.name.rfind("Left", 0) == 0 || j.name == "LHipJoint" ||
                      j.name == "LFingers" || j.name == "LThumb";
    if (right) {
      const Joint& l = s.joints[s.find(mirrorName(j.name))];
      j.offset = l.offset.cwiseProduct(Eigen::Vector3f(-1, 1, 1));
      j.end_site = l.end_site.cwiseProduct(Eigen::Vector3f(-1, 1, 1));
    } else if (!left) {
      j.offset.x() = 0.f;
      j.end_site.x() = 0.f;
    }
  }
  m.values.assign(s.channel_count, 0.f);
  m.values[1] = 17.87f;
  return m;
}

std::shared_ptr<Clip> clipWithBox(const Motion& motion, const Eigen::Vector3f& size,
                                  const Eigen::Vector3f& centre) {
  auto clip = std::make_shared<Clip>();
  clip->motion = motion;
  clip->pose.unit = kUnit;
  ClipObject object;
  object.name = "box";
  object.mesh = box(size);
  object.transform = Eigen::Translation3f(centre) * Eigen::Isometry3f::Identity();
  clip->objects.push_back(object);
  return clip;
}

/** 01_01 with a 12 cm box attached to the right hand, 16 cm out along the hand's bone (the
 * joint's -x for CMU's right hand): its near face 4 cm beyond the fingertips (6.3 cm from the
 * hand joint). */
std::shared_ptr<Clip> ballInTheRightHand() {
  auto clip = std::make_shared<Clip>();
  clip->motion = readBVH(pcl_ibs_test::dataDir() + "/motion/01_01.bvh");
  clip->pose.unit = kUnit;
  ClipObject ball;
  ball.name = "ball";
  ball.mesh = box(Eigen::Vector3f::Constant(0.12f));
  ball.placement = ClipObject::Placement::Attached;
  ball.joint = clip->motion.skeleton.find("RightHand");
  ball.transform = Eigen::Translation3f(-0.16f, 0.f, 0.f) * Eigen::Isometry3f::Identity();
  clip->objects.push_back(ball);
  return clip;
}

std::size_t regionNamed(const BodyModel& body, int level, const std::string& name) {
  for (std::size_t r = 0; r < body.regionCount(level); ++r)
    if (body.regionName(level, r) == name)
      return r;
  ADD_FAILURE() << "no region '" << name << "' at level " << level + 1;
  return 0;
}

struct Scene {
  Motion motion = symmetricRestPose();
  PoseParameters pose;
  JointFrames frames;
  BodyModel::ConstPtr body;
  Eigen::Vector3f forward;

  Scene() {
    pose.unit = kUnit;
    jointFrames(motion, 0, pose, frames);
    body = std::make_shared<BodyModel>(motion.skeleton, pose);
    forward = worldFromFile(pose).linear() * Eigen::Vector3f::UnitZ(); // CMU faces the file's +z
  }
  Eigen::Vector3f joint(const std::string& name) const {
    return frames[motion.skeleton.find(name)].translation();
  }
  Eigen::Vector3f fingertip(const std::string& fingers) const {
    return endSitePosition(motion.skeleton, motion.skeleton.find(fingers), frames, pose);
  }
  /** A 20 cm box 2.5 cm beyond the fingertips of one hand, along the arm (the T pose). */
  FrameIBS handOnBox(const std::string& fingers, const std::string& hand) const {
    const Eigen::Vector3f tip = fingertip(fingers);
    const Eigen::Vector3f out = (tip - joint(hand)).normalized();
    return MotionIBS(clipWithBox(motion, Eigen::Vector3f::Constant(0.2f), tip + out * 0.125f), body)
        .compute(0);
  }
};

const Scene& scene() {
  static const Scene s;
  return s;
}

double share(const FrameIBS& f, const BodyModel& body, int level, const std::string& region) {
  return f.V.level[level][regionNamed(body, level, region)];
}

// Every V^r is the eq. 3.1 weight of the body's IBS normalised: it sums to 1 at each level, and
// the levels agree (a region's weight is the sum of its subregions').
void expectConsistent(const FrameIBS& f, const BodyModel& body) {
  for (int level = 0; level < kBodyLevels; ++level) {
    EXPECT_NEAR(f.V.level[level].sum(), 1.0, 1e-9) << "level " << level + 1;
    EXPECT_GE(f.V.level[level].minCoeff(), 0.0);
    if (level == 0)
      continue;
    Eigen::VectorXd up = Eigen::VectorXd::Zero(body.regionCount(level - 1));
    for (std::size_t r = 0; r < body.regionCount(level); ++r)
      up[body.parentRegion(level, r)] += f.V.level[level][r];
    EXPECT_TRUE(up.isApprox(f.V.level[level - 1], 1e-9)) << "level " << level + 1;
  }
  EXPECT_GT(f.raw_weight, 0.0);
}

// The right hand reaches a box: the IBS weight lies on the right arm, almost all on the hand.
TEST(MotionIBS, HandTouchingABoxWeighsOnTheHand) {
  const Scene& s = scene();
  const FrameIBS f = s.handOnBox("RFingers", "RightHand");
  expectConsistent(f, *s.body);
  EXPECT_GT(share(f, *s.body, 0, "upper"), 0.99);
  EXPECT_GT(share(f, *s.body, 1, "right arm"), 0.95);
  EXPECT_LT(share(f, *s.body, 1, "left arm"), 0.01);
  EXPECT_GT(share(f, *s.body, 2, "right hand"), 0.8);
  // Within the hand, the fingers (distal half) face the box more than the palm.
  EXPECT_GT(share(f, *s.body, 3, "right hand distal"), share(f, *s.body, 3, "right hand proximal"));
  // Refinement (on by default) added samples where the IBS of the plain samples cut a surface.
  EXPECT_GT(f.samples->size(), s.body->samples().size() + 1000);
  // Body-object polygons carry their body regions.
  std::size_t body_polygons = 0;
  for (std::size_t k = 0; k < f.ibs->size(); ++k)
    if (f.ibs->info[k].label_a == MotionIBS::kBodyLabel) {
      ++body_polygons;
      for (int level = 0; level < kBodyLevels; ++level)
        EXPECT_GE(f.polygon_regions[k][level], 0);
    }
  EXPECT_GT(body_polygons, 100u);
}

// A slab under the feet: the lower body carries the weight, the feet more than the shins above
// them (the falloff of eq. 3.3), left and right alike.
TEST(MotionIBS, FloorUnderTheFeetWeighsOnTheFeet) {
  const Scene& s = scene();
  float lowest = 1e9f;
  pcl::PointCloud<pcl::PointNormal> posed;
  s.body->pose(s.frames, posed);
  for (const auto& p : posed)
    lowest = std::min(lowest, p.z);
  const Eigen::Vector3f hips = s.joint("Hips");
  const FrameIBS f =
      MotionIBS(clipWithBox(s.motion, Eigen::Vector3f(1.f, 1.f, 0.05f),
                            Eigen::Vector3f(hips.x(), hips.y(), lowest - 0.02f - 0.025f)),
                s.body)
          .compute(0);
  expectConsistent(f, *s.body);
  EXPECT_GT(share(f, *s.body, 0, "lower"), 0.95);
  const double left = share(f, *s.body, 2, "left foot"), right = share(f, *s.body, 2, "right foot");
  const double shins = share(f, *s.body, 2, "left shin") + share(f, *s.body, 2, "right shin");
  EXPECT_GT(left + right + shins, 0.95);
  EXPECT_GT(left + right, shins);
  EXPECT_NEAR(left, right, 0.1 * (left + right));
}

/** "left ..." <-> "right ..." (regions off the mirror plane map to themselves). */
std::string mirrored(const std::string& name) {
  if (name.rfind("left ", 0) == 0)
    return "right " + name.substr(5);
  if (name.rfind("right ", 0) == 0)
    return "left " + name.substr(6);
  return name;
}

// The character is mirror-symmetric and the box stands on its plane of symmetry, in front of the
// chest: V^r(left X) = V^r(right X) at every level, up to the sampling (neither the capsules'
// spirals nor the box's samples are mirror images, so the two sides see slightly different
// samples: 0.01 of the total). The chest's front faces the box, not its back.
TEST(MotionIBS, SymmetricPoseAndObjectGiveMirroredVectors) {
  const Scene& s = scene();
  ASSERT_NEAR(s.joint("Spine1").x(), 0.f, 1e-6f);
  const FrameIBS f = MotionIBS(clipWithBox(s.motion, Eigen::Vector3f(0.4f, 0.2f, 0.3f),
                                           s.joint("Spine1") + s.forward * 0.26f),
                               s.body)
                         .compute(0);
  expectConsistent(f, *s.body);
  std::size_t pairs = 0;
  for (int level = 1; level < kBodyLevels; ++level)
    for (std::size_t r = 0; r < s.body->regionCount(level); ++r) {
      const std::string& name = s.body->regionName(level, r);
      if (mirrored(name) == name)
        continue;
      ++pairs;
      EXPECT_NEAR(f.V.level[level][r], share(f, *s.body, level, mirrored(name)), 0.01) << name;
    }
  EXPECT_EQ(pairs, 4u + 12u + 24u + 32u); // arms and legs: 4, 12, 24, 32 regions
  EXPECT_GT(share(f, *s.body, 1, "torso"), 0.6);
  EXPECT_GT(share(f, *s.body, 4, "torso distal front"), 0.3);
  EXPECT_LT(share(f, *s.body, 4, "torso distal back"), 0.01);
  EXPECT_LT(share(f, *s.body, 4, "torso proximal back"), 0.01);
}

// Eq. 5.2 by hand: all the weight on region 0 against all of it on region 1, at every level,
// differ by sqrt(2) at each level: d = sqrt(2) sum_r 0.5^r / n_r.
TEST(MotionIBS, MultiresolutionDistanceByHand) {
  const std::size_t n[kBodyLevels] = {2, 6, 14, 28, 38};
  CorrespondenceVectors a, b;
  double expected = 0.0;
  for (int level = 0; level < kBodyLevels; ++level) {
    a.level[level] = Eigen::VectorXd::Unit(n[level], 0);
    b.level[level] = Eigen::VectorXd::Unit(n[level], 1);
    expected += std::sqrt(2.0) * std::pow(0.5, level + 1) / n[level];
  }
  EXPECT_NEAR(multiresolutionDistance(a, b), expected, 1e-12);
  EXPECT_DOUBLE_EQ(multiresolutionDistance(a, a), 0.0);
  b.level[3] = Eigen::VectorXd::Zero(5);
  EXPECT_THROW(multiresolutionDistance(a, b), std::invalid_argument);
}

// The right hand and the left hand on a box are the same interaction at level 1 and differ
// below, so d_multi is above 0 but far below that of two interactions in different halves of the
// body (a hand on a box against the feet on a floor).
TEST(MotionIBS, MultiresolutionDistanceOrdersInteractions) {
  const Scene& s = scene();
  const FrameIBS right = s.handOnBox("RFingers", "RightHand");
  const FrameIBS left = s.handOnBox("LFingers", "LeftHand");
  EXPECT_GT(share(left, *s.body, 1, "left arm"), 0.95);
  // Mirror images of each other: V^r of one is V^r of the other with the sides swapped.
  for (int level = 1; level < kBodyLevels; ++level)
    for (std::size_t r = 0; r < s.body->regionCount(level); ++r)
      EXPECT_NEAR(right.V.level[level][r],
                  share(left, *s.body, level, mirrored(s.body->regionName(level, r))), 0.02)
          << s.body->regionName(level, r);
  const double sides = multiresolutionDistance(right.V, left.V);
  EXPECT_NEAR((right.V.level[0] - left.V.level[0]).norm(), 0.0, 0.01);
  EXPECT_GT(sides, 0.05);
  CorrespondenceVectors feet;
  for (int level = 0; level < kBodyLevels; ++level)
    feet.level[level] = Eigen::VectorXd::Zero(s.body->regionCount(level));
  feet.level[0][regionNamed(*s.body, 0, "lower")] = 1.0;
  feet.level[1][regionNamed(*s.body, 1, "left leg")] = 0.5;
  feet.level[1][regionNamed(*s.body, 1, "right leg")] = 0.5;
  EXPECT_GT(multiresolutionDistance(right.V, feet), sides);
}

// A ball attached to the right hand of 01_01 (a real clip), sampled every tenth of the clip. The
// arm mostly hangs by the thigh, so the thigh shares the ball's IBS; what holds in every frame is
// that the interaction is the right side's: the right hand carries a good share, the left arm
// nothing, and right arm, right leg and torso all but everything.
TEST(MotionIBS, AttachedObjectOnARealClip) {
  const auto clip = ballInTheRightHand();
  const BodyModel::ConstPtr body = std::make_shared<BodyModel>(clip->motion.skeleton, clip->pose);
  const MotionIBS ibs(clip, body);
  double arm = 0.0;
  std::size_t frames = 0;
  for (std::size_t frame = 0; frame < clip->motion.frameCount();
       frame += clip->motion.frameCount() / 10, ++frames) {
    const FrameIBS f = ibs.compute(frame);
    expectConsistent(f, *body);
    EXPECT_GT(share(f, *body, 2, "right hand"), 0.25) << "frame " << frame;
    EXPECT_LT(share(f, *body, 1, "left arm"), 0.01) << "frame " << frame;
    EXPECT_GT(share(f, *body, 1, "right arm") + share(f, *body, 1, "right leg") +
                  share(f, *body, 1, "torso"),
              0.95)
        << "frame " << frame;
    arm += share(f, *body, 1, "right arm");
  }
  EXPECT_GT(arm / frames, 0.5);
}

// Turning and moving the whole scene (character and box) changes none of the descriptors: V^r
// and the IBS shape (the IBS turns with the scene; only the bounding sphere's far samples differ),
// and POS+OBJ exactly, being in the root's frame. A quarter turn about the file's up (y) and a
// step of 1 m.
TEST(MotionIBS, DescriptorsIgnoreARigidMotionOfTheScene) {
  const Scene& s = scene();
  const Eigen::Vector3f tip = s.fingertip("RFingers");
  const Eigen::Vector3f centre = tip + (tip - s.joint("RightHand")).normalized() * 0.125f;
  const auto clip = clipWithBox(s.motion, Eigen::Vector3f::Constant(0.2f), centre);
  // The moved scene: the root turned by 90 degrees about the file's y (its Yrotation channel,
  // the others being 0) and shifted; the box's world pose moved the same way.
  Motion moved = s.motion;
  const Eigen::AngleAxisf turn_file(static_cast<float>(M_PI / 2), Eigen::Vector3f::UnitY());
  const Eigen::Vector3f root = Eigen::Map<const Eigen::Vector3f>(s.motion.frame(0));
  const Eigen::Vector3f shift(10.f, 0.f, 7.f); // file units
  Eigen::Map<Eigen::Vector3f>(moved.values.data()) = turn_file * root + shift;
  ASSERT_EQ(moved.skeleton.joints[0].channels[4], Channel::Yrotation);
  moved.values[4] = 90.f;
  const Eigen::Isometry3f to_world = worldFromFile(s.pose);
  Eigen::Isometry3f motion_world = Eigen::Isometry3f::Identity();
  motion_world.linear() =
      to_world.linear() * turn_file.toRotationMatrix() * to_world.linear().transpose();
  motion_world.translation() = to_world.linear() * (kUnit * shift);
  auto moved_clip = clipWithBox(moved, Eigen::Vector3f::Constant(0.2f), centre);
  moved_clip->objects[0].transform = motion_world * clip->objects[0].transform;

  const MotionIBS a(clip, s.body), b(moved_clip, s.body);
  const FrameIBS fa = a.compute(0), fb = b.compute(0);
  EXPECT_LT(multiresolutionDistance(fa.V, fb.V), 1e-3);
  ASSERT_TRUE(fa.shape.allFinite() && fb.shape.allFinite());
  EXPECT_LT(shapeDistance(fa.shape, fb.shape), 0.05);
  JointFrames ja, jb;
  jointFrames(clip->motion, 0, clip->pose, ja);
  jointFrames(moved_clip->motion, 0, moved_clip->pose, jb);
  ASSERT_TRUE(jb[0].translation().isApprox(motion_world * ja[0].translation(), 1e-5f));
  EXPECT_LT(posObjDistance(a.posObj(ja, 0), b.posObj(jb, 0)), 1e-4);
  // POS+OBJ by hand: the root at the origin of its own frame, the box's centre where it was put.
  const Eigen::VectorXf pos = a.posObj(ja, 0);
  ASSERT_EQ(pos.size(), 3 * (31 + 1));
  EXPECT_TRUE(pos.head<3>().isZero(1e-6f));
  EXPECT_TRUE(pos.tail<3>().isApprox(ja[0].inverse() * centre, 1e-2f));
  // d_relation is eq. 5.3 with its weights.
  RelationDistanceParameters w;
  w.w_multi = 2.0;
  w.w_shape = 0.5;
  EXPECT_NEAR(relationDistance(fa, fb, w),
              2.0 * multiresolutionDistance(fa.V, fb.V) + 0.5 * shapeDistance(fa.shape, fb.shape),
              1e-12);
  EXPECT_THROW(shapeDistance(fa.shape, Eigen::VectorXf::Zero(3)), std::invalid_argument);
  EXPECT_THROW(posObjDistance(pos, Eigen::VectorXf::Zero(3)), std::invalid_argument);
}

// describeClip: the frames of the range in order, each what MotionIBS::compute gives, the same on
// one thread and two; the IBS of a ball beside a hand separates two regions of space, one disk
// to the bounding sphere: Betti numbers (1, 0, 0).
TEST(MotionIBS, DescribeClip) {
  const Scene& s = scene();
  const FrameIBS hand = s.handOnBox("RFingers", "RightHand");
  std::vector<std::size_t> body;
  for (std::size_t p = 0; p < hand.ibs->size(); ++p)
    if (hand.ibs->info[p].label_a == MotionIBS::kBodyLabel)
      body.push_back(p);
  EXPECT_EQ(computeBettiNumbers(*hand.ibs, body), (BettiNumbers{1, 0, 0}));

  const auto clip = ballInTheRightHand();
  BodyModelParameters few;
  few.samples = 800;
  MotionIBSParameters params;
  params.object_samples = 300;
  const MotionIBS ibs(clip, std::make_shared<BodyModel>(clip->motion.skeleton, clip->pose, few),
                      params);
  ClipDescriptionParameters range;
  range.first = 100;
  range.last = 400;
  range.step = 100;
  range.threads = 1;
  std::size_t calls = 0;
  const auto one =
      describeClip(ibs, clip->motion.frameCount(), range, [&](std::size_t done, std::size_t total) {
        ++calls;
        EXPECT_EQ(total, 3u);
        EXPECT_EQ(done, calls);
      });
  EXPECT_EQ(calls, 3u);
  range.threads = 2;
  const auto two = describeClip(ibs, clip->motion.frameCount(), range);
  ASSERT_EQ(one.size(), 3u);
  ASSERT_EQ(two.size(), 3u);
  for (std::size_t k = 0; k < 3; ++k) {
    EXPECT_EQ(one[k].frame, 100 + 100 * k);
    EXPECT_EQ(two[k].frame, one[k].frame);
    const FrameIBS direct = ibs.compute(one[k].frame);
    for (int level = 0; level < kBodyLevels; ++level) {
      EXPECT_TRUE(one[k].V.level[level] == direct.V.level[level]) << "level " << level + 1;
      EXPECT_TRUE(two[k].V.level[level] == direct.V.level[level]) << "level " << level + 1;
    }
    EXPECT_EQ(one[k].betti, two[k].betti);
    EXPECT_GE(one[k].betti.b0, 1);
    EXPECT_GT(one[k].polygons, 0u);
    EXPECT_EQ(one[k].samples, direct.samples->size());
  }
  range.step = 0;
  EXPECT_THROW(describeClip(ibs, clip->motion.frameCount(), range), std::invalid_argument);
  range.step = 1;
  range.first = 5000;
  EXPECT_THROW(describeClip(ibs, clip->motion.frameCount(), range), std::invalid_argument);
}

} // namespace
