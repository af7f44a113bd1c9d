// The box baselines (box_baseline.h) on boxes whose numbers are worked out by hand, and the
// benchmark's splits (relation_benchmark.h): groups never straddle a split, the
// out-of-distribution test side holds the held-out families and the larger pairs only; on
// generated data sets no group and no real mesh file is on both sides of any split.
#include <pcl/ibs/analysis/box_baseline.h>
#include <pcl/ibs/analysis/relation_benchmark.h>
#include <pcl/ibs/generators/honest_pair_dataset.h>

#include "honest_pairs.h"

#include <pcl/conversions.h>

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <set>

namespace {

/** The 8 corners of [lo, hi] (a box's extreme points are all the baselines look at). */
pcl::PointCloud<pcl::PointXYZ> corners(const Eigen::Vector3f& lo, const Eigen::Vector3f& hi) {
  pcl::PointCloud<pcl::PointXYZ> c;
  for (int i = 0; i < 8; ++i)
    c.push_back(pcl::PointXYZ((i & 1) ? hi.x() : lo.x(), (i & 2) ? hi.y() : lo.y(),
                              (i & 4) ? hi.z() : lo.z()));
  return c;
}

TEST(BoxBaseline, CubeAboveAWideSlab) {
  // a = [0,1]^2 x [2,3] floats 1 above b = [0,2]^2 x [0,1].
  const auto a = corners({0, 0, 2}, {1, 1, 3});
  const auto b = corners({0, 0, 0}, {2, 2, 1});
  const float u = (std::sqrt(3.f) + 3.f) / 2; // mean diagonal
  const std::vector<float> expected = {0, 0,  1 / u, -3 / u, -0.5f / u, -0.5f / u, 2 / u, 1,
                                       1, -1, 1,     1,      0,         0.5f,      0.5f,  0};
  const auto f = pcl::ibs::boxFeatures(a, b);
  ASSERT_EQ(f.size(), 16u);
  for (std::size_t k = 0; k < 16; ++k)
    EXPECT_NEAR(f[k], expected[k], 1e-6f) << "feature " << k;
  const auto dis = pcl::ibs::signedDIS(a, b);
  ASSERT_EQ(dis.size(), 2u);
  EXPECT_NEAR(dis[0], 2 / u, 1e-6f);
  EXPECT_NEAR(dis[1], std::sqrt(0.5f) / u, 1e-6f);
  // Seen from b: above and below swap sign, the distance does not.
  const auto back = pcl::ibs::signedDIS(b, a);
  EXPECT_NEAR(back[0], -dis[0], 1e-6f);
  EXPECT_NEAR(back[1], dis[1], 1e-6f);
}

TEST(BoxBaseline, UpAxisIsRespected) {
  // The same pair with y up: a's box lies above b's along y.
  const auto a = corners({0, 2, 0}, {1, 3, 1});
  const auto b = corners({0, 0, 0}, {2, 1, 2});
  const auto dis = pcl::ibs::signedDIS(a, b, Eigen::Vector3f::UnitY());
  const float u = (std::sqrt(3.f) + 3.f) / 2;
  EXPECT_NEAR(dis[0], 2 / u, 1e-6f);
  const auto f = pcl::ibs::boxFeatures(a, b, Eigen::Vector3f::UnitY());
  ASSERT_EQ(f.size(), 16u);
  EXPECT_NEAR(f[2], 1 / u, 1e-6f); // the gap along up
}

TEST(BoxBaseline, EmptyObjectIsRefused) {
  EXPECT_TRUE(pcl::ibs::boxFeatures({}, corners({0, 0, 0}, {1, 1, 1})).empty());
  EXPECT_TRUE(pcl::ibs::signedDIS(corners({0, 0, 0}, {1, 1, 1}), {}).empty());
}

/** The mesh vertices of a pair's object k (what BOX of a scene pair is computed on). */
pcl::PointCloud<pcl::PointXYZ> verticesOf(const pcl::ibs::PairSample& p, std::size_t k) {
  pcl::PointCloud<pcl::PointXYZ> c;
  pcl::fromPCLPointCloud2(p.scene.objects[k].mesh->cloud, c);
  return c;
}

TEST(BoxBaseline, MembersOfEveryHardGroupHaveTheSame16Numbers) {
  // A hard group is box-identical: whatever tells its members apart is not in their boxes, so
  // BOX can only guess (at most one member of each group right). Every kind, 3 data seeds.
  std::set<std::string> kinds;
  for (unsigned seed : {1u, 2u, 3u}) {
    const auto pairs = pcl_ibs_test::honestPairs(2, 12, seed);
    // Each group's pairs as built (a w.r.t. b) and their mirrored twins, in order.
    std::map<std::string, std::vector<std::vector<float>>> as_built, twins;
    for (std::size_t i = 0; i < pairs.size(); ++i) {
      const auto& p = pairs[i];
      if (p.hard.empty())
        continue;
      kinds.insert(p.hard);
      (i % 2 ? twins : as_built)[p.group].push_back(
          pcl::ibs::boxFeatures(verticesOf(p, 0), verticesOf(p, 1)));
    }
    ASSERT_FALSE(as_built.empty());
    for (const auto* members : {&as_built, &twins})
      for (const auto& [group, f] : *members) {
        ASSERT_EQ(f.size(), 2u) << group;
        ASSERT_EQ(f[0].size(), 16u) << group;
        ASSERT_EQ(f[1].size(), 16u) << group;
        for (std::size_t k = 0; k < 16; ++k) // dimensionless; float noise of a 90-degree turn
          EXPECT_NEAR(f[0][k], f[1][k], 1e-5f)
              << "seed " << seed << " " << group << " number " << k;
      }
  }
  EXPECT_EQ(kinds, (std::set<std::string>{"cutout", "lid", "link", "ring"}));
}

/** 60 groups of two pairs (classes 2k-1, 2k of 1..16), 12 of them hard; families and sizes
 * vary with the group. */
pcl::ibs::LabelledDescriptors syntheticData() {
  pcl::ibs::LabelledDescriptors d;
  const char* families[] = {"primitive", "classic", "furniture", "household", "hanging"};
  for (int g = 0; g < 60; ++g)
    for (int twin = 0; twin < 2; ++twin) {
      d.descriptors.emplace_back();
      d.labels.push_back(2 * (g % 8) + 1 + twin);
      d.complex.push_back(false);
      d.groups.push_back("g" + std::to_string(g));
      d.families.push_back(families[g % 5]);
      d.sizes.push_back(0.1f + 0.05f * static_cast<float>((g * 7) % 60));
      d.hard.push_back(g % 5 == 1 ? "lid" : "");
    }
  return d;
}

TEST(RelationBenchmark, GroupSplitKeepsGroupsTogether) {
  const auto d = syntheticData();
  const auto s = pcl::ibs::groupSplit(d, 0.7, 3);
  EXPECT_EQ(s.train.size() + s.test.size(), d.labels.size());
  std::set<std::string> train_groups, test_groups;
  for (auto i : s.train)
    train_groups.insert(d.groups[i]);
  for (auto i : s.test)
    test_groups.insert(d.groups[i]);
  for (const auto& g : test_groups)
    EXPECT_EQ(train_groups.count(g), 0u) << g << " on both sides";
  EXPECT_NEAR(static_cast<double>(s.train.size()) / d.labels.size(), 0.7, 0.1);
  bool hard_tested = false;
  for (auto i : s.test)
    hard_tested |= !d.hard[i].empty();
  EXPECT_TRUE(hard_tested);
}

TEST(RelationBenchmark, OutOfDistributionSidesDoNotMeet) {
  const auto d = syntheticData();
  pcl::ibs::BenchmarkParameters p;
  float lo = 0, hi = 0;
  const auto s = pcl::ibs::oodSplit(d, p, &lo, &hi);
  ASSERT_FALSE(s.train.empty());
  ASSERT_FALSE(s.test.empty());
  EXPECT_LT(lo, hi);
  for (auto i : s.train) {
    EXPECT_NE(d.families[i], "furniture");
    EXPECT_NE(d.families[i], "household");
    EXPECT_LE(d.sizes[i], lo);
  }
  for (auto i : s.test)
    EXPECT_TRUE(d.families[i] == "furniture" || d.families[i] == "household" || d.sizes[i] > hi);
  std::set<std::string> train_groups;
  for (auto i : s.train)
    train_groups.insert(d.groups[i]);
  for (auto i : s.test)
    EXPECT_EQ(train_groups.count(d.groups[i]), 0u);
}

/** What the splits read of a generated data set (no descriptors needed). */
pcl::ibs::LabelledDescriptors splitInput(const std::vector<pcl::ibs::PairSample>& pairs) {
  pcl::ibs::LabelledDescriptors d;
  for (const auto& p : pairs) {
    d.descriptors.emplace_back();
    d.labels.push_back(p.class_id);
    d.complex.push_back(p.complex);
    d.groups.push_back(p.group);
    d.families.push_back(p.family);
    d.sizes.push_back(p.scale);
    d.hard.push_back(p.hard);
    d.sources_a.push_back(p.source_a);
    d.sources_b.push_back(p.source_b);
  }
  return d;
}

/** Fails the test if a group or a real mesh file is on both sides of s. */
void expectSidesApart(const pcl::ibs::LabelledDescriptors& d, const pcl::ibs::BenchmarkSplit& s,
                      const std::string& what) {
  std::set<std::string> train_groups, train_meshes;
  for (auto i : s.train) {
    train_groups.insert(d.groups[i]);
    for (const auto& f : pcl::ibs::pairMeshFiles(d, i))
      train_meshes.insert(f);
  }
  std::size_t groups_on_both = 0, meshes_on_both = 0;
  for (auto i : s.test) {
    groups_on_both += train_groups.count(d.groups[i]);
    for (const auto& f : pcl::ibs::pairMeshFiles(d, i))
      meshes_on_both += train_meshes.count(f);
  }
  EXPECT_EQ(groups_on_both, 0u) << what;
  EXPECT_EQ(meshes_on_both, 0u) << what;
  EXPECT_FALSE(s.train.empty()) << what;
  EXPECT_FALSE(s.test.empty()) << what;
}

TEST(RelationBenchmark, NoGroupAndNoMeshFileOnBothSidesOfAnySplit) {
  for (unsigned data_seed : {1u, 2u, 3u}) {
    const auto d = splitInput(pcl_ibs_test::honestPairs(120, 8, data_seed));
    std::size_t real = 0;
    for (std::size_t i = 0; i < d.labels.size(); ++i)
      real += !pcl::ibs::pairMeshFiles(d, i).empty();
    ASSERT_GT(real, d.labels.size() / 4) << "the data set should use real meshes";
    for (unsigned split_seed : {1u, 2u, 3u}) {
      const std::string what =
          "data seed " + std::to_string(data_seed) + ", split seed " + std::to_string(split_seed);
      const auto s = pcl::ibs::groupSplit(d, 0.7, split_seed);
      expectSidesApart(d, s, "group split, " + what);
      // Every pair is on a side or counted as mixing the sides.
      EXPECT_EQ(s.train.size() + s.test.size() + s.mixed_left_out, d.labels.size()) << what;
      EXPECT_GT(s.train_meshes, 0u);
      EXPECT_GT(s.test_meshes, 0u);
      pcl::ibs::BenchmarkParameters p;
      p.grid.seed = split_seed;
      const auto ood = pcl::ibs::oodSplit(d, p);
      expectSidesApart(d, ood, "OOD split, " + what);
      // Training sees no object of a held-out family, in either role.
      for (auto i : ood.train)
        for (const auto& f : pcl::ibs::pairMeshFiles(d, i))
          EXPECT_TRUE(f.rfind("furniture/", 0) != 0 && f.rfind("household/", 0) != 0)
              << f << " in OOD training, " << what;
    }
  }
}

} // namespace
