// InteractionBisectorSurface used the way PCL's own surface tests use a reconstruction class:
// both reconstruct() overloads, a point type with more fields (XYZRGBL), setIndices, and bad
// input. The geometry is two parallel planes 0.5 apart, whose IBS is the plane midway.
#include <pcl/common/io.h>
#include <pcl/conversions.h>
#include <pcl/ibs/betti_numbers.h>
#include <pcl/ibs/interaction_bisector_surface.h>
#include <pcl/point_types.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <type_traits>

namespace {

/** Two n x n grids, label 1 at z = 0 and label 2 at z = 0.5; rgb encodes the point index, so
 * a point can be recognised after the IBS reorders and copies them. */
template <typename PointT>
typename pcl::PointCloud<PointT>::Ptr twoPlanes(int n = 12) {
  auto cloud = std::make_shared<pcl::PointCloud<PointT>>();
  for (const std::uint32_t label : {1u, 2u})
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) {
        PointT p;
        p.x = static_cast<float>(i) / (n - 1);
        p.y = static_cast<float>(j) / (n - 1);
        p.z = label == 1u ? 0.f : 0.5f;
        p.label = label;
        if constexpr (std::is_same_v<PointT, pcl::PointXYZRGBL>)
          p.rgba = static_cast<std::uint32_t>(cloud->size()) | 0xff000000u;
        cloud->push_back(p);
      }
  return cloud;
}

/** IBS vertices over the middle of the grids, and how many of them leave the plane z = 0.25. */
template <typename PointT>
std::pair<int, int> midPlaneVertices(const pcl::PointCloud<PointT>& v) {
  int central = 0, off = 0;
  for (const auto& p : v)
    if (p.x > 0.2f && p.x < 0.8f && p.y > 0.2f && p.y < 0.8f && p.z > 0.f && p.z < 0.5f) {
      ++central;
      off += std::abs(p.z - 0.25f) > 1e-4f;
    }
  return {central, off};
}

TEST(IBSPclContract, BothReconstructOverloadsGiveTheMidPlane) {
  pcl::ibs::InteractionBisectorSurface<pcl::PointXYZL> ibs;
  ibs.setInputCloud(twoPlanes<pcl::PointXYZL>());
  pcl::PolygonMesh mesh;
  ibs.reconstruct(mesh);
  pcl::PointCloud<pcl::PointXYZL> points;
  std::vector<pcl::Vertices> polygons;
  ibs.reconstruct(points, polygons);

  ASSERT_FALSE(polygons.empty());
  ASSERT_EQ(mesh.polygons.size(), polygons.size());
  pcl::PointCloud<pcl::PointXYZ> mesh_points;
  pcl::fromPCLPointCloud2(mesh.cloud, mesh_points);
  ASSERT_EQ(mesh_points.size(), points.size());
  for (std::size_t i = 0; i < points.size(); ++i)
    EXPECT_EQ(mesh_points[i].getVector3fMap(), points[i].getVector3fMap());
  for (std::size_t k = 0; k < polygons.size(); ++k)
    EXPECT_EQ(mesh.polygons[k].vertices, polygons[k].vertices);
  const auto [central, off] = midPlaneVertices(points);
  EXPECT_GT(central, 0);
  EXPECT_EQ(off, 0);
  EXPECT_EQ(pcl::ibs::computeBettiNumbers(ibs.getIBS()), (pcl::ibs::BettiNumbers{1, 0, 0}));
  EXPECT_TRUE(ibs.getLastError().empty());
}

TEST(IBSPclContract, ReconstructIsRepeatable) {
  // The same input gives the same mesh, vertex for vertex, on the same object and on a new one.
  const auto cloud = twoPlanes<pcl::PointXYZL>();
  pcl::ibs::InteractionBisectorSurface<pcl::PointXYZL> a, b;
  a.setInputCloud(cloud);
  b.setInputCloud(cloud);
  pcl::PointCloud<pcl::PointXYZL> p1, p2, p3;
  std::vector<pcl::Vertices> f1, f2, f3;
  a.reconstruct(p1, f1);
  a.reconstruct(p2, f2);
  b.reconstruct(p3, f3);
  ASSERT_FALSE(f1.empty());
  for (const auto* other : {&p2, &p3}) {
    ASSERT_EQ(p1.size(), other->size());
    std::size_t differ = 0;
    for (std::size_t i = 0; i < p1.size(); ++i)
      differ += p1[i].getVector3fMap() != (*other)[i].getVector3fMap();
    EXPECT_EQ(differ, 0u);
  }
  EXPECT_EQ(f1.size(), f2.size());
  EXPECT_EQ(f1.size(), f3.size());
}

TEST(IBSPclContract, XYZRGBLGivesTheSameSurfaceAndKeepsTheColours) {
  const auto rgbl = twoPlanes<pcl::PointXYZRGBL>();
  pcl::ibs::InteractionBisectorSurface<pcl::PointXYZRGBL> coloured;
  coloured.setInputCloud(rgbl);
  pcl::PolygonMesh a;
  coloured.reconstruct(a);
  pcl::ibs::InteractionBisectorSurface<pcl::PointXYZL> plain;
  plain.setInputCloud(twoPlanes<pcl::PointXYZL>());
  pcl::PolygonMesh b;
  plain.reconstruct(b);
  EXPECT_EQ(a.polygons.size(), b.polygons.size());
  EXPECT_EQ(coloured.getIBS().vertices.size(), plain.getIBS().vertices.size());

  // Every sample the IBS kept from the input carries that input point's colour and label.
  const auto& samples = *coloured.getSamples();
  const auto& origin = coloured.getSampleInputIndices();
  ASSERT_EQ(samples.size(), origin.size());
  std::size_t from_input = 0;
  for (std::size_t i = 0; i < samples.size(); ++i) {
    if (origin[i] < 0)
      continue;
    ++from_input;
    const auto& in = (*rgbl)[static_cast<std::size_t>(origin[i])];
    EXPECT_EQ(samples[i].rgba, in.rgba);
    EXPECT_EQ(samples[i].label, in.label);
  }
  EXPECT_EQ(from_input, rgbl->size());
}

TEST(IBSPclContract, SetIndicesEqualsTheExtractedCloud) {
  // Keep the inner 8 x 8 of each 12 x 12 grid: the IBS of the indexed cloud must be the IBS of
  // the copied subset (a second route), and the sample indices must refer to the full cloud.
  const auto cloud = twoPlanes<pcl::PointXYZL>();
  auto indices = std::make_shared<pcl::Indices>();
  for (std::size_t i = 0; i < cloud->size(); ++i) {
    const auto& p = (*cloud)[i];
    if (p.x > 0.15f && p.x < 0.85f && p.y > 0.15f && p.y < 0.85f)
      indices->push_back(static_cast<pcl::index_t>(i));
  }
  ASSERT_EQ(indices->size(), 2u * 8u * 8u);
  pcl::ibs::InteractionBisectorSurface<pcl::PointXYZL> indexed;
  indexed.setInputCloud(cloud);
  indexed.setIndices(indices);
  pcl::PointCloud<pcl::PointXYZL> indexed_points;
  std::vector<pcl::Vertices> indexed_polygons;
  indexed.reconstruct(indexed_points, indexed_polygons);

  auto subset = std::make_shared<pcl::PointCloud<pcl::PointXYZL>>();
  pcl::copyPointCloud(*cloud, *indices, *subset);
  pcl::ibs::InteractionBisectorSurface<pcl::PointXYZL> copied;
  copied.setInputCloud(subset);
  pcl::PointCloud<pcl::PointXYZL> copied_points;
  std::vector<pcl::Vertices> copied_polygons;
  copied.reconstruct(copied_points, copied_polygons);

  ASSERT_FALSE(indexed_polygons.empty());
  EXPECT_EQ(indexed_polygons.size(), copied_polygons.size());
  ASSERT_EQ(indexed_points.size(), copied_points.size());
  for (std::size_t i = 0; i < indexed_points.size(); ++i)
    EXPECT_EQ(indexed_points[i].getVector3fMap(), copied_points[i].getVector3fMap());
  for (const auto i : indexed.getSampleInputIndices())
    if (i >= 0) {
      EXPECT_TRUE(std::find(indices->begin(), indices->end(), i) != indices->end());
    }
}

TEST(IBSPclContract, BadInputGivesAnEmptyOutputAndAReason) {
  pcl::ibs::InteractionBisectorSurface<pcl::PointXYZL> ibs;
  pcl::PolygonMesh mesh;
  ibs.reconstruct(mesh); // no input at all
  EXPECT_TRUE(mesh.polygons.empty());
  EXPECT_FALSE(ibs.getLastError().empty());

  auto one_object = twoPlanes<pcl::PointXYZL>();
  for (auto& p : *one_object)
    p.label = 1;
  ibs.setInputCloud(one_object);
  ibs.reconstruct(mesh);
  EXPECT_TRUE(mesh.polygons.empty());
  EXPECT_TRUE(ibs.getIBS().empty());
  EXPECT_NE(ibs.getLastError().find("at least two"), std::string::npos) << ibs.getLastError();

  ibs.setInputCloud(twoPlanes<pcl::PointXYZL>());
  ibs.setBoundingSphereScale(0.5f); // a sphere smaller than the scene cannot trim it
  ibs.reconstruct(mesh);
  EXPECT_TRUE(mesh.polygons.empty());
  EXPECT_NE(ibs.getLastError().find("sphere"), std::string::npos) << ibs.getLastError();

  ibs.setBoundingSphereScale(1.5f); // and the same object recovers
  ibs.reconstruct(mesh);
  EXPECT_FALSE(mesh.polygons.empty());
  EXPECT_TRUE(ibs.getLastError().empty());
}

} // namespace
