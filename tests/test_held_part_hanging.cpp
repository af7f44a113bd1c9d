// Hanging through the part that held (held_part_hanging.h), on shapes whose answer is known by
// construction: an example bag (a box with a handle loop) hung on a rack's peg rising 35 degrees,
// and a new rack whose thinner peg rises 45 degrees at another azimuth and height beside a
// thicker post.
// The held part (the example peg's segment in the handle) is found on the new rack's peg, not
// its post; a new bag of other proportions, left where the example's bag was, ends with the new
// peg's axis through its handle's hole, resting on the peg (its hole's top just over the peg),
// upright and clear of the post: all checked on the known axes, not with the code's own tests.
// On a bare post it is refused.
#include <pcl/conversions.h>
#include <pcl/ibs/primitives.h>
#include <pcl/ibs/synthesis/held_part_hanging.h>
#include <pcl/ibs/synthesis/holder_part_room.h>

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <memory>

namespace {

namespace prim = pcl::ibs::primitives;
const Eigen::Vector3f kUp = Eigen::Vector3f::UnitZ();
constexpr float kDeg = static_cast<float>(M_PI) / 180.f;

std::shared_ptr<pcl::ibs::CandidateObject> candidate(const pcl::PolygonMesh& mesh) {
  return std::make_shared<pcl::ibs::CandidateObject>("part",
                                                     std::make_shared<pcl::PolygonMesh>(mesh), kUp);
}

/** A peg's direction: at `azimuth` about up, rising `rise` (radians). */
Eigen::Vector3f rising(float azimuth, float rise) {
  return {std::cos(rise) * std::cos(azimuth), std::cos(rise) * std::sin(azimuth), std::sin(rise)};
}

/** A post (radius `post`, 40 cm) and one peg (radius `radius`, 15 cm) from its axis at `height`. */
pcl::PolygonMesh rack(float post, float height, const Eigen::Vector3f& peg, float radius) {
  return prim::merge({prim::makeCylinder({0.f, 0.f, 0.f}, kUp, post, 0.4f, 24),
                      prim::makeCylinder({0.f, 0.f, height}, peg, radius, 0.15f, 16)});
}

/** A bag: a box `w` wide (across `across`), `d` deep (along `along`), `h` high under `top`, and a
 * handle loop (hole radius 3.9 cm, tube 6 mm) standing on the box's top, its axis `along`. */
pcl::PolygonMesh bag(const Eigen::Vector3f& top, const Eigen::Vector3f& along, float w, float d,
                     float h) {
  pcl::PolygonMesh box = prim::makeBox({-d / 2, -w / 2, -h}, {d / 2, w / 2, 0.f});
  pcl::PointCloud<pcl::PointXYZ> v;
  pcl::fromPCLPointCloud2(box.cloud, v);
  const Eigen::Matrix3f turn =
      Eigen::Quaternionf::FromTwoVectors(Eigen::Vector3f::UnitX(), along).toRotationMatrix();
  for (auto& p : v)
    p.getVector3fMap() = top + turn * p.getVector3fMap();
  pcl::toPCLPointCloud2(v, box.cloud);
  return prim::merge({box, prim::makeTorus(top, along, 0.045f, 0.006f, 48, 12)});
}

pcl::PointCloud<pcl::PointXYZ> samplesOf(pcl::ibs::CandidateObject& c,
                                         const pcl::ibs::SynthesisParameters& params) {
  return c.solid(params).samples;
}

/** The example of the room tests: a rack with an 8 mm peg rising 35 degrees from 25 cm, a bag
 * hung on it 11 cm out; its rack's samples and the held part, its room measured. */
struct ExampleHanging {
  pcl::ibs::ExampleObject rack;
  pcl::ibs::HeldPart part;
};

ExampleHanging exampleHanging(const pcl::ibs::SynthesisParameters& params, float clearance) {
  const Eigen::Vector3f peg0 = rising(0.f, 35.f * kDeg);
  const Eigen::Vector3f top0 = Eigen::Vector3f(0.f, 0.f, 0.25f) + 0.11f * peg0 +
                               (0.008f / std::cos(35.f * kDeg) + 0.005f - 0.039f) * kUp;
  const pcl::PolygonMesh example_mesh = rack(0.012f, 0.25f, peg0, 0.008f);
  auto example_rack = candidate(example_mesh);
  auto example_bag = candidate(bag(top0, Eigen::Vector3f::UnitX(), 0.1f, 0.03f, 0.1f));
  ExampleHanging example;
  example.rack.samples = samplesOf(*example_rack, params);
  example.part = pcl::ibs::describeHeldPart(
      *pcl::ibs::heldRegion(samplesOf(*example_bag, params), example.rack.samples, 0.015f));
  pcl::ibs::measureHeldPartRoom(example.part, *pcl::ibs::ObjectSurface::fromMesh(example_mesh),
                                clearance);
  return example;
}

} // namespace

TEST(HeldPartHanging, ANewBagHangsOnTheNewRacksPegThroughItsHandle) {
  pcl::ibs::SynthesisParameters params;
  // The example: a peg along +x rising 35 degrees from 25 cm; the bag's handle round it 11 cm
  // out, its hole's top 5 mm over the peg's top where the peg crosses the loop's plane.
  const Eigen::Vector3f peg0 = rising(0.f, 35.f * kDeg);
  const Eigen::Vector3f axis_point = Eigen::Vector3f(0.f, 0.f, 0.25f) + 0.11f * peg0;
  const Eigen::Vector3f horizontal0 = Eigen::Vector3f::UnitX();
  const Eigen::Vector3f top0 =
      axis_point + (0.008f / std::cos(35.f * kDeg) + 0.005f - 0.039f) * kUp;
  auto example_rack = candidate(rack(0.012f, 0.25f, peg0, 0.008f));
  auto example_bag = candidate(bag(top0, horizontal0, 0.1f, 0.03f, 0.1f));
  const auto held = pcl::ibs::heldRegion(samplesOf(*example_bag, params),
                                         samplesOf(*example_rack, params), 0.015f);
  const pcl::ibs::HeldPart part = pcl::ibs::describeHeldPart(*held);
  ASSERT_TRUE(part.points);
  // Within 15 degrees: the held region is lopsided (more of the peg under the handle's top than
  // by the box), which tilts its principal axis 12 degrees off the peg's.
  EXPECT_GT(std::abs(part.axis.dot(peg0)), std::cos(15.f * kDeg)) << "the held part runs along";

  // The new rack: a thicker post, its peg (6 mm) at 120 degrees rising 45 from 20 cm.
  const float azimuth = 120.f * kDeg, rise = 45.f * kDeg, radius = 0.006f;
  const Eigen::Vector3f peg1 = rising(azimuth, rise), base1(0.f, 0.f, 0.2f);
  auto new_rack = candidate(rack(0.018f, 0.2f, peg1, radius));
  // A new bag of other proportions, left where the example's bag was.
  auto new_bag = candidate(bag(top0, horizontal0, 0.13f, 0.025f, 0.12f));
  pcl::ibs::ExampleObject rack_object, bag_object;
  rack_object.samples = samplesOf(*example_rack, params);
  bag_object.samples = samplesOf(*example_bag, params);
  std::vector<pcl::ibs::PlacedCandidate> placed = {
      {&rack_object, new_rack.get(), Eigen::Matrix4f::Identity()},
      {&bag_object, new_bag.get(), Eigen::Matrix4f::Identity()}};

  const auto parts = pcl::ibs::findHolderParts(part, rack_object.samples, placed[0], kUp, params);
  ASSERT_FALSE(parts.empty());
  // The best part is on the peg: its axis along it, its centre within 1.5 cm of its axis.
  EXPECT_GT(std::abs(parts[0].axis.dot(peg1)), std::cos(10.f * kDeg));
  const Eigen::Vector3f off = parts[0].centre - base1;
  EXPECT_LT((off - off.dot(peg1) * peg1).norm(), 0.015f);

  float error = 0.f;
  ASSERT_TRUE(
      pcl::ibs::hangThroughHeldPart(placed, 1, 0, part, parts, kUp, 0.002f, 0.005f, params, error));
  const Eigen::Matrix4f& m = placed[1].placement;
  EXPECT_GT((m.topLeftCorner<3, 3>() * kUp).dot(kUp), std::cos(1.f * kDeg)) << "upright";
  // The handle's loop after the move: its centre and axis.
  const Eigen::Vector3f centre = (m * top0.homogeneous()).head<3>();
  const Eigen::Vector3f normal = m.topLeftCorner<3, 3>() * horizontal0;
  // Where the new peg's axis crosses the loop's plane: inside the hole's upper half, and the
  // peg's top there just under the hole's top (resting on it, not hovering over it).
  const float t = normal.dot(centre - base1) / normal.dot(peg1);
  const Eigen::Vector3f cross = base1 + t * peg1;
  EXPECT_GT(t, 0.02f) << "on the peg, past the post";
  EXPECT_LT(t, 0.15f) << "not past the peg's end";
  EXPECT_LT((cross - centre).norm(), 0.039f - radius) << "the peg through the hole";
  EXPECT_GT((cross - centre).dot(kUp), 0.f) << "above the box's top";
  const float gap = centre.z() + 0.039f - (cross.z() + radius / std::cos(rise));
  EXPECT_GT(gap, -0.002f);
  EXPECT_LT(gap, 0.015f) << "resting on the peg";

  // A bare post (the new rack without its peg) has nothing to go through: the bag is refused,
  // not leant on the post or stood on nothing.
  auto post = candidate(prim::makeCylinder({0.f, 0.f, 0.f}, kUp, 0.018f, 0.4f, 24));
  placed[0].candidate = post.get();
  placed[1].placement = Eigen::Matrix4f::Identity();
  const auto post_parts =
      pcl::ibs::findHolderParts(part, rack_object.samples, placed[0], kUp, params);
  EXPECT_FALSE(pcl::ibs::hangThroughHeldPart(placed, 1, 0, part, post_parts, kUp, 0.002f, 0.005f,
                                             params, error));
  EXPECT_TRUE(placed[1].placement.isIdentity()) << "left where it was";
}

// The room round a part (holder_part_room.h), on a rack whose answer is known by construction: a
// ring twice a 6 mm peg's thickness out from its axis, 7 cm from the post, is all free; the same
// ring about a segment lying on the 18 mm post's side (where a fit of the held part can also
// land, at any slope) has the post across half of it. And findHolderParts, asked for the room
// the example's peg had, keeps the new rack's peg and no part on its post.
TEST(HeldPartHanging, APartOnAPostsSideHasNoRoomForALoopAPegHas) {
  const Eigen::Vector3f peg = rising(120.f * kDeg, 45.f * kDeg), base(0.f, 0.f, 0.2f);
  const pcl::PolygonMesh mesh = rack(0.018f, 0.2f, peg, 0.006f);
  const auto surface = pcl::ibs::ObjectSurface::fromMesh(mesh);
  ASSERT_TRUE(surface);
  const float clearance = 0.001f, ring = 2.f * 0.006f + clearance;
  pcl::ibs::PartSegment on_peg;
  on_peg.centre = base + 0.1f * peg;
  on_peg.axis = peg;
  on_peg.half_length = 0.02f;
  EXPECT_GT(
      pcl::ibs::freeShareRound(*surface, Eigen::Matrix4f::Identity(), on_peg, ring, clearance),
      0.95f);
  // On the post's side facing away from the peg (azimuth 300 degrees), 3 mm in as a fit leaves
  // it, rising 45 degrees along the post's surface.
  const Eigen::Vector3f out(std::cos(300.f * kDeg), std::sin(300.f * kDeg), 0.f);
  pcl::ibs::PartSegment on_post = on_peg;
  on_post.centre = 0.015f * out + Eigen::Vector3f(0.f, 0.f, 0.3f);
  on_post.axis = (kUp + kUp.cross(out)).normalized();
  const float post_share =
      pcl::ibs::freeShareRound(*surface, Eigen::Matrix4f::Identity(), on_post, ring, clearance);
  EXPECT_LT(post_share, 0.6f);
  EXPECT_GT(post_share, 0.2f) << "the post blocks the ring's inner side only";

  // The example: the same rack with a 35-degree peg and a bag on it; the new rack as above.
  pcl::ibs::SynthesisParameters params;
  const ExampleHanging example = exampleHanging(params, clearance);
  const pcl::ibs::ExampleObject& rack_object = example.rack;
  const pcl::ibs::HeldPart& part = example.part;
  ASSERT_TRUE(part.points);
  EXPECT_NEAR(part.radius, 0.008f, 0.004f) << "the example peg's thickness";
  // Not all: the held part's axis is 12 degrees off the peg's (above), its ends' rings cut it.
  EXPECT_GT(part.free_share, 0.8f) << "room round the example's peg";
  auto new_rack = candidate(mesh);
  const pcl::ibs::PlacedCandidate placed{&rack_object, new_rack.get(), Eigen::Matrix4f::Identity()};
  const auto parts = pcl::ibs::findHolderParts(part, rack_object.samples, placed, kUp, params);
  ASSERT_FALSE(parts.empty()) << "the peg kept";
  for (const auto& p : parts) {
    const Eigen::Vector3f off = p.centre - base;
    EXPECT_LT((off - off.dot(peg) * peg).norm(), 0.015f) << "a part off the peg (on the post?)";
  }
}

// A bag leaning on a post, its body against the post's side: the segment found there has its
// axis line running out of the post into the bag's body, and the bag's samples go round that
// line; they do not go round the post's own samples there, which have the bag on one side.
TEST(HeldPartHanging, ABagTouchingAPostIsNotRoundIt) {
  pcl::ibs::SynthesisParameters params;
  auto post = candidate(prim::makeCylinder({0.f, 0.f, 0.f}, kUp, 0.018f, 0.4f, 24));
  // The bag's 3 cm deep body along x, 1 mm off the post's side at x = 0.018, its top at 30 cm.
  auto leaning = candidate(bag({0.034f, 0.f, 0.3f}, Eigen::Vector3f::UnitX(), 0.1f, 0.03f, 0.1f));
  pcl::ibs::PartSegment part;
  part.centre = {0.015f, 0.f, 0.26f}; // on the post's side, beside the bag's body
  part.axis = rising(0.f, 45.f * kDeg);
  part.half_length = 0.02f;
  part.radius = 0.008f;
  const auto& post_samples = samplesOf(*post, params);
  const auto& bag_samples = samplesOf(*leaning, params);
  const Eigen::Matrix4f identity = Eigen::Matrix4f::Identity();
  EXPECT_GE(pcl::ibs::gapRoundHolderPart(post_samples, identity, bag_samples, identity, part, kUp,
                                         0.006f),
            180.f);
  // The same bag hung by its handle on a 6 mm peg through the hole (the peg along x through
  // the loop's centre 2 cm up, resting under the hole's top): round it.
  auto peg =
      candidate(prim::makeCylinder({0.f, 0.f, 0.32f}, Eigen::Vector3f::UnitX(), 0.006f, 0.1f, 16));
  pcl::ibs::PartSegment through = part;
  through.centre = {0.034f, 0.f, 0.32f};
  through.axis = Eigen::Vector3f::UnitX();
  EXPECT_LT(pcl::ibs::gapRoundHolderPart(samplesOf(*peg, params), identity, bag_samples, identity,
                                         through, kUp, 0.006f),
            180.f);
  // Empty of holder samples there (the segment in the air): nothing to go round.
  through.centre = {0.2f, 0.f, 0.5f};
  EXPECT_EQ(pcl::ibs::gapRoundHolderPart(samplesOf(*peg, params), identity, bag_samples, identity,
                                         through, kUp, 0.006f),
            360.f);
}

// A bag whose single handle loop stands over the middle of its depth (the generated bags), with
// the held part carried to its box's edge, where the example's handle was: across the part at
// that place there is only the bag's side below it, so the loop is missed there; along the part
// within the bag's reach it is found round the peg. Known by construction: the loop's plane is
// the bag's middle, 2.9 cm from the carried place.
TEST(HeldPartHanging, TheLoopIsFoundAlongThePartNotOnlyWhereItWasCarried) {
  pcl::ibs::SynthesisParameters params;
  // 6 cm deep along x, the handle's loop (hole 3.9 cm) in the plane x = 0 over the top at 30 cm.
  auto bag_candidate =
      candidate(bag({0.f, 0.f, 0.3f}, Eigen::Vector3f::UnitX(), 0.1f, 0.06f, 0.1f));
  // A 6 mm peg along x through the hole, 2 cm over the box's top.
  auto peg = candidate(
      prim::makeCylinder({-0.1f, 0.f, 0.32f}, Eigen::Vector3f::UnitX(), 0.006f, 0.2f, 16));
  const auto& peg_samples = samplesOf(*peg, params);
  const auto& bag_samples = samplesOf(*bag_candidate, params);
  const Eigen::Matrix4f identity = Eigen::Matrix4f::Identity();
  pcl::ibs::PartSegment carried;
  carried.centre = {0.029f, 0.f, 0.32f}; // 0.97 of the half depth: the side of the box
  carried.axis = Eigen::Vector3f::UnitX();
  carried.half_length = 0.02f;
  carried.radius = 0.006f;
  EXPECT_GE(pcl::ibs::gapRoundHolderPart(peg_samples, identity, bag_samples, identity, carried, kUp,
                                         0.006f),
            180.f)
      << "only the box's side lies across the part at its edge";
  EXPECT_LT(pcl::ibs::gapAlongHolderPart(peg_samples, identity, bag_samples, identity, carried, kUp,
                                         0.006f, 0.06f),
            180.f)
      << "the loop round the part 2.9 cm along it";
  // Not when the bag hangs beside the peg (moved 6 cm across it): no loop anywhere along it.
  Eigen::Matrix4f beside = identity;
  beside(1, 3) = 0.06f;
  EXPECT_GE(pcl::ibs::gapAlongHolderPart(peg_samples, identity, bag_samples, beside, carried, kUp,
                                         0.006f, 0.06f),
            180.f);
}

// A bag with two handle loops, like the shipped backpack's two straps: a body 12 cm along x, its
// top at 30 cm, and two loops (hole 2.5 cm, tube 5 mm) standing on it in the planes x = -4 and
// x = 4 cm. A 6 mm peg 1.5 cm over the top running along y between the loops, parallel to them,
// holds nothing (the bag would drop off it): across it the loops' tops lie 4 cm to either side,
// 69 degrees from straight up, and the body below, so the hung samples leave only a 138 degree
// gap, straight up, and the half-way-round test alone takes it. Asked for something over the
// part (within its radius and the slab of the vertical), it is refused. The peg along x through
// both loops has the loop's top straight over it: taken either way.
TEST(HeldPartHanging, TwoHandlesEitherSideOfAPegAreNotOverIt) {
  pcl::ibs::SynthesisParameters params;
  auto hung = candidate(prim::merge(
      {prim::makeBox({-0.06f, -0.03f, 0.22f}, {0.06f, 0.03f, 0.3f}),
       prim::makeTorus({-0.04f, 0.f, 0.3f}, Eigen::Vector3f::UnitX(), 0.03f, 0.005f, 48, 12),
       prim::makeTorus({0.04f, 0.f, 0.3f}, Eigen::Vector3f::UnitX(), 0.03f, 0.005f, 48, 12)}));
  const auto& hung_samples = samplesOf(*hung, params);
  const Eigen::Matrix4f identity = Eigen::Matrix4f::Identity();
  const float slab = 0.006f, over = 0.012f;
  auto between = candidate(
      prim::makeCylinder({0.f, -0.1f, 0.315f}, Eigen::Vector3f::UnitY(), 0.006f, 0.2f, 16));
  pcl::ibs::PartSegment part;
  part.centre = {0.f, 0.f, 0.315f};
  part.axis = Eigen::Vector3f::UnitY();
  part.half_length = 0.02f;
  part.radius = 0.006f;
  const auto& between_samples = samplesOf(*between, params);
  EXPECT_LT(pcl::ibs::gapRoundHolderPart(between_samples, identity, hung_samples, identity, part,
                                         kUp, slab),
            180.f)
      << "more than half way round without the rule";
  EXPECT_EQ(pcl::ibs::gapRoundHolderPart(between_samples, identity, hung_samples, identity, part,
                                         kUp, slab, over),
            360.f);
  EXPECT_LT(pcl::ibs::gapAlongHolderPart(between_samples, identity, hung_samples, identity, part,
                                         kUp, slab, 0.06f),
            180.f)
      << "along the part too, without the rule";
  EXPECT_GE(pcl::ibs::gapAlongHolderPart(between_samples, identity, hung_samples, identity, part,
                                         kUp, slab, 0.06f, over),
            180.f);
  auto through = candidate(
      prim::makeCylinder({-0.1f, 0.f, 0.315f}, Eigen::Vector3f::UnitX(), 0.006f, 0.2f, 16));
  part.axis = Eigen::Vector3f::UnitX();
  part.centre = {0.04f, 0.f, 0.315f}; // in the loop's plane
  const auto& through_samples = samplesOf(*through, params);
  EXPECT_LT(pcl::ibs::gapRoundHolderPart(through_samples, identity, hung_samples, identity, part,
                                         kUp, slab, over),
            180.f);
  part.centre = {0.f, 0.f, 0.315f}; // between the loops: found along the part
  EXPECT_LT(pcl::ibs::gapAlongHolderPart(through_samples, identity, hung_samples, identity, part,
                                         kUp, slab, 0.06f, over),
            180.f);
}

/** `hung` (its loop in the plane x = 0) on a 6 mm peg along x at height `axis_z` from x = -0.1:
 * the peg stopped `short_of` short of the loop's plane does not hold it, the peg run on 10 cm
 * past the loop does. */
void expectStubRefusedThroughHeld(const pcl::PolygonMesh& hung, float axis_z,
                                  float short_of = 0.004f) {
  pcl::ibs::SynthesisParameters params;
  auto hung_candidate = candidate(hung);
  auto stub = candidate(prim::makeCylinder({-0.1f, 0.f, axis_z}, Eigen::Vector3f::UnitX(), 0.006f,
                                           0.1f - short_of, 16));
  auto through = candidate(
      prim::makeCylinder({-0.1f, 0.f, axis_z}, Eigen::Vector3f::UnitX(), 0.006f, 0.2f, 16));
  const auto& hung_samples = samplesOf(*hung_candidate, params);
  const Eigen::Matrix4f identity = Eigen::Matrix4f::Identity();
  pcl::ibs::PartSegment carried;
  carried.centre = {-0.01f, 0.f, axis_z};
  carried.axis = Eigen::Vector3f::UnitX();
  carried.half_length = 0.02f;
  carried.radius = 0.006f;
  EXPECT_GE(pcl::ibs::gapAlongHolderPart(samplesOf(*stub, params), identity, hung_samples, identity,
                                         carried, kUp, 0.006f, 0.06f),
            180.f)
      << "hooked over the end";
  EXPECT_LT(pcl::ibs::gapAlongHolderPart(samplesOf(*through, params), identity, hung_samples,
                                         identity, carried, kUp, 0.006f, 0.06f),
            180.f)
      << "the peg through the loop";
}

// The same bag hooked over a peg's end: the peg stops 4 mm short of the loop's plane, inside its
// 6 mm tube, as the generated seeds 61-62 left bags (the handle's plane 0.4-1 cm past the tip).
// Round the tip the loop still leaves no gap, but the peg does not go on through it: not held.
TEST(HeldPartHanging, ALoopHookedOverAPegsEndIsNotThroughIt) {
  expectStubRefusedThroughHeld(bag({0.f, 0.f, 0.3f}, Eigen::Vector3f::UnitX(), 0.1f, 0.06f, 0.1f),
                               0.32f);
}

/** A 3 cm deep bag whose loop has a 2.4 cm thick tube (minor radius 1.2 cm, hole radius 3.3 cm) in
 * the plane x = 0 over its top at 30 cm; a 6 mm peg along x at kThickLoopPegZ has its top 1 mm
 * under the hole's top. */
pcl::PolygonMesh thickLoopBag() {
  const Eigen::Vector3f top(0.f, 0.f, 0.3f);
  return prim::merge({prim::makeBox(top - Eigen::Vector3f(0.015f, 0.05f, 0.1f),
                                    top + Eigen::Vector3f(0.015f, 0.05f, 0.f)),
                      prim::makeTorus(top, Eigen::Vector3f::UnitX(), 0.045f, 0.012f, 48, 12)});
}
constexpr float kThickLoopPegZ = 0.3f + 0.045f - 0.012f - 0.006f - 0.001f;

// A loop resting on a peg whose end lies inside the loop's own thickness: a 2.4 cm thick handle
// tube (minor radius 1.2 cm) whose core plane is 4 mm past the peg's tip, the peg's top 1 mm under
// the hole's top. The tube spans 1.2 cm either side of its core, so the peg ends within it and
// the loop slides off. (The planes' test alone refuses this one too, and a 45-degree version:
// the dev seeds' hooked loops were not rebuilt here; this states what the loop's span must give.)
TEST(HeldPartHanging, ALoopRestingOnAPegsEndWithinItsThicknessIsNotThroughIt) {
  expectStubRefusedThroughHeld(thickLoopBag(), kThickLoopPegZ);
}

// The same thick loop with the peg ending 3 mm short of its core: the loop's and the bag's centre
// of mass (both in the plane x = 0) lie past the last point the peg can bear it on, so it tips
// off the end. A plane across the part 1.3 cm inside the tip (the holder goes on 1.2-1.8 cm past
// it both ways) still has the tube's near side within a thickness of it, all round the peg, so
// the planes' test alone passes it (checked against the code before the loop's own span was
// asked for, db199ab^); the span of the loop's samples nearest the axis (across x = -1 to +1 cm)
// runs past the tip.
TEST(HeldPartHanging, ALoopWhoseCentreIsPastAPegsEndIsNotThroughIt) {
  expectStubRefusedThroughHeld(thickLoopBag(), kThickLoopPegZ, 0.003f);
}

// A part's own thickness (partRadiusOn) on a rack whose pegs' radii are known: the found parts
// carry the thickness of the peg they lie on, not the example peg's.
TEST(HeldPartHanging, APartsThicknessIsItsOwnPegs) {
  const Eigen::Vector3f peg = rising(120.f * kDeg, 45.f * kDeg), base(0.f, 0.f, 0.2f);
  pcl::ibs::SynthesisParameters params;
  for (const float radius : {0.003f, 0.006f, 0.01f}) {
    auto rack_candidate = candidate(rack(0.018f, 0.2f, peg, radius));
    pcl::ibs::PartSegment on_peg;
    on_peg.centre = base + 0.1f * peg;
    on_peg.axis = peg;
    on_peg.half_length = 0.02f;
    on_peg.radius = 0.008f; // the example peg's, as a found part carries it
    const float measured = pcl::ibs::partRadiusOn(samplesOf(*rack_candidate, params),
                                                  Eigen::Matrix4f::Identity(), on_peg, -1.f);
    EXPECT_NEAR(measured, radius, 0.1f * radius + 0.0005f) << "peg radius " << radius;
  }
  // In the air: nothing there, the fallback.
  auto rack_candidate = candidate(rack(0.018f, 0.2f, peg, 0.006f));
  pcl::ibs::PartSegment in_air;
  in_air.centre = {0.3f, 0.3f, 0.5f};
  in_air.half_length = 0.02f;
  in_air.radius = 0.008f;
  EXPECT_EQ(pcl::ibs::partRadiusOn(samplesOf(*rack_candidate, params), Eigen::Matrix4f::Identity(),
                                   in_air, -1.f),
            -1.f);

  // findHolderParts on a rack with a 3 mm peg (the example's is 8 mm): the parts it keeps lie on
  // the peg and carry its thickness.
  const ExampleHanging example = exampleHanging(params, 0.001f);
  const pcl::ibs::ExampleObject& rack_object = example.rack;
  const pcl::ibs::HeldPart& part = example.part;
  ASSERT_TRUE(part.points);
  auto thin = candidate(rack(0.018f, 0.2f, peg, 0.003f));
  const pcl::ibs::PlacedCandidate placed{&rack_object, thin.get(), Eigen::Matrix4f::Identity()};
  const auto parts = pcl::ibs::findHolderParts(part, rack_object.samples, placed, kUp, params);
  ASSERT_FALSE(parts.empty());
  for (const auto& p : parts) {
    const Eigen::Vector3f off = p.centre - base;
    EXPECT_LT((off - off.dot(peg) * peg).norm(), 0.015f) << "a part off the peg";
    EXPECT_LT(p.radius, 0.0055f) << "the 3 mm peg's thickness, not the example's 8 mm";
  }
}

namespace {

/** The example of the run tests: exampleHanging's rack (its peg rising 35 degrees) and bag, the
 * rack's samples and surface and the held region. */
struct HeldOnPeg {
  Eigen::Vector3f peg;
  pcl::PointCloud<pcl::PointXYZ> rack_samples;
  pcl::PointCloud<pcl::PointXYZ>::Ptr held;
  pcl::ibs::ObjectSurface::ConstPtr surface;
};

HeldOnPeg heldOnPeg(const pcl::ibs::SynthesisParameters& params) {
  HeldOnPeg example;
  example.peg = rising(0.f, 35.f * kDeg);
  const Eigen::Vector3f top0 = Eigen::Vector3f(0.f, 0.f, 0.25f) + 0.11f * example.peg +
                               (0.008f / std::cos(35.f * kDeg) + 0.005f - 0.039f) * kUp;
  const pcl::PolygonMesh rack_mesh = rack(0.012f, 0.25f, example.peg, 0.008f);
  auto example_bag = candidate(bag(top0, Eigen::Vector3f::UnitX(), 0.1f, 0.03f, 0.1f));
  example.rack_samples = samplesOf(*candidate(rack_mesh), params);
  example.held =
      pcl::ibs::heldRegion(samplesOf(*example_bag, params), example.rack_samples, 0.015f);
  example.surface = pcl::ibs::ObjectSurface::fromMesh(rack_mesh);
  return example;
}

} // namespace

// The held part's own direction, read off the example rack's normals at the held points (the
// direction they are all across: the peg's axis), on the example above whose peg rises 35
// degrees: within 2 degrees of it, where the held region's principal axis, tilted by the
// lopsided region, is 8 or more off. (The shipped example: 50.0 degrees by the normals on every
// seed, 62-69 by the principal axis; issue 22's ninth pass.)
TEST(HeldPartHanging, TheHeldPartRunsAlongThePegByTheHoldersNormals) {
  pcl::ibs::SynthesisParameters params;
  const HeldOnPeg example = heldOnPeg(params);
  ASSERT_TRUE(example.surface);
  const Eigen::Vector3f& peg0 = example.peg;
  const pcl::ibs::HeldPart part = pcl::ibs::describeHeldPart(*example.held, example.surface.get());
  ASSERT_TRUE(part.points);
  ASSERT_FALSE(part.run.isZero()) << "a peg's patch curves about one direction";
  EXPECT_GT(std::abs(part.run.dot(peg0)), std::cos(2.f * kDeg)) << "along the peg";
  EXPECT_LT(std::abs(part.axis.dot(peg0)), std::cos(8.f * kDeg)) << "the principal axis is not";
  EXPECT_TRUE(pcl::ibs::describeHeldPart(*example.held).run.isZero())
      << "not read without the holder";
}

// A holder of the kind that gave no part (the coat rack's hooks on shipped seed 9): the example's
// peg rises 35 degrees; a new rack's peg rising 8 degrees is within hang_axis_degrees (30) of
// it, but not of the example region's principal axis, which rises 47. Measured along the parts'
// runs a part lying along the peg (its run within 10 degrees of the peg's axis, its centre on
// it) is found; along the principal axes none is (the parts kept then lie across the peg or on
// the post, their runs 26-72 degrees).
TEST(HeldPartHanging, APegAsSteepAsTheExamplesRunIsFoundWhateverItsRegionsPrincipalAxis) {
  pcl::ibs::SynthesisParameters params;
  const HeldOnPeg example = heldOnPeg(params);
  ASSERT_TRUE(example.surface);
  pcl::ibs::ExampleObject rack_object;
  rack_object.samples = example.rack_samples;
  const pcl::ibs::HeldPart part = pcl::ibs::describeHeldPart(*example.held, example.surface.get());
  ASSERT_TRUE(part.points);
  const float principal = std::asin(std::abs(part.axis.z())) / kDeg;
  const float rise = 8.f;
  ASSERT_GT(principal - rise, params.hang_axis_degrees) << "the case needs a steeper region";

  const Eigen::Vector3f peg1 = rising(120.f * kDeg, rise * kDeg), base1(0.f, 0.f, 0.2f);
  auto new_rack = candidate(rack(0.018f, 0.2f, peg1, 0.006f));
  const pcl::ibs::PlacedCandidate placed{&rack_object, new_rack.get(), Eigen::Matrix4f::Identity()};
  const auto onPeg = [&](const std::vector<pcl::ibs::HolderPart>& parts) {
    return std::count_if(parts.begin(), parts.end(), [&](const pcl::ibs::HolderPart& p) {
      const Eigen::Vector3f off = p.centre - base1;
      return off.dot(peg1) > 0.02f && (off - off.dot(peg1) * peg1).norm() < 0.015f &&
             std::abs(p.run.dot(peg1)) > std::cos(10.f * kDeg);
    });
  };
  params.hang_slope_from_normals = true;
  EXPECT_GT(onPeg(pcl::ibs::findHolderParts(part, rack_object.samples, placed, kUp, params)), 0)
      << "found along the runs";
  params.hang_slope_from_normals = false;
  EXPECT_EQ(onPeg(pcl::ibs::findHolderParts(part, rack_object.samples, placed, kUp, params)), 0)
      << "not along the principal axes (before)";
}

// A ring let down 6 mm into a horizontal rod (as sparse samples let a thin handle sink into a
// peg) is lifted clear by the dense samples (settleOnHolder) and is still round the rod: the rod
// inside its hole. Known by construction: a 6 mm rod along x; a ring (hole 12 mm, tube 8 mm)
// in the plane x = 0 whose hole's top rests on the rod's top when its centre is 6 mm under the
// rod's axis, placed 6 mm lower.
TEST(HeldPartHanging, ARingSunkIntoARodIsLiftedClearAndStaysRoundIt) {
  pcl::ibs::SynthesisParameters params;
  const float radius = 0.006f, hole = 0.012f, tube = 0.008f, contact = 0.001f;
  auto rod =
      candidate(prim::makeCylinder({-0.1f, 0.f, 0.3f}, Eigen::Vector3f::UnitX(), radius, 0.2f, 24));
  const Eigen::Vector3f rest(0.f, 0.f, 0.3f + radius - hole);
  auto ring = candidate(
      prim::makeTorus(rest - 0.006f * kUp, Eigen::Vector3f::UnitX(), hole + tube, tube, 64, 16));
  pcl::ibs::ExampleObject rack_object, bag_object;
  std::vector<pcl::ibs::PlacedCandidate> placed = {
      {&rack_object, rod.get(), Eigen::Matrix4f::Identity()},
      {&bag_object, ring.get(), Eigen::Matrix4f::Identity()}};
  const auto denseDepth = [&] {
    return pcl::ibs::mutualPenetration(rod->denseSolid(params), placed[0].placement,
                                       ring->denseSolid(params), placed[1].placement, contact, 1)
        .depth;
  };
  ASSERT_GT(denseDepth(), 0.005f) << "sunk as constructed";
  float lift = 0.f;
  ASSERT_TRUE(pcl::ibs::settleOnHolder(placed, 1, 0, kUp, contact, radius, params, lift));
  EXPECT_GT(lift, 0.006f - 2.f * contact);
  EXPECT_LT(lift, 0.006f + contact);
  EXPECT_LE(denseDepth(), contact + 0.0005f) << "clear of the rod";
  const Eigen::Vector3f centre =
      (placed[1].placement * (rest - 0.006f * kUp).homogeneous()).head<3>();
  EXPECT_NEAR(centre.x(), 0.f, 1e-6f) << "moved along up only";
  EXPECT_NEAR(centre.y(), 0.f, 1e-6f);
  // The rod's axis at the ring's plane, and the whole rod there, inside the hole.
  const float off = (Eigen::Vector3f(0.f, 0.f, 0.3f) - centre).norm();
  EXPECT_LT(off + radius, hole + contact) << "the rod inside the hole";
  // A lift it may not make (half the sink) leaves it where it was.
  const Eigen::Matrix4f settled = placed[1].placement;
  placed[1].placement = Eigen::Matrix4f::Identity();
  EXPECT_FALSE(pcl::ibs::settleOnHolder(placed, 1, 0, kUp, contact, 0.003f, params, lift));
  EXPECT_TRUE(placed[1].placement.isIdentity());
  EXPECT_FALSE(settled.isIdentity());
}
