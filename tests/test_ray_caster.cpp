// RayCaster (Embree 3) against answers known without it: distances from inside and outside an
// axis-aligned box in closed form, a sphere's radius, a sampled plane's height, and misses.
#include <pcl/ibs/primitives.h>
#include <pcl/ibs/ray_caster.h>

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

namespace {

using pcl::ibs::RayCaster;

/** Distance from a point inside the box [-h, h]^3 to its surface along unit d (slab formula). */
float insideBoxDistance(const Eigen::Vector3f& o, const Eigen::Vector3f& d, float h) {
  float t = std::numeric_limits<float>::infinity();
  for (int i = 0; i < 3; ++i)
    if (d[i] != 0.f)
      t = std::min(t, ((d[i] > 0.f ? h : -h) - o[i]) / d[i]);
  return t;
}

RayCaster::Directions randomDirections(int n, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<float> g;
  RayCaster::Directions out;
  while (static_cast<int>(out.size()) < n) {
    const Eigen::Vector3f d(g(rng), g(rng), g(rng));
    if (d.norm() > 1e-3f)
      out.push_back(d.normalized());
  }
  return out;
}

TEST(RayCaster, DistancesInsideABoxAreTheSlabDistances) {
  RayCaster caster;
  ASSERT_TRUE(caster.setMesh(pcl::ibs::primitives::makeBox({-1, -1, -1}, {1, 1, 1})))
      << caster.getLastError();
  const Eigen::Vector3f origin(0.2f, -0.3f, 0.1f);
  const auto directions = randomDirections(500, 1);
  std::vector<float> stream;
  caster.cast(origin, directions, stream);
  ASSERT_EQ(stream.size(), directions.size());
  for (std::size_t i = 0; i < directions.size(); ++i) {
    const float expected = insideBoxDistance(origin, directions[i], 1.f);
    EXPECT_NEAR(caster.cast(origin, directions[i]), expected, 1e-5f * expected);
    EXPECT_NEAR(stream[i], expected, 1e-5f * expected);
  }
}

TEST(RayCaster, OutsideRaysHitTheNearFaceOrMiss) {
  RayCaster caster;
  ASSERT_TRUE(caster.setMesh(pcl::ibs::primitives::makeBox({-1, -1, -1}, {1, 1, 1})));
  EXPECT_NEAR(caster.cast({5, 0, 0}, {-1, 0, 0}), 4.f, 1e-5f);
  EXPECT_NEAR(caster.cast({5, 0, 0}, {-3, 0, 0}), 4.f, 1e-5f) << "directions need not be unit";
  EXPECT_TRUE(std::isinf(caster.cast({5, 0, 0}, {1, 0, 0})));
  EXPECT_TRUE(std::isinf(caster.cast({5, 3, 0}, {-1, 0, 0}))) << "passes beside the box";
  EXPECT_TRUE(std::isinf(caster.cast({5, 0, 0}, {0, 0, 0})));
}

TEST(RayCaster, FromTheCentreOfASphereEveryRayHitsAtTheRadius) {
  RayCaster caster;
  ASSERT_TRUE(caster.setMesh(pcl::ibs::primitives::makeSphere({1, 2, 3}, 0.5f, 4)));
  const auto directions = randomDirections(400, 2);
  std::vector<float> d;
  caster.cast({1, 2, 3}, directions, d);
  for (const float x : d) {
    EXPECT_LE(x, 0.5f * 1.0001f);
    EXPECT_GE(x, 0.5f * 0.995f) << "a 4-times subdivided icosphere is within 0.5 % of the ball";
  }
}

TEST(RayCaster, ASampledPlaneStopsEveryRayAtItsHeight) {
  // A plane z = 0 sampled every 1 cm: no downward ray slips through, and each stops within one
  // sphere radius above the plane.
  pcl::PointCloud<pcl::PointXYZ> plane;
  for (int i = -50; i <= 50; ++i)
    for (int j = -50; j <= 50; ++j)
      plane.push_back(pcl::PointXYZ(0.01f * i, 0.01f * j, 0.f));
  RayCaster caster;
  ASSERT_TRUE(caster.setPoints(plane)) << caster.getLastError();
  EXPECT_NEAR(caster.getPointRadius(), RayCaster::kPointRadiusFactor * 0.01f, 1e-6f);
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> u(-0.4f, 0.4f);
  for (int k = 0; k < 300; ++k) {
    const float d = caster.cast({u(rng), u(rng), 1.f}, {0, 0, -1});
    ASSERT_TRUE(std::isfinite(d)) << "a ray slipped through the sampled plane";
    EXPECT_GE(d, 1.f - caster.getPointRadius() - 1e-5f);
    EXPECT_LE(d, 1.f + 1e-5f);
  }
  EXPECT_TRUE(std::isinf(caster.cast({2, 0, 1}, {0, 0, -1}))) << "beside the plane";
}

TEST(RayCaster, BadInputIsRefusedWithAReason) {
  RayCaster caster;
  EXPECT_TRUE(caster.empty());
  EXPECT_TRUE(std::isinf(caster.cast({0, 0, 0}, {1, 0, 0}))) << "an empty caster hits nothing";
  EXPECT_FALSE(caster.setMesh(pcl::PolygonMesh()));
  EXPECT_NE(caster.getLastError().find("no triangle"), std::string::npos);

  pcl::PolygonMesh broken = pcl::ibs::primitives::makeBox({0, 0, 0}, {1, 1, 1});
  broken.polygons[0].vertices[0] = 1000;
  EXPECT_FALSE(caster.setMesh(broken));
  EXPECT_NE(caster.getLastError().find("out of range"), std::string::npos);
  EXPECT_TRUE(caster.empty());

  pcl::PointCloud<pcl::PointXYZ> nan_only;
  nan_only.push_back(pcl::PointXYZ(NAN, 0, 0));
  EXPECT_FALSE(caster.setPoints(nan_only));
  pcl::PointCloud<pcl::PointXYZ> one;
  one.push_back(pcl::PointXYZ(0, 0, 0));
  EXPECT_FALSE(caster.setPoints(one, -1.f));
  EXPECT_FALSE(caster.setPoints(one)) << "one point has no spacing: a radius must be given";
  EXPECT_TRUE(caster.setPoints(one, 0.1f));
  EXPECT_NEAR(caster.cast({0, 0, 1}, {0, 0, -1}), 0.9f, 1e-5f) << "a sphere of radius 0.1";
}

} // namespace
