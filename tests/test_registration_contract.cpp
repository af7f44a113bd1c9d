// Both registrations of the project as user code sees them: through a
// pcl::Registration<PointXYZ, PointXYZ>::Ptr, with PCL's meaning of the guess, the iteration cap,
// the correspondences and getFitnessScore(max_range). The answers are computed here (the truth
// the fixtures built the problems with, a brute-force nearest-point loop), not read from the
// classes.
#include "registration_fixtures.h"

#include <pcl/common/centroid.h>
#include <pcl/common/transforms.h>
#include <pcl/ibs/registration/distance_field_icp.h>
#include <pcl/ibs/registration/geometric_hashing.h>
#include <pcl/registration/registration.h>

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <cmath>
#include <limits>
#include <memory>

namespace {

using Point = pcl::PointXYZ;
using Cloud = pcl::PointCloud<Point>;
using Registration = pcl::Registration<Point, Point>;
using Hashing = pcl::ibs::GeometricHashingRegistration<Point, Point>;
using ICP = pcl::ibs::DistanceFieldICP<Point, Point>;

/** A registration with its inputs set, and what the test knows about the answer. */
struct Problem {
  Registration::Ptr reg;
  Cloud::ConstPtr source;
  Eigen::Matrix4f truth = Eigen::Matrix4f::Identity();      ///< source -> target
  Eigen::Matrix4f near_guess = Eigen::Matrix4f::Identity(); ///< the truth, a little off
  std::size_t true_points = 0; ///< the first source points, whose truth is known
  float diameter = 0.f;        ///< of the target, target units
  /** RMS distance between where `found` and the truth put the true points (diameters). */
  double error(const Eigen::Matrix4f& found) const {
    return pcl_ibs_test::placementRms(*source, true_points, found, truth) / diameter;
  }
};

/** The truth turned by `degrees` about the target's centre and shifted by `shift` diameters. */
Eigen::Matrix4f perturbed(const Eigen::Matrix4f& truth, const Eigen::Vector3f& centre,
                          float degrees, float shift, float diameter) {
  Eigen::Affine3f t =
      Eigen::Translation3f(centre) *
      Eigen::AngleAxisf(degrees * float(M_PI) / 180.f, Eigen::Vector3f(1, 2, 3).normalized()) *
      Eigen::Translation3f(-centre);
  t.pretranslate(shift * diameter * Eigen::Vector3f(3, -1, 2).normalized());
  return t.matrix() * truth;
}

template <typename T>
struct Traits;

template <>
struct Traits<Hashing> {
  static Problem make() {
    const auto trial = pcl_ibs_test::makeBunnyTrial(7);
    Eigen::Vector4f centre;
    pcl::compute3DCentroid(*trial.target, centre);
    return {pcl_ibs_test::bunnyHashing(trial),
            trial.source,
            trial.truth,
            perturbed(trial.truth, centre.head<3>(), 4.f, 0.02f, trial.diameter),
            trial.true_points,
            trial.diameter};
  }
  /** What setMaximumIterations bounds: source bases voted with. */
  static std::size_t tried(Registration& reg) {
    return dynamic_cast<const Hashing&>(reg).getMatch().source_bases;
  }
  static const pcl::Correspondences& correspondences(Registration& reg) {
    return dynamic_cast<const Hashing&>(reg).getCorrespondences();
  }
  /** The inlier distance used (0, the default, is 1.5 target spacings). */
  static double inlierDistance(Registration& reg) {
    return dynamic_cast<const Hashing&>(reg).getMatch().inlier_distance;
  }
};

template <>
struct Traits<ICP> {
  static Problem make() {
    const auto trial = pcl_ibs_test::makeDistanceTrial(5, 8.f, 0.03f, 0.f);
    auto reg = std::make_shared<ICP>();
    reg->setInputSource(trial.source);
    reg->setInputTargetMesh(pcl_ibs_test::bunnyMesh());
    reg->setOriginalDistances(trial.original);
    // The feature points lie 2-12 % of the diameter off the surface: the nearer ones are inliers.
    reg->setMaxCorrespondenceDistance(0.08 * trial.diameter);
    return {reg, trial.source, trial.truth, trial.guess, trial.true_points, trial.diameter};
  }
  /** What setMaximumIterations bounds: iterations. */
  static std::size_t tried(Registration& reg) {
    return static_cast<std::size_t>(dynamic_cast<const ICP&>(reg).getIterations());
  }
  static const pcl::Correspondences& correspondences(Registration& reg) {
    return dynamic_cast<const ICP&>(reg).getCorrespondences();
  }
  static double inlierDistance(Registration& reg) { return reg.getMaxCorrespondenceDistance(); }
};

template <typename T>
class RegistrationContract : public ::testing::Test {};
using Classes = ::testing::Types<Hashing, ICP>;
TYPED_TEST_SUITE(RegistrationContract, Classes);

TYPED_TEST(RegistrationContract, GuessNearTheTruthConvergesToIt) {
  const Problem p = Traits<TypeParam>::make();
  Cloud aligned;
  p.reg->align(aligned, p.near_guess);
  ASSERT_TRUE(p.reg->hasConverged());
  const double before = p.error(p.near_guess), after = p.error(p.reg->getFinalTransformation());
  std::printf("placement error %.4f -> %.4f diameters\n", before, after);
  EXPECT_LT(after, 0.02);
  EXPECT_LT(after, before);
  ASSERT_EQ(aligned.size(), p.source->size());
  const Eigen::Vector4f moved = p.reg->getFinalTransformation() * (*p.source)[0].getVector4fMap();
  EXPECT_LT((moved.head<3>() - aligned[0].getVector3fMap()).norm(), 1e-4f * p.diameter);
}

TYPED_TEST(RegistrationContract, FitnessScoreIsPCLsThroughTheBasePointer) {
  const Problem p = Traits<TypeParam>::make();
  Cloud aligned;
  p.reg->align(aligned, p.near_guess);
  ASSERT_TRUE(p.reg->hasConverged());
  const Cloud& target = *p.reg->getInputTarget();
  Cloud moved;
  pcl::transformPointCloud(*p.source, moved, p.reg->getFinalTransformation());
  // PCL's definition: the mean over the source points of the squared distance to the nearest
  // target point, over those whose squared distance is at most max_range.
  for (const double max_range :
       {std::numeric_limits<double>::max(), double(0.05f * p.diameter * 0.05f * p.diameter)}) {
    double sum = 0.;
    int n = 0;
    for (const auto& q : moved) {
      float nearest = std::numeric_limits<float>::infinity();
      for (const auto& t : target)
        nearest = std::min(nearest, (q.getVector3fMap() - t.getVector3fMap()).squaredNorm());
      if (nearest <= max_range) {
        sum += nearest;
        ++n;
      }
    }
    ASSERT_GT(n, 0);
    const double expected = sum / n;
    EXPECT_NEAR(p.reg->getFitnessScore(max_range), expected, 1e-4 * expected)
        << "max_range " << max_range;
  }
}

TYPED_TEST(RegistrationContract, CorrespondencesAreInliersOfTheFinalTransform) {
  const Problem p = Traits<TypeParam>::make();
  Cloud aligned;
  p.reg->align(aligned, p.near_guess);
  ASSERT_TRUE(p.reg->hasConverged());
  const auto& correspondences = Traits<TypeParam>::correspondences(*p.reg);
  const double threshold = Traits<TypeParam>::inlierDistance(*p.reg);
  const Cloud& target = *p.reg->getInputTarget();
  const Eigen::Matrix4f t = p.reg->getFinalTransformation();
  ASSERT_GT(correspondences.size(), p.true_points / 4);
  for (const auto& c : correspondences) {
    ASSERT_LT(static_cast<std::size_t>(c.index_query), p.source->size());
    ASSERT_LT(static_cast<std::size_t>(c.index_match), target.size());
    const Eigen::Vector4f moved = t * (*p.source)[c.index_query].getVector4fMap();
    const float sqr = (moved.head<3>() - target[c.index_match].getVector3fMap()).squaredNorm();
    EXPECT_NEAR(c.distance, sqr, 1e-4f * p.diameter * p.diameter);
    EXPECT_LE(std::sqrt(sqr), threshold * (1.0 + 1e-4));
  }
}

TYPED_TEST(RegistrationContract, MaximumIterationsIsTheCap) {
  const Problem p = Traits<TypeParam>::make();
  Cloud aligned;
  p.reg->align(aligned, p.near_guess);
  const std::size_t by_default = Traits<TypeParam>::tried(*p.reg);
  p.reg->setMaximumIterations(1);
  p.reg->align(aligned, p.near_guess);
  const std::size_t capped = Traits<TypeParam>::tried(*p.reg);
  std::printf("%zu tried by default, %zu with setMaximumIterations(1)\n", by_default, capped);
  EXPECT_GT(by_default, 1u);
  EXPECT_LE(capped, 1u);
}

TYPED_TEST(RegistrationContract, NonFiniteSourcePointsAreSkipped) {
  const Problem p = Traits<TypeParam>::make();
  auto holes = pcl::make_shared<Cloud>(*p.source);
  for (std::size_t i = 0; i < holes->size(); i += 9)
    (*holes)[i].x = std::numeric_limits<float>::quiet_NaN();
  holes->is_dense = false;
  p.reg->setInputSource(holes);
  Cloud aligned;
  p.reg->align(aligned, p.near_guess);
  ASSERT_TRUE(p.reg->hasConverged());
  EXPECT_LT(p.error(p.reg->getFinalTransformation()), 0.02);
  for (const auto& c : Traits<TypeParam>::correspondences(*p.reg))
    EXPECT_NE(c.index_query % 9, 0) << "a skipped point has a correspondence";
  for (auto& q : *holes) // all of them: nothing to register
    q.y = std::numeric_limits<float>::quiet_NaN();
  p.reg->align(aligned, p.near_guess);
  EXPECT_FALSE(p.reg->hasConverged());
}

TYPED_TEST(RegistrationContract, EmptyInputsFailCleanly) {
  const Problem p = Traits<TypeParam>::make();
  Registration::Ptr fresh = std::make_shared<TypeParam>();
  auto empty = pcl::make_shared<Cloud>();
  fresh->setInputSource(empty); // refused by Registration (PCL_ERROR)
  fresh->setInputTarget(empty); // refused
  Cloud aligned;
  fresh->align(aligned, p.near_guess);
  EXPECT_FALSE(fresh->hasConverged());
  fresh->setInputSource(p.source); // no target yet
  fresh->align(aligned, p.near_guess);
  EXPECT_FALSE(fresh->hasConverged());
}

} // namespace
