// DistanceFieldICP brings points that should keep known distances from an object (the Stanford
// bunny) back to the pose where they do, from a perturbed guess: the answer is the pose the test
// built the points in, not anything the class says.
#include "registration_fixtures.h"

#include <pcl/common/transforms.h>
#include <pcl/ibs/object_surface.h>
#include <pcl/ibs/registration/axis_similarity.h>
#include <pcl/ibs/registration/distance_field_icp.h>

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <limits>
#include <random>
#include <vector>

namespace {

using pcl_ibs_test::bunnyMesh;
using Cloud = pcl::PointCloud<pcl::PointXYZ>;
using ICP = pcl::ibs::DistanceFieldICP<pcl::PointXYZ, pcl::PointXYZ>;

using pcl_ibs_test::bunnySurface;
using Trial = pcl_ibs_test::DistanceTrial; // the problem: see makeDistanceTrial
using pcl_ibs_test::placementError;
Trial makeTrial(unsigned seed, float max_deg, float max_shift, float outlier_fraction) {
  return pcl_ibs_test::makeDistanceTrial(seed, max_deg, max_shift, outlier_fraction);
}

struct Outcome {
  int succeeded = 0;
  double worst = 0., start_worst = 0., ms = 0.;
};

/** Trials with one registration, as a user refines many poses against one object (the field,
 * exact or gridded, is built once for the target). */
Outcome runTrials(ICP& icp, int trials, float max_deg, float max_shift, float outliers,
                  double bound, int first_trial = 0) {
  Outcome out;
  for (int k = first_trial; k < first_trial + trials; ++k) {
    const Trial trial = makeTrial(200 + k, max_deg, max_shift, outliers);
    icp.setInputSource(trial.source);
    icp.setOriginalDistances(trial.original);
    Cloud aligned;
    const auto start = std::chrono::steady_clock::now();
    icp.align(aligned, trial.guess);
    out.ms +=
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    const double before = placementError(trial, trial.guess);
    const double after = placementError(trial, icp.getFinalTransformation());
    std::printf("  trial %2d: placement error %.4f -> %.5f diameters, %d iterations, mean "
                "distance error %.5f diameters\n",
                k, before, after, icp.getIterations(),
                icp.getMeanDistanceError() / pcl_ibs_test::scaleOf(trial.truth) / trial.diameter);
    const bool ok = icp.hasConverged() && after < bound;
    out.succeeded += ok;
    out.start_worst = std::max(out.start_worst, before);
    if (ok)
      out.worst = std::max(out.worst, after);
  }
  out.ms /= trials;
  return out;
}

} // namespace

TEST(DistanceFieldICP, ConvergesBackFromAPerturbedSimilarity) {
  ICP icp;
  icp.setInputTargetMesh(bunnyMesh());
  const Outcome o = runTrials(icp, 20, 15.f, 0.05f, 0.f, 0.001);
  std::printf("exact distances: %d of 20 within 0.1 %% of the diameter (worst %.5f, from up to "
              "%.3f), %.1f ms per align\n",
              o.succeeded, o.worst, o.start_worst, o.ms);
  EXPECT_GE(o.succeeded, 18);
}

// Exact queries or a grid: the grid costs its nodes' exact queries once (48 cells: about 90 000
// nodes), then each query is a trilinear lookup. Both timings are printed; the test asserts only
// that the grid converges too (to within its interpolation error).
TEST(DistanceFieldICP, GridFieldConvergesAsWell) {
  ICP icp;
  icp.setInputTargetMesh(bunnyMesh());
  icp.setGridResolution(48);
  const auto start = std::chrono::steady_clock::now();
  const Outcome first = runTrials(icp, 1, 15.f, 0.05f, 0.f, 0.005, 0);
  const double build_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  ASSERT_TRUE(icp.getDistanceField() && icp.getDistanceField()->hasGrid());
  const Outcome o = runTrials(icp, 10, 15.f, 0.05f, 0.f, 0.005, 1);
  std::printf("48-cell grid: %d of 10 within 0.5 %% of the diameter (worst %.5f), %.1f ms per "
              "align after a first align of %.0f ms (grid included)\n",
              o.succeeded, o.worst, o.ms, build_ms);
  EXPECT_EQ(first.succeeded, 1);
  EXPECT_GE(o.succeeded, 9);
}

TEST(DistanceFieldICP, PointCloudTargetAndOutliers) {
  // The object as 5000 points: distances to the nearest point are off by up to about half the
  // spacing, and 10 % of the feature points carry wrong distances.
  auto points = pcl::make_shared<Cloud>();
  pcl::copyPointCloud(pcl_ibs_test::sampleWithNormals(bunnyMesh(), 5000, 5), *points);
  ICP icp;
  icp.setInputTarget(points);
  const Outcome o = runTrials(icp, 10, 15.f, 0.05f, 0.1f, 0.01);
  std::printf("point target, 10 %% outliers: %d of 10 within 1 %% of the diameter (worst %.5f)\n",
              o.succeeded, o.worst);
  EXPECT_GE(o.succeeded, 9);
}

TEST(DistanceFieldICP, FitnessIsTheDistanceDifferenceOfTheFinalPose) {
  const Trial trial = makeTrial(3, 10.f, 0.03f, 0.f);
  auto icp = pcl::make_shared<ICP>();
  icp->setInputSource(trial.source);
  icp->setInputTargetMesh(bunnyMesh());
  icp->setOriginalDistances(trial.original);
  Cloud aligned;
  icp->align(aligned, trial.guess);
  ASSERT_TRUE(icp->hasConverged()) << icp->getLastError();
  // Recompute eq. 6.2 independently from the output cloud and the exact surface.
  const double s = pcl_ibs_test::scaleOf(icp->getFinalTransformation());
  double diff = 0.;
  for (std::size_t i = 0; i < aligned.size(); ++i)
    diff += std::abs(bunnySurface().nearest(aligned[i].getVector3fMap()).distance -
                     s * trial.original[i]);
  EXPECT_NEAR(icp->getDistanceFieldError(), diff, 1e-3 * diff + 1e-6);
  EXPECT_NE(icp->getStopReason(), ICP::StopReason::FAILED);
}

TEST(DistanceFieldICP, TransformationEpsilonStopsOnASmallChange) {
  // PCL's meaning: stop when the change of the transform between two iterations moves less
  // than sqrt(epsilon) (and turns less than the rotation epsilon allows).
  const Trial trial = makeTrial(6, 10.f, 0.03f, 0.f);
  ICP icp;
  icp.setInputTargetMesh(bunnyMesh());
  icp.setInputSource(trial.source);
  icp.setOriginalDistances(trial.original);
  Cloud aligned;
  icp.align(aligned, trial.guess);
  ASSERT_TRUE(icp.hasConverged());
  const int full = icp.getIterations();
  const Eigen::Matrix4f full_pose = icp.getFinalTransformation();
  icp.setTransformationEpsilon(1e6 * trial.diameter * trial.diameter); // any step is small
  icp.setTransformationRotationEpsilon(1e-9); // cosine > 0: any turn under 90 degrees
  icp.align(aligned, trial.guess);
  EXPECT_EQ(icp.getIterations(), 1);
  EXPECT_EQ(icp.getStopReason(), ICP::StopReason::SMALL_TRANSFORMATION);
  icp.setTransformationEpsilon(1e-4 * trial.diameter * trial.diameter); // a step of 1 %
  icp.setTransformationRotationEpsilon(0.0);                            // PCL's 0.99999
  icp.align(aligned, trial.guess);
  std::printf("iterations: %d without epsilon, %d with a 1 %%-of-diameter epsilon\n", full,
              icp.getIterations());
  EXPECT_GT(icp.getIterations(), 1);
  EXPECT_LT(icp.getIterations(), full);
  EXPECT_LT(placementError(trial, icp.getFinalTransformation()),
            placementError(trial, full_pose) + 0.02);
}

TEST(DistanceFieldICP, EstimateScaleCorrectsAGuessWhoseScaleIsOff) {
  // The true pose scaled by 1.15 about the object's centre: a rigid refinement keeps the wrong
  // scale; with setEstimateScale the final scale comes back to the truth's.
  int corrected = 0;
  for (unsigned k = 0; k < 5; ++k) {
    Trial trial = makeTrial(300 + k, 0.f, 0.f, 0.f);
    const Eigen::Vector3f centre = bunnySurface().bounds().center();
    const Eigen::Affine3f grow =
        Eigen::Translation3f(centre) * Eigen::Scaling(1.15f) * Eigen::Translation3f(-centre);
    trial.guess = grow.matrix() * trial.truth;
    const double truth_scale = pcl_ibs_test::scaleOf(trial.truth);
    Cloud aligned;
    ICP rigid, scaled;
    for (ICP* icp : {&rigid, &scaled}) {
      icp->setInputTargetMesh(bunnyMesh());
      icp->setInputSource(trial.source);
      icp->setOriginalDistances(trial.original);
    }
    scaled.setEstimateScale(true);
    rigid.align(aligned, trial.guess);
    scaled.align(aligned, trial.guess);
    ASSERT_TRUE(rigid.hasConverged() && scaled.hasConverged());
    const double rigid_ratio = pcl_ibs_test::scaleOf(rigid.getFinalTransformation()) / truth_scale;
    const double scaled_ratio =
        pcl_ibs_test::scaleOf(scaled.getFinalTransformation()) / truth_scale;
    std::printf("  trial %u: scale ratio rigid %.4f, estimated %.4f; placement error %.4f -> "
                "%.4f diameters\n",
                k, rigid_ratio, scaled_ratio, placementError(trial, rigid.getFinalTransformation()),
                placementError(trial, scaled.getFinalTransformation()));
    EXPECT_NEAR(rigid_ratio, 1.15, 1e-3); // rigid: the guess's scale, untouched
    corrected += std::abs(scaled_ratio - 1.0) < 0.02 &&
                 placementError(trial, scaled.getFinalTransformation()) < 0.01;
  }
  EXPECT_GE(corrected, 4);
}

TEST(SimilarityAboutAxis, RecoversAKnownTurnScaleAndShift) {
  std::mt19937 rng(11);
  std::normal_distribution<float> gauss;
  for (int k = 0; k < 20; ++k) {
    const Eigen::Vector3f axis = Eigen::Vector3f(gauss(rng), gauss(rng), gauss(rng)).normalized();
    const float angle = 3.f * gauss(rng), scale = 0.5f + 0.1f * std::abs(gauss(rng)) * 10.f;
    Eigen::Affine3f truth = Eigen::Translation3f(gauss(rng), gauss(rng), gauss(rng)) *
                            Eigen::AngleAxisf(angle, axis) * Eigen::Scaling(scale);
    Eigen::Matrix3Xf from = Eigen::Matrix3Xf::Random(3, 50), to(3, 50);
    for (int i = 0; i < 50; ++i)
      to.col(i) = truth * Eigen::Vector3f(from.col(i));
    const Eigen::Matrix4f found = pcl::ibs::similarityAboutAxis(from, to, axis, true);
    EXPECT_LT((found - truth.matrix()).cwiseAbs().maxCoeff(), 1e-4f) << "trial " << k;
    const Eigen::Matrix4f rigid = pcl::ibs::similarityAboutAxis(from, to, axis, false);
    EXPECT_NEAR((rigid.topLeftCorner<3, 3>().determinant()), 1.f, 1e-4f);
  }
  // With noise there is no exact answer: the fit must be the least-squares optimum, which a
  // brute-force scan over the angle (each with its best scale and shift) cannot beat.
  for (int k = 0; k < 5; ++k) {
    const Eigen::Vector3f axis = Eigen::Vector3f(gauss(rng), gauss(rng), gauss(rng)).normalized();
    Eigen::Matrix3Xf from = Eigen::Matrix3Xf::Random(3, 40), to(3, 40);
    const Eigen::Matrix3f truth = 1.3f * Eigen::AngleAxisf(1.f + k, axis).toRotationMatrix();
    for (int i = 0; i < 40; ++i)
      to.col(i) = truth * from.col(i) + 0.2f * Eigen::Vector3f(gauss(rng), gauss(rng), gauss(rng));
    auto cost = [&](const Eigen::Matrix4f& t) -> double {
      return ((t.topLeftCorner<3, 3>() * from).colwise() + t.topRightCorner<3, 1>() - to)
          .squaredNorm();
    };
    const double found = cost(pcl::ibs::similarityAboutAxis(from, to, axis, true));
    double best = std::numeric_limits<double>::infinity();
    const Eigen::Vector3f from_c = from.rowwise().mean(), to_c = to.rowwise().mean();
    const Eigen::Matrix3Xf p = from.colwise() - from_c, q = to.colwise() - to_c;
    for (int step = 0; step < 3600; ++step) {
      const Eigen::Matrix3f r =
          Eigen::AngleAxisf(float(2.0 * M_PI * step / 3600), axis).toRotationMatrix();
      const float c = std::max(0.f, (q.cwiseProduct(r * p)).sum() / p.squaredNorm());
      Eigen::Matrix4f t = Eigen::Matrix4f::Identity();
      t.topLeftCorner<3, 3>() = c * r;
      t.topRightCorner<3, 1>() = to_c - c * r * from_c;
      best = std::min(best, cost(t));
    }
    EXPECT_LE(found, best * (1.0 + 1e-5)) << "trial " << k;
  }
  EXPECT_FALSE(pcl::ibs::similarityAboutAxis(Eigen::Matrix3Xf::Ones(3, 4),
                                             Eigen::Matrix3Xf::Ones(3, 4), Eigen::Vector3f::UnitZ(),
                                             false)
                   .allFinite())
      << "no extent: no turn";
}

TEST(DistanceFieldICP, RotationAxisKeepsTheTiltAndRecoversTheTurnAboutIt) {
  // The truth turned about an axis through the object's centre: refining about that axis only
  // brings it back. Tilted first about a perpendicular axis by 8 degrees, the refinement keeps
  // the tilt exactly (the angle between the axis and the error rotation's image of it), where a
  // free refinement removes it.
  const Eigen::Vector3f centre = bunnySurface().bounds().center();
  auto about = [&](const Eigen::Vector3f& axis, float degrees) {
    const Eigen::Affine3f turn = Eigen::Translation3f(centre) *
                                 Eigen::AngleAxisf(degrees * float(M_PI) / 180.f, axis) *
                                 Eigen::Translation3f(-centre);
    return turn.matrix();
  };
  auto tiltOf = [](const Eigen::Matrix4f& found, const Eigen::Matrix4f& truth,
                   const Eigen::Vector3f& axis) {
    const Eigen::Matrix3f f = found.topLeftCorner<3, 3>() / float(pcl_ibs_test::scaleOf(found));
    const Eigen::Matrix3f t = truth.topLeftCorner<3, 3>() / float(pcl_ibs_test::scaleOf(truth));
    const Eigen::Vector3f image = (f * t.transpose()).transpose() * axis;
    return std::acos(std::clamp(image.normalized().dot(axis), -1.f, 1.f)) * 180.f / float(M_PI);
  };
  int recovered = 0;
  for (unsigned k = 0; k < 5; ++k) {
    Trial trial = makeTrial(400 + k, 0.f, 0.f, 0.f);
    const Eigen::Vector3f axis = Eigen::Vector3f::UnitY(), across = Eigen::Vector3f::UnitX();
    Cloud aligned;
    ICP about_axis, free;
    for (ICP* icp : {&about_axis, &free}) {
      icp->setInputTargetMesh(bunnyMesh());
      icp->setInputSource(trial.source);
      icp->setOriginalDistances(trial.original);
    }
    about_axis.setRotationAxis(axis);
    about_axis.align(aligned, about(axis, 15.f) * trial.truth);
    ASSERT_TRUE(about_axis.hasConverged());
    const double error = placementError(trial, about_axis.getFinalTransformation());
    EXPECT_LT(tiltOf(about_axis.getFinalTransformation(), trial.truth, axis), 0.01f);
    recovered += error < 0.01;

    const Eigen::Matrix4f tilted = about(axis, 15.f) * about(across, 8.f) * trial.truth;
    about_axis.align(aligned, tilted);
    free.align(aligned, tilted);
    ASSERT_TRUE(about_axis.hasConverged() && free.hasConverged());
    const float kept = tiltOf(about_axis.getFinalTransformation(), trial.truth, axis);
    const float freed = tiltOf(free.getFinalTransformation(), trial.truth, axis);
    std::printf("  trial %u: turn of 15 deg -> placement error %.4f diameters; tilt of 8 deg "
                "kept %.4f about the axis, %.4f free\n",
                k, error, kept, freed);
    EXPECT_NEAR(kept, 8.f, 0.01f);
    EXPECT_LT(freed, 1.f);
  }
  EXPECT_GE(recovered, 4);
}

TEST(DistanceFieldICP, BadInputFailsCleanly) {
  const Trial trial = makeTrial(4, 10.f, 0.03f, 0.f);
  Cloud aligned;
  { // no target: Registration::initCompute refuses (PCL_ERROR)
    ICP icp;
    icp.setInputSource(trial.source);
    icp.setOriginalDistances(trial.original);
    icp.align(aligned);
    EXPECT_FALSE(icp.hasConverged());
  }
  { // fewer than 3 points
    auto two = pcl::make_shared<Cloud>();
    two->push_back((*trial.source)[0]);
    two->push_back((*trial.source)[1]);
    ICP icp;
    icp.setInputSource(two);
    icp.setInputTargetMesh(bunnyMesh());
    icp.setOriginalDistances({0.1f, 0.1f});
    icp.align(aligned);
    EXPECT_FALSE(icp.hasConverged());
    EXPECT_NE(icp.getLastError().find("at least 3"), std::string::npos) << icp.getLastError();
  }
  { // no original distances
    ICP icp;
    icp.setInputSource(trial.source);
    icp.setInputTargetMesh(bunnyMesh());
    icp.align(aligned);
    EXPECT_FALSE(icp.hasConverged());
    EXPECT_NE(icp.getLastError().find("original distances"), std::string::npos);
  }
  { // an empty mesh: refused before PCL's converter sees it (it would bind &data[0] of an
    // empty vector)
    ICP icp;
    icp.setInputSource(trial.source);
    icp.setOriginalDistances(trial.original);
    icp.setInputTargetMesh(pcl::PolygonMesh());
    EXPECT_NE(icp.getLastError().find("no points"), std::string::npos) << icp.getLastError();
    icp.align(aligned);
    EXPECT_FALSE(icp.hasConverged());
  }
  { // vertices without x, y, z fields, and a short buffer
    pcl::PolygonMesh fieldless = bunnyMesh();
    fieldless.cloud.fields.clear();
    pcl::PolygonMesh short_data = bunnyMesh();
    short_data.cloud.data.resize(short_data.cloud.data.size() / 2);
    for (const auto* mesh : {&fieldless, &short_data}) {
      ICP icp;
      icp.setInputSource(trial.source);
      icp.setOriginalDistances(trial.original);
      icp.setInputTargetMesh(*mesh);
      EXPECT_NE(icp.getLastError().find("cannot be read"), std::string::npos) << icp.getLastError();
      icp.align(aligned);
      EXPECT_FALSE(icp.hasConverged());
    }
  }
}

TEST(SimilarityAboutAxis, KeepHeightIsTheBestPlanarMotion) {
  // Points turned about an axis and shifted along and across it: with keep_height the fit
  // turns by the true angle, shifts only across the axis (the along-axis shift is what it may
  // not do), keeps the scale at 1 even when asked to estimate one, and no planar motion of a
  // brute-force scan over the angle does better.
  std::mt19937 rng(5);
  std::normal_distribution<float> gauss;
  for (int k = 0; k < 10; ++k) {
    const Eigen::Vector3f axis = Eigen::Vector3f(gauss(rng), gauss(rng), gauss(rng)).normalized();
    const Eigen::Vector3f across = axis.unitOrthogonal();
    const float angle = 2.f * gauss(rng), lift = gauss(rng);
    const Eigen::Affine3f truth = Eigen::Translation3f(lift * axis + 0.7f * across) *
                                  Eigen::AngleAxisf(angle, axis) * Eigen::Scaling(1.4f);
    Eigen::Matrix3Xf from = Eigen::Matrix3Xf::Random(3, 60), to(3, 60);
    for (int i = 0; i < 60; ++i)
      to.col(i) = truth * Eigen::Vector3f(from.col(i));
    const Eigen::Matrix4f found = pcl::ibs::similarityAboutAxis(from, to, axis, true, true);
    ASSERT_TRUE(found.allFinite());
    const float determinant = found.topLeftCorner<3, 3>().determinant();
    EXPECT_NEAR(determinant, 1.f, 1e-4f) << "no scale";
    for (int i = 0; i < 60; ++i) // every point keeps its height
      EXPECT_NEAR(axis.dot(Eigen::Vector3f(found.topLeftCorner<3, 3>() * from.col(i) +
                                           found.topRightCorner<3, 1>())),
                  axis.dot(Eigen::Vector3f(from.col(i))), 1e-4f);
    const Eigen::Matrix3f turn = found.topLeftCorner<3, 3>();
    EXPECT_LT((turn - Eigen::AngleAxisf(angle, axis).toRotationMatrix()).cwiseAbs().maxCoeff(),
              1e-3f)
        << "trial " << k;
    auto cost = [&](const Eigen::Matrix4f& t) -> double {
      return ((t.topLeftCorner<3, 3>() * from).colwise() + t.topRightCorner<3, 1>() - to)
          .squaredNorm();
    };
    double best = std::numeric_limits<double>::infinity();
    for (int step = 0; step < 3600; ++step) {
      const Eigen::Matrix3f r =
          Eigen::AngleAxisf(float(2.0 * M_PI * step / 3600), axis).toRotationMatrix();
      Eigen::Vector3f t = to.rowwise().mean() - r * from.rowwise().mean();
      t -= axis * axis.dot(t);
      Eigen::Matrix4f m = Eigen::Matrix4f::Identity();
      m.topLeftCorner<3, 3>() = r;
      m.topRightCorner<3, 1>() = t;
      best = std::min(best, cost(m));
    }
    EXPECT_LE(cost(found), best * (1.0 + 1e-5)) << "trial " << k;
  }
}

// Scaling about a plane (the floor an object stands on): a known turn about the axis, scale
// about the plane axis . x = h and shift across the axis is recovered exactly; a point on the
// plane stays on it; with noise no (angle, scale) of a brute-force grid, each with its best
// shift across, does better.
TEST(SimilarityAboutPlane, RecoversATurnAndAScaleAboutTheFloor) {
  std::mt19937 rng(17);
  std::normal_distribution<float> gauss;
  for (int k = 0; k < 10; ++k) {
    const Eigen::Vector3f axis = Eigen::Vector3f(gauss(rng), gauss(rng), gauss(rng)).normalized();
    const Eigen::Vector3f across = axis.unitOrthogonal();
    const float angle = 2.f * gauss(rng), scale = 0.5f + 0.2f * k, height = gauss(rng);
    // Scaling about the plane: x -> h axis + scale (x - h axis), then turned and shifted across.
    const Eigen::Affine3f truth = Eigen::Translation3f(0.7f * gauss(rng) * across) *
                                  Eigen::AngleAxisf(angle, axis) *
                                  Eigen::Translation3f(height * axis) * Eigen::Scaling(scale) *
                                  Eigen::Translation3f(-height * axis);
    Eigen::Matrix3Xf from = Eigen::Matrix3Xf::Random(3, 60), to(3, 60);
    for (int i = 0; i < 60; ++i)
      to.col(i) = truth * Eigen::Vector3f(from.col(i));
    const Eigen::Matrix4f found = pcl::ibs::similarityAboutPlane(from, to, axis, height);
    ASSERT_TRUE(found.allFinite());
    EXPECT_LT((found - truth.matrix()).cwiseAbs().maxCoeff(), 1e-4f) << "trial " << k;
    const Eigen::Vector3f on_plane = height * axis + 0.3f * across;
    EXPECT_NEAR(axis.dot((found * on_plane.homogeneous()).head<3>()), height, 1e-4f);
  }
  for (int k = 0; k < 3; ++k) {
    const Eigen::Vector3f axis = Eigen::Vector3f::UnitZ();
    const float height = 0.5f * k;
    Eigen::Matrix3Xf from = Eigen::Matrix3Xf::Random(3, 40), to(3, 40);
    for (int i = 0; i < 40; ++i)
      to.col(i) = 1.3f * (Eigen::AngleAxisf(1.f + k, axis) * Eigen::Vector3f(from.col(i))) +
                  0.2f * Eigen::Vector3f(gauss(rng), gauss(rng), gauss(rng));
    auto cost = [&](const Eigen::Matrix4f& t) -> double {
      return ((t.topLeftCorner<3, 3>() * from).colwise() + t.topRightCorner<3, 1>() - to)
          .squaredNorm();
    };
    const double found = cost(pcl::ibs::similarityAboutPlane(from, to, axis, height));
    double best = std::numeric_limits<double>::infinity();
    for (int step = 0; step < 720; ++step)
      for (int s = 1; s <= 300; ++s) {
        const float c = 0.01f * s;
        const Eigen::Matrix3f r =
            Eigen::AngleAxisf(float(2.0 * M_PI * step / 720), axis).toRotationMatrix();
        Eigen::Vector3f t = to.rowwise().mean() - c * r * from.rowwise().mean();
        t = t - axis * axis.dot(t) + axis * height * (1.f - c);
        Eigen::Matrix4f m = Eigen::Matrix4f::Identity();
        m.topLeftCorner<3, 3>() = c * r;
        m.topRightCorner<3, 1>() = t;
        best = std::min(best, cost(m));
      }
    EXPECT_LE(found, best * (1.0 + 1e-5)) << "trial " << k;
  }
}

TEST(DistanceFieldICP, KeepHeightTurnsAndSlidesButNeverLifts) {
  // The truth turned by 15 degrees about the vertical through the object's centre, shifted
  // across it and lifted by 2 % of the object's diameter: refined with the vertical as rotation
  // axis and heights kept, every point ends at the height the guess gave it (a free refinement
  // of the same guess drops them back by the lift), the scale stays (setEstimateScale is on),
  // and the turn and shift are undone: the result is the truth at the guess's height.
  const Eigen::Vector3f up = Eigen::Vector3f::UnitY(), centre = bunnySurface().bounds().center();
  int recovered = 0;
  for (unsigned k = 0; k < 5; ++k) {
    Trial trial = makeTrial(500 + k, 0.f, 0.f, 0.f);
    const float lift = 0.02f * trial.diameter;
    const Eigen::Affine3f lifted = Eigen::Translation3f(lift * up) * Eigen::Affine3f::Identity();
    const Eigen::Affine3f move =
        lifted * Eigen::Translation3f(0.02f * trial.diameter * Eigen::Vector3f::UnitX()) *
        Eigen::Translation3f(centre) * Eigen::AngleAxisf(15.f * float(M_PI) / 180.f, up) *
        Eigen::Translation3f(-centre);
    const Eigen::Matrix4f guess = move.matrix() * trial.truth;
    ICP kept, free;
    for (ICP* icp : {&kept, &free}) {
      icp->setInputTargetMesh(bunnyMesh());
      icp->setInputSource(trial.source);
      icp->setOriginalDistances(trial.original);
      icp->setEstimateScale(true);
      icp->setRotationAxis(up);
    }
    kept.setKeepHeight(true);
    Cloud aligned;
    kept.align(aligned, guess);
    free.align(aligned, guess);
    ASSERT_TRUE(kept.hasConverged() && free.hasConverged());
    const Eigen::Matrix4f found = kept.getFinalTransformation();
    auto largestLift = [&](const Eigen::Matrix4f& pose) {
      float largest = 0.f;
      for (const auto& p : *trial.source) {
        const Eigen::Vector4f q(p.x, p.y, p.z, 1.f);
        largest = std::max(largest,
                           std::abs(up.dot((pose * q).head<3>()) - up.dot((guess * q).head<3>())));
      }
      return largest;
    };
    EXPECT_LT(largestLift(found), 1e-4f * trial.diameter) << "trial " << k;
    EXPECT_GT(largestLift(free.getFinalTransformation()), 0.5f * lift) << "trial " << k;
    EXPECT_NEAR(pcl_ibs_test::scaleOf(found), pcl_ibs_test::scaleOf(guess),
                1e-4 * pcl_ibs_test::scaleOf(guess));
    const double before = placementError(trial, guess);
    trial.truth = lifted.matrix() * trial.truth; // the answer at the guess's height
    const double error = placementError(trial, found);
    std::printf("  trial %u: placement error %.4f -> %.5f diameters from the lifted truth\n", k,
                before, error);
    recovered += error < 0.005;
  }
  EXPECT_GE(recovered, 4);
}
