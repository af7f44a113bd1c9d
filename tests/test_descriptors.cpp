// IBS relation descriptors (thesis 3.4.3, 4.1.2): shape (PFH mean + std), direction, distance,
// Betti numbers, the DIS baseline and the feature-set concatenation. Every expected value below
// follows from the geometry of a hand-built sample set, not from the implementation.
#include "canonical_scenes.h"

#include <pcl/ibs/features/dis.h>
#include <pcl/ibs/features/ibs_histograms.h>
#include <pcl/ibs/features/ibs_shape.h>
#include <pcl/ibs/features/relation_descriptor.h>
#include <pcl/ibs/filters/scene_sampler.h>
#include <pcl/ibs/interaction_bisector_surface.h>
#include <pcl/ibs/primitives.h>

#include <pcl/features/pfh.h>
#include <pcl/features/pfh_tools.h>

#include "ibs_fixtures.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <numeric>
#include <random>
#include <set>

namespace {

using pcl::ibs::IBSSample;
using SampleCloud = pcl::PointCloud<IBSSample>;

IBSSample sample(const Eigen::Vector3f& p, const Eigen::Vector3f& n, float distance = 0.1f,
                 std::uint32_t a = 1, std::uint32_t b = 2) {
  IBSSample s;
  s.getVector3fMap() = p;
  s.getNormalVector3fMap() = n;
  s.data_n[3] = 0.f;
  s.label_a = a;
  s.label_b = b;
  s.weight = 1.f;
  s.distance = distance;
  return s;
}

SampleCloud::Ptr finish(SampleCloud::Ptr c) {
  c->width = static_cast<std::uint32_t>(c->size());
  c->height = 1;
  c->is_dense = true;
  return c;
}

/** A 10 x 10 grid in the plane z = 0, every normal n. */
SampleCloud::Ptr planarGrid(const Eigen::Vector3f& n, float distance = 0.1f) {
  auto c = std::make_shared<SampleCloud>();
  for (int i = 0; i < 10; ++i)
    for (int j = 0; j < 10; ++j)
      c->push_back(sample(Eigen::Vector3f(0.1f * i, 0.1f * j, 0.f), n, distance));
  return finish(c);
}

/** Samples on a wavy sheet z = 0.2 sin(3x) cos(2y), normals from the gradient (toward +z). */
SampleCloud::Ptr wavySheet(std::size_t n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u(-1.f, 1.f);
  auto c = std::make_shared<SampleCloud>();
  for (std::size_t k = 0; k < n; ++k) {
    const float x = u(rng), y = u(rng);
    const float z = 0.2f * std::sin(3 * x) * std::cos(2 * y);
    const float zx = 0.6f * std::cos(3 * x) * std::cos(2 * y);
    const float zy = -0.4f * std::sin(3 * x) * std::sin(2 * y);
    c->push_back(sample(Eigen::Vector3f(x, y, z), Eigen::Vector3f(-zx, -zy, 1.f).normalized(),
                        0.05f + 0.1f * (u(rng) + 1.f)));
  }
  return finish(c);
}

/** Samples on the upper hemisphere of the unit sphere, normals toward the centre (a bowl-shaped
 * IBS around a reference object inside it). */
SampleCloud::Ptr bowl(std::size_t n, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<float> g(0.f, 1.f);
  auto c = std::make_shared<SampleCloud>();
  while (c->size() < n) {
    Eigen::Vector3f p(g(rng), g(rng), g(rng));
    if (p.norm() < 1e-3f)
      continue;
    p.normalize();
    p.z() = std::abs(p.z());
    c->push_back(sample(p, -p));
  }
  return finish(c);
}

SampleCloud::Ptr transformed(const SampleCloud& in, const Eigen::Affine3f& t) {
  auto c = std::make_shared<SampleCloud>(in);
  for (auto& s : *c) {
    s.getVector3fMap() = t * s.getVector3fMap();
    s.getNormalVector3fMap() = t.linear() * s.getNormalVector3fMap();
  }
  return c;
}

/** The one point a whole-set estimator emits, as a vector; empty if it emitted none. Expects a
 * described (finite) point unless `expect_described` is false. */
template <typename Estimator>
std::vector<float> describe(Estimator& est, bool expect_described = true) {
  typename Estimator::PointCloudOut out;
  est.compute(out);
  if (out.empty())
    return {};
  EXPECT_EQ(out.size(), 1u);
  EXPECT_EQ(out.is_dense, expect_described) << est.getFailureReason();
  EXPECT_EQ(est.getFailureReason().empty(), expect_described);
  return std::vector<float>(out[0].histogram, out[0].histogram + out[0].descriptorSize());
}

std::vector<float> shapeOf(const SampleCloud::ConstPtr& cloud, unsigned threads = 0) {
  pcl::ibs::IBSShapeEstimation<IBSSample> est;
  est.setInputCloud(cloud);
  est.setNumberOfThreads(threads);
  return describe(est);
}

std::vector<float> directionOf(const SampleCloud::ConstPtr& cloud,
                               const Eigen::Vector3f& up = Eigen::Vector3f::UnitZ()) {
  pcl::ibs::IBSDirectionEstimation<IBSSample> est;
  est.setInputCloud(cloud);
  est.setUpAxis(up);
  return describe(est);
}

float sum(const std::vector<float>& v) {
  return std::accumulate(v.begin(), v.end(), 0.f);
}

bool allNaN(const std::vector<float>& v) {
  return std::all_of(v.begin(), v.end(), [](float x) { return std::isnan(x); });
}

// PFH bin of (k1, k2, k3) for b = 5 (impl/pfh.hpp: k1 + b k2 + b^2 k3).
constexpr int bin(int k1, int k2, int k3) {
  return k1 + 5 * k2 + 25 * k3;
}

// ----------------------------------------------------------------------------------------------
// Direction

TEST(Direction, NormalEqualToUpFillsBinZero) {
  const auto h = directionOf(planarGrid(Eigen::Vector3f::UnitZ()));
  ASSERT_EQ(h.size(), 10u);
  EXPECT_FLOAT_EQ(h[0], 1.f);
  EXPECT_NEAR(sum(h), 1.f, 1e-6f);
}

TEST(Direction, NormalOppositeToUpFillsLastBin) {
  const auto h = directionOf(planarGrid(-Eigen::Vector3f::UnitZ()));
  ASSERT_EQ(h.size(), 10u);
  EXPECT_FLOAT_EQ(h[9], 1.f);
  EXPECT_NEAR(sum(h), 1.f, 1e-6f);
}

TEST(Direction, UpAxisIsAParameter) {
  // Normals +x with up = +x: bin 0; with up = +z they are horizontal: theta = pi/2 = 5 pi/10 is
  // the lower edge of bin 5.
  const auto cloud = planarGrid(Eigen::Vector3f::UnitX());
  EXPECT_FLOAT_EQ(directionOf(cloud, Eigen::Vector3f(2, 0, 0))[0], 1.f);
  EXPECT_FLOAT_EQ(directionOf(cloud)[5], 1.f);
}

TEST(Direction, KnownAnglesLandInKnownBinsAndNormalsNeedNotBeUnit) {
  auto c = std::make_shared<SampleCloud>();
  auto at = [](float deg, float len) {
    const float t = deg * static_cast<float>(M_PI) / 180.f;
    return Eigen::Vector3f(len * std::sin(t), 0.f, len * std::cos(t));
  };
  // bins are 18 degrees wide
  for (int k = 0; k < 3; ++k)
    c->push_back(sample(Eigen::Vector3f(k, 0, 0), at(45.f, 2.f))); // bin 2
  c->push_back(sample(Eigen::Vector3f(5, 0, 0), at(100.f, 0.5f))); // bin 5
  c->push_back(sample(Eigen::Vector3f(6, 0, 0), at(170.f, 1.f)));  // bin 9
  const auto h = directionOf(finish(c));
  const std::vector<float> expected = {0, 0, 0.6f, 0, 0, 0.2f, 0, 0, 0, 0.2f};
  for (int k = 0; k < 10; ++k)
    EXPECT_NEAR(h[k], expected[k], 1e-6f) << "bin " << k;
}

TEST(Direction, SwappingReferenceMirrorsTheHistogram) {
  // Angles away from bin edges: theta = (k + 0.5 + jitter) * pi / 10, unequal counts per bin.
  std::mt19937 rng(5);
  std::uniform_real_distribution<float> jitter(-0.35f, 0.35f), phi(0.f, 6.28f);
  auto c = std::make_shared<SampleCloud>();
  for (int k = 0; k < 10; ++k)
    for (int m = 0; m <= k * k % 7; ++m) {
      const float t = (k + 0.5f + jitter(rng)) * static_cast<float>(M_PI) / 10.f;
      const float f = phi(rng);
      const Eigen::Vector3f n(std::sin(t) * std::cos(f), std::sin(t) * std::sin(f), std::cos(t));
      c->push_back(sample(Eigen::Vector3f(k, m, 0), n, 0.1f, 1, 2));
    }
  finish(c);
  SampleCloud swapped;
  ASSERT_EQ(pcl::ibs::orientToReference(*c, 2, 1, swapped), c->size());
  for (const auto& s : swapped) {
    EXPECT_EQ(s.label_a, 2u);
    EXPECT_EQ(s.label_b, 1u);
  }
  const auto h = directionOf(c);
  const auto hs = directionOf(std::make_shared<SampleCloud>(swapped));
  ASSERT_EQ(hs.size(), 10u);
  bool asymmetric = false;
  for (int k = 0; k < 10; ++k) {
    EXPECT_FLOAT_EQ(hs[k], h[9 - k]) << "bin " << k;
    asymmetric = asymmetric || std::abs(h[k] - h[9 - k]) > 1e-3f;
  }
  EXPECT_TRUE(asymmetric) << "the test set must not be mirror-symmetric itself";
  EXPECT_NEAR(sum(h), 1.f, 1e-6f);
}

TEST(Direction, BadInputGivesEmptyOutputAndUndescribableSetsNaN) {
  pcl::ibs::IBSDirectionEstimation<IBSSample> est;
  EXPECT_TRUE(describe(est).empty()); // no input
  EXPECT_FALSE(est.getFailureReason().empty());
  est.setInputCloud(planarGrid(Eigen::Vector3f::Zero())); // no usable normal
  const auto h = describe(est, false);
  EXPECT_EQ(h.size(), 10u);
  EXPECT_TRUE(allNaN(h));
  est.setInputCloud(planarGrid(Eigen::Vector3f::UnitZ()));
  est.setUpAxis(Eigen::Vector3f::Zero()); // a bad parameter
  EXPECT_TRUE(describe(est).empty());
  EXPECT_FALSE(est.getFailureReason().empty());
}

// ----------------------------------------------------------------------------------------------
// Distance

TEST(Distance, KnownDistancesLandInKnownBins) {
  // diagonal 2 -> range [0, 1), bins 0.1 wide; 1.5 is beyond the range -> last bin.
  auto c = std::make_shared<SampleCloud>();
  const float d[] = {0.05f, 0.05f, 0.25f, 0.55f, 0.95f, 1.5f, 0.0f, 0.31f};
  for (float v : d)
    c->push_back(sample(Eigen::Vector3f::Zero(), Eigen::Vector3f::UnitZ(), v));
  pcl::ibs::IBSDistanceEstimation<IBSSample> est;
  est.setInputCloud(finish(c));
  est.setDiagonal(2.f);
  EXPECT_FLOAT_EQ(est.getMaxDistance(), 1.f);
  const auto h = describe(est);
  ASSERT_EQ(h.size(), 10u);
  const std::vector<float> expected = {3 / 8.f, 0, 1 / 8.f, 1 / 8.f, 0, 1 / 8.f, 0, 0, 0, 2 / 8.f};
  for (int k = 0; k < 10; ++k)
    EXPECT_FLOAT_EQ(h[k], expected[k]) << "bin " << k;
  EXPECT_NEAR(sum(h), 1.f, 1e-6f);
}

TEST(Distance, InvalidDistancesAreSkippedAndRangeMustBeSet) {
  auto c = std::make_shared<SampleCloud>();
  c->push_back(sample(Eigen::Vector3f::Zero(), Eigen::Vector3f::UnitZ(), 0.15f));
  c->push_back(sample(Eigen::Vector3f::Zero(), Eigen::Vector3f::UnitZ(), -1.f));
  c->push_back(sample(Eigen::Vector3f::Zero(), Eigen::Vector3f::UnitZ(),
                      std::numeric_limits<float>::quiet_NaN()));
  pcl::ibs::IBSDistanceEstimation<IBSSample> est;
  est.setInputCloud(finish(c));
  EXPECT_TRUE(describe(est).empty()) << "no diagonal given: bad input";
  EXPECT_FALSE(est.getFailureReason().empty());
  est.setDiagonal(2.f);
  const auto h = describe(est);
  ASSERT_EQ(h.size(), 10u);
  EXPECT_FLOAT_EQ(h[1], 1.f);
}

TEST(Distance, BoundingBoxDiagonalOfBothObjects) {
  pcl::PointCloud<pcl::PointXYZ> a, b;
  a.push_back({0, 0, 0});
  a.push_back({1, 0, 0});
  b.push_back({1, 2, 2});
  EXPECT_FLOAT_EQ(pcl::ibs::boundingBoxDiagonal(a, b), 3.f);
}

// ----------------------------------------------------------------------------------------------
// Shape

TEST(Shape, BinningIsPclPfhBinning) {
  // A 2-point PFHEstimation with k = 2 histograms exactly one pair feature (neighbourhood {0, 1}
  // of query 0). computePairFeatures picks the same source point for (p, q) and (q, p) unless
  // the two normals make exactly equal angles with the line, which random normals never do, so
  // both of our per-sample histograms must have all their mass in PCL's bin.
  std::mt19937 rng(17);
  std::normal_distribution<float> g(0.f, 1.f);
  pcl::PFHEstimation<pcl::PointNormal, pcl::PointNormal, pcl::PFHSignature125> pfh;
  pfh.setKSearch(2);
  std::set<int> bins_seen;
  for (int trial = 0; trial < 300; ++trial) {
    auto pn = std::make_shared<pcl::PointCloud<pcl::PointNormal>>();
    auto ibs = std::make_shared<SampleCloud>();
    for (int k = 0; k < 2; ++k) {
      const Eigen::Vector3f p(g(rng), g(rng), g(rng));
      const Eigen::Vector3f n = Eigen::Vector3f(g(rng), g(rng), g(rng)).normalized();
      pcl::PointNormal q;
      q.getVector3fMap() = p;
      q.getNormalVector3fMap() = n;
      q.data_n[3] = 0.f;
      pn->push_back(q);
      ibs->push_back(sample(p, n));
    }
    finish(ibs);
    pfh.setInputCloud(pn);
    pfh.setInputNormals(pn);
    pcl::PointCloud<pcl::PFHSignature125> ref;
    pfh.compute(ref);
    ASSERT_EQ(ref.size(), 2u);
    pcl::ibs::IBSShapeHistogramEstimation ours;
    ours.setInputCloud(ibs);
    pcl::PointCloud<pcl::PFHSignature125> out;
    ours.compute(out);
    ASSERT_EQ(out.size(), 2u);
    const float* r = ref[0].histogram;
    const int ref_bin = static_cast<int>(std::max_element(r, r + 125) - r);
    EXPECT_FLOAT_EQ(r[ref_bin], 100.f) << "PCL's PFH sums to 100";
    for (int row = 0; row < 2; ++row)
      for (int k = 0; k < 125; ++k)
        EXPECT_FLOAT_EQ(out[row].histogram[k], k == ref_bin ? 1.f : 0.f)
            << "trial " << trial << " sample " << row << " bin " << k;
    bins_seen.insert(ref_bin);
  }
  EXPECT_GT(bins_seen.size(), 30u) << "random pairs should exercise many bins";
}

TEST(Shape, PlanarSetWithEqualNormalsHasAllMassInOneBin) {
  // Coplanar points, equal normals n: d . n = 0 -> f3 = 0; v = d x n is horizontal -> f2 = v . n
  // = 0; w . n = 0 and n . n = 1 -> f1 = atan2(0, 1) = 0. Each maps to the middle bin 2 of its
  // axis, so every pair lands in bin 2 + 5 * 2 + 25 * 2 = 62.
  for (const auto& transform :
       {Eigen::Affine3f::Identity(),
        Eigen::Affine3f(Eigen::Translation3f(3, -2, 1) *
                        Eigen::AngleAxisf(1.1f, Eigen::Vector3f(1, -2, 0.5f).normalized()))}) {
    const auto cloud = transformed(*planarGrid(Eigen::Vector3f::UnitZ()), transform);
    const auto d = shapeOf(cloud);
    ASSERT_EQ(d.size(), 250u);
    for (int k = 0; k < 125; ++k) {
      EXPECT_FLOAT_EQ(d[k], k == bin(2, 2, 2) ? 1.f : 0.f) << "mean, bin " << k;
      EXPECT_FLOAT_EQ(d[125 + k], 0.f) << "std, bin " << k;
    }
  }
}

TEST(Shape, PerSampleHistogramsAreAPclFeature) {
  const auto cloud = planarGrid(Eigen::Vector3f::UnitZ());
  pcl::ibs::IBSShapeHistogramEstimation est;
  est.setInputCloud(cloud);
  auto indices = std::make_shared<pcl::Indices>(pcl::Indices{0, 42, 99});
  est.setIndices(indices);
  pcl::PointCloud<pcl::PFHSignature125> out;
  est.compute(out); // no search method / k / radius needed: the neighbourhood is every sample
  ASSERT_EQ(out.size(), 3u);
  EXPECT_TRUE(out.is_dense);
  for (const auto& h : out)
    for (int k = 0; k < 125; ++k)
      EXPECT_FLOAT_EQ(h.histogram[k], k == bin(2, 2, 2) ? 1.f : 0.f);

  // A sample with no valid pair (all others coincide with it) is NaN and is_dense false.
  auto dup = std::make_shared<SampleCloud>();
  for (int k = 0; k < 3; ++k)
    dup->push_back(sample(Eigen::Vector3f(1, 1, 1), Eigen::Vector3f::UnitZ()));
  dup->push_back(sample(Eigen::Vector3f(std::numeric_limits<float>::quiet_NaN(), 0, 0),
                        Eigen::Vector3f::UnitZ()));
  pcl::ibs::IBSShapeHistogramEstimation est2;
  est2.setInputCloud(finish(dup));
  est2.compute(out);
  ASSERT_EQ(out.size(), 4u);
  EXPECT_FALSE(out.is_dense);
  EXPECT_TRUE(std::isnan(out[0].histogram[0]));
  EXPECT_TRUE(std::isnan(out[3].histogram[62]));
}

TEST(Shape, PerSampleHistogramAgainstASearchSurface) {
  // One query sample against a surface of 4 others with known pair features. Query at the
  // origin, normal u = +z. Three surface samples in the plane z = 0 with normal +z: bin 62 (see
  // above). One at (1, 0, 0) with normal n2 = (0, sin 60, cos 60): n2 . d = 0 = u . d, a tie, so
  // no swap and f3 = 0 (k3 = 2); v = d x u = (0, -1, 0), f2 = v . n2 = -0.866 -> k2 =
  // floor(5 * 0.067) = 0; w = u x v = (1, 0, 0), f1 = atan2(w . n2 = 0, u . n2 = 0.5) = 0 -> k1
  // = 2.
  auto query = std::make_shared<SampleCloud>();
  query->push_back(sample(Eigen::Vector3f::Zero(), Eigen::Vector3f::UnitZ()));
  auto surface = std::make_shared<SampleCloud>();
  surface->push_back(sample(Eigen::Vector3f(0, 1, 0), Eigen::Vector3f::UnitZ()));
  surface->push_back(sample(Eigen::Vector3f(0, -2, 0), Eigen::Vector3f::UnitZ()));
  surface->push_back(sample(Eigen::Vector3f(-1, 1, 0), Eigen::Vector3f::UnitZ()));
  surface->push_back(
      sample(Eigen::Vector3f(1, 0, 0), Eigen::Vector3f(0, std::sqrt(3.f) / 2, 0.5f)));
  pcl::ibs::IBSShapeHistogramEstimation est;
  est.setInputCloud(finish(query));
  est.setSearchSurface(finish(surface));
  pcl::PointCloud<pcl::PFHSignature125> out;
  est.compute(out);
  ASSERT_EQ(out.size(), 1u);
  for (int k = 0; k < 125; ++k) {
    const float expected = k == bin(2, 2, 2) ? 0.75f : k == bin(2, 0, 2) ? 0.25f : 0.f;
    EXPECT_FLOAT_EQ(out[0].histogram[k], expected) << "bin " << k;
  }
}

TEST(Shape, MeanAndPopulationStdOfKnownHistograms) {
  // Q0 = origin, Q1 = (0, 1, 0), both normal +z; Q2 = (1, 0, 0), normal (0, sin 60, cos 60).
  //  Q0-Q1 (either order): coplanar, equal normals -> bin 62.
  //  Q0-Q2 (either order): both normals at 90 degrees to the line, no swap; f3 = 0, f2 = -0.866,
  //    f1 = 0 -> bin (2, 0, 2) = 52 (worked out in the search-surface test; same from Q2's side).
  //  Q1-Q2: the source is Q2 (its normal is the more aligned with the line) in both orders;
  //    d = (-1, 1, 0), f3 = 0.612 -> k3 = 4; v = (0.447, 0.447, -0.775), f2 = -0.775 -> k2 = 0;
  //    w . n = -0.387, u . n = 0.5 -> f1 = -0.659 -> k1 = floor(1.976) = 1: bin 1 + 100 = 101.
  // Histograms: Q0 {62, 52}, Q1 {62, 101}, Q2 {52, 101}, each half-half. Every used bin holds
  // {0.5, 0.5, 0}: mean 1/3, population std sqrt(((1/6)^2 * 2 + (1/3)^2) / 3) = sqrt(1/18).
  auto c = std::make_shared<SampleCloud>();
  c->push_back(sample(Eigen::Vector3f::Zero(), Eigen::Vector3f::UnitZ()));
  c->push_back(sample(Eigen::Vector3f(0, 1, 0), Eigen::Vector3f::UnitZ()));
  c->push_back(sample(Eigen::Vector3f(1, 0, 0), Eigen::Vector3f(0, std::sqrt(3.f) / 2, 0.5f)));
  pcl::ibs::IBSShapeEstimation<IBSSample> est;
  est.setInputCloud(finish(c));
  const auto d = describe(est);
  ASSERT_EQ(d.size(), 250u);
  const int used[] = {52, 62, 101};
  for (int k = 0; k < 125; ++k) {
    const bool in = std::find(std::begin(used), std::end(used), k) != std::end(used);
    EXPECT_NEAR(d[k], in ? 1.f / 3 : 0.f, 1e-6f) << "mean, bin " << k;
    EXPECT_NEAR(d[125 + k], in ? std::sqrt(1.f / 18) : 0.f, 1e-6f) << "std, bin " << k;
  }
  const auto& h = est.getSampleHistograms();
  ASSERT_EQ(h.size(), 3u * 125);
  EXPECT_FLOAT_EQ(h[0 * 125 + 62], 0.5f);
  EXPECT_FLOAT_EQ(h[0 * 125 + 52], 0.5f);
  EXPECT_FLOAT_EQ(h[1 * 125 + 62], 0.5f);
  EXPECT_FLOAT_EQ(h[1 * 125 + 101], 0.5f);
  EXPECT_FLOAT_EQ(h[2 * 125 + 52], 0.5f);
  EXPECT_FLOAT_EQ(h[2 * 125 + 101], 0.5f);
}

TEST(Shape, InvariantToRigidMotion) {
  const auto cloud = wavySheet(300, 3);
  const Eigen::Affine3f t = Eigen::Translation3f(-4, 2.5f, 7) *
                            Eigen::AngleAxisf(2.2f, Eigen::Vector3f(0.3f, 1, -0.6f).normalized());
  const auto d0 = shapeOf(cloud);
  const auto d1 = shapeOf(transformed(*cloud, t));
  ASSERT_EQ(d0.size(), 250u);
  ASSERT_EQ(d1.size(), 250u);
  // Pair features are rotation invariant; only a pair whose feature lies within float rounding
  // of a bin edge can change bin, which moves 1/299 of one sample's histogram.
  double max_diff = 0.0, spread = 0.0;
  for (int k = 0; k < 250; ++k) {
    max_diff = std::max(max_diff, static_cast<double>(std::abs(d0[k] - d1[k])));
    spread = std::max(spread, static_cast<double>(d0[k]));
  }
  EXPECT_LT(max_diff, 2e-3);
  EXPECT_GT(spread, 0.05) << "the sheet is curved: the descriptor must not be trivial";
  int occupied = 0;
  for (int k = 0; k < 125; ++k)
    occupied += d0[k] > 0.f;
  EXPECT_GT(occupied, 5);
}

TEST(Shape, InvariantToSampleOrderAndThreadCount) {
  auto cloud = wavySheet(200, 9);
  const auto d0 = shapeOf(cloud, 1);
  auto shuffled = std::make_shared<SampleCloud>(*cloud);
  std::mt19937 rng(4);
  std::shuffle(shuffled->begin(), shuffled->end(), rng);
  const auto d1 = shapeOf(shuffled, 2);
  const auto d2 = shapeOf(cloud, 3);
  for (int k = 0; k < 250; ++k) {
    EXPECT_NEAR(d0[k], d1[k], 1e-6f) << "bin " << k;
    EXPECT_EQ(d0[k], d2[k]) << "bin " << k;
  }
}

TEST(Shape, SymmetricPairLoopEqualsTheOrderedOne) {
  // The whole-set estimator computes each unordered pair once; the per-sample pcl::Feature makes
  // every ordered call. Their histograms must agree bit for bit, including on sets full of ties
  // (the planar grid: every normal at 90 degrees to every line), duplicates and a bad sample.
  auto mixed = std::make_shared<SampleCloud>(*wavySheet(150, 8));
  const auto grid = planarGrid(Eigen::Vector3f::UnitZ());
  for (const auto& s : *grid)
    mixed->push_back(s);
  mixed->push_back((*mixed)[3]); // a duplicate
  mixed->push_back(sample(Eigen::Vector3f(0.5f, 0.5f, 0.5f), Eigen::Vector3f(0, 0, 2.f)));
  mixed->push_back(sample(Eigen::Vector3f(std::numeric_limits<float>::quiet_NaN(), 0, 0),
                          Eigen::Vector3f::UnitZ()));
  finish(mixed);
  for (unsigned threads : {1u, 3u}) {
    pcl::ibs::IBSShapeEstimation<IBSSample> whole;
    whole.setInputCloud(mixed);
    whole.setNumberOfThreads(threads);
    ASSERT_EQ(describe(whole).size(), 250u);
    const auto& rows = whole.getSampleHistograms();
    pcl::ibs::IBSShapeHistogramEstimation per_sample;
    per_sample.setInputCloud(mixed);
    pcl::PointCloud<pcl::PFHSignature125> out;
    per_sample.compute(out);
    ASSERT_EQ(rows.size(), out.size() * 125);
    std::size_t nan_rows = 0;
    for (std::size_t i = 0; i < out.size(); ++i) {
      nan_rows += std::isnan(out[i].histogram[0]);
      for (int k = 0; k < 125; ++k) {
        const float a = rows[i * 125 + k], b = out[i].histogram[k];
        ASSERT_TRUE(a == b || (std::isnan(a) && std::isnan(b)))
            << "sample " << i << " bin " << k << ": " << a << " vs " << b;
      }
    }
    EXPECT_EQ(nan_rows, 1u) << "only the NaN sample";
  }
}

TEST(Shape, SwappingReferenceMirrorsThetaAndPhi) {
  // Negating every normal negates f1 and f3 and keeps f2 (u, v flip, w stays), so bin
  // (k1, k2, k3) of a w.r.t. b becomes bin (4 - k1, k2, 4 - k3) of b w.r.t. a. A bowl is not
  // symmetric under that, so the two descriptors differ: the shape feature is directed.
  const auto c = bowl(250, 21);
  SampleCloud flipped;
  pcl::ibs::orientToReference(*c, 2, 1, flipped);
  const auto d = shapeOf(c);
  const auto f = shapeOf(std::make_shared<SampleCloud>(flipped));
  double differ = 0.0;
  for (int k1 = 0; k1 < 5; ++k1)
    for (int k2 = 0; k2 < 5; ++k2)
      for (int k3 = 0; k3 < 5; ++k3) {
        const int a = bin(k1, k2, k3), m = bin(4 - k1, k2, 4 - k3);
        EXPECT_NEAR(f[a], d[m], 1e-4f) << "mean " << k1 << k2 << k3;
        EXPECT_NEAR(f[125 + a], d[125 + m], 1e-4f) << "std " << k1 << k2 << k3;
        differ = std::max(differ, static_cast<double>(std::abs(f[a] - d[a])));
      }
  EXPECT_GT(differ, 0.05);
}

TEST(Shape, BadInputGivesEmptyOutputAndUndescribableSetsNaN) {
  pcl::ibs::IBSShapeEstimation<IBSSample> est;
  EXPECT_TRUE(describe(est).empty()); // no input
  auto one = std::make_shared<SampleCloud>();
  one->push_back(sample(Eigen::Vector3f::Zero(), Eigen::Vector3f::UnitZ()));
  est.setInputCloud(finish(one));
  auto d = describe(est, false); // a single sample has no pair
  EXPECT_EQ(d.size(), 250u);
  EXPECT_TRUE(allNaN(d));
  auto same = std::make_shared<SampleCloud>();
  for (int k = 0; k < 5; ++k)
    same->push_back(sample(Eigen::Vector3f(1, 2, 3), Eigen::Vector3f::UnitZ()));
  est.setInputCloud(finish(same));
  d = describe(est, false); // all coincide: no valid pair features
  EXPECT_TRUE(allNaN(d));
}

TEST(Shape, SubdivisionsAreAParameterOfThePairLoop) {
  // The signature fixes b = 5; the pair loop under it takes any b: with b = 3 the planar set's
  // pairs land in the middle bin of each axis, 1 + 3 * 1 + 9 * 1.
  pcl::ibs::detail::PackedSamples packed;
  pcl::ibs::detail::packSamples(*planarGrid(Eigen::Vector3f::UnitZ()), nullptr, packed);
  std::vector<float> histograms, d;
  std::vector<std::size_t> valid;
  pcl::ibs::detail::pairFeatureHistogramsSymmetric(packed, 3, 1, histograms, valid);
  ASSERT_EQ(pcl::ibs::histogramMeanAndStd(histograms, 27, valid, d), 100u);
  ASSERT_EQ(d.size(), 54u);
  EXPECT_FLOAT_EQ(d[1 + 3 * 1 + 9 * 1], 1.f);
}

TEST(Shape, TimingAtThousandSamples) {
  // Prints only: timing is the benchmarks' business, not a test's.
  const auto cloud = wavySheet(1000, 1);
  for (unsigned threads : {1u, 0u}) {
    pcl::ibs::IBSShapeEstimation<IBSSample> est;
    est.setInputCloud(cloud);
    est.setNumberOfThreads(threads);
    const auto t0 = std::chrono::steady_clock::now();
    ASSERT_EQ(describe(est).size(), 250u);
    const double ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    std::printf("[ timing   ] shape descriptor, N = 1000 (999000 ordered pairs), %s: %.1f ms\n",
                threads == 1 ? "1 thread" : "all cores", ms);
  }
}

// ----------------------------------------------------------------------------------------------
// DIS

pcl::PointCloud<pcl::PointXYZ>::Ptr boxCorners(const Eigen::Vector3f& lo, const Eigen::Vector3f& hi,
                                               int extra_near_lo = 0) {
  auto c = std::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
  for (int k = 0; k < 8; ++k)
    c->push_back(
        pcl::PointXYZ(k & 1 ? hi.x() : lo.x(), k & 2 ? hi.y() : lo.y(), k & 4 ? hi.z() : lo.z()));
  for (int k = 0; k < extra_near_lo; ++k) // a dense cluster in one corner: moves the centroid
    c->push_back(pcl::PointXYZ(lo.x(), lo.y(), lo.z()));
  return c;
}

TEST(DIS, BoxesWithKnownCentres) {
  const auto a = boxCorners({0, 0, 0}, {1, 1, 1});    // centre (0.5, 0.5, 0.5)
  const auto b = boxCorners({3, 4, 2}, {5, 4.5f, 4}); // centre (4, 4.25, 3)
  pcl::ibs::DISEstimation<pcl::PointXYZ> dis;
  dis.setInputObjects(a, b);
  auto f = describe(dis);
  ASSERT_EQ(f.size(), 2u); // [height displacement, radial separation]
  EXPECT_FLOAT_EQ(f[0], 2.5f);
  EXPECT_FLOAT_EQ(f[1], std::hypot(3.5f, 3.75f));
  // symmetric: absolute values
  dis.setInputObjects(b, a);
  f = describe(dis);
  ASSERT_EQ(f.size(), 2u);
  EXPECT_FLOAT_EQ(f[0], 2.5f);
  EXPECT_FLOAT_EQ(f[1], std::hypot(3.5f, 3.75f));
  // up = +y: height is the y offset, radial the x-z one
  dis.setUpAxis(Eigen::Vector3f(0, 3, 0));
  f = describe(dis);
  ASSERT_EQ(f.size(), 2u);
  EXPECT_FLOAT_EQ(f[0], 3.75f);
  EXPECT_FLOAT_EQ(f[1], std::hypot(3.5f, 2.5f));
}

TEST(DIS, BoxCentreIgnoresSamplingDensityCentroidDoesNot) {
  const auto a = boxCorners({0, 0, 0}, {2, 2, 2}, 992); // 1000 points, 993 at the origin
  const auto b = boxCorners({0, 0, 4}, {2, 2, 6});
  pcl::ibs::DISEstimation<pcl::PointXYZ> dis;
  dis.setInputObjects(a, b);
  auto f = describe(dis);
  ASSERT_EQ(f.size(), 2u);
  EXPECT_FLOAT_EQ(f[0], 4.f);
  EXPECT_NEAR(f[1], 0.f, 1e-6f);
  dis.setReferencePoint(pcl::ibs::DISReferencePoint::Centroid);
  f = describe(dis);
  ASSERT_EQ(f.size(), 2u);
  // centroid of a: 4 of 1000 points at each of x = 2, y = 2, z = 2 -> (0.008, 0.008, 0.008)
  EXPECT_NEAR(f[0], 5.f - 0.008f, 1e-5f);
  EXPECT_NEAR(f[1], std::hypot(1.f - 0.008f, 1.f - 0.008f), 1e-5f);
}

TEST(DIS, BadInputGivesEmptyOutputAndObjectsWithoutFinitePointsNaN) {
  pcl::ibs::DISEstimation<pcl::PointXYZ> dis;
  EXPECT_TRUE(describe(dis).empty()); // no objects
  dis.setInputObjects(boxCorners({0, 0, 0}, {1, 1, 1}),
                      std::make_shared<pcl::PointCloud<pcl::PointXYZ>>());
  EXPECT_TRUE(describe(dis).empty()); // b empty
  EXPECT_FALSE(dis.getFailureReason().empty());
  auto nan = std::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
  nan->push_back(pcl::PointXYZ(std::numeric_limits<float>::quiet_NaN(), 0, 0));
  dis.setInputObjects(boxCorners({0, 0, 0}, {1, 1, 1}), nan);
  EXPECT_TRUE(allNaN(describe(dis, false)));
}

// ----------------------------------------------------------------------------------------------
// Feature sets

TEST(FeatureSets, ConcatenationOrderAndSizes) {
  pcl::ibs::RelationDescriptor d;
  d.shape.assign(250, 0.f);
  d.shape[0] = 1.f;
  d.direction.assign(10, 0.f);
  d.direction[0] = 2.f;
  d.distance.assign(10, 0.f);
  d.distance[0] = 3.f;
  d.betti = {4.f, 5.f};
  d.dis = {6.f, 7.f};
  using FS = pcl::ibs::FeatureSet;
  const auto p = pcl::ibs::concatenate(d, FS::P);
  const auto pdi = pcl::ibs::concatenate(d, FS::PDI);
  const auto pdd = pcl::ibs::concatenate(d, FS::PDD);
  const auto pddb = pcl::ibs::concatenate(d, FS::PDDB);
  const auto dis = pcl::ibs::concatenate(d, FS::DIS);
  EXPECT_EQ(p.size(), 250u);
  EXPECT_EQ(pdi.size(), 260u);
  EXPECT_EQ(pdd.size(), 270u);
  EXPECT_EQ(pddb.size(), 272u);
  EXPECT_EQ(dis, (std::vector<float>{6.f, 7.f}));
  for (FS s : {FS::P, FS::PDI, FS::PDD, FS::PDDB, FS::DIS})
    EXPECT_EQ(pcl::ibs::concatenate(d, s).size(), pcl::ibs::featureSetSize(s));
  EXPECT_EQ(pddb[0], 1.f);
  EXPECT_EQ(pddb[250], 2.f);
  EXPECT_EQ(pddb[260], 3.f);
  EXPECT_EQ(pddb[270], 4.f);
  EXPECT_EQ(pddb[271], 5.f);
  EXPECT_TRUE(std::equal(pdd.begin(), pdd.end(), pddb.begin())) << "sets are prefixes";
  FS parsed;
  ASSERT_TRUE(pcl::ibs::parseFeatureSet("PDDb", parsed));
  EXPECT_EQ(parsed, FS::PDDB);
  EXPECT_FALSE(pcl::ibs::parseFeatureSet("PX", parsed));

  d.betti.clear(); // a set that needs a missing part yields nothing
  EXPECT_TRUE(pcl::ibs::concatenate(d, FS::PDDB).empty());
  EXPECT_EQ(pcl::ibs::concatenate(d, FS::PDD).size(), 270u);
  d.direction[3] = std::numeric_limits<float>::quiet_NaN();
  EXPECT_TRUE(pcl::ibs::concatenate(d, FS::PDI).empty());
}

// ----------------------------------------------------------------------------------------------
// End to end on a real IBS: box 1 above box 2 (gap 0.3), IBS samples built by hand from the IBS
// polygons near the gap (centroid, normal toward label_a, polygon distance).

struct Stacked {
  pcl::ibs::IBSMesh ibs;
  SampleCloud::Ptr samples = std::make_shared<SampleCloud>();
  pcl::PointCloud<pcl::PointXYZ>::Ptr top = std::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
  pcl::PointCloud<pcl::PointXYZ>::Ptr bottom = std::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
};

Stacked stackedBoxes() {
  namespace prim = pcl::ibs::primitives;
  pcl::ibs::Scene scene;
  scene.objects.resize(2);
  scene.objects[0].label = 1;
  scene.objects[0].mesh = std::make_shared<pcl::PolygonMesh>(
      prim::makeBox(Eigen::Vector3f(0, 0, 1.3f), Eigen::Vector3f(1, 1, 2.3f)));
  scene.objects[1].label = 2;
  scene.objects[1].mesh = std::make_shared<pcl::PolygonMesh>(
      prim::makeBox(Eigen::Vector3f(0, 0, 0), Eigen::Vector3f(1, 1, 1)));
  const auto r = pcl_ibs_test::sceneIBS(scene, 1500, 2, 0);
  Stacked s;
  s.ibs = r.ibs;
  for (const auto& p : *r.samples)
    (p.label == 1 ? s.top : s.bottom)->push_back(pcl::PointXYZ(p.x, p.y, p.z));
  for (std::size_t k = 0; k < s.ibs.size(); ++k) {
    const auto& info = s.ibs.info[k];
    if (info.distance > 0.25f)
      continue; // keep the part of the IBS in the gap, as importance sampling would
    // IBSMesh normals point from label_a toward label_b; IBSSample normals toward label_a.
    s.samples->push_back(
        sample(s.ibs.centroid(k), -s.ibs.normal(k), info.distance, info.label_a, info.label_b));
  }
  finish(s.samples);
  return s;
}

TEST(RelationDescriptor, StackedBoxesEndToEnd) {
  const Stacked s = stackedBoxes();
  ASSERT_GT(s.samples->size(), 20u);
  for (const auto& x : *s.samples)
    ASSERT_EQ(x.label_a, 1u) << "box 1 has the lower label";

  pcl::ibs::RelationDescriptorEstimation est;
  est.setInputCloud(s.samples);
  est.setIBS(std::make_shared<pcl::ibs::IBSMesh>(s.ibs));
  est.setObjects(s.top, s.bottom);
  est.setLabels(1, 2);
  pcl::ibs::RelationDescriptor top;
  ASSERT_TRUE(est.compute(top));
  EXPECT_EQ(top.reference, 1u);
  EXPECT_EQ(top.other, 2u);
  // The gap is horizontal: the normal toward the top box is +z -> direction bin 0.
  EXPECT_GT(top.direction[0], 0.9f);
  // Distances ~0.15 (half the gap); the range is half the diagonal of [0,1]^2 x [0,2.3].
  const float range = 0.5f * std::sqrt(1.f + 1.f + 2.3f * 2.3f);
  EXPECT_GT(top.distance[static_cast<int>(0.15f / range * 10)], 0.9f);
  // Betti of a disk-like sheet: b1 = b2 = 0; DIS between box centres: 1.3 up, 0 apart.
  EXPECT_EQ(top.betti, (std::vector<float>{0.f, 0.f}));
  ASSERT_EQ(top.dis.size(), 2u);
  EXPECT_NEAR(top.dis[0], 1.3f, 0.02f);
  EXPECT_NEAR(top.dis[1], 0.f, 0.02f);
  // The sheet is nearly planar with normals along z: bin 62 holds the most mass.
  EXPECT_EQ(std::max_element(top.shape.begin(), top.shape.begin() + 125) - top.shape.begin(),
            bin(2, 2, 2));
  EXPECT_EQ(pcl::ibs::concatenate(top, pcl::ibs::FeatureSet::PDDB).size(), 272u);

  // The bottom box w.r.t. the top one: mirrored direction, same distance, Betti and DIS.
  est.setObjects(s.bottom, s.top);
  est.setLabels(2, 1);
  pcl::ibs::RelationDescriptor bottom;
  ASSERT_TRUE(est.compute(bottom));
  EXPECT_EQ(bottom.reference, 2u);
  EXPECT_GT(bottom.direction[9], 0.9f);
  // Mirrored bin for bin, except across 90 degrees: a sample whose normal is exactly
  // perpendicular to the boxes' axis (the sheet's rim) sits on the edge between bins 4 and 5,
  // and the half-open bins put it in bin 5 seen from either box. So bins 4 and 5 hold the same
  // mass together, and every other bin is the mirror of its partner.
  EXPECT_FLOAT_EQ(bottom.direction[4] + bottom.direction[5], top.direction[4] + top.direction[5]);
  for (int k = 0; k < 10; ++k) {
    if (k != 4 && k != 5) {
      EXPECT_FLOAT_EQ(bottom.direction[k], top.direction[9 - k]) << "bin " << k;
    }
    EXPECT_FLOAT_EQ(bottom.distance[k], top.distance[k]);
  }
  EXPECT_EQ(bottom.betti, top.betti);
  EXPECT_EQ(bottom.dis, top.dis);
}

TEST(RelationDescriptor, BettiOfBallInBoxAndMissingPairs) {
  const auto canonical = pcl_ibs_test::ballInClosedBox();
  const auto r = pcl_ibs_test::sceneIBS(canonical.scene, 3000, 3, 0);
  std::vector<float> betti;
  ASSERT_TRUE(pcl::ibs::bettiFeature(r.ibs, 2, 1, betti));
  EXPECT_EQ(betti, (std::vector<float>{0.f, 1.f})) << canonical.why;
  EXPECT_FALSE(pcl::ibs::bettiFeature(r.ibs, 1, 7, betti));
  EXPECT_TRUE(allNaN(betti));

  // No samples of the requested pair: the estimation reports it.
  pcl::ibs::RelationDescriptorEstimation est;
  est.setInputCloud(planarGrid(Eigen::Vector3f::UnitZ())); // pair (1, 2)
  est.setLabels(1, 3);
  est.setDiagonal(1.f);
  pcl::ibs::RelationDescriptor d;
  EXPECT_FALSE(est.compute(d));
  EXPECT_TRUE(pcl::ibs::concatenate(d, pcl::ibs::FeatureSet::P).empty());
}

} // namespace
