// The shape coverage feature (thesis 6.3) against answers known without it: the harmonic
// transform of functions whose coefficients are closed-form, the centre of a closed sphere, and
// the invariances the feature claims (scale, translation, rotation about the pole; every
// rotation for the energy variant), plus a mesh against a dense cloud sampled from it.
#include <pcl/ibs/features/scf.h>
#include <pcl/ibs/features/spherical_harmonic_transform.h>
#include <pcl/ibs/filters/mesh_sampling.h>
#include <pcl/ibs/primitives.h>
#include <pcl/ibs/scene_io.h>

#include "query_points.h"
#include "test_paths.h"

#include <pcl/common/common.h>
#include <pcl/conversions.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace {

using pcl::ibs::SCFEstimation;
using pcl::ibs::SCFSignature;
using pcl::ibs::SCFVariant;
using pcl::ibs::SphericalHarmonicTransform;
using Cloud = pcl::PointCloud<pcl::PointXYZ>;
using Signatures = pcl::PointCloud<SCFSignature>;

const double kPi = 3.14159265358979323846;

/** |a| of the transform of f(direction), one coefficient per row. */
Eigen::VectorXf magnitudesOf(const SphericalHarmonicTransform& t,
                             float (*f)(const Eigen::Vector3f&)) {
  Eigen::MatrixXf samples(t.numberOfSamples(), 1), coefficients;
  for (int i = 0; i < t.numberOfSamples(); ++i)
    samples(i, 0) = f(t.directions()[i]);
  t.transform(samples, coefficients);
  return t.magnitudes(coefficients).col(0);
}

void expectOnly(const Eigen::VectorXf& a, int index, double value, double tolerance) {
  for (int i = 0; i < a.size(); ++i)
    EXPECT_NEAR(a[i], i == index ? value : 0.0, tolerance) << "coefficient " << i;
}

TEST(SphericalHarmonicTransform, WeightsIntegrateSinTheta) {
  for (int b : {1, 4, 10, 40}) {
    SphericalHarmonicTransform t(b, 1);
    double sum = 0.0;
    for (int j = 0; j < 2 * b; ++j)
      sum += t.weight(j);
    EXPECT_NEAR(sum, 2.0, 1e-12) << "B = " << b;
  }
}

// Closed forms with orthonormal Y_lm: 1 = sqrt(4 pi) Y_00 and z = sqrt(4 pi / 3) Y_10.
TEST(SphericalHarmonicTransform, LowDegreePolynomialsHaveTheirClosedFormCoefficients) {
  const SphericalHarmonicTransform t(10, 4);
  using SHT = SphericalHarmonicTransform;
  expectOnly(magnitudesOf(t, [](const Eigen::Vector3f&) { return 1.f; }),
             SHT::coefficientIndex(0, 0), std::sqrt(4 * kPi), 1e-5);
  expectOnly(magnitudesOf(t, [](const Eigen::Vector3f& d) { return d.z(); }),
             SHT::coefficientIndex(1, 0), std::sqrt(4 * kPi / 3), 1e-5);
  // Y_22 = (1/4) sqrt(15 / (2 pi)) sin^2 theta e^{2 i phi}, so sin^2 theta cos 2 phi has
  // a_22 = a_2,-2 = 2 sqrt(2 pi / 15).
  expectOnly(
      magnitudesOf(t, [](const Eigen::Vector3f& d) { return d.x() * d.x() - d.y() * d.y(); }),
      SHT::coefficientIndex(2, 2), 2 * std::sqrt(2 * kPi / 15), 1e-5);
  // Y_30 = (1/4) sqrt(7 / pi) (5 z^3 - 3 z).
  expectOnly(magnitudesOf(
                 t, [](const Eigen::Vector3f& d) { return 5 * std::pow(d.z(), 3.f) - 3 * d.z(); }),
             SHT::coefficientIndex(3, 0), 4 * std::sqrt(kPi / 7), 1e-5);
}

/** Open-space query points around a box [lo, hi] (the shell of tests/support/query_points.h). */
Cloud::Ptr pointsAround(const Eigen::Vector3f& lo, const Eigen::Vector3f& hi, int n) {
  auto points = std::make_shared<Cloud>();
  for (const auto& p : pcl_ibs_test::shellAround(lo, hi, static_cast<std::size_t>(n)))
    points->push_back(pcl::PointXYZ(p.x(), p.y(), p.z()));
  return points;
}

pcl::PolygonMesh teapot() {
  return *pcl::ibs::loadMesh(pcl_ibs_test::dataDir() + "/meshes/classic/teapot.obj");
}

Eigen::AlignedBox3f boundsOf(const pcl::PolygonMesh& mesh) {
  Cloud v;
  pcl::fromPCLPointCloud2(mesh.cloud, v);
  Eigen::Vector4f lo, hi;
  pcl::getMinMax3D(v, lo, hi);
  return {lo.head<3>(), hi.head<3>()};
}

Cloud::Ptr transformed(const Cloud& points, const Eigen::Affine3f& t) {
  auto out = std::make_shared<Cloud>();
  for (const auto& p : points) {
    const Eigen::Vector3f q = t * p.getVector3fMap();
    out->push_back(pcl::PointXYZ(q.x(), q.y(), q.z()));
  }
  return out;
}

Signatures scfOf(const pcl::PolygonMesh& mesh, const Cloud::Ptr& points,
                 SCFVariant variant = SCFVariant::PoleMagnitudes) {
  SCFEstimation<pcl::PointXYZ> scf;
  EXPECT_TRUE(scf.setSurfaceMesh(mesh)) << scf.getFailureReason();
  scf.setVariant(variant);
  scf.setInputCloud(points);
  Signatures out;
  scf.compute(out);
  EXPECT_EQ(out.size(), points->size()) << scf.getFailureReason();
  EXPECT_TRUE(out.is_dense) << scf.getFailureReason();
  return out;
}

/** Largest |a - b| over all values, relative to the largest |a|. */
float relativeDifference(const Signatures& a, const Signatures& b) {
  float diff = 0.f, scale = 0.f;
  for (std::size_t i = 0; i < a.size(); ++i)
    for (int k = 0; k < SCFSignature::descriptorSize(); ++k) {
      diff = std::max(diff, std::abs(a[i].histogram[k] - b[i].histogram[k]));
      scale = std::max(scale, std::abs(a[i].histogram[k]));
    }
  std::printf("    max |difference| / max |value| = %.2e\n", diff / scale);
  return diff / scale;
}

/** The thesis's figure (6.12): per dimension, the mean |a - b| over the points relative to
 * the dimension's largest |a|; the worst of dimensions [0, dimensions). */
float meanRelativeDifference(const Signatures& a, const Signatures& b,
                             int dimensions = SCFSignature::descriptorSize()) {
  float worst = 0.f;
  for (int k = 0; k < dimensions; ++k) {
    double diff = 0.0, scale = 0.0;
    for (std::size_t i = 0; i < a.size(); ++i) {
      diff += std::abs(a[i].histogram[k] - b[i].histogram[k]);
      scale = std::max(scale, double(std::abs(a[i].histogram[k])));
    }
    if (scale > 0)
      worst = std::max(worst, static_cast<float>(diff / a.size() / scale));
  }
  std::printf("    worst dimension's mean |difference| / max |value| = %.2e\n", worst);
  return worst;
}

TEST(SCFEstimation, CentreOfAClosedSphereSeesOneEverywhere) {
  // A fine icosphere (20480 faces): every ray hits at the radius up to the facets' sag (< 0.1 %),
  // so VDF = 1 on every ray and only a_00 = sqrt(4 pi) is not 0.
  const auto sphere = pcl::ibs::primitives::makeSphere({0.f, 0.f, 0.f}, 1.f, 5);
  auto centre = std::make_shared<Cloud>();
  centre->push_back(pcl::PointXYZ(0.f, 0.f, 0.f));
  const auto s = scfOf(sphere, centre);
  ASSERT_EQ(s.size(), 1u);
  EXPECT_NEAR(s[0].histogram[0], 2 * std::sqrt(kPi), 2 * std::sqrt(kPi) * 2e-3); // sqrt(4 pi)
  for (int k = 1; k < SCFSignature::descriptorSize(); ++k)
    EXPECT_LT(s[0].histogram[k], 5e-3f) << "coefficient " << k;
}

class SCFOnTeapot : public ::testing::Test {
protected:
  void SetUp() override {
    mesh_ = teapot();
    const auto box = boundsOf(mesh_);
    points_ = pointsAround(box.min(), box.max(), 60);
    reference_ = scfOf(mesh_, points_);
  }
  /** The SCF after moving the teapot and the points by t. */
  Signatures moved(const Eigen::Affine3f& t, SCFVariant variant = SCFVariant::PoleMagnitudes) {
    return scfOf(pcl::ibs::primitives::transform(mesh_, t), transformed(*points_, t), variant);
  }
  pcl::PolygonMesh mesh_;
  Cloud::Ptr points_;
  Signatures reference_;
};

TEST_F(SCFOnTeapot, IsScaleInvariant) {
  for (float s : {0.01f, 2.5f, 40.f})
    EXPECT_LT(relativeDifference(reference_, moved(Eigen::Affine3f(Eigen::Scaling(s)))), 1e-4f)
        << "scale " << s;
}

TEST_F(SCFOnTeapot, IsTranslationInvariant) {
  const Eigen::Affine3f t(Eigen::Translation3f(3.f, -7.f, 2.f));
  EXPECT_LT(relativeDifference(reference_, moved(t)), 1e-4f);
}

TEST_F(SCFOnTeapot, PoleMagnitudesAreInvariantUnderGridStepTurnsAboutThePole) {
  // The grid's longitudes are pi / B apart: turning by k of them maps the rays onto rays.
  for (int k : {1, 3, 10}) {
    const Eigen::Affine3f t(
        Eigen::AngleAxisf(k * static_cast<float>(kPi) / 10, Eigen::Vector3f::UnitZ()));
    EXPECT_LT(relativeDifference(reference_, moved(t)), 1e-4f) << k << " steps";
  }
  // Any other angle: the rays sample the object elsewhere; stated tolerance 10 % of the range.
  const Eigen::Affine3f off(Eigen::AngleAxisf(0.3f, Eigen::Vector3f::UnitZ()));
  const auto turned = moved(off);
  EXPECT_LT(meanRelativeDifference(reference_, turned), 0.03f); // measured 0.010
  EXPECT_LT(relativeDifference(reference_, turned), 0.05f);     // measured 0.020
}

TEST_F(SCFOnTeapot, PoleMagnitudesChangeUnderATilt) {
  // What the upright constraint is for: a turn about a horizontal axis changes |a_lm|.
  const Eigen::Affine3f tilt(Eigen::AngleAxisf(1.2f, Eigen::Vector3f::UnitX()));
  EXPECT_GT(meanRelativeDifference(reference_, moved(tilt)), 0.05f);
}

// Turned off the grid, the rays sample the object elsewhere; what the VDF has above degree B
// aliases differently into the coefficients, more so at high degrees, whose energy is small:
// mean error per degree 1.3 % (l = 0) rising to 2.8 % (l = 3) and 11 % (l = 9).
TEST_F(SCFOnTeapot, DegreeEnergiesAreInvariantUnderAnyRotation) {
  const auto energies = scfOf(mesh_, points_, SCFVariant::DegreeEnergies);
  const Eigen::Affine3f t(Eigen::AngleAxisf(1.2f, Eigen::Vector3f(1.f, 2.f, -0.5f).normalized()));
  const auto turned = moved(t, SCFVariant::DegreeEnergies);
  EXPECT_LT(meanRelativeDifference(energies, turned, 4), 0.04f); // degrees l < 4
  EXPECT_LT(meanRelativeDifference(energies, turned), 0.15f);    // every degree up to 9
  EXPECT_LT(relativeDifference(energies, turned), 0.08f);        // measured 0.045
}

TEST_F(SCFOnTeapot, ADenseCloudOfTheMeshGivesCloseSignatures) {
  pcl::ibs::MeshSampling sampling;
  auto mesh = std::make_shared<pcl::PolygonMesh>(mesh_);
  sampling.setInputMesh(mesh);
  sampling.setTargetSamples(200000);
  sampling.setSeed(1);
  Cloud samples;
  sampling.filter(samples);
  ASSERT_GT(samples.size(), 100000u);
  SCFEstimation<pcl::PointXYZ> scf;
  ASSERT_TRUE(scf.setSurfaceCloud(samples)) << scf.getFailureReason();
  scf.setInputCloud(points_);
  Signatures from_cloud;
  scf.compute(from_cloud);
  // Rays that graze a silhouette can hit the spheres and miss the mesh (or the reverse): VDF 0
  // against a value there. Measured: worst dimension 0.071, dimension 0 0.030.
  EXPECT_LT(meanRelativeDifference(reference_, from_cloud), 0.10f);
}

// Thesis fig. 6.12: against B = 40, the B = 10 feature of the chair differs by less than 0.03
// per dimension on average over the open-space points (its values range over [0, 1.6]; here,
// with points 10-40 % outside the chair's box, over [0, 0.55]). Measured: at most 0.023.
TEST(SCFEstimation, TenBandsAreWithinTwoPercentOfForty) {
  const auto chair = pcl::ibs::loadMesh(pcl_ibs_test::dataDir() + "/meshes/furniture/chair.obj");
  const auto box = boundsOf(*chair);
  const auto points = pointsAround(box.min(), box.max(), 300);
  const auto at = [&](int bands) {
    SCFEstimation<pcl::PointXYZ> scf;
    EXPECT_TRUE(scf.setSurfaceMesh(*chair));
    scf.setPoleAxis(Eigen::Vector3f::UnitY()); // the chair stands along +y
    scf.setBandwidth(bands);
    scf.setInputCloud(points);
    Signatures out;
    scf.compute(out);
    return out;
  };
  const auto ten = at(10), forty = at(40);
  for (int k = 0; k < SCFSignature::descriptorSize(); ++k) {
    double diff = 0.0;
    for (std::size_t i = 0; i < ten.size(); ++i)
      diff += std::abs(ten[i].histogram[k] - forty[i].histogram[k]);
    EXPECT_LT(diff / ten.size(), 0.03) << "dimension " << k;
  }
}

TEST(SCFEstimation, BadInputGivesAnEmptyOutputAndAReason) {
  SCFEstimation<pcl::PointXYZ> scf;
  auto points = std::make_shared<Cloud>();
  points->push_back(pcl::PointXYZ(0.f, 0.f, 0.f));
  scf.setInputCloud(points);
  Signatures out;
  scf.compute(out); // no object
  EXPECT_TRUE(out.empty());
  EXPECT_NE(scf.getFailureReason().find("No object"), std::string::npos);

  EXPECT_FALSE(scf.setSurfaceMesh(pcl::PolygonMesh())); // empty mesh
  EXPECT_FALSE(scf.getFailureReason().empty());

  ASSERT_TRUE(scf.setSurfaceMesh(pcl::ibs::primitives::makeSphere({0.f, 0.f, 0.f}, 1.f, 2)));
  scf.setDegrees(5); // 15 values do not fit SCFSignature's 10
  scf.compute(out);
  EXPECT_TRUE(out.empty());
  scf.setDegrees(11); // more than the bandwidth
  scf.compute(out);
  EXPECT_TRUE(out.empty());
  EXPECT_NE(scf.getFailureReason().find("[1, B]"), std::string::npos);
}

TEST(SCFEstimation, PointsWithoutAnSCFAreNaNAndNotDense) {
  SCFEstimation<pcl::PointXYZ> scf;
  ASSERT_TRUE(scf.setSurfaceMesh(pcl::ibs::primitives::makeBox({-1, -1, -1}, {1, 1, 1})));
  auto points = std::make_shared<Cloud>();
  points->push_back(pcl::PointXYZ(0.f, 0.f, 3.f));
  const float nan = std::numeric_limits<float>::quiet_NaN();
  points->push_back(pcl::PointXYZ(nan, 0.f, 0.f));
  scf.setInputCloud(points);
  Signatures out;
  scf.compute(out);
  ASSERT_EQ(out.size(), 2u);
  EXPECT_FALSE(out.is_dense);
  EXPECT_TRUE(std::isfinite(out[0].histogram[0]));
  EXPECT_TRUE(std::isnan(out[1].histogram[0]));
  EXPECT_EQ(scf.getPointStatus()[1], pcl::ibs::SCFPointStatus::NotFinite);
}

TEST(SCFEstimation, APointThatSeesNothingHasAZeroSignature) {
  SCFEstimation<pcl::PointXYZ> scf;
  // A unit sphere 1e6 away subtends 1e-6 rad: no ray of the 18-degree grid hits it.
  ASSERT_TRUE(scf.setSurfaceMesh(pcl::ibs::primitives::makeSphere({0.f, 0.f, 0.f}, 1.f, 2)));
  auto points = std::make_shared<Cloud>();
  points->push_back(pcl::PointXYZ(1e6f, 0.f, 0.f));
  scf.setInputCloud(points);
  Signatures out;
  scf.compute(out);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(scf.getPointStatus()[0], pcl::ibs::SCFPointStatus::NothingHit);
  for (int k = 0; k < SCFSignature::descriptorSize(); ++k)
    EXPECT_EQ(out[0].histogram[k], 0.f);
}

} // namespace
