// GeometricHashingRegistration recovers a known similarity between two independent samplings of
// a real shape (the Stanford bunny), one of them cut to a part, noisy, with outliers, rotated,
// scaled and moved: the answer is the similarity the test applied, not anything the class says.
#include "registration_fixtures.h"

#include <pcl/common/transforms.h>
#include <pcl/features/fpfh.h>
#include <pcl/ibs/registration/geometric_hashing.h>
#include <pcl/search/kdtree.h>

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <random>
#include <vector>

namespace {

using pcl_ibs_test::bunnyMesh;
using Cloud = pcl::PointCloud<pcl::PointXYZ>;
using Features = pcl::PointCloud<pcl::FPFHSignature33>;
using Registration = pcl::ibs::GeometricHashingRegistration<pcl::PointXYZ, pcl::PointXYZ>;

/** A dense sampling of the bunny with normals, the surface FPFH is computed on. */
const pcl::PointCloud<pcl::PointNormal>::ConstPtr& denseBunny() {
  static const pcl::PointCloud<pcl::PointNormal>::ConstPtr dense(
      new pcl::PointCloud<pcl::PointNormal>(
          pcl_ibs_test::sampleWithNormals(bunnyMesh(), 4000, 99)));
  return dense;
}

/** FPFH of the dense surface, computed once. */
const Features& denseFPFH() {
  static const Features features = [] {
    pcl::FPFHEstimation<pcl::PointNormal, pcl::PointNormal, pcl::FPFHSignature33> fpfh;
    fpfh.setInputCloud(denseBunny());
    fpfh.setInputNormals(denseBunny());
    fpfh.setSearchMethod(pcl::make_shared<pcl::search::KdTree<pcl::PointNormal>>());
    fpfh.setRadiusSearch(0.1f * pcl_ibs_test::diameterOf(*denseBunny()));
    Features out;
    fpfh.compute(out);
    return out;
  }();
  return features;
}

/** The feature at each of `at` (points in the bunny's own frame): the FPFH of the nearest dense
 * surface point, the same function of the position on the shape for both clouds, as the SCF of
 * a point is a function of its position relative to the object. */
Features fpfhAt(const pcl::PointCloud<pcl::PointNormal>& at) {
  static const auto tree = [] {
    auto t = pcl::make_shared<pcl::search::KdTree<pcl::PointNormal>>();
    t->setInputCloud(denseBunny());
    return t;
  }();
  Features out;
  pcl::Indices nn;
  std::vector<float> sqr;
  for (const auto& p : at) {
    tree->nearestKSearch(p, 1, nn, sqr);
    out.push_back(denseFPFH()[nn[0]]);
  }
  return out;
}

Cloud::Ptr xyzOf(const pcl::PointCloud<pcl::PointNormal>& in) {
  auto out = pcl::make_shared<Cloud>();
  pcl::copyPointCloud(in, *out);
  return out;
}

struct Trial {
  Cloud::Ptr source, target;
  Features source_features, target_features;
  Eigen::Matrix4f truth;       ///< source -> target
  std::size_t true_points = 0; ///< source points from the surface (the rest are outliers)
  float diameter = 0.f;        ///< of the target
};

/**
 * Target: ~200 points on the bunny. Source: an independent ~220-point sampling cut to the 70 %
 * of points below a random plane through the bunny, with 0.3 %-of-diameter noise and 20 %
 * outliers (uniform in the bounding box, carrying the features of random surface points), then
 * moved by a random similarity (scale 0.5-2).
 */
Trial makeTrial(unsigned seed) {
  std::mt19937 rng(seed);
  Trial trial;
  const auto target = pcl_ibs_test::sampleWithNormals(bunnyMesh(), 200, 2 * seed + 1);
  const auto all = pcl_ibs_test::sampleWithNormals(bunnyMesh(), 220, 2 * seed + 2);
  const float diameter = pcl_ibs_test::diameterOf(target);
  trial.target = xyzOf(target);
  trial.diameter = diameter;
  trial.target_features = fpfhAt(target);

  std::normal_distribution<float> gauss;
  const std::vector<bool> part_of = pcl_ibs_test::belowRandomPlane(all, 0.7f, rng);
  pcl::PointCloud<pcl::PointNormal> part, feature_points;
  for (std::size_t i = 0; i < all.size(); ++i)
    if (part_of[i]) {
      auto p = all[i];
      feature_points.push_back(p);
      p.getVector3fMap() += 0.003f * diameter * Eigen::Vector3f(gauss(rng), gauss(rng), gauss(rng));
      part.push_back(p);
    }
  trial.true_points = part.size();
  Eigen::AlignedBox3f box;
  for (const auto& p : target)
    box.extend(p.getVector3fMap());
  std::uniform_real_distribution<float> unit(0.f, 1.f);
  std::uniform_int_distribution<std::size_t> any_point(0, denseBunny()->size() - 1);
  const std::size_t outliers = part.size() / 4; // 20 % of the source
  for (std::size_t i = 0; i < outliers; ++i) {
    pcl::PointNormal p;
    p.getVector3fMap() =
        box.min() + box.sizes().cwiseProduct(Eigen::Vector3f(unit(rng), unit(rng), unit(rng)));
    part.push_back(p);
    feature_points.push_back((*denseBunny())[any_point(rng)]);
  }
  trial.source_features = fpfhAt(feature_points);

  const Eigen::Matrix4f move = pcl_ibs_test::randomSimilarity(rng, 0.5f, 2.f, diameter);
  trial.source = xyzOf(part);
  pcl::transformPointCloud(*trial.source, *trial.source, move);
  trial.truth = move.inverse();
  return trial;
}

/** Placement error over the source's surface points (target units). */
double placementError(const Trial& trial, const Eigen::Matrix4f& found) {
  return pcl_ibs_test::placementRms(*trial.source, trial.true_points, found, trial.truth);
}

Registration::Ptr registrationFor(const Trial& trial) {
  auto reg = pcl::make_shared<Registration>();
  reg->setInputSource(trial.source);
  reg->setInputTarget(trial.target);
  reg->setSourceFeatures(trial.source_features);
  reg->setTargetFeatures(trial.target_features);
  // FPFH distances measured on these clouds: corresponding points median 12, 90 % under 28;
  // random pairs median 40.
  reg->setFeatureDistanceThreshold(25.f);
  reg->setSeed(7);
  return reg;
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
    const Trial trial = makeTrial(100 + k);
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
  const Trial trial = makeTrial(7);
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
  using ms = std::chrono::duration<double, std::milli>;
  std::printf("200 target points, %zu source points: first align %.1f ms (hash table of %zu "
              "entries built), second %.1f ms (table reused)\n",
              trial.source->size(), ms(t1 - t0).count(), reg->getHashTable().entries(),
              ms(t2 - t1).count());
}

TEST(GeometricHashing, RejectsEarlyWhenNoFeatureIsCompatible) {
  Trial trial = makeTrial(3);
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
  const Trial trial = makeTrial(5);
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
