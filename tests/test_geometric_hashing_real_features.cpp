// GeometricHashingRegistration on the features a user has (issue 22): FPFH computed on each cloud
// itself (view_trials.h: a partial, noisy scan with outliers, voxel-filtered, normals and FPFH by
// PCL's OMP estimators) against a sampling of the model, answer known. What it claims is
// geometric: the similarity found against the one the problem applied.
//
// Asserted: recognition from the features alone (seeded recognition, setUpForFeaturesOfEachCloud)
// at scale 1, and the refinement of a guess that is itself outside the success bounds, at scale
// 1 and 0.5-2.
#include "registration_fixtures.h"
#include "view_trials.h"

#include <pcl/ibs/registration/geometric_hashing.h>
#include <pcl/ibs/registration/hashing_presets.h>

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>

#include <cstdio>
#include <random>

namespace {

using Point = pcl::PointNormal;
using Registration = pcl::ibs::GeometricHashingRegistration<Point, Point>;

/** The truth moved off: rotated by `degrees` about a random axis through the seen part,
 * scaled by `scale` and shifted by `shift` target leaves. */
Eigen::Matrix4f perturbed(const pcl_ibs_test::ViewTrial& trial, float degrees, float scale,
                          float shift, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<float> gauss;
  const Eigen::Vector3f axis = Eigen::Vector3f(gauss(rng), gauss(rng), gauss(rng)).normalized();
  const Eigen::Vector3f direction =
      Eigen::Vector3f(gauss(rng), gauss(rng), gauss(rng)).normalized();
  Eigen::Affine3f off =
      Eigen::Translation3f(trial.seen_centroid + shift * trial.target.leaf * direction) *
      Eigen::AngleAxisf(degrees * static_cast<float>(M_PI / 180.0), axis) * Eigen::Scaling(scale) *
      Eigen::Translation3f(-trial.seen_centroid);
  return off.matrix() * trial.truth;
}

/** Aligns the trial's scan with `reg` (its clouds, features and settings already given), prints
 * the errors under `label` and says whether it succeeded (PoseError::success). */
bool recovered(Registration& reg, const pcl_ibs_test::ViewTrial& trial, int label) {
  pcl::PointCloud<Point> aligned;
  reg.align(aligned);
  const auto e = pcl_ibs_test::poseError(trial, reg.getFinalTransformation());
  std::printf("problem %d: %s rotation %.2f deg, scale ratio %.3f, centroid %.2f leaves\n", label,
              reg.hasConverged() ? "converged" : "failed   ", e.rotation_deg, e.scale_ratio,
              e.translation);
  return reg.hasConverged() && e.success();
}

/** The problem of `seed` on `mesh` at a true scale drawn in 0.5-2, set up with
 * pcl::ibs::setUpForScanToModel and the scale range a user derives from the clouds
 * (scaleRangeFromExtents). */
struct UnknownScaleProblem {
  pcl_ibs_test::ViewTrial trial;
  Registration reg;
  UnknownScaleProblem(const char* mesh, unsigned seed) {
    pcl_ibs_test::ViewTrialOptions options;
    options.min_scale = 0.5f;
    options.max_scale = 2.f;
    trial = pcl_ibs_test::makeViewTrial(pcl_ibs_test::sharedMesh(mesh), seed, options);
    reg.setInputSource(trial.source.points);
    reg.setInputTarget(trial.target.points);
    reg.setSourceFeatures(*trial.source.features);
    reg.setTargetFeatures(*trial.target.features);
    pcl::ibs::setUpForScanToModel(reg);
    const auto [lo, hi] =
        pcl::ibs::scaleRangeFromExtents(*trial.source.points, *trial.target.points);
    reg.setScaleRange(lo, hi);
    reg.setSeed(7);
  }
};

} // namespace

// 6 problems on the bunny at scale 1 (seeds the benchmark does not use). Success as in
// bench_registration_real: rotation within 10 degrees, scale within 5 %, the seen part's centroid
// within 2 voxels. Measured: 5 of 6 here (the sixth 10.2 degrees off), 19 of 20 on the
// benchmark's bunny problems. Asserted: 4 of 6; the table's recognition gets 0-3 of those 20, and
// a registration that returned the identity or a wrong scale would get none.
TEST(GeometricHashingRealFeatures, RecognisesPartialScansFromFeaturesComputedOnEachCloud) {
  int succeeded = 0;
  for (int k = 0; k < 6; ++k) {
    const auto trial = pcl_ibs_test::makeViewTrial(
        pcl_ibs_test::sharedMesh("classic/stanford-bunny.obj"), 950 + k);
    Registration reg;
    reg.setInputSource(trial.source.points);
    reg.setInputTarget(trial.target.points);
    reg.setSourceFeatures(*trial.source.features);
    reg.setTargetFeatures(*trial.target.features);
    reg.setScaleRange(0.95f, 1.05f); // the user knows both clouds are in one unit
    reg.setSeed(7);
    pcl_ibs_test::setUpForFeaturesOfEachCloud(reg);
    succeeded += recovered(reg, trial, k);
  }
  EXPECT_GE(succeeded, 4);
}

// 6 problems on the bunny (3 at scale 1, 3 at scale 0.5-2), seeds never used while tuning the
// benchmark's settings. Measured: 5 of 6 (rotation errors 1.7-8.5 degrees, one scale 5.7 % off).
// Asserted: 5 of 6; the
// guess alone fails every one (12 degrees, 8 % of scale), so a refinement that did nothing, or
// drifted, fails the test.
TEST(GeometricHashingRealFeatures, RefinesAGuessOnFeaturesComputedOnEachCloud) {
  int succeeded = 0, trials = 0;
  for (int k = 0; k < 6; ++k) {
    pcl_ibs_test::ViewTrialOptions options;
    if (k >= 3) {
      options.min_scale = 0.5f;
      options.max_scale = 2.f;
    }
    const auto trial = pcl_ibs_test::makeViewTrial(
        pcl_ibs_test::sharedMesh("classic/stanford-bunny.obj"), 900 + k, options);
    const Eigen::Matrix4f guess = perturbed(trial, 12.f, 1.08f, 3.f, 77 + k);
    ASSERT_FALSE(pcl_ibs_test::poseError(trial, guess).success());
    Registration reg;
    reg.setInputSource(trial.source.points);
    reg.setInputTarget(trial.target.points);
    reg.setSourceFeatures(*trial.source.features);
    reg.setTargetFeatures(*trial.target.features);
    reg.setFeatureNeighbours(10);
    reg.setFeatureGatedVerification(false);
    reg.setScaleRange(0.25f, 4.f);
    reg.setMaximumIterations(0); // the guess alone: what is claimed is its refinement
    pcl::PointCloud<Point> aligned;
    reg.align(aligned, guess);
    const auto e = pcl_ibs_test::poseError(trial, reg.getFinalTransformation());
    std::printf("problem %d: %s rotation %.2f deg, scale ratio %.3f, centroid %.2f leaves, %zu "
                "inliers of %zu\n",
                k, reg.hasConverged() ? "converged" : "failed   ", e.rotation_deg, e.scale_ratio,
                e.translation, reg.getInliers().size(), trial.source.points->size());
    succeeded += reg.hasConverged() && e.success();
    ++trials;
  }
  EXPECT_GE(succeeded, 5) << succeeded << " of " << trials;
}

// Oriented-pair recognition (pcl::ibs::setUpForScanToModel) at an unknown scale, the range told
// by pcl::ibs::scaleRangeFromExtents: 4 bunny and 4 teapot problems at scale 0.5-2 (seeds
// 970-973, used neither while choosing the settings, 6000-6007 and 5000-5019, nor for the
// held-out table, 7000-7019). Measured: 8 of 8 (within 3.8 degrees and 2.5 % of scale); without
// the preset's half turns (setTurnedFits(0)) 6 of 8, the two teapot failures 180-degree turns
// about its axis. Asserted: 8 of 8. Seeded triangles with a blind scale range (0.25-4), an
// earlier setting, recovered 11 and 6 of the benchmark's 20 bunny and teapot problems.
TEST(GeometricHashingRealFeatures, RecognisesScansOfUnknownScaleFromOrientedPairs) {
  int succeeded = 0, trials = 0;
  for (const char* mesh : {"classic/stanford-bunny.obj", "classic/teapot.obj"})
    for (unsigned k = 0; k < 4; ++k) {
      UnknownScaleProblem problem(mesh, 970 + k);
      succeeded += recovered(problem.reg, problem.trial, trials++);
    }
  EXPECT_GE(succeeded, 8) << succeeded << " of " << trials;
}

// Oriented pairs need normals: with a point type without them align() fails with one clear
// error instead of matching on garbage.
TEST(GeometricHashingRealFeatures, OrientedPairsWithoutNormalsFailCleanly) {
  const auto trial =
      pcl_ibs_test::makeViewTrial(pcl_ibs_test::sharedMesh("classic/stanford-bunny.obj"), 980);
  const auto xyz = [](const pcl::PointCloud<Point>& cloud) {
    auto out = pcl::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
    for (const auto& p : cloud)
      out->push_back(pcl::PointXYZ(p.x, p.y, p.z));
    return out;
  };
  pcl::ibs::GeometricHashingRegistration<pcl::PointXYZ, pcl::PointXYZ> reg;
  reg.setInputSource(xyz(*trial.source.points));
  reg.setInputTarget(xyz(*trial.target.points));
  reg.setSourceFeatures(*trial.source.features);
  reg.setTargetFeatures(*trial.target.features);
  pcl::ibs::setUpForScanToModel(reg);
  pcl::PointCloud<pcl::PointXYZ> aligned;
  reg.align(aligned);
  EXPECT_FALSE(reg.hasConverged());
  EXPECT_NE(reg.getLastError().find("normal"), std::string::npos) << reg.getLastError();
}

// The normals' signs need not agree (setPairUnsignedNormals, in setUpForScanToModel): 3 bunny
// problems at scale 1 (seeds 990-992, used nowhere else) with the normal of every other model
// point reversed after the features were computed, as a model whose normals were oriented by a
// rule its shape breaks has them. The pairs' angles then agree for the true pose only if the
// reversed signs are tried. Asserted: all 3 recovered (rotation within 10 degrees, scale 5 %,
// centroid 2 voxels).
TEST(GeometricHashingRealFeatures, OrientedPairsIgnoreTheSignsOfNormals) {
  int succeeded = 0;
  for (int k = 0; k < 3; ++k) {
    auto trial = pcl_ibs_test::makeViewTrial(pcl_ibs_test::sharedMesh("classic/stanford-bunny.obj"),
                                             990 + k);
    auto flipped = pcl::make_shared<pcl::PointCloud<Point>>(*trial.target.points);
    for (std::size_t i = 0; i < flipped->size(); i += 2)
      (*flipped)[i].getNormalVector3fMap() *= -1.f;
    Registration reg;
    reg.setInputSource(trial.source.points);
    reg.setInputTarget(flipped);
    reg.setSourceFeatures(*trial.source.features);
    reg.setTargetFeatures(*trial.target.features);
    pcl::ibs::setUpForScanToModel(reg);
    ASSERT_TRUE(reg.getPairUnsignedNormals());
    reg.setScaleRange(0.95f, 1.05f);
    reg.setSeed(7);
    succeeded += recovered(reg, trial, k);
  }
  EXPECT_EQ(succeeded, 3);
}

// The scale of a noisy scan, refined from the true pose: least squares from the scan onto the
// model (Umeyama with scaling on nearest pairs) has the scan's noise in its regressor and shrinks
// it (measured on these 4 chair problems, seeds 960-963, used nowhere else: 0.965-0.979 of the
// true scale with setReverseRefinement(0), 3 of 4 outside the bound below); the reverse polish of
// setUpForScanToModel regresses the model's points onto the scan's (measured: 0.989-1.000). The
// truth is the guess and no hypothesis is voted (setMaximumIterations(0)), so what is asserted
// is the refinement alone: the scale within 2 % of the true one and the rotation within 3
// degrees on all 4.
TEST(GeometricHashingRealFeatures, RefinementKeepsTheScaleOfANoisyScan) {
  for (unsigned k = 0; k < 4; ++k) {
    UnknownScaleProblem problem("furniture/chair.obj", 960 + k);
    problem.reg.setMaximumIterations(0); // the truth alone
    ASSERT_GT(problem.reg.getReverseRefinement(), 0);
    pcl::PointCloud<Point> aligned;
    problem.reg.align(aligned, problem.trial.truth);
    ASSERT_TRUE(problem.reg.hasConverged()) << problem.reg.getLastError();
    const auto e = pcl_ibs_test::poseError(problem.trial, problem.reg.getFinalTransformation());
    std::printf("problem %u: rotation %.2f deg, scale ratio %.4f\n", k, e.rotation_deg,
                e.scale_ratio);
    EXPECT_NEAR(e.scale_ratio, 1.0, 0.02) << "problem " << k;
    EXPECT_LE(e.rotation_deg, 3.0) << "problem " << k;
  }
}

// Recognition of the chair at an unknown scale (setUpForScanToModel with its distinct poses and
// reverse polish): 4 problems at scale 0.5-2, seeds 964-967, used nowhere else. Success as in
// bench_registration_real (10 degrees, 5 % of scale, 2 voxels). Measured: 3 of 4 (the fourth a
// half turn, 179 degrees; with a 16-times shortlist, not kept, 4 of 4). Asserted: 3 of 4; a
// registration that returned the identity, a wrong turn or the one-way refinement's shrunk
// scale on most of them would not pass.
TEST(GeometricHashingRealFeatures, RecognisesChairScansOfUnknownScale) {
  int succeeded = 0;
  for (unsigned k = 0; k < 4; ++k) {
    UnknownScaleProblem problem("furniture/chair.obj", 964 + k);
    succeeded += recovered(problem.reg, problem.trial, static_cast<int>(k));
  }
  EXPECT_GE(succeeded, 3);
}

// A chair nearly maps onto itself under a half turn about an axis in its mirror plane between
// the seat and the back (none of its principal axes: measured on the benchmark's chair problems
// at scale 1, seeds 7000-7019, the wrong fits' turns were 179-180 degrees about axes 89-90
// degrees from the model's middle principal axis and 26-27 or 61 degrees from its first). Given
// as the only hypothesis (setMaximumIterations(0)) the truth turned so, about both such axes
// through the model's centroid (8 guesses on 4 problems at scale 0.5-2, seeds 968-971, used
// nowhere else), the preset with the target's own near-symmetries verified
// (setSymmetryTurns(4)) must bring more of them back within the benchmark's success bounds than
// the preset without. Measured: 4 of 8 with, 0 of 8 without (each problem's other axis stays a
// half turn: only one of the two is the seat-back swap). Asserted: at least 3 of 8 with and more
// than without; a verification that ignored the near-symmetries would bring back none.
TEST(GeometricHashingRealFeatures, HalfTurnedChairGuessesComeBackAboutTheChairsNearSymmetry) {
  int with = 0, without = 0;
  for (unsigned k = 0; k < 4; ++k) {
    UnknownScaleProblem problem("furniture/chair.obj", 968 + k);
    const auto& target = *problem.trial.target.points;
    Eigen::Vector3f c = Eigen::Vector3f::Zero();
    for (const auto& p : target)
      c += p.getVector3fMap();
    c /= static_cast<float>(target.size());
    Eigen::Matrix3f cov = Eigen::Matrix3f::Zero();
    for (const auto& p : target)
      cov += (p.getVector3fMap() - c) * (p.getVector3fMap() - c).transpose();
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3f> axes(cov);
    const float angle = 26.5f * static_cast<float>(M_PI / 180.0);
    for (const float side : {1.f, -1.f}) {
      const Eigen::Vector3f a = (std::cos(angle) * axes.eigenvectors().col(0) +
                                 side * std::sin(angle) * axes.eigenvectors().col(2))
                                    .normalized();
      const Eigen::Affine3f turn = Eigen::Translation3f(c) *
                                   Eigen::AngleAxisf(static_cast<float>(M_PI), a) *
                                   Eigen::Translation3f(-c);
      const Eigen::Matrix4f guess = turn.matrix() * problem.trial.truth;
      for (const std::size_t symmetries : {std::size_t(0), std::size_t(4)}) {
        problem.reg.setMaximumIterations(0); // the guess alone
        problem.reg.setSymmetryTurns(symmetries);
        pcl::PointCloud<Point> aligned;
        problem.reg.align(aligned, guess);
        const auto e = pcl_ibs_test::poseError(problem.trial, problem.reg.getFinalTransformation());
        const bool ok = problem.reg.hasConverged() && e.success();
        std::printf("problem %u side %+.0f symmetries %zu: rotation %.1f deg, scale ratio %.3f\n",
                    k, side, symmetries, e.rotation_deg, e.scale_ratio);
        (symmetries > 0 ? with : without) += ok;
      }
    }
  }
  std::printf("within bounds: %d of 8 with the near-symmetries, %d of 8 without\n", with, without);
  EXPECT_GE(with, 3);
  EXPECT_GT(with, without);
}

// The target's near-symmetries depend on the model alone (setUpForScanToModel verifies the best
// fits composed with 4 of them): a second align() against the same model does not search them
// again and gives the transformation a registration object that searched afresh gives; a new
// target (setInputTarget, even of the same points) searches again. Seed 972, used nowhere else.
TEST(GeometricHashingRealFeatures, NearSymmetriesAreSearchedOncePerModel) {
  UnknownScaleProblem kept("furniture/chair.obj", 972), fresh("furniture/chair.obj", 972);
  ASSERT_GT(kept.reg.getSymmetryTurns(), 0u);
  ASSERT_GT(kept.reg.getTurnedFits(), 0u);
  pcl::PointCloud<Point> aligned;
  kept.reg.align(aligned);
  ASSERT_TRUE(kept.reg.hasConverged()) << kept.reg.getLastError();
  EXPECT_EQ(kept.reg.getSymmetrySearches(), 1u);
  kept.reg.align(aligned);
  EXPECT_EQ(kept.reg.getSymmetrySearches(), 1u) << "the second align searched again";
  fresh.reg.align(aligned);
  ASSERT_TRUE(fresh.reg.hasConverged()) << fresh.reg.getLastError();
  EXPECT_EQ(fresh.reg.getSymmetrySearches(), 1u);
  EXPECT_TRUE(kept.reg.getFinalTransformation().isApprox(fresh.reg.getFinalTransformation(), 1e-6f))
      << "kept:\n"
      << kept.reg.getFinalTransformation() << "\nfresh:\n"
      << fresh.reg.getFinalTransformation();
  kept.reg.setInputTarget(kept.trial.target.points);
  kept.reg.align(aligned);
  EXPECT_EQ(kept.reg.getSymmetrySearches(), 2u) << "a new target keeps the old one's symmetries";
}
