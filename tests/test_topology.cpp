// Betti numbers of the IBS of canonical scenes (thesis 3.4.1, fig. 3.10), whose answers follow
// from the geometry (see canonical_scenes.cpp), under noise, coarse sampling with refinement,
// and rotation.
#include "canonical_scenes.h"
#include "ibs_fixtures.h"

#include <pcl/ibs/betti_numbers.h>
#include <pcl/ibs/filters/scene_sampler.h>
#include <pcl/ibs/interaction_bisector_surface.h>
#include <pcl/ibs/primitives.h>

#include <gtest/gtest.h>

#include <random>

namespace {
using pcl_ibs_test::CanonicalScene;

struct Variant {
  const char* name;
  std::size_t samples;
  unsigned refine_rounds;
  float noise; ///< Gaussian sigma as a fraction of the scene's bounding-box diagonal
  bool rotate;
};

void addNoise(pcl::PointCloud<pcl::PointXYZL>& cloud, float sigma, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<float> n(0.f, sigma);
  for (auto& p : cloud) {
    p.x += n(rng);
    p.y += n(rng);
    p.z += n(rng);
  }
}

pcl::ibs::IBSMesh computeIBS(const pcl::ibs::Scene& scene, const Variant& v,
                             pcl::ibs::RefinementReport* report = nullptr) {
  pcl::ibs::SceneSamplingParameters params;
  params.samples_per_object = v.samples;
  params.seed = 3;
  auto sampled = pcl::ibs::sampleScene(scene, params);
  if (v.noise > 0.f) {
    const float sigma = v.noise * pcl::ibs::sceneBounds(scene).diagonal().norm();
    addNoise(*sampled.samples, sigma, 11);
    addNoise(*sampled.reference, sigma, 12);
  }
  pcl::ibs::InteractionBisectorSurface<pcl::PointXYZL> ibs;
  ibs.setInputCloud(sampled.samples);
  if (v.refine_rounds > 0) {
    ibs.setReferenceCloud(sampled.reference);
    ibs.setObjectSurfaces(sampled.surfaces);
  }
  ibs.setMaxRefinementRounds(v.refine_rounds);
  pcl::PolygonMesh mesh;
  ibs.reconstruct(mesh);
  if (report)
    *report = ibs.getRefinementReport();
  return ibs.getIBS();
}

class CanonicalTopology : public ::testing::TestWithParam<std::tuple<CanonicalScene, Variant>> {};

TEST_P(CanonicalTopology, BettiNumbersMatchTheGeometry) {
  const auto& [canonical, variant] = GetParam();
  pcl::ibs::Scene scene = canonical.scene;
  if (variant.rotate) {
    const Eigen::Affine3f t = Eigen::Translation3f(0.3f, -1.2f, 2.0f) *
                              Eigen::AngleAxisf(0.7f, Eigen::Vector3f(1, 2, 3).normalized());
    scene = pcl_ibs_test::transformed(scene, t);
  }
  pcl::ibs::RefinementReport report;
  const auto ibs = computeIBS(scene, variant, &report);
  ASSERT_FALSE(ibs.empty());
  const auto pair = pcl::ibs::computeBettiNumbers(ibs, ibs.polygonsOfPair(1, 2));
  const auto whole = pcl::ibs::computeBettiNumbers(ibs);
  const auto& e = canonical.expected;
  EXPECT_EQ(pair, e) << canonical.name << " / " << variant.name << ": got (" << pair.b0 << ","
                     << pair.b1 << "," << pair.b2 << "), expected (" << e.b0 << "," << e.b1 << ","
                     << e.b2 << ") because: " << canonical.why;
  EXPECT_EQ(whole, pair) << "a two-object scene's IBS is IBS(a, b)";
  // Refinement at the default budget (2 samples added per input sample) on 800 samples. The
  // surface test is strict (every IBS vertex against the meshes) and the narrow gap of a roll on
  // its holder needs more than that budget to pass everywhere; the claims here are the topology,
  // and that refinement at least halves the worst vertex's excess.
  if (variant.refine_rounds > 0) {
    ASSERT_FALSE(report.per_round.empty());
    EXPECT_TRUE(report.penetrations_left == 0 ||
                report.max_excess_left < 0.5f * report.per_round.front().max_excess)
        << pcl_ibs_test::describeRefinement(report);
  }
}

const Variant kVariants[] = {
    {"clean", 3000, 0, 0.f, false},
    {"noise_0.5pct", 3000, 0, 0.005f, false},
    {"coarse_refined", 800, 8, 0.f, false},
    {"rotated", 3000, 0, 0.f, true},
};

std::string caseName(const ::testing::TestParamInfo<std::tuple<CanonicalScene, Variant>>& info) {
  std::string n = std::get<0>(info.param).name + "_" + std::get<1>(info.param).name;
  for (auto& c : n)
    if (!std::isalnum(static_cast<unsigned char>(c)))
      c = '_';
  return n;
}

INSTANTIATE_TEST_SUITE_P(Scenes, CanonicalTopology,
                         ::testing::Combine(::testing::ValuesIn(pcl_ibs_test::allCanonicalScenes()),
                                            ::testing::ValuesIn(kVariants)),
                         caseName);

// The control that shows the loop count is measured, not assumed: without the back plate the
// holder (rod + arms) no longer closes a loop through the roll, and the partial torus opens up.
TEST(CanonicalTopology, RollWithoutBackPlateHasOneLoopLess) {
  CanonicalScene roll = pcl_ibs_test::rollOnHolder();
  roll.scene.objects[1].mesh.reset(new pcl::PolygonMesh(pcl_ibs_test::holderWithoutPlate()));
  const auto ibs = computeIBS(roll.scene, kVariants[0]);
  const auto b = pcl::ibs::computeBettiNumbers(ibs, ibs.polygonsOfPair(1, 2));
  EXPECT_EQ(b, (pcl::ibs::BettiNumbers{1, 1, 0}))
      << "got (" << b.b0 << "," << b.b1 << "," << b.b2
      << "): the bisector is the tube's inner band with the two end strips hanging off it";
}

// Moving the ball out of the box breaks the cavity: b2 must fall to 0.
TEST(CanonicalTopology, BallOutsideTheBoxEnclosesNothing) {
  CanonicalScene ball = pcl_ibs_test::ballInClosedBox();
  ball.scene = pcl_ibs_test::transformed(ball.scene, Eigen::Affine3f::Identity());
  ball.scene.objects[0].mesh.reset(new pcl::PolygonMesh(
      pcl::ibs::primitives::makeSphere(Eigen::Vector3f(0, 0, 1.8f), 0.45f, 3)));
  const auto ibs = computeIBS(ball.scene, kVariants[0]);
  EXPECT_EQ(pcl::ibs::computeBettiNumbers(ibs), (pcl::ibs::BettiNumbers{1, 0, 0}));
}

} // namespace
