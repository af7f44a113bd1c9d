// Adjusting a combination of fits to each other, on boxes whose answers are known: under a box
// held 2 cm above a table's top (or sunk 1 cm into it) the support's surface is the top, beside
// the table there is none (support_contact.h); a box run 1 cm into another's side is slid clear
// by about that much without leaving its height (combination_adjustment.h), the clearance
// checked on the boxes' coordinates, not by the penetration test the code uses. A box on a table
// rests stably over its middle, not with its centre beyond the edge nor 3 cm above it; a box
// beside the table is slid onto its top, just past its edge. A ring hung where a rack's peg was
// turned a quarter and lowered 4 cm is moved onto the new peg, the peg through its hole. An
// overlap deeper than the combination's tolerance is beyond its contact band, and slid clear.
#include <pcl/conversions.h>
#include <pcl/ibs/primitives.h>
#include <pcl/ibs/synthesis/combination_adjustment.h>
#include <pcl/ibs/synthesis/support_contact.h>

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <cmath>
#include <limits>
#include <memory>

namespace {

using pcl::ibs::PlacedCandidate;

const Eigen::Vector3f kUp = Eigen::Vector3f::UnitZ();

/** A candidate made of one mesh, up +z. */
std::shared_ptr<pcl::ibs::CandidateObject> candidate(const pcl::PolygonMesh& mesh) {
  return std::make_shared<pcl::ibs::CandidateObject>("box",
                                                     std::make_shared<pcl::PolygonMesh>(mesh), kUp);
}

Eigen::Matrix4f shift(const Eigen::Vector3f& t) {
  return Eigen::Affine3f(Eigen::Translation3f(t)).matrix();
}

/** The placed mesh's box of vertices. */
Eigen::AlignedBox3f placedBox(const PlacedCandidate& p) {
  pcl::PointCloud<pcl::PointXYZ> v;
  pcl::fromPCLPointCloud2(p.candidate->mesh()->cloud, v);
  Eigen::AlignedBox3f box;
  for (const auto& q : v)
    box.extend((p.placement * q.getVector3fMap().homogeneous()).head<3>());
  return box;
}

/** An example object with no feature points: the error of any pose is 0. */
pcl::ibs::ExampleObject exampleObject() {
  return {};
}

/** A box slid off the unit cube's x = 0 face: clear of the cube (within `tolerance`) when its x
 * extent ends at that face or it left the cube's y extent. */
void expectClearOfTheCube(const Eigen::AlignedBox3f& moved, float tolerance) {
  const bool clear = moved.max().x() <= tolerance || moved.min().y() >= 1.f - tolerance ||
                     moved.max().y() <= tolerance;
  EXPECT_TRUE(clear) << "x " << moved.min().x() << ".." << moved.max().x() << ", y "
                     << moved.min().y() << ".." << moved.max().y();
}

} // namespace

TEST(SupportContact, TheTableTopIsUnderABoxAboveOrSunkIntoItAndNothingBesideIt) {
  // A table top 1 x 1 m, 4 cm thick, its top at z = 0.75; a 20 cm box over its middle, 2 cm
  // above it or sunk 1 cm into it: the support's surface under the box is the top; beside the
  // table there is none.
  const auto table =
      candidate(pcl::ibs::primitives::makeBox({-0.5f, -0.5f, 0.71f}, {0.5f, 0.5f, 0.75f}));
  const auto box =
      candidate(pcl::ibs::primitives::makeBox({-0.1f, -0.1f, 0.f}, {0.1f, 0.1f, 0.2f}));
  pcl::ibs::SynthesisParameters params;
  const auto& top = table->solid(params).samples;
  const auto& samples = box->solid(params).samples;
  const Eigen::Matrix4f identity = Eigen::Matrix4f::Identity();
  for (const float start : {0.77f, 0.74f}) {
    const float under = pcl::ibs::supportHeightUnder(samples, shift({0.2f, 0.1f, start}), top,
                                                     identity, kUp, params.footprint_cell);
    EXPECT_NEAR(under, 0.75f, 1e-4f) << "start " << start;
    EXPECT_NEAR(pcl::ibs::lowestSample(samples, shift({0.2f, 0.1f, start}), kUp), start, 1e-4f);
  }
  EXPECT_FALSE(std::isfinite(pcl::ibs::supportHeightUnder(samples, shift({1.f, 0.f, 0.77f}), top,
                                                          identity, kUp, params.footprint_cell)));
}

TEST(CombinationAdjustment, BoxRunIntoAnothersSideIsSlidClearAtItsHeight) {
  // A 1 m cube and a 30 cm box whose side runs 1 cm into it along x.
  const auto big = candidate(pcl::ibs::primitives::makeBox({0.f, 0.f, 0.f}, {1.f, 1.f, 1.f}));
  const auto small = candidate(pcl::ibs::primitives::makeBox({-0.3f, 0.f, 0.f}, {0.f, 0.3f, 0.3f}));
  const pcl::ibs::ExampleObject object = exampleObject();
  pcl::ibs::SynthesisParameters params;
  std::vector<PlacedCandidate> placed = {{&object, big.get(), Eigen::Matrix4f::Identity()},
                                         {&object, small.get(), shift({0.01f, 0.3f, 0.2f})}};
  const float contact = 0.002f, tolerance = 0.003f;
  const pcl::ibs::Penetration before = pcl::ibs::penetrationWithOthers(placed, 1, contact, params);
  EXPECT_NEAR(before.depth, 0.01f, 0.003f);
  ASSERT_TRUE(pcl::ibs::clearPenetration(placed, 1, before.depth, kUp, contact, tolerance, params));
  const Eigen::AlignedBox3f moved = placedBox(placed[1]);
  expectClearOfTheCube(moved, tolerance);
  EXPECT_NEAR(moved.min().z(), 0.2f, 1e-6f) << "slid across up only";
  const float distance = (moved.min() - Eigen::Vector3f(-0.29f, 0.3f, 0.2f)).norm();
  EXPECT_LE(distance, 3.f * before.depth + 1e-4f) << "at most 3 x the depth";
  // Too deep for the limit (5 % of its diagonal, 2.6 cm): no shift clears 10 cm, nothing moves.
  placed[1].placement = shift({0.1f, 0.3f, 0.2f});
  const pcl::ibs::Penetration deep = pcl::ibs::penetrationWithOthers(placed, 1, contact, params);
  EXPECT_FALSE(pcl::ibs::clearPenetration(placed, 1, deep.depth, kUp, contact, tolerance, params));
  EXPECT_NEAR(placedBox(placed[1]).min().x(), -0.2f, 1e-6f);
}

TEST(CombinationAdjustment, AnOverlapDeeperThanTheToleranceIsBeyondContactAndSlidClear) {
  // The desk, chair and lamp example is 2.14 m across: 0.25 % of it is 5.3 mm, more than the
  // 5 mm a combination may penetrate. A 30 cm box run 5.2 mm into a cube (by construction)
  // must then not count as touching it: the combination slides clear only what is deeper than
  // the contact band, and rejects what is deeper than the tolerance, so a band wider than the
  // tolerance left such overlaps to reject (generated seed 17: every result). Slid with the
  // band, it ends within the tolerance, checked on the boxes' coordinates.
  const auto big = candidate(pcl::ibs::primitives::makeBox({0.f, 0.f, 0.f}, {1.f, 1.f, 1.f}));
  const auto small = candidate(pcl::ibs::primitives::makeBox({-0.3f, 0.f, 0.f}, {0.f, 0.3f, 0.3f}));
  const pcl::ibs::ExampleObject object = exampleObject();
  const pcl::ibs::SynthesisParameters params;
  const float diagonal = 2.14f;
  const float band = params.contactBandFor(diagonal);
  const float tolerance = params.penetrationToleranceFor(diagonal);
  ASSERT_NEAR(tolerance, 0.005f, 1e-6f) << "the 5 mm cap";
  std::vector<PlacedCandidate> placed = {{&object, big.get(), Eigen::Matrix4f::Identity()},
                                         {&object, small.get(), shift({0.0052f, 0.3f, 0.2f})}};
  const pcl::ibs::Penetration before = pcl::ibs::penetrationWithOthers(placed, 1, band, params);
  ASSERT_NEAR(before.depth, 0.0052f, 1e-4f); // under 5.3 mm: the band of 0.25 % before
  ASSERT_GT(before.depth, tolerance) << "a combination left so is rejected";
  EXPECT_GT(before.depth, band) << "deeper than the tolerance, so beyond contact";
  ASSERT_TRUE(pcl::ibs::clearPenetration(placed, 1, before.depth, kUp, band, band, params));
  expectClearOfTheCube(placedBox(placed[1]), tolerance);
  // A small example keeps its relative band (1.9 m, the chair under desk's: 4.7 mm).
  EXPECT_NEAR(params.contactBandFor(1.9f), 0.0025f * 1.9f, 1e-6f);
}

namespace {

/** The samples of `c`'s solid mapped by `placement`. */
pcl::PointCloud<pcl::PointXYZ> placedSamples(pcl::ibs::CandidateObject& c,
                                             const pcl::ibs::SynthesisParameters& params,
                                             const Eigen::Matrix4f& placement) {
  pcl::PointCloud<pcl::PointXYZ> out;
  for (const auto& s : c.solid(params).samples) {
    pcl::PointXYZ p;
    p.getVector3fMap() = (placement * s.getVector3fMap().homogeneous()).head<3>();
    out.push_back(p);
  }
  return out;
}

const auto kTable = [] {
  return candidate(pcl::ibs::primitives::makeBox({-0.5f, -0.5f, 0.71f}, {0.5f, 0.5f, 0.75f}));
};

} // namespace

TEST(SupportContact, ABoxRestsStablyOverATablesTopNotBeyondItsEdgeNorAboveIt) {
  // A 20 x 20 x 30 cm box (own frame: its bottom at z = 0) on a 1 x 1 m top at z = 0.75.
  const auto table = kTable();
  const auto box =
      candidate(pcl::ibs::primitives::makeBox({-0.1f, -0.1f, 0.f}, {0.1f, 0.1f, 0.3f}));
  pcl::ibs::SynthesisParameters params;
  const auto& top = table->denseSolid(params).samples;
  const auto& samples = box->solid(params).samples;
  const Eigen::Matrix4f identity = Eigen::Matrix4f::Identity();
  const auto stable = [&](const Eigen::Vector3f& at) {
    return pcl::ibs::restsStably(samples, shift(at), top, identity, kUp, params.footprint_cell,
                                 params.rest_tolerance);
  };
  EXPECT_TRUE(stable({0.2f, 0.1f, 0.75f})) << "over the top's middle";
  EXPECT_TRUE(stable({0.45f, 0.f, 0.75f})) << "its centre 5 cm inside the edge";
  EXPECT_FALSE(stable({0.55f, 0.f, 0.75f})) << "its centre 5 cm beyond the edge";
  EXPECT_FALSE(stable({0.2f, 0.1f, 0.78f})) << "3 cm above the top";
}

TEST(CombinationAdjustment, ABoxBesideATableIsSlidOntoItsTopJustPastTheEdge) {
  const auto table = kTable();
  const auto box =
      candidate(pcl::ibs::primitives::makeBox({-0.1f, -0.1f, 0.f}, {0.1f, 0.1f, 0.3f}));
  const pcl::ibs::ExampleObject object = exampleObject();
  pcl::ibs::SynthesisParameters params;
  // Its bottom 0.55-0.75 m along x, beside the top (which ends at 0.5), 5 cm above it.
  const Eigen::Matrix4f beside = shift({0.65f, 0.f, 0.8f});
  std::vector<PlacedCandidate> placed = {{&object, table.get(), Eigen::Matrix4f::Identity()},
                                         {&object, box.get(), beside}};
  float lift = 0.f, slide = 0.f;
  ASSERT_TRUE(pcl::ibs::restOnSupport(placed, 1, 0, kUp, params, lift, slide));
  const Eigen::AlignedBox3f moved = placedBox(placed[1]);
  EXPECT_NEAR(moved.min().z(), 0.75f, 2e-3f) << "on the top";
  EXPECT_NEAR(lift, -0.05f, 2e-3f);
  const Eigen::Vector3f centre = moved.center();
  EXPECT_LT(centre.x(), 0.5f) << "its centre over the top";
  EXPECT_LT(std::abs(centre.y()), 0.5f);
  // The shortest slide that does it: its centre just inside the edge (0.15 m), not the middle.
  EXPECT_GT(slide, 0.15f);
  EXPECT_LT(slide, 0.2f);
  // Without the slide it is refused where it is and not moved.
  params.max_support_slide = 0.f;
  placed[1].placement = beside;
  EXPECT_FALSE(pcl::ibs::restOnSupport(placed, 1, 0, kUp, params, lift, slide));
  EXPECT_TRUE(placed[1].placement.isApprox(beside));
}

TEST(CombinationAdjustment, WhatItRestsOnIsTheSupportsLevelTopNotItsSidesBesideIt) {
  // A 1 x 1 m top at z = 0.75 and, beside it, an open tube (r 3 cm, no caps: vertical faces
  // only) standing to 5 mm under the top's height at x = 0.62. A 20 cm box with its centre at
  // x = 0.55, 5 cm beyond the top's edge, touches the top but not the tube: it tips over. The
  // tube's walls within 1.5 cm of its bottom widened the hull it was tested against to the
  // tube (before); measured on level faces in a 1 cm band, it is slid back over the top.
  const auto support = candidate(pcl::ibs::primitives::merge(
      {pcl::ibs::primitives::makeBox({-0.5f, -0.5f, 0.71f}, {0.5f, 0.5f, 0.75f}),
       pcl::ibs::primitives::makeCylinder({0.62f, 0.f, 0.5f}, kUp, 0.03f, 0.245f, 24, false)}));
  const auto box =
      candidate(pcl::ibs::primitives::makeBox({-0.1f, -0.1f, 0.f}, {0.1f, 0.1f, 0.3f}));
  const pcl::ibs::ExampleObject object = exampleObject();
  const Eigen::Matrix4f over_edge = shift({0.55f, 0.f, 0.75f});
  for (const bool level : {false, true}) {
    pcl::ibs::SynthesisParameters params;
    if (!level) { // the rule before
      params.level_facing_cos = 0.f;
      params.stability_band = 0.f;
    }
    std::vector<PlacedCandidate> placed = {{&object, support.get(), Eigen::Matrix4f::Identity()},
                                           {&object, box.get(), over_edge}};
    float lift = 0.f, slide = 0.f;
    ASSERT_TRUE(pcl::ibs::restOnSupport(placed, 1, 0, kUp, params, lift, slide));
    const float centre = placedBox(placed[1]).center().x();
    if (level) {
      EXPECT_LT(centre, 0.5f) << "its centre of mass over the top";
      EXPECT_GT(slide, 0.05f);
    } else {
      EXPECT_NEAR(centre, 0.55f, 1e-4f) << "before: left over the gap";
    }
  }
}

TEST(CombinationAdjustment, AnOverlapSlideKeepsAResterOnItsSupport) {
  // A 30 x 30 x 40 cm box resting on a 1 x 1 m top (z = 0.75) with its centre 2 cm inside the
  // edge (x = 0.48), and a larger box on the top whose side runs 2.5 cm into it from the
  // inside. The only tried shift that clears it (2.5 cm along +x: 5 % of its diagonal allows no
  // longer one) puts its centre 0.5 cm beyond the edge; kept resting, no shift is taken.
  const auto table = kTable();
  const auto box =
      candidate(pcl::ibs::primitives::makeBox({-0.15f, -0.15f, 0.f}, {0.15f, 0.15f, 0.4f}));
  const auto wall =
      candidate(pcl::ibs::primitives::makeBox({0.f, -0.45f, 0.75f}, {0.355f, 0.45f, 1.05f}));
  pcl::ibs::ExampleObject on_table = exampleObject();
  on_table.rests_on = 0;
  const pcl::ibs::ExampleObject object = exampleObject();
  const Eigen::Matrix4f start = shift({0.48f, 0.f, 0.75f});
  const float contact = 0.002f, tolerance = 0.003f;
  for (const bool keep : {false, true}) {
    pcl::ibs::SynthesisParameters params;
    params.slide_keeps_resting = keep;
    std::vector<PlacedCandidate> placed = {{&object, table.get(), Eigen::Matrix4f::Identity()},
                                           {&on_table, box.get(), start},
                                           {&object, wall.get(), Eigen::Matrix4f::Identity()}};
    const float depth = pcl::ibs::penetrationWithOthers(placed, 1, contact, params).depth;
    ASSERT_NEAR(depth, 0.025f, 0.004f);
    const bool cleared =
        pcl::ibs::clearPenetration(placed, 1, depth, kUp, contact, tolerance, params);
    const float centre = placedBox(placed[1]).center().x();
    if (keep) {
      EXPECT_FALSE(cleared);
      EXPECT_NEAR(centre, 0.48f, 1e-4f) << "not moved";
    } else {
      EXPECT_TRUE(cleared);
      EXPECT_GT(centre, 0.5f) << "before: slid past the edge";
    }
  }
}

TEST(CombinationAdjustment, ARingIsHungOnTheNewRacksPegThroughItsHole) {
  // A rack: a post 40 cm high and one peg 12 cm long along +x at a height `peg` (r 8 mm).
  const auto rack = [](float peg) {
    return candidate(pcl::ibs::primitives::merge(
        {pcl::ibs::primitives::makeCylinder({0.f, 0.f, 0.f}, kUp, 0.012f, 0.4f, 24),
         pcl::ibs::primitives::makeCylinder({0.f, 0.f, peg}, Eigen::Vector3f::UnitX(), 0.008f,
                                            0.12f, 16)}));
  };
  // A ring (its hole 5 cm across) about the example's peg: the rack turned a quarter (peg
  // along +y, at 30 cm), the ring's axis along the peg, 8 cm out.
  const auto ring = candidate(pcl::ibs::primitives::makeTorus(
      {0.f, 0.08f, 0.3f}, Eigen::Vector3f::UnitY(), 0.03f, 0.005f, 48, 12));
  const auto example_rack = rack(0.3f);
  pcl::ibs::SynthesisParameters params;
  params.hang_starts = 12; // --hang-held-region
  const Eigen::Matrix4f quarter =
      Eigen::Affine3f(Eigen::AngleAxisf(static_cast<float>(M_PI / 2), kUp)).matrix();
  const auto held = pcl::ibs::heldRegion(placedSamples(*ring, params, Eigen::Matrix4f::Identity()),
                                         placedSamples(*example_rack, params, quarter), 0.03f);
  ASSERT_GT(held->size(), 10u);
  for (const auto& p : *held) // the peg's, not the post's
    ASSERT_GT(p.y, 0.03f);
  // The new rack: its peg along +x, 4 cm lower; the ring left where the example's peg was.
  const auto new_rack = rack(0.26f);
  const pcl::ibs::ExampleObject object = exampleObject();
  pcl::ibs::ExampleObject example_ring = exampleObject();
  example_ring.samples = placedSamples(*ring, params, Eigen::Matrix4f::Identity());
  std::vector<PlacedCandidate> placed = {{&object, new_rack.get(), Eigen::Matrix4f::Identity()},
                                         {&example_ring, ring.get(), Eigen::Matrix4f::Identity()}};
  float error = 0.f;
  ASSERT_TRUE(pcl::ibs::hangOnHeldRegion(placed, 1, 0, held, kUp, 0.002f, 0.005f, params, error));
  EXPECT_LT(error, 0.005f);
  const Eigen::Vector3f centre =
      (placed[1].placement * Eigen::Vector4f(0.f, 0.08f, 0.3f, 1.f)).head<3>();
  const Eigen::Vector3f axis = placed[1].placement.topLeftCorner<3, 3>() * Eigen::Vector3f::UnitY();
  // The ring's hole round the new peg: its centre within 1.5 cm of the peg's axis, along it.
  EXPECT_LT(std::hypot(centre.y(), centre.z() - 0.26f), 0.015f)
      << centre.x() << " " << centre.y() << " " << centre.z();
  EXPECT_GT(centre.x(), 0.02f);
  EXPECT_LT(centre.x(), 0.12f);
  EXPECT_GT(std::abs(axis.x()), 0.95f) << "its axis along the peg";
}
