// The scenes around the CMU clips (contact_scene.h): a ladder and a bar for 01_03, a punching
// bag for Boxing_Toes, placed from the clips' own joint trajectories. Checked on the clip files as
// written and read back (loadClip), with the body's surface samples (BodyModel) against the
// written meshes (ObjectSurface: nearest point, inside by ray parity): not with the capsules and
// cylinders the placement reasoned with. What must hold is what the clips show: 01_03 climbs (its
// feet stand at several heights above the floor) and hangs (its hands hold a bar), Boxing_Toes
// punches; the props meet the body there and the body is not inside them.
#include "scratch_dir.h"
#include "test_paths.h"

#include <pcl/ibs/motion/bvh_reader.h>
#include <pcl/ibs/motion/clip.h>
#include <pcl/ibs/motion/contact_scene.h>
#include <pcl/ibs/object_surface.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <limits>
#include <map>

namespace {

using namespace pcl::ibs;

constexpr float kCmuUnit = 0.056444f;

std::string motionFile(const std::string& name) {
  return pcl_ibs_test::dataDir() + "/motion/" + name + ".bvh";
}

/** A scene written as a clip file and read back, its body's samples and each object's
 * triangles (in the object's frame). */
struct WrittenScene {
  ContactScene scene;
  Clip clip;
  std::unique_ptr<BodyModel> body;
  std::vector<ObjectSurface::Ptr> meshes;
  /** Each sample's level-3 region name. */
  std::vector<std::string> region;
};

WrittenScene build(const std::string& name, float unit, bool punch,
                   const pcl_ibs_test::ScratchDir& dir) {
  WrittenScene w;
  const Motion motion = readBVH(motionFile(name));
  PoseParameters pose;
  pose.unit = unit;
  BodyModelParameters params;
  params.regions = boneRegionsFor(motion.skeleton);
  params.samples = 2000;
  const BodyModel placement_body(motion.skeleton, pose, params);
  w.scene = punch ? punchingBagScene(motion, pose, placement_body)
                  : ladderAndBarScene(motion, pose, placement_body);
  w.clip = loadClip(writeContactScene(w.scene, pose, motionFile(name), dir.path().string(), name));
  w.body = std::make_unique<BodyModel>(w.clip.motion.skeleton, w.clip.pose, params);
  for (const ClipObject& o : w.clip.objects)
    w.meshes.push_back(ObjectSurface::fromMesh(*o.mesh));
  for (const BodySample& s : w.body->samples())
    w.region.push_back(w.body->regionName(2, s.region[2]));
  return w;
}

/** The body's samples at frame f (world) and each object's pose there. */
struct Frame {
  pcl::PointCloud<pcl::PointNormal> samples;
  std::vector<Eigen::Isometry3f> object_from_world;
};

Frame frameOf(const WrittenScene& w, std::size_t f) {
  Frame out;
  JointFrames frames;
  jointFrames(w.clip.motion, f, w.clip.pose, frames);
  w.body->pose(frames, out.samples);
  for (std::size_t i = 0; i < w.clip.objects.size(); ++i)
    out.object_from_world.push_back(w.clip.objectPose(i, f, frames).inverse());
  return out;
}

/** The least distance from the samples of \a region ("left hand"; empty: every sample) to
 * object \a i, and the deepest any sample is inside it (0 if none is). */
struct Against {
  float nearest = std::numeric_limits<float>::infinity();
  float deepest = 0.f;
};

Against against(const WrittenScene& w, const Frame& fr, std::size_t i, const std::string& region) {
  Against out;
  Eigen::AlignedBox3f near = w.meshes[i]->bounds();
  near.min() -= Eigen::Vector3f::Constant(0.1f);
  near.max() += Eigen::Vector3f::Constant(0.1f);
  for (std::size_t s = 0; s < fr.samples.size(); ++s) {
    if (!region.empty() && w.region[s] != region)
      continue;
    const Eigen::Vector3f p = fr.object_from_world[i] * fr.samples[s].getVector3fMap();
    if (!near.contains(p))
      continue;
    const float d = w.meshes[i]->nearest(p).distance;
    if (w.meshes[i]->contains(p)) {
      out.deepest = std::max(out.deepest, d);
      out.nearest = 0.f;
    } else {
      out.nearest = std::min(out.nearest, d);
    }
  }
  return out;
}

/** Frames (every \a step-th) at which some body sample is deeper than \a depth inside an object;
 * \a per_object: the same for each object alone. */
std::size_t deepFrames(const WrittenScene& w, std::size_t step, float depth, std::size_t& seen,
                       std::vector<std::size_t>& per_object) {
  std::size_t deep = 0;
  seen = 0;
  per_object.assign(w.meshes.size(), 0);
  for (std::size_t f = 0; f < w.clip.motion.frameCount(); f += step, ++seen) {
    const Frame fr = frameOf(w, f);
    bool in = false;
    for (std::size_t i = 0; i < w.meshes.size(); ++i)
      if (against(w, fr, i, "").deepest > depth) {
        in = true;
        ++per_object[i];
      }
    deep += in ? 1 : 0;
  }
  return deep;
}

// 01_03: the feet stand on the ladder at three heights or more, each above the floor (the clip
// climbs three steps), both hands hold the bar, and the body is inside neither prop (deeper than
// 1.5 cm: the props' cylinders are 2-3 cm thick) at more than 5 % of the frames.
TEST(ContactScenes, LadderAndBarMeetTheClimb) {
  const pcl_ibs_test::ScratchDir dir("contact_scene_ladder");
  const WrittenScene w = build("01_03", kCmuUnit, false, dir);
  ASSERT_EQ(w.clip.objects.size(), 2u);
  EXPECT_EQ(w.clip.objects[0].name, "ladder");
  EXPECT_EQ(w.clip.objects[1].name, "bar");
  EXPECT_EQ(w.clip.motion.frameCount(), 4511u) << "the clip names the shipped BVH";

  // The floor: the lowest body sample over the clip (every 10th frame).
  float floor = std::numeric_limits<float>::infinity();
  for (std::size_t f = 0; f < w.clip.motion.frameCount(); f += 10)
    for (const auto& p : frameOf(w, f).samples)
      floor = std::min(floor, p.z);

  std::vector<float> stand; // heights above the floor at which a foot touches the ladder
  std::map<std::string, float> bar_nearest;
  std::size_t bar_frames = 0, seen = 0;
  for (std::size_t f = 0; f < w.clip.motion.frameCount(); f += 3, ++seen) {
    const Frame fr = frameOf(w, f);
    for (const char* foot : {"left foot", "right foot"}) {
      const Against a = against(w, fr, 0, foot);
      if (a.nearest <= 0.02f) {
        float low = std::numeric_limits<float>::infinity();
        for (std::size_t s = 0; s < fr.samples.size(); ++s)
          if (w.region[s] == foot)
            low = std::min(low, fr.samples[s].z);
        stand.push_back(low - floor);
      }
    }
    bool both = true;
    for (const char* hand : {"left hand", "right hand"}) {
      const Against a = against(w, fr, 1, hand);
      auto& n = bar_nearest.try_emplace(hand, std::numeric_limits<float>::infinity()).first->second;
      n = std::min(n, a.nearest);
      both = both && a.nearest <= 0.03f;
    }
    bar_frames += both ? 1 : 0;
  }
  std::sort(stand.begin(), stand.end());
  std::vector<float> heights; // the foot heights, 15 cm or more apart
  for (float h : stand)
    if (h > 0.2f && (heights.empty() || h - heights.back() > 0.15f))
      heights.push_back(h);
  EXPECT_GE(heights.size(), 3u) << "the feet stand on the ladder at " << heights.size()
                                << " heights more than 0.2 m above the floor";
  for (const auto& [hand, nearest] : bar_nearest)
    EXPECT_LE(nearest, 0.01f) << hand << " never comes within 1 cm of the bar";
  std::printf("[ measured ] feet on the ladder at %zu heights (first %.2f m, last %.2f m); both "
              "hands within 3 cm of the bar at %zu of %zu frames (every 3rd)\n",
              heights.size(), heights.empty() ? 0.f : heights.front(),
              heights.empty() ? 0.f : heights.back(), bar_frames, seen);
  EXPECT_GE(bar_frames * 3 * w.clip.motion.frame_time, 1.0)
      << "both hands on the bar for less than a second";

  std::vector<std::size_t> per_object;
  const std::size_t deep = deepFrames(w, 5, 0.015f, seen, per_object);
  std::printf("[ measured ] a body sample deeper than 1.5 cm inside a prop at %zu of %zu frames "
              "(every 5th; the ladder %zu, the bar %zu)\n",
              deep, seen, per_object[0], per_object[1]);
  EXPECT_LE(deep, seen / 20);
}

// Boxing_Toes: the fists strike the bag (a hand within 1 cm of it) in five separate punches or
// more (0.3 s or more apart), the bag hangs above the floor on a rope above the head, and the body
// is deeper than 1.5 cm inside it at 5 % of the frames or fewer.
TEST(ContactScenes, BagMeetsThePunches) {
  const pcl_ibs_test::ScratchDir dir("contact_scene_bag");
  const WrittenScene w = build("Boxing_Toes", 0.01f, true, dir);
  ASSERT_EQ(w.clip.objects.size(), 1u);
  EXPECT_EQ(w.clip.objects[0].name, "bag");
  std::size_t strikes = 0, last = 0;
  const auto gap = static_cast<std::size_t>(0.3 / w.clip.motion.frame_time);
  for (std::size_t f = 0; f < w.clip.motion.frameCount(); ++f) {
    const Frame fr = frameOf(w, f);
    bool hit = false;
    for (const char* hand : {"left hand", "right hand"})
      hit = hit || against(w, fr, 0, hand).nearest <= 0.01f;
    if (hit && (strikes == 0 || f - last > gap))
      ++strikes;
    if (hit)
      last = f;
  }
  std::size_t seen = 0;
  std::vector<std::size_t> per_object;
  const std::size_t deep = deepFrames(w, 3, 0.015f, seen, per_object);
  std::printf("[ measured ] %zu strikes; a body sample deeper than 1.5 cm inside the bag at %zu of "
              "%zu frames\n",
              strikes, deep, seen);
  EXPECT_GE(strikes, 5u);
  EXPECT_LE(deep, seen / 20);
  ASSERT_TRUE(w.meshes[0]->isClosed());
  const Eigen::AlignedBox3f box = w.meshes[0]->bounds(); // the bag's own frame: z is the world's
  EXPECT_GT(box.min().z(), 0.2f) << "the bag hangs clear of the floor";
  EXPECT_GT(box.max().z(), 2.0f) << "on a rope above the head";
}

// Motions that do not do what a scene needs are refused with one line.
TEST(ContactScenes, RefusesMotionsWithoutTheirContacts) {
  const Motion boxing = readBVH(motionFile("Boxing_Toes"));
  PoseParameters cm;
  cm.unit = 0.01f;
  BodyModelParameters params;
  params.regions = boxingBoneRegions();
  const BodyModel boxer(boxing.skeleton, cm, params);
  try {
    ladderAndBarScene(boxing, cm, boxer);
    FAIL() << "a boxer climbed";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("no foot rests above the floor"), std::string::npos)
        << e.what();
  }
  // 01_01's first frame held for a second: standing, the arms down, no punch.
  Motion still = readBVH(motionFile("01_01"));
  still.values.resize(still.skeleton.channel_count);
  for (int k = 0; k < 120; ++k)
    still.values.insert(still.values.end(), still.values.begin(),
                        still.values.begin() +
                            static_cast<std::ptrdiff_t>(still.skeleton.channel_count));
  PoseParameters cmu;
  cmu.unit = kCmuUnit;
  const BodyModel stander(still.skeleton, cmu);
  try {
    punchingBagScene(still, cmu, stander);
    FAIL() << "a still body punched";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("no punch"), std::string::npos) << e.what();
  }
  Skeleton other = still.skeleton;
  other.joints[static_cast<std::size_t>(other.find("LeftUpLeg"))].name = "LeftThigh";
  EXPECT_THROW(boneRegionsFor(other), std::invalid_argument);
  EXPECT_EQ(&boneRegionsFor(still.skeleton), &cmuBoneRegions());
  EXPECT_EQ(&boneRegionsFor(boxing.skeleton), &boxingBoneRegions());
}

} // namespace
