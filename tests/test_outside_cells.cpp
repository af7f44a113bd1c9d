// The penetration check's shortcuts on a rack-like solid whose inside is known by construction
// (a post on a base, two closed boxes): no point of a cell OutsideCells marks outside lies in
// either box, and nearly every point 2 cm or more from both is in a marked cell (where the rays
// are saved). clearOf answers "no sample deeper than d" for a cube sunk exactly 1 cm into the
// base: not clear at 5 mm, clear at 15 mm, clear held 1 cm above it; and it agrees with
// mutualPenetration's depth there.
#include <pcl/ibs/primitives.h>
#include <pcl/ibs/synthesis/candidate_object.h>
#include <pcl/ibs/synthesis/placement_penetration.h>

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <memory>
#include <random>

namespace {

const Eigen::AlignedBox3f kBase(Eigen::Vector3f(-0.08f, -0.08f, 0.f),
                                Eigen::Vector3f(0.08f, 0.08f, 0.02f));
const Eigen::AlignedBox3f kPost(Eigen::Vector3f(-0.01f, -0.01f, 0.02f),
                                Eigen::Vector3f(0.01f, 0.01f, 0.4f));

std::shared_ptr<pcl::ibs::CandidateObject> candidate(const pcl::PolygonMesh& mesh) {
  return std::make_shared<pcl::ibs::CandidateObject>(
      "solid", std::make_shared<pcl::PolygonMesh>(mesh), Eigen::Vector3f::UnitZ());
}

std::shared_ptr<pcl::ibs::CandidateObject> rack() {
  namespace prim = pcl::ibs::primitives;
  return candidate(prim::merge(
      {prim::makeBox(kBase.min(), kBase.max()), prim::makeBox(kPost.min(), kPost.max())}));
}

float distanceOutside(const Eigen::AlignedBox3f& box, const Eigen::Vector3f& q) {
  return box.exteriorDistance(q);
}

Eigen::Matrix4f shift(const Eigen::Vector3f& t) {
  return Eigen::Affine3f(Eigen::Translation3f(t)).matrix();
}

} // namespace

TEST(OutsideCells, MarkedCellsHoldNoInsideAndFarPointsAreMarked) {
  const auto r = rack();
  const pcl::ibs::SynthesisParameters params;
  const pcl::ibs::CandidateSolid& solid = r->solid(params);
  EXPECT_GT(solid.outside.outsideShare(), 0.5f); // a thin post: most of its box is air
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> x(-0.08f, 0.08f), z(0.f, 0.4f);
  int wrong = 0, far = 0, far_marked = 0;
  for (int i = 0; i < 20000; ++i) {
    const Eigen::Vector3f q(x(rng), x(rng), z(rng));
    const bool inside = kBase.contains(q) || kPost.contains(q);
    const bool marked = solid.outside.surelyOutside(q);
    wrong += inside && marked;
    if (std::min(distanceOutside(kBase, q), distanceOutside(kPost, q)) >= 0.02f) {
      ++far;
      far_marked += marked;
    }
  }
  EXPECT_EQ(wrong, 0);
  ASSERT_GT(far, 1000);
  EXPECT_GT(static_cast<float>(far_marked) / far, 0.95f);
}

TEST(OutsideCells, ClearOfAnswersTheKnownDepth) {
  namespace prim = pcl::ibs::primitives;
  const auto r = rack();
  // A 4 cm cube beside the post on the base, its bottom 1 cm below the base's top (2 cm thick).
  const auto cube = candidate(prim::makeBox({0.03f, 0.03f, 0.f}, {0.07f, 0.07f, 0.04f}));
  const pcl::ibs::SynthesisParameters params;
  const auto& a = cube->solid(params);
  const auto& b = r->solid(params);
  const Eigen::Matrix4f at = Eigen::Matrix4f::Identity();
  const Eigen::Matrix4f sunk = shift({0.f, 0.f, 0.01f});
  EXPECT_FALSE(pcl::ibs::clearOf(a, sunk, b, at, 0.005f));
  EXPECT_TRUE(pcl::ibs::clearOf(a, sunk, b, at, 0.015f));
  EXPECT_TRUE(pcl::ibs::clearOf(a, shift({0.f, 0.f, 0.03f}), b, at, 0.f));
  const float depth = pcl::ibs::mutualPenetration(a, sunk, b, at, 0.f, 1).depth;
  EXPECT_NEAR(depth, 0.01f, 0.001f);
  for (const float d : {0.5f * depth, 0.99f * depth, 1.01f * depth, 2.f * depth})
    EXPECT_EQ(pcl::ibs::clearOf(a, sunk, b, at, d), depth <= d) << d;
}
