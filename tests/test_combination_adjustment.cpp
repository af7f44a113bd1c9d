// Adjusting a combination of fits to each other, on boxes whose answers are known: under a box
// held 2 cm above a table's top (or sunk 1 cm into it) the support's surface is the top, beside
// the table there is none (support_contact.h); a box run 1 cm into another's side is slid clear
// by about that much without leaving its height (combination_adjustment.h), the clearance
// checked on the boxes' coordinates, not by the penetration test the code uses.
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
  // Clear of the cube: its x extent ends at the cube's face, or it left the cube's y-z extent.
  const bool clear = moved.max().x() <= tolerance || moved.min().y() >= 1.f - tolerance ||
                     moved.max().y() <= tolerance;
  EXPECT_TRUE(clear) << "x " << moved.min().x() << ".." << moved.max().x() << ", y "
                     << moved.min().y() << ".." << moved.max().y();
  EXPECT_NEAR(moved.min().z(), 0.2f, 1e-6f) << "slid across up only";
  const float distance = (moved.min() - Eigen::Vector3f(-0.29f, 0.3f, 0.2f)).norm();
  EXPECT_LE(distance, 3.f * before.depth + 1e-4f) << "at most 3 x the depth";
  // Too deep for the limit (5 % of its diagonal, 2.6 cm): no shift clears 10 cm, nothing moves.
  placed[1].placement = shift({0.1f, 0.3f, 0.2f});
  const pcl::ibs::Penetration deep = pcl::ibs::penetrationWithOthers(placed, 1, contact, params);
  EXPECT_FALSE(pcl::ibs::clearPenetration(placed, 1, deep.depth, kUp, contact, tolerance, params));
  EXPECT_NEAR(placedBox(placed[1]).min().x(), -0.2f, 1e-6f);
}
