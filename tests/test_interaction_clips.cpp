// Generated interaction clips (issue 19, item 5) on CMU 01_01's skeleton, checked against what
// their construction fixes: the same seed writes the same bytes; every grasp or kick puts the
// wrist or ankle within 1 cm of its object point in the clip as read back by loadClip; no foot
// goes below the floor; a box rests on the floor before it is picked up and after it is put down;
// loadClip gives the joint frames the generator posed; bodies and timings vary; and the IBS puts
// the weight of a frame where the class says (upper body and both arms for a held box, the
// kicking leg for a kick).
#include "mesh_triangles.h"
#include "motion_fixtures.h"
#include "scratch_dir.h"
#include "test_paths.h"

#include <pcl/ibs/motion/body_model.h>
#include <pcl/ibs/motion/bvh_reader.h>
#include <pcl/ibs/motion/clip.h>
#include <pcl/ibs/motion/interaction_clip_generator.h>
#include <pcl/ibs/motion/motion_ibs.h>

#include <pcl/common/common.h>
#include <pcl/conversions.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <tuple>

namespace {

using namespace pcl::ibs;
using pcl_ibs_test::Triangles;

const Skeleton& cmuSkeleton() {
  static const Motion m = readBVH(pcl_ibs_test::dataDir() + "/motion/01_01.bvh");
  return m.skeleton;
}

std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

/** The lowest z of a mesh's vertices placed by \a pose. */
float lowest(const pcl::PolygonMesh& mesh, const Eigen::Isometry3f& pose) {
  pcl::PointCloud<pcl::PointXYZ> v;
  pcl::fromPCLPointCloud2(mesh.cloud, v);
  float z = std::numeric_limits<float>::max();
  for (const auto& p : v)
    z = std::min(z, (pose * p.getVector3fMap()).z());
  return z;
}

TEST(InteractionClips, SameSeedSameBytesOtherSeedOtherClip) {
  pcl_ibs_test::ScratchDir dir("clips");
  InteractionClipParameters params;
  params.seed = 5;
  const InteractionClipGenerator gen(cmuSkeleton(), pcl_ibs_test::kCmuUnit, params);
  writeGeneratedClipSet(gen, 3, (dir.path() / "a").string());
  writeGeneratedClipSet(gen, 3, (dir.path() / "b").string());
  params.seed = 6;
  writeGeneratedClipSet(InteractionClipGenerator(cmuSkeleton(), pcl_ibs_test::kCmuUnit, params), 3,
                        (dir.path() / "c").string());
  for (const char* f : {"clip_0000.bvh", "clip_0001.json", "clip_0002_box_track.json",
                        "clip_0000_box.ply", "manifest.json"}) {
    SCOPED_TRACE(f);
    const std::string a = slurp(dir.path() / "a" / f);
    ASSERT_FALSE(a.empty());
    EXPECT_EQ(a, slurp(dir.path() / "b" / f));
  }
  EXPECT_NE(slurp(dir.path() / "a" / "clip_0000.bvh"), slurp(dir.path() / "c" / "clip_0000.bvh"));
  // Clip i depends on (seed, i) alone, not on the clips before it.
  const GeneratedClip third = gen.generate(2);
  InteractionClipParameters params5;
  params5.seed = 5;
  EXPECT_EQ(third.motion.values,
            InteractionClipGenerator(cmuSkeleton(), pcl_ibs_test::kCmuUnit, params5)
                .generate(2)
                .motion.values);
}

/** A class, and its set: 0 the one-object set, 1 pooled (pool_variants), 2 the contrast set
 * (contrast_variants). */
using ClassAndSet = std::tuple<InteractionClass, int>;
class EveryClass : public ::testing::TestWithParam<ClassAndSet> {};

TEST_P(EveryClass, ContactsFloorAndReadBack) {
  const auto [label, set] = GetParam();
  const bool pooled = set > 0;
  InteractionClipParameters params;
  params.pool_variants = pooled;
  params.contrast_variants = set == 2;
  const InteractionClipGenerator gen(cmuSkeleton(), pcl_ibs_test::kCmuUnit, params);
  pcl_ibs_test::ScratchDir dir("clip");
  // Pooled, enough seeds that each class's variants occur.
  const std::vector<unsigned> seeds = pooled ? std::vector<unsigned>{1, 2, 3, 4, 5, 6, 7, 8, 9, 10}
                                             : std::vector<unsigned>{1, 2, 3, 4};
  for (unsigned seed : seeds) {
    const GeneratedClip g = gen.generate(label, seed);
    SCOPED_TRACE(std::string(interactionClassName(label)) + " (" + g.variant + ") seed " +
                 std::to_string(seed));
    ASSERT_GT(g.motion.frameCount(), 30u);
    ASSERT_EQ(g.frames.size(), g.motion.frameCount());
    const std::string name = "c" + std::to_string(seed);
    const Clip clip = loadClip(writeGeneratedClip(g, dir.path().string(), name));
    EXPECT_EQ(clip.label, interactionClassName(label));
    ASSERT_EQ(clip.objects.size(), g.objects.size());
    const Skeleton& s = clip.motion.skeleton;
    JointFrames frames;
    float worst_readback = 0.f, floor = 1.f;
    for (std::size_t f = 0; f < clip.motion.frameCount(); ++f) {
      jointFrames(clip.motion, f, clip.pose, frames);
      for (std::size_t j = 0; j < frames.size(); ++j)
        worst_readback = std::max(worst_readback,
                                  (frames[j].translation() - g.frames[f][j].translation()).norm());
      for (const char* side : {"Left", "Right"}) {
        const int foot = s.find(std::string(side) + "Foot"),
                  toe = s.find(std::string(side) + "ToeBase");
        floor = std::min({floor, frames[foot].translation().z(), frames[toe].translation().z(),
                          endSitePosition(s, toe, frames, clip.pose).z()});
      }
    }
    EXPECT_LT(worst_readback, 1e-3f) << "loadClip gives the posed joints";
    EXPECT_GE(floor, 0.f) << "no foot joint below the floor";

    // Contacts, checked on the clip as read back: the joint on the object's point.
    const bool grasping =
        label != InteractionClass::SitDown && label != InteractionClass::StandUp &&
        label != InteractionClass::Swing && label != InteractionClass::StepOver &&
        label != InteractionClass::StepThrough && label != InteractionClass::WalkPast &&
        label != InteractionClass::SquatBeside;
    EXPECT_EQ(!g.contacts.empty(), grasping);
    float worst_contact = 0.f;
    for (const GeneratedContact& c : g.contacts) {
      jointFrames(clip.motion, c.frame, clip.pose, frames);
      const Eigen::Vector3f target = clip.objectPose(c.object, c.frame, frames) * c.point;
      worst_contact =
          std::max(worst_contact, (frames[s.find(c.joint)].translation() - target).norm());
      EXPECT_LE(c.residual, 0.01f);
    }
    EXPECT_LT(worst_contact, 0.01f) << g.contacts.size() << " contacts";

    // Objects stand on the floor where nothing holds them up; with a second object, a support,
    // on that (RaisedLifts checks how).
    const bool on_support = g.objects.size() == 2;
    jointFrames(clip.motion, 0, clip.pose, frames);
    const Eigen::Isometry3f first = clip.objectPose(0, 0, frames);
    if (label == InteractionClass::PickUp || label == InteractionClass::Kick ||
        label == InteractionClass::SitDown || label == InteractionClass::StandUp ||
        label == InteractionClass::Lean || label == InteractionClass::StepOver ||
        label == InteractionClass::StepThrough || label == InteractionClass::Push ||
        label == InteractionClass::WalkPast || label == InteractionClass::SquatBeside ||
        label == InteractionClass::ReachPast || label == InteractionClass::HandsOnBox) {
      EXPECT_NEAR(lowest(*clip.objects[on_support ? 1 : 0].mesh,
                         clip.objectPose(on_support ? 1 : 0, 0, frames)),
                  0.f, 1e-3f);
      if (!on_support) {
        EXPECT_NEAR(lowest(*clip.objects[0].mesh, first), 0.f, 1e-3f);
      }
    }
    const std::size_t last = clip.motion.frameCount() - 1;
    jointFrames(clip.motion, last, clip.pose, frames);
    if ((label == InteractionClass::PutDown && !on_support) || label == InteractionClass::Push ||
        label == InteractionClass::ReachPast) {
      EXPECT_NEAR(lowest(*clip.objects[0].mesh, clip.objectPose(0, last, frames)), 0.f, 1e-3f);
    }
    if (label == InteractionClass::PickUp || label == InteractionClass::Carry) {
      EXPECT_GT(lowest(*clip.objects[0].mesh, clip.objectPose(0, last, frames)), 0.4f)
          << "the box is held up at the end";
    }
  }
}

std::string classAndSetName(const ::testing::TestParamInfo<ClassAndSet>& info) {
  constexpr const char* kSets[] = {"single_", "pooled_", "contrast_"};
  return std::string(kSets[std::get<1>(info.param)]) +
         interactionClassName(std::get<0>(info.param));
}

INSTANTIATE_TEST_SUITE_P(Single, EveryClass,
                         ::testing::Combine(::testing::ValuesIn(allInteractionClasses()),
                                            ::testing::Values(0)),
                         classAndSetName);
INSTANTIATE_TEST_SUITE_P(Pooled, EveryClass,
                         ::testing::Combine(::testing::ValuesIn(pooledInteractionClasses()),
                                            ::testing::Values(1)),
                         classAndSetName);
INSTANTIATE_TEST_SUITE_P(Contrast, EveryClass,
                         ::testing::Combine(::testing::ValuesIn(contrastInteractionClasses()),
                                            ::testing::Values(2)),
                         classAndSetName);

InteractionClipGenerator pooledGenerator() {
  InteractionClipParameters params;
  params.pool_variants = true;
  params.classes = pooledInteractionClasses();
  return InteractionClipGenerator(cmuSkeleton(), pcl_ibs_test::kCmuUnit, params);
}

/** The mesh's vertices in its own frame. */
pcl::PointCloud<pcl::PointXYZ> vertices(const pcl::PolygonMesh& mesh) {
  pcl::PointCloud<pcl::PointXYZ> v;
  pcl::fromPCLPointCloud2(mesh.cloud, v);
  return v;
}

// A pooled class draws every object and motion it pools (a variant that could never be placed
// would be redrawn as another and silently drop out of the class).
TEST(InteractionClips, PooledClassesDrawEveryVariant) {
  const InteractionClipGenerator gen = pooledGenerator();
  const std::set<std::string> lifted{"ball",       "box",       "hoop",      "stick",
                                     "ball_table", "box_table", "box_shelf", "stick_rack"};
  const std::set<std::string> supports{"chair", "table", "tall_box"};
  const std::map<InteractionClass, std::set<std::string>> expected{
      {InteractionClass::PickUp, lifted},
      {InteractionClass::PutDown, lifted},
      {InteractionClass::Carry, {"ball", "box", "box_on_shoulder", "hoop", "stick"}},
      {InteractionClass::SitDown, {"bench", "box_seat", "chair", "stool"}},
      {InteractionClass::StepOver, {"beam", "hoop", "stick"}},
      {InteractionClass::StepThrough, {"upright_hoop"}},
      {InteractionClass::Push, {"box", "tall_box"}},
      {InteractionClass::Lean, supports},
      {InteractionClass::WalkPast, supports}};
  for (const auto& [label, variants] : expected) {
    std::map<std::string, int> seen;
    // Uniform draws, 8 of each variant expected (32 draws at least): fewer than 3, the variant
    // mostly fails to be placed.
    const unsigned draws = 8 * static_cast<unsigned>(std::max<std::size_t>(4, variants.size()));
    for (unsigned seed = 1; seed <= draws; ++seed)
      ++seen[gen.generate(label, seed).variant];
    std::set<std::string> names;
    for (const auto& [name, count] : seen) {
      names.insert(name);
      EXPECT_GE(count, 3) << interactionClassName(label) << ": " << name;
    }
    EXPECT_EQ(names, variants) << interactionClassName(label);
  }
}

/** A mesh's vertices and points every 2 cm or less along its triangles' edges (a stick's
 * cylinder has vertices only at its ends). */
std::vector<Eigen::Vector3f> surfacePoints(const pcl::PolygonMesh& mesh) {
  const auto v = vertices(mesh);
  std::vector<Eigen::Vector3f> out;
  for (const auto& poly : mesh.polygons)
    for (std::size_t k = 0; k < poly.vertices.size(); ++k) {
      const Eigen::Vector3f a = v[poly.vertices[k]].getVector3fMap(),
                            b = v[poly.vertices[(k + 1) % poly.vertices.size()]].getVector3fMap();
      const int n = 1 + static_cast<int>((b - a).norm() / 0.02f);
      for (int i = 0; i < n; ++i)
        out.push_back(a + (b - a) * (static_cast<float>(i) / static_cast<float>(n)));
    }
  return out;
}

// Picking up from and putting down on a table, a shelf or a rack (the support the clip's second
// object, fixed): where nothing holds it the object rests on the support (its lowest point within
// 1 cm above the support's surface straight below, none of it inside), at a real furniture height;
// the support stands on the floor; no joint and no point of a bone passes through the support at
// any frame, and neither does the object (points of its edges) while it is moved. Checked on the
// written meshes, not on the generator's boxes.
TEST(InteractionClips, RaisedLiftsRestOnTheirSupport) {
  const InteractionClipGenerator gen = pooledGenerator();
  std::set<std::string> seen;
  for (const InteractionClass label : {InteractionClass::PickUp, InteractionClass::PutDown})
    for (unsigned seed = 1; seed <= 40; ++seed) {
      const GeneratedClip g = gen.generate(label, seed);
      if (g.objects.size() != 2)
        continue;
      SCOPED_TRACE(std::string(interactionClassName(label)) + " " + g.variant + " seed " +
                   std::to_string(seed));
      seen.insert(g.variant);
      const GeneratedObject &object = g.objects[0], &support = g.objects[1];
      ASSERT_EQ(object.placement, GeneratedObject::Placement::Track);
      ASSERT_EQ(support.placement, GeneratedObject::Placement::Fixed);
      EXPECT_NEAR(lowest(support.mesh, support.transform), 0.f, 1e-3f) << "on the floor";
      const Triangles furniture(support.mesh, support.transform);
      const std::size_t rest = label == InteractionClass::PickUp ? 0 : g.frames.size() - 1;
      float gap = std::numeric_limits<float>::infinity(), height = 0.f;
      // A resting object's lowest vertices are on the support's top: tested 1 mm up (a point on
      // a face is neither inside nor out).
      const Eigen::Vector3f up(0.f, 0.f, 1e-3f);
      const std::vector<Eigen::Vector3f> surface = surfacePoints(object.mesh);
      for (const Eigen::Vector3f& v : surface) {
        const Eigen::Vector3f p = object.track[rest] * v + up;
        EXPECT_FALSE(furniture.inside(p)) << "the object is not in its support";
        if (furniture.below(p) - up.z() < gap) {
          gap = furniture.below(p) - up.z();
          height = p.z() - furniture.below(p);
        }
      }
      EXPECT_GE(gap, -1e-3f);
      EXPECT_LT(gap, 0.01f) << "the object rests on the support";
      EXPECT_GE(height, 0.69f);
      EXPECT_LE(height, 1.51f);
      const Skeleton& s = g.motion.skeleton;
      for (std::size_t f = 0; f < g.frames.size(); ++f) {
        for (std::size_t j = 1; j < s.joints.size(); ++j) {
          const Eigen::Vector3f a = g.frames[f][s.joints[j].parent].translation(),
                                b = g.frames[f][j].translation();
          for (int k = 0; k <= 8; ++k)
            ASSERT_FALSE(furniture.inside(a + (b - a) * (static_cast<float>(k) / 8.f)))
                << "the bone to " << s.joints[j].name << " passes through the " << support.name
                << " at frame " << f;
        }
        for (const Eigen::Vector3f& v : surface)
          ASSERT_FALSE(furniture.inside(object.track[f] * v + up))
              << "the " << object.name << " passes through the " << support.name << " at frame "
              << f;
      }
    }
  EXPECT_EQ(seen, (std::set<std::string>{"ball_table", "box_shelf", "box_table", "stick_rack"}));
}

// Stepping through an upright hoop: the head and the hips cross the hoop's plane inside the
// ring (the duck makes room), and the feet are never below the floor (EveryClass).
TEST(InteractionClips, StepThroughPassesInsideTheRing) {
  const InteractionClipGenerator gen = pooledGenerator();
  for (unsigned seed = 1; seed <= 6; ++seed) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    const GeneratedClip g = gen.generate(InteractionClass::StepThrough, seed);
    ASSERT_EQ(g.objects.size(), 1u);
    const GeneratedObject& hoop = g.objects[0];
    float inner = std::numeric_limits<float>::max();
    for (const auto& p : vertices(hoop.mesh))
      inner = std::min(inner, p.getVector3fMap().tail<2>().norm());
    const Eigen::Isometry3f hoop_from_world = hoop.transform.inverse();
    for (const char* name : {"Head", "Hips"}) {
      const int j = g.motion.skeleton.find(name);
      ASSERT_GE(j, 0);
      int crossings = 0;
      for (std::size_t f = 1; f < g.frames.size(); ++f) {
        const Eigen::Vector3f a = hoop_from_world * g.frames[f - 1][j].translation();
        const Eigen::Vector3f b = hoop_from_world * g.frames[f][j].translation();
        if ((a.x() < 0.f) == (b.x() < 0.f))
          continue;
        ++crossings;
        const Eigen::Vector3f at = a + (b - a) * (a.x() / (a.x() - b.x()));
        // The head's capsule is about 10 cm in radius, the hips' about 13 cm.
        EXPECT_LT(at.tail<2>().norm(), inner - 0.1f)
            << name << " crosses the plane at frame " << f << ", the ring's inside " << inner;
      }
      EXPECT_EQ(crossings, 1) << name << " passes the hoop's plane once";
    }
  }
}

// Walking past a table, chair or tall box: no joint comes within 15 cm of its bounding box
// (the supports are boxes inside it), while leaning puts both palms on it (EveryClass).
TEST(InteractionClips, WalkPastNeverTouches) {
  const InteractionClipGenerator gen = pooledGenerator();
  for (unsigned seed = 1; seed <= 9; ++seed) {
    const GeneratedClip g = gen.generate(InteractionClass::WalkPast, seed);
    SCOPED_TRACE(g.variant + " seed " + std::to_string(seed));
    ASSERT_EQ(g.objects.size(), 1u);
    Eigen::AlignedBox3f box;
    for (const auto& p : vertices(g.objects[0].mesh))
      box.extend(p.getVector3fMap());
    const Eigen::Isometry3f object_from_world = g.objects[0].transform.inverse();
    float nearest = std::numeric_limits<float>::max();
    for (const JointFrames& frames : g.frames)
      for (const auto& joint : frames)
        nearest = std::min(nearest, box.exteriorDistance(object_from_world * joint.translation()));
    EXPECT_GT(nearest, 0.15f);
    EXPECT_LT(nearest, 0.8f) << "beside the path, part of the scene";
  }
}

InteractionClipGenerator contrastGenerator() {
  return InteractionClipGenerator(cmuSkeleton(), pcl_ibs_test::kCmuUnit, contrastClipParameters());
}

/** The bounding box of a mesh's vertices in its own frame. */
Eigen::AlignedBox3f meshBox(const pcl::PolygonMesh& mesh) {
  Eigen::AlignedBox3f box;
  for (const auto& p : vertices(mesh))
    box.extend(p.getVector3fMap());
  return box;
}

// The contrast set's first pair: sitting down puts the hips on the seat, squatting beside it
// takes them as low but no bone comes near the seat (checked on the written mesh's box, not the
// generator's). A sitter's Hips joint ends above the seat's top (within 20 cm: the pelvis
// capsule's flesh and the thighs), inside its footprint; a squatter's ends within 15 cm of the
// height sitters reach, while no point of any bone enters the seat's box at any frame and the
// Hips joint stays 10 cm or more outside it (nothing sits on it).
TEST(InteractionClips, SquatBesideGoesAsLowAsSittingButNotOnTheSeat) {
  const InteractionClipGenerator gen = contrastGenerator();
  std::set<std::string> seats;
  float lowest_sitter = 1e9f, highest_sitter = 0.f;
  for (unsigned seed = 1; seed <= 12; ++seed) {
    const GeneratedClip g = gen.generate(InteractionClass::SitDown, seed);
    SCOPED_TRACE("sit down " + g.variant + " seed " + std::to_string(seed));
    ASSERT_EQ(g.objects.size(), 1u);
    const Eigen::AlignedBox3f seat = meshBox(g.objects[0].mesh);
    const int hips = g.motion.skeleton.find("Hips");
    const Eigen::Vector3f end =
        g.objects[0].transform.inverse() * g.frames.back()[hips].translation();
    EXPECT_GT(end.z(), 0.38f);
    EXPECT_LT(end.z(), 0.48f + 0.2f) << "the hips on a seat 40-48 cm high";
    EXPECT_TRUE(end.x() > seat.min().x() && end.x() < seat.max().x() && end.y() > seat.min().y() &&
                end.y() < seat.max().y())
        << "over the seat";
    lowest_sitter = std::min(lowest_sitter, end.z());
    highest_sitter = std::max(highest_sitter, end.z());
  }
  for (unsigned seed = 1; seed <= 12; ++seed) {
    const GeneratedClip g = gen.generate(InteractionClass::SquatBeside, seed);
    SCOPED_TRACE("squat beside " + g.variant + " seed " + std::to_string(seed));
    seats.insert(g.variant);
    ASSERT_EQ(g.objects.size(), 1u);
    EXPECT_NEAR(lowest(g.objects[0].mesh, g.objects[0].transform), 0.f, 1e-3f);
    const Eigen::AlignedBox3f seat = meshBox(g.objects[0].mesh);
    const Eigen::Isometry3f seat_from_world = g.objects[0].transform.inverse();
    const Skeleton& s = g.motion.skeleton;
    const int hips = s.find("Hips");
    EXPECT_LT(g.frames.back()[hips].translation().z(), highest_sitter + 0.05f);
    EXPECT_GT(g.frames.back()[hips].translation().z(), lowest_sitter - 0.15f);
    float nearest = 1e9f, hips_nearest = 1e9f;
    for (const JointFrames& frames : g.frames) {
      hips_nearest = std::min(hips_nearest,
                              seat.exteriorDistance(seat_from_world * frames[hips].translation()));
      for (std::size_t j = 1; j < s.joints.size(); ++j) {
        const Eigen::Vector3f a = seat_from_world * frames[s.joints[j].parent].translation(),
                              b = seat_from_world * frames[j].translation();
        for (int k = 0; k <= 8; ++k)
          nearest =
              std::min(nearest, seat.exteriorDistance(a + (b - a) * (static_cast<float>(k) / 8.f)));
      }
    }
    EXPECT_GT(nearest, 0.f) << "no bone in the seat";
    EXPECT_GE(hips_nearest, 0.1f) << "not sat on";
    EXPECT_LT(nearest, 0.6f) << "beside it";
  }
  EXPECT_GE(seats.size(), 3u) << "the seats vary";
}

// The second pair: picking up lifts the object (EveryClass: above 0.4 m at the end); reaching
// past it leaves it where it lay (its track constant) while the hands that would take it touch
// the floor (the wrist under 8 cm) 3 cm or more from the object: outside a box's, ball's or
// stick's bounding box; from every surface point of a hoop (inside its ring is beside it).
TEST(InteractionClips, ReachPastTouchesTheFloorBesideTheObject) {
  const InteractionClipGenerator gen = contrastGenerator();
  std::set<std::string> objects;
  for (unsigned seed = 1; seed <= 16; ++seed) {
    const GeneratedClip g = gen.generate(InteractionClass::ReachPast, seed);
    SCOPED_TRACE(g.variant + " seed " + std::to_string(seed));
    objects.insert(g.variant);
    ASSERT_EQ(g.objects.size(), 1u);
    const GeneratedObject& o = g.objects[0];
    ASSERT_EQ(o.track.size(), g.frames.size());
    for (const Eigen::Isometry3f& pose : o.track)
      EXPECT_TRUE(pose.isApprox(o.track.front(), 1e-6f)) << "never moved";
    const Eigen::AlignedBox3f box = meshBox(o.mesh);
    ASSERT_FALSE(g.contacts.empty());
    for (const GeneratedContact& c : g.contacts) {
      const Eigen::Vector3f wrist =
          g.frames[c.frame][g.motion.skeleton.find(c.joint)].translation();
      EXPECT_LT(wrist.z(), 0.08f) << "on the floor";
      const Eigen::Vector3f local = o.track[c.frame].inverse() * wrist;
      float away = box.exteriorDistance(local);
      if (g.variant == "hoop") {
        away = 1e9f;
        for (const Eigen::Vector3f& p : surfacePoints(o.mesh))
          away = std::min(away, (p - local).norm());
      }
      EXPECT_GE(away, 0.03f) << "beside the object, not on it";
    }
  }
  EXPECT_EQ(objects, (std::set<std::string>{"ball", "box", "hoop", "stick"}));
}

// The third pair: leaning puts the palms on the table (its only object); hands on a box put them
// on a box standing on the table (the clip's first object, resting on the table's top within
// 1 mm), the table its second, and no bone passes through the table.
TEST(InteractionClips, HandsOnBoxRestOnABoxOnTheTable) {
  const InteractionClipGenerator gen = contrastGenerator();
  std::set<std::string> variants;
  for (unsigned seed = 1; seed <= 10; ++seed) {
    const GeneratedClip lean = gen.generate(InteractionClass::Lean, seed);
    ASSERT_EQ(lean.objects.size(), 1u);
    EXPECT_EQ(lean.variant, "table");
    const GeneratedClip g = gen.generate(InteractionClass::HandsOnBox, seed);
    SCOPED_TRACE(g.variant + " seed " + std::to_string(seed));
    variants.insert(g.variant);
    ASSERT_EQ(g.objects.size(), 2u);
    const GeneratedObject &box = g.objects[0], &table = g.objects[1];
    EXPECT_EQ(box.name, "box");
    EXPECT_EQ(table.name, "table");
    const float table_top = meshBox(table.mesh).max().z();
    EXPECT_NEAR(lowest(box.mesh, box.transform), table_top, 1e-3f) << "on the table";
    ASSERT_FALSE(g.contacts.empty());
    for (const GeneratedContact& c : g.contacts)
      EXPECT_EQ(c.object, 0u) << "the hands on the box";
    const Triangles furniture(table.mesh, table.transform);
    const Skeleton& s = g.motion.skeleton;
    for (std::size_t f = 0; f < g.frames.size(); ++f)
      for (std::size_t j = 1; j < s.joints.size(); ++j) {
        const Eigen::Vector3f a = g.frames[f][s.joints[j].parent].translation(),
                              b = g.frames[f][j].translation();
        for (int k = 0; k <= 8; ++k)
          ASSERT_FALSE(furniture.inside(a + (b - a) * (static_cast<float>(k) / 8.f)))
              << "the bone to " << s.joints[j].name << " at frame " << f;
      }
  }
  EXPECT_EQ(variants, (std::set<std::string>{"box_sides_table", "box_top_table"}));
}

TEST(InteractionClips, BodiesAndTimingsVary) {
  const InteractionClipGenerator gen(cmuSkeleton(), pcl_ibs_test::kCmuUnit);
  const int forearm = cmuSkeleton().find("RightForeArm");
  const float cmu = cmuSkeleton().joints[forearm].offset.norm() * pcl_ibs_test::kCmuUnit;
  std::vector<float> upper_arm;
  std::vector<std::size_t> frames;
  for (unsigned seed = 1; seed <= 8; ++seed) {
    const GeneratedClip g = gen.generate(InteractionClass::PickUp, seed);
    upper_arm.push_back(g.motion.skeleton.joints[forearm].offset.norm() * g.pose.unit);
    frames.push_back(g.motion.frameCount());
    EXPECT_GE(g.scale, 0.9f);
    EXPECT_LE(g.scale, 1.1f);
  }
  const auto [amin, amax] = std::minmax_element(upper_arm.begin(), upper_arm.end());
  const auto [fmin, fmax] = std::minmax_element(frames.begin(), frames.end());
  // CMU's right upper arm (30 cm) scaled by 0.9-1.1 and jittered by 3 %.
  EXPECT_GT(*amin, cmu * 0.9f * 0.97f - 1e-4f);
  EXPECT_LT(*amax, cmu * 1.1f * 1.03f + 1e-4f);
  EXPECT_GT(*amax - *amin, 0.01f);
  EXPECT_GT(*fmax, *fmin + 10) << "durations vary by more than a third of a second";
}

/** V^2 of a frame (6 regions at level 2) by region name, on a light IBS. */
std::map<std::string, double> levelTwo(const GeneratedClip& g, std::size_t frame,
                                       const std::string& folder) {
  const auto clip = std::make_shared<const Clip>(loadClip(writeGeneratedClip(g, folder, "v")));
  BodyModelParameters bp;
  bp.samples = 800;
  const auto body = std::make_shared<const BodyModel>(clip->motion.skeleton, clip->pose, bp);
  MotionIBSParameters ip;
  ip.object_samples = 300;
  ip.ibs.max_refinement_rounds = 0;
  ip.shape_samples = 0;
  const MotionIBS ibs(clip, body, ip);
  const FrameIBS f = ibs.compute(frame);
  std::map<std::string, double> out;
  for (std::size_t r = 0; r < body->regionCount(1); ++r)
    out[body->regionName(1, r)] = f.V.level[1][r];
  return out;
}

// POS+OBJ of a clip with a support holds the joints and the centre of the object taken alone
// (the first object; the support is scene): as long as a floor clip's, and its object part where
// the box is (its mesh centred on its origin, so its centre is its track's translation, within
// what 300 surface samples leave of a box's centroid), in the root's frame.
TEST(InteractionClips, PosObjHoldsTheObjectTakenNotItsSupport) {
  const InteractionClipGenerator gen = pooledGenerator();
  pcl_ibs_test::ScratchDir dir("posobj");
  std::size_t floor_length = 0;
  std::vector<std::size_t> support_lengths;
  for (unsigned seed = 1; seed <= 24 && support_lengths.size() < 2; ++seed) {
    const GeneratedClip g = gen.generate(InteractionClass::PickUp, seed);
    if (g.objects.size() == 2 && g.objects[0].name != "box")
      continue;
    const auto clip = std::make_shared<const Clip>(
        loadClip(writeGeneratedClip(g, dir.path().string(), "p" + std::to_string(seed))));
    BodyModelParameters bp;
    bp.samples = 300;
    MotionIBSParameters ip;
    ip.object_samples = 300;
    const MotionIBS ibs(
        clip, std::make_shared<const BodyModel>(clip->motion.skeleton, clip->pose, bp), ip);
    const Eigen::VectorXf v = ibs.posObj(0);
    if (g.objects.size() == 1) {
      floor_length = static_cast<std::size_t>(v.size());
      continue;
    }
    SCOPED_TRACE(g.variant + " seed " + std::to_string(seed));
    support_lengths.push_back(static_cast<std::size_t>(v.size()));
    EXPECT_EQ(v.size(), 3 * static_cast<int>(g.motion.skeleton.joints.size() + 1));
    const Eigen::Vector3f expected = g.frames[0][0].inverse() * g.objects[0].track[0].translation();
    EXPECT_LT((v.tail<3>() - expected).norm(), 0.02f);
  }
  ASSERT_EQ(support_lengths.size(), 2u) << "two boxes on a support among 24 seeds";
  ASSERT_GT(floor_length, 0u);
  for (std::size_t n : support_lengths)
    EXPECT_EQ(n, floor_length);
}

TEST(InteractionClips, IBSWeightWhereTheClassSays) {
  const InteractionClipGenerator gen(cmuSkeleton(), pcl_ibs_test::kCmuUnit);
  pcl_ibs_test::ScratchDir dir("weights");
  // Holding the box at the chest (the last frame of a pick-up): the upper body makes nearly all
  // of it, each arm a real share (both hands hold it); the lower body little.
  InteractionClipParameters chest;
  chest.low_hold_share = 0.f;
  const GeneratedClip pick = InteractionClipGenerator(cmuSkeleton(), pcl_ibs_test::kCmuUnit, chest)
                                 .generate(InteractionClass::PickUp, 3);
  auto v = levelTwo(pick, pick.motion.frameCount() - 1, dir.path().string());
  EXPECT_GT(v["left arm"] + v["right arm"] + v["torso"], 0.8);
  EXPECT_GT(v["left arm"], 0.1);
  EXPECT_GT(v["right arm"], 0.1);
  EXPECT_LT(v["left leg"] + v["right leg"], 0.15);
  // At the kick's contact the kicking leg does, whichever it is.
  for (unsigned seed : {3u, 4u}) {
    const GeneratedClip kick = gen.generate(InteractionClass::Kick, seed);
    ASSERT_FALSE(kick.contacts.empty());
    const bool left = kick.contacts.front().joint == "LeftFoot";
    v = levelTwo(kick, kick.contacts.front().frame, dir.path().string());
    const double kicking = left ? v["left leg"] : v["right leg"];
    const double standing = left ? v["right leg"] : v["left leg"];
    EXPECT_GT(kicking, 0.5) << "seed " << seed;
    EXPECT_GT(kicking, 3.0 * standing) << "seed " << seed;
  }
  // Stepping over a hoop on the floor: the legs make nearly all of it at every frame.
  const GeneratedClip step = gen.generate(InteractionClass::StepOver, 3);
  v = levelTwo(step, step.motion.frameCount() / 2, dir.path().string());
  EXPECT_GT(v["left leg"] + v["right leg"], 0.8);
}

// Either side of the body, by the seed: kicks with the left and the right foot, a stick swung
// in the left and the right hand, the other side's joints doing what the script's did (the
// kicking toe ahead of the other, the stick's hand raised in the swing).
/** Distance from \a p to the polyline through \a points. */
float polylineDistance(const std::vector<Eigen::Vector3f>& points, const Eigen::Vector3f& p) {
  float best = std::numeric_limits<float>::max();
  for (std::size_t i = 0; i + 1 < points.size(); ++i) {
    const Eigen::Vector3f a = points[i], ab = points[i + 1] - points[i];
    const float t = std::clamp((p - a).dot(ab) / std::max(ab.squaredNorm(), 1e-12f), 0.f, 1.f);
    best = std::min(best, (a + t * ab - p).norm());
  }
  return best;
}

// Free arms (free_arm_share): only the joints below an elbow move; the rest of the body, the
// objects and every grasp are those of the clip with hanging arms; a free wrist is somewhere
// else than hanging at every frame (step over: both arms free throughout) and, where it moved,
// stays out of the torso (the Hips-Neck line, beyond the torso capsule's 13 cm).
TEST(InteractionClips, FreeArmsMoveOnlyTheFreeHands) {
  InteractionClipParameters params;
  params.pool_variants = true;
  params.classes = pooledInteractionClasses();
  const InteractionClipGenerator hanging(cmuSkeleton(), pcl_ibs_test::kCmuUnit, params);
  params.free_arm_share = 1.f;
  const InteractionClipGenerator free(cmuSkeleton(), pcl_ibs_test::kCmuUnit, params);
  std::set<std::string> wrists_moved;
  for (InteractionClass label : pooledInteractionClasses())
    for (unsigned seed = 1; seed <= 6; ++seed) {
      const GeneratedClip a = hanging.generate(label, seed), b = free.generate(label, seed);
      SCOPED_TRACE(std::string(interactionClassName(label)) + " (" + b.variant + ") seed " +
                   std::to_string(seed));
      ASSERT_EQ(a.variant, b.variant);
      ASSERT_EQ(a.frames.size(), b.frames.size());
      ASSERT_EQ(a.contacts.size(), b.contacts.size());
      for (std::size_t c = 0; c < a.contacts.size(); ++c) {
        EXPECT_EQ(a.contacts[c].frame, b.contacts[c].frame);
        EXPECT_EQ(a.contacts[c].joint, b.contacts[c].joint);
        EXPECT_LE(b.contacts[c].residual, 0.01f);
      }
      ASSERT_EQ(a.objects.size(), b.objects.size());
      for (std::size_t o = 0; o < a.objects.size(); ++o) {
        ASSERT_EQ(a.objects[o].track.size(), b.objects[o].track.size());
        for (std::size_t f = 0; f < a.objects[o].track.size(); ++f)
          EXPECT_LT(
              (a.objects[o].track[f].translation() - b.objects[o].track[f].translation()).norm(),
              1e-5f);
      }
      const Skeleton& s = b.motion.skeleton;
      std::vector<int> spine;
      for (const char* j : {"Hips", "LowerBack", "Spine", "Spine1", "Neck"})
        spine.push_back(s.find(j));
      float torso = std::numeric_limits<float>::max(), step_over_apart[2] = {1e9f, 1e9f};
      for (std::size_t f = 0; f < b.frames.size(); ++f) {
        std::vector<Eigen::Vector3f> line;
        for (int j : spine)
          line.push_back(b.frames[f][j].translation());
        for (std::size_t j = 0; j < s.joints.size(); ++j) {
          const std::string& n = s.joints[j].name;
          const bool below_elbow =
              n.find("ForeArm") != std::string::npos || n.find("Hand") != std::string::npos ||
              n.find("Finger") != std::string::npos || n.find("Thumb") != std::string::npos;
          const float moved = (a.frames[f][j].translation() - b.frames[f][j].translation()).norm();
          if (!below_elbow) {
            EXPECT_LT(moved, 1e-4f) << n << " frame " << f;
          }
          for (int side = 0; side < 2; ++side)
            if (n == (side == 0 ? "LeftHand" : "RightHand")) {
              if (moved > 1e-3f) // the hands the script placed are RaisedLifts' and EveryClass's
                torso = std::min(torso, polylineDistance(line, b.frames[f][j].translation()));
              step_over_apart[side] = std::min(step_over_apart[side], moved);
              if (moved > 0.05f)
                wrists_moved.insert(n);
            }
        }
      }
      EXPECT_GT(torso, 0.15f) << "a free hand out of the torso";
      if (label == InteractionClass::StepOver) {
        EXPECT_GT(step_over_apart[0], 0.08f) << "the left hand not hanging";
        EXPECT_GT(step_over_apart[1], 0.08f) << "the right hand not hanging";
      }
    }
  EXPECT_EQ(wrists_moved, (std::set<std::string>{"LeftHand", "RightHand"}));
}

TEST(InteractionClips, EitherSideOfTheBody) {
  const InteractionClipGenerator gen(cmuSkeleton(), pcl_ibs_test::kCmuUnit);
  std::set<std::string> feet, hands;
  for (unsigned seed = 1; seed <= 12; ++seed) {
    const GeneratedClip kick = gen.generate(InteractionClass::Kick, seed);
    ASSERT_FALSE(kick.contacts.empty());
    const std::string joint = kick.contacts.front().joint;
    feet.insert(joint);
    const JointFrames& at = kick.frames[kick.contacts.front().frame];
    const std::string other = joint == "LeftFoot" ? "RightFoot" : "LeftFoot";
    const Eigen::Isometry3f root_from_world = at[0].inverse();
    const Eigen::Vector3f toward =
        root_from_world * at[kick.motion.skeleton.find(joint)].translation() -
        root_from_world * at[kick.motion.skeleton.find(other)].translation();
    EXPECT_GT(toward.norm(), 0.2f)
        << "seed " << seed << ": the kicking foot is away from the other";
    hands.insert(gen.generate(InteractionClass::Swing, seed).objects.at(0).joint);
  }
  EXPECT_EQ(feet, (std::set<std::string>{"LeftFoot", "RightFoot"}));
  EXPECT_EQ(hands, (std::set<std::string>{"LeftHand", "RightHand"}));
  InteractionClipParameters one_side;
  one_side.mirror_share = 0.f;
  const InteractionClipGenerator right(cmuSkeleton(), pcl_ibs_test::kCmuUnit, one_side);
  for (unsigned seed = 1; seed <= 6; ++seed)
    EXPECT_EQ(right.generate(InteractionClass::Kick, seed).contacts.front().joint, "RightFoot");
}

} // namespace
