// GeometricHashingRegistration recovers a known similarity between two independent samplings of
// a real shape (the Stanford bunny), one of them cut to a part, noisy, with outliers, rotated,
// scaled and moved: the answer is the similarity the test applied, not anything the class says.
#include "registration_fixtures.h"

#include <pcl/ibs/registration/geometric_hashing.h>

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <chrono>
#include <cstdio>

namespace {

using Cloud = pcl::PointCloud<pcl::PointXYZ>;
using Registration = pcl::ibs::GeometricHashingRegistration<pcl::PointXYZ, pcl::PointXYZ>;

using Trial = pcl_ibs_test::BunnyTrial; // the problem: see makeBunnyTrial
using pcl_ibs_test::makeBunnyTrial;
using pcl_ibs_test::placementError;

Registration::Ptr registrationFor(const Trial& trial) {
  return pcl_ibs_test::bunnyHashing(trial);
}

} // namespace

// 20 seeded trials (about 2 s): each a new target sampling, source sampling, cut, outliers and
// similarity. Measured: 20 of 20 recovered, placement error at most 2.5 % of the diameter,
// rotation error median 2.6 and at most 5.9 degrees, scale within 4.3 % (50 of 50 on an earlier
// run of 50 seeds): the stage is coarse by design (6.4.1), distance-field ICP refines it.
// Asserted: 90 % within 3 %.
TEST(GeometricHashing, RecoversRandomSimilaritiesOfPartialNoisyCopiesWithOutliers) {
  const int trials = 20;
  int succeeded = 0;
  double worst_success_error = 0., total_ms = 0.;
  for (int k = 0; k < trials; ++k) {
    const Trial trial = makeBunnyTrial(100 + k);
    auto reg = registrationFor(trial);
    Cloud aligned;
    const auto start = std::chrono::steady_clock::now();
    reg->align(aligned);
    const double ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    total_ms += ms;
    const Eigen::Matrix4f found = reg->getFinalTransformation();
    const double error = placementError(trial, found) / trial.diameter;
    const bool ok = reg->hasConverged() && error < 0.03;
    succeeded += ok;
    if (ok)
      worst_success_error = std::max(worst_success_error, error);
    std::printf("trial %2d: %s placement error %.4f diameters, rotation %.2f deg, scale ratio "
                "%.3f, %zu inliers, %d votes, %zu of %zu source bases rejected early, %.1f ms\n",
                k, reg->hasConverged() ? "converged" : "failed   ", error,
                pcl_ibs_test::rotationErrorDeg(found, trial.truth),
                pcl_ibs_test::scaleOf(found) / pcl_ibs_test::scaleOf(trial.truth),
                reg->getInliers().size(), reg->getMatch().votes, reg->getMatch().rejected_bases,
                reg->getMatch().source_bases, ms);
    // The output cloud is the source moved by the final transformation.
    ASSERT_EQ(aligned.size(), trial.source->size());
    EXPECT_LT(
        ((found * (*trial.source)[0].getVector4fMap()).head<3>() - aligned[0].getVector3fMap())
            .norm(),
        1e-4f * trial.diameter);
  }
  std::printf("%d of %d recovered (placement error < 3 %% of the diameter), worst %.4f; mean "
              "%.1f ms per align on 200 target points (hash table included)\n",
              succeeded, trials, worst_success_error, total_ms / trials);
  EXPECT_GE(succeeded, trials * 9 / 10);
}

TEST(GeometricHashing, SameSeedSameResultAndTheTableIsReused) {
  const Trial trial = makeBunnyTrial(7);
  auto reg = registrationFor(trial);
  Cloud aligned;
  const auto t0 = std::chrono::steady_clock::now();
  reg->align(aligned);
  const auto t1 = std::chrono::steady_clock::now();
  ASSERT_TRUE(reg->hasConverged()) << reg->getLastError();
  const Eigen::Matrix4f first = reg->getFinalTransformation();
  reg->align(aligned); // same target: the hash table is kept
  const auto t2 = std::chrono::steady_clock::now();
  EXPECT_TRUE(reg->getFinalTransformation().isApprox(first));
  auto other = registrationFor(trial);
  other->align(aligned);
  EXPECT_TRUE(other->getFinalTransformation().isApprox(first));
  // One table per (target, seed, table parameters): built once, kept while they stay the same,
  // also across seeds (synthesis cycles seeds for every candidate).
  EXPECT_EQ(reg->getHashTableBuilds(), 1u);
  reg->setSeed(8);
  reg->align(aligned);
  EXPECT_EQ(reg->getHashTableBuilds(), 2u);
  reg->setSeed(7);
  reg->align(aligned);
  EXPECT_EQ(reg->getHashTableBuilds(), 2u) << "seed 7's table is kept";
  EXPECT_TRUE(reg->getFinalTransformation().isApprox(first));
  reg->setQuantisation(pcl::ibs::HashQuantisation{});
  reg->align(aligned);
  EXPECT_EQ(reg->getHashTableBuilds(), 3u) << "a table parameter drops the tables";
  reg->setInputTarget(trial.target);
  reg->align(aligned);
  EXPECT_EQ(reg->getHashTableBuilds(), 4u) << "a new target drops the tables";
  EXPECT_TRUE(reg->getFinalTransformation().isApprox(first));
  using ms = std::chrono::duration<double, std::milli>;
  std::printf("200 target points, %zu source points: first align %.1f ms (hash table of %zu "
              "entries built), second %.1f ms (table reused)\n",
              trial.source->size(), ms(t1 - t0).count(), reg->getHashTable().entries(),
              ms(t2 - t1).count());
}

TEST(GeometricHashing, UprightConstraintKeepsOnlyFitsThatKeepTheAxisUp) {
  const Trial trial = makeBunnyTrial(7);
  // An axis of the source and where the true similarity takes it: a constraint that names that
  // image keeps the match; one that asks for an axis 90 degrees away leaves no admissible fit.
  const Eigen::Vector3f axis = Eigen::Vector3f::UnitZ();
  const Eigen::Vector3f image = (trial.truth.topLeftCorner<3, 3>() * axis).normalized();
  Cloud aligned;
  auto right = registrationFor(trial);
  right->setUprightConstraint(axis, image, 10.f);
  right->align(aligned);
  ASSERT_TRUE(right->hasConverged()) << right->getLastError();
  EXPECT_LT(placementError(trial, right->getFinalTransformation()), 0.025 * trial.diameter);
  auto wrong = registrationFor(trial);
  wrong->setUprightConstraint(axis, image.unitOrthogonal(), 10.f);
  wrong->align(aligned);
  EXPECT_FALSE(wrong->hasConverged());
  EXPECT_NE(wrong->getLastError().find("tilt"), std::string::npos) << wrong->getLastError();
}

TEST(GeometricHashing, RejectsEarlyWhenNoFeatureIsCompatible) {
  Trial trial = makeBunnyTrial(3);
  for (auto& f : trial.source_features) // far from every FPFH (whose bins sum to 300)
    for (float& v : f.histogram)
      v += 100.f;
  auto reg = registrationFor(trial);
  Cloud aligned;
  reg->align(aligned);
  EXPECT_FALSE(reg->hasConverged());
  EXPECT_NE(reg->getLastError().find("feature similarity too low"), std::string::npos)
      << reg->getLastError();
  EXPECT_EQ(reg->getMatch().source_bases, 0u); // nothing voted
}

TEST(GeometricHashing, BadInputFailsCleanly) {
  const Trial trial = makeBunnyTrial(5);
  Cloud aligned;
  { // no target: Registration::initCompute refuses (PCL_ERROR)
    Registration reg;
    reg.setInputSource(trial.source);
    reg.align(aligned);
    EXPECT_FALSE(reg.hasConverged());
  }
  { // fewer than 3 points
    auto two = pcl::make_shared<Cloud>();
    two->push_back((*trial.source)[0]);
    two->push_back((*trial.source)[1]);
    Registration reg;
    reg.setInputSource(two);
    reg.setInputTarget(trial.target);
    reg.align(aligned);
    EXPECT_FALSE(reg.hasConverged());
    EXPECT_NE(reg.getLastError().find("at least 3"), std::string::npos) << reg.getLastError();
  }
  { // features for one side only
    Registration reg;
    reg.setInputSource(trial.source);
    reg.setInputTarget(trial.target);
    reg.setSourceFeatures(trial.source_features);
    reg.align(aligned);
    EXPECT_FALSE(reg.hasConverged());
    EXPECT_NE(reg.getLastError().find("one side"), std::string::npos) << reg.getLastError();
  }
  { // as many features as the other cloud's points
    auto reg = registrationFor(trial);
    reg->setSourceFeatures(trial.target_features);
    reg->align(aligned);
    EXPECT_FALSE(reg->hasConverged());
    EXPECT_NE(reg->getLastError().find("do not match"), std::string::npos) << reg->getLastError();
  }
}

TEST(GeometricHashing, TheGuessIsTheFirstHypothesis) {
  // No source basis at all (setMaximumIterations(0)): with the identity nothing is voted and
  // align fails; with a guess near the truth the guess, refined, is the match.
  const Trial trial = makeBunnyTrial(11);
  auto reg = registrationFor(trial);
  reg->setMaximumIterations(0);
  Cloud aligned;
  reg->align(aligned);
  EXPECT_FALSE(reg->hasConverged());
  EXPECT_EQ(reg->getMatch().source_bases, 0u);
  const Eigen::Affine3f off(Eigen::AngleAxisf(0.05f, Eigen::Vector3f::UnitZ()));
  const Eigen::Matrix4f guess = trial.truth * off.matrix();
  reg->align(aligned, guess);
  ASSERT_TRUE(reg->hasConverged()) << reg->getLastError();
  EXPECT_TRUE(reg->getMatch().from_guess);
  EXPECT_LT(placementError(trial, reg->getFinalTransformation()),
            placementError(trial, guess) / 2.0);
  EXPECT_LT(placementError(trial, reg->getFinalTransformation()), 0.02 * trial.diameter);
}
