// The sampling core under MeshSampling and IBSImportanceSampling on answers known without it:
// systematic allocation's totals and per-triangle floor/ceil shares, the capacity carry, the
// corners and mean of uniform points in a triangle, and the regular split's centroids.
#include <pcl/ibs/filters/triangle_sampling.h>

#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <tuple>
#include <vector>

namespace ts = pcl::ibs::triangle_sampling;
using Allocation = ts::SystematicAllocation;

TEST(TriangleSampling, OneOffsetGivesFloorOrCeilOfEachShareAndNInAll) {
  // Shares 0.7, 2.5, 0.3, 3.1, 3.4 (N = 10): each triangle gets floor or ceil of its share.
  const std::vector<double> shares{0.7, 2.5, 0.3, 3.1, 3.4};
  for (unsigned seed = 0; seed < 50; ++seed) {
    std::mt19937 rng(seed);
    Allocation allocation(rng, Allocation::Offsets::kOne);
    double cumulative = 0.0;
    std::uint64_t total = 0;
    for (const double share : shares) {
      cumulative += share;
      const auto n = allocation.next(cumulative);
      EXPECT_GE(static_cast<double>(n), std::floor(share)) << "seed " << seed;
      EXPECT_LE(static_cast<double>(n), std::ceil(share)) << "seed " << seed;
      total += n;
    }
    EXPECT_EQ(total, 10u) << "seed " << seed;
  }
}

TEST(TriangleSampling, PerSlotOffsetsHitAnIntegerTotalAndKeepRunsWithinTwo) {
  // 1000 triangles of share 0.1 each: 100 in all, and any 100 consecutive triangles (share 10)
  // get 8 to 12.
  std::mt19937 rng(7);
  Allocation allocation(rng, Allocation::Offsets::kPerSlot);
  std::vector<std::uint64_t> counts;
  for (int i = 1; i <= 1000; ++i)
    counts.push_back(allocation.next(0.1 * i));
  std::uint64_t total = 0;
  for (const auto n : counts)
    total += n;
  EXPECT_EQ(total, 100u);
  for (std::size_t start = 0; start + 100 <= counts.size(); start += 50) {
    std::uint64_t run = 0;
    for (std::size_t i = start; i < start + 100; ++i)
      run += counts[i];
    EXPECT_GE(run, 8u);
    EXPECT_LE(run, 12u);
  }
}

TEST(TriangleSampling, CapacitySurplusGoesToTheNextTriangle) {
  std::mt19937 rng(3);
  Allocation allocation(rng, Allocation::Offsets::kOne);
  // A share of 5 in a triangle that holds 2: 2 there, the other 3 carried to the next.
  EXPECT_EQ(allocation.next(5.0, 2), 2u);
  EXPECT_EQ(allocation.next(5.0), 3u);
  EXPECT_EQ(allocation.next(5.0), 0u);
}

TEST(TriangleSampling, UniformPointInTriangleSpansTheTriangle) {
  const Eigen::Vector3d a(0, 0, 0), b(2, 0, 0), c(0, 3, 1);
  EXPECT_TRUE(ts::uniformPointInTriangle(a, b, c, 0.0, 0.7).isApprox(a));
  EXPECT_TRUE(ts::uniformPointInTriangle(a, b, c, 1.0, 0.0).isApprox(b));
  EXPECT_TRUE(ts::uniformPointInTriangle(a, b, c, 1.0, 1.0).isApprox(c));
  // A uniform grid of (u1, u2) gives uniform points: their mean is the centroid.
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  const int n = 400;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      sum += ts::uniformPointInTriangle(a, b, c, (i + 0.5) / n, (j + 0.5) / n);
  EXPECT_LT((sum / (n * n) - (a + b + c) / 3.0).norm(), 1e-3);
}

TEST(TriangleSampling, SubTriangleCentroidsAreTheRegularSplitsCentroids) {
  const Eigen::Vector3d a(0, 0, 0), b(3, 0, 0), c(0, 3, 0);
  // k = 3 splits the right triangle into 9 triangles of legs 1, centroids at (i + 1/3, j + 1/3)
  // ("up") and (i + 2/3, j + 2/3) ("down") with i + j <= 2 resp. <= 1.
  std::set<std::tuple<long, long>> expected, got;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; i + j < 3; ++j) {
      expected.emplace(std::lround(3 * (i + 1.0 / 3)), std::lround(3 * (j + 1.0 / 3)));
      if (i + j < 2)
        expected.emplace(std::lround(3 * (i + 2.0 / 3)), std::lround(3 * (j + 2.0 / 3)));
    }
  ASSERT_EQ(expected.size(), 9u);
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (std::uint64_t idx = 0; idx < 9; ++idx) {
    const Eigen::Vector3d p = ts::subTriangleCentroid(a, b, c, 3, idx);
    got.emplace(std::lround(3 * p.x()), std::lround(3 * p.y()));
    mean += p / 9.0;
  }
  EXPECT_EQ(got, expected);
  EXPECT_TRUE(mean.isApprox((a + b + c) / 3.0));
}

namespace {
/** The corners of the unit square in z = 0, counter-clockwise from the origin. */
pcl::PointCloud<pcl::PointXYZ> unitSquare() {
  pcl::PointCloud<pcl::PointXYZ> v;
  const float xy[4][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  for (const auto& c : xy)
    v.push_back({c[0], c[1], 0.f});
  return v;
}
} // namespace

TEST(TriangleSampling, CentroidTrianglesOfAQuadMeetAtItsCentreFromEveryFirstCorner) {
  // The unit square listed from each corner: always the same four triangles from (0.5, 0.5),
  // a quarter of the area each; a triangle is passed through as it is.
  const pcl::PointCloud<pcl::PointXYZ> v = unitSquare();
  for (int first = 0; first < 4; ++first) {
    pcl::Vertices quad;
    for (int k = 0; k < 4; ++k)
      quad.vertices.push_back((first + k) % 4);
    int triangles = 0;
    ts::forEachCentroidTriangle(quad, v, [&](const auto& p0, const auto& p1, const auto& p2) {
      EXPECT_TRUE(p0.isApprox(Eigen::Vector3f(0.5f, 0.5f, 0.f))) << "first corner " << first;
      EXPECT_FLOAT_EQ(0.5f * (p1 - p0).cross(p2 - p0).norm(), 0.25f);
      ++triangles;
    });
    EXPECT_EQ(triangles, 4);
  }
  pcl::Vertices triangle;
  triangle.vertices = {2, 0, 1};
  int calls = 0;
  ts::forEachCentroidTriangle(triangle, v, [&](const auto& p0, const auto& p1, const auto& p2) {
    EXPECT_EQ(p0, v[2].getVector3fMap());
    EXPECT_EQ(p1, v[0].getVector3fMap());
    EXPECT_EQ(p2, v[1].getVector3fMap());
    ++calls;
  });
  EXPECT_EQ(calls, 1);
}

TEST(TriangleSampling, FanTriangulationOfAQuad) {
  const pcl::PointCloud<pcl::PointXYZ> v = unitSquare();
  pcl::Vertices quad;
  quad.vertices = {0, 1, 2, 3};
  EXPECT_TRUE(ts::verticesInRange(quad, v.size()));
  EXPECT_FALSE(ts::verticesInRange(quad, 3));
  double area = 0.0;
  int triangles = 0;
  ts::forEachFanTriangle(quad, v, [&](const auto& p0, const auto& p1, const auto& p2) {
    EXPECT_EQ(p0, v[0].getVector3fMap());
    area += 0.5 * (p1 - p0).cross(p2 - p0).norm();
    ++triangles;
  });
  EXPECT_EQ(triangles, 2);
  EXPECT_FLOAT_EQ(area, 1.0);
}
