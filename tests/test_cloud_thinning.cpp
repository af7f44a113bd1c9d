// CloudThinning<PointT> used as PCL's own tests use pcl::Filter (test/filters/test_filters.cpp):
// every field of a kept point survives, setIndices restricts the input, the negative and the
// removed indices partition it, NaNs leave, organized input stays organized on request, and
// missing or empty input gives an empty output and a PCL_ERROR instead of a crash.
#include <pcl/common/io.h>
#include <pcl/ibs/filters/cloud_thinning.h>
#include <pcl/point_types.h>

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <set>
#include <string>

namespace {

using pcl::ibs::CloudThinning;

/** An organized 60 x 40 scan of the tilted plane z = 0.3 x + 0.2 y (step 1 cm) with dropouts:
 * every 7th point and one whole row NaN. Points carry what PointT holds besides xyz, distinct
 * per point (label = index, colour from the index, normal = the plane's, curvature = index), so
 * a field copied from the wrong point shows. */
template <typename PointT>
typename pcl::PointCloud<PointT>::Ptr tiltedScan() {
  const int width = 60, height = 40;
  typename pcl::PointCloud<PointT>::Ptr cloud(new pcl::PointCloud<PointT>(width, height));
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const Eigen::Vector3f normal = Eigen::Vector3f(-0.3f, -0.2f, 1.f).normalized();
  for (int r = 0; r < height; ++r)
    for (int c = 0; c < width; ++c) {
      const int i = r * width + c;
      PointT& p = (*cloud)(c, r);
      p.x = c * 0.01f;
      p.y = r * 0.01f;
      p.z = 0.3f * p.x + 0.2f * p.y;
      if (i % 7 == 3 || r == height / 2)
        p.x = p.y = p.z = nan;
      if constexpr (pcl::traits::has_label_v<PointT>)
        p.label = static_cast<std::uint32_t>(i);
      if constexpr (pcl::traits::has_color_v<PointT>) {
        p.r = static_cast<std::uint8_t>(i % 251);
        p.g = static_cast<std::uint8_t>(i / 251);
        p.b = static_cast<std::uint8_t>(255 - i % 256);
      }
      if constexpr (pcl::traits::has_normal_v<PointT>) {
        p.normal_x = normal.x();
        p.normal_y = normal.y();
        p.normal_z = normal.z();
        p.curvature = static_cast<float>(i);
      }
    }
  cloud->is_dense = false;
  return cloud;
}

template <typename PointT>
bool sameBytes(const PointT& a, const PointT& b) {
  return std::memcmp(&a, &b, sizeof(PointT)) == 0;
}

/** A thinning of `input` at a 5 cm leaf (5 grid steps). */
template <typename PointT>
CloudThinning<PointT> atLeaf(const typename pcl::PointCloud<PointT>::Ptr& input,
                             bool extract_removed_indices = false) {
  CloudThinning<PointT> thinning(extract_removed_indices);
  thinning.setInputCloud(input);
  thinning.setSpacing(0.05f);
  return thinning;
}

template <typename PointT>
class CloudThinningFilter : public ::testing::Test {};

using PointTypes =
    ::testing::Types<pcl::PointXYZ, pcl::PointXYZL, pcl::PointXYZRGB, pcl::PointXYZRGBA,
                     pcl::PointXYZRGBL, pcl::PointNormal, pcl::PointXYZRGBNormal>;
TYPED_TEST_SUITE(CloudThinningFilter, PointTypes);

// Every output point is a copy of the input point filter(indices) names, all fields included;
// the points chosen depend on xyz alone, so every type keeps the same ones as PointXYZ.
TYPED_TEST(CloudThinningFilter, KeepsEveryFieldOfTheInputPoints) {
  using PointT = TypeParam;
  const auto input = tiltedScan<PointT>();
  auto thinning = atLeaf<PointT>(input);
  pcl::PointCloud<PointT> output;
  thinning.filter(output);
  pcl::Indices indices;
  thinning.filter(indices);
  ASSERT_GT(output.size(), 20u);
  ASSERT_EQ(output.size(), indices.size());
  EXPECT_TRUE(output.is_dense);
  EXPECT_EQ(output.height, 1u);
  EXPECT_EQ(output.width, output.size());
  for (std::size_t i = 0; i < output.size(); ++i)
    EXPECT_TRUE(sameBytes(output[i], (*input)[indices[i]])) << "point " << i;

  const auto xyz = tiltedScan<pcl::PointXYZ>();
  auto reference = atLeaf<pcl::PointXYZ>(xyz);
  pcl::Indices reference_indices;
  reference.filter(reference_indices);
  EXPECT_EQ(indices, reference_indices);
}

TEST(CloudThinningFilter, XYZRGBLKeepsColourAndLabelOfEveryPoint) {
  const auto input = tiltedScan<pcl::PointXYZRGBL>();
  CloudThinning<pcl::PointXYZRGBL> thinning;
  thinning.setInputCloud(input);
  thinning.setTargetSamples(150);
  pcl::PointCloud<pcl::PointXYZRGBL> output;
  thinning.filter(output);
  ASSERT_NEAR(static_cast<double>(output.size()), 150.0, 15.0);
  std::set<std::uint32_t> labels;
  for (const auto& p : output) {
    ASSERT_LT(p.label, input->size());
    const auto& q = (*input)[p.label]; // the label is the input index
    EXPECT_EQ(p.x, q.x);
    EXPECT_EQ(p.y, q.y);
    EXPECT_EQ(p.z, q.z);
    EXPECT_EQ(p.rgba, q.rgba);
    EXPECT_TRUE(labels.insert(p.label).second) << "point " << p.label << " twice";
  }
}

TEST(CloudThinningFilter, SetIndicesRestrictsTheInput) {
  const auto input = tiltedScan<pcl::PointXYZRGB>();
  pcl::IndicesPtr left(new pcl::Indices);
  for (std::size_t i = 0; i < input->size(); ++i)
    if (i % 60 < 30) // the left half of each row, NaNs included
      left->push_back(static_cast<pcl::index_t>(i));

  auto thinning = atLeaf<pcl::PointXYZRGB>(input);
  thinning.setIndices(left);
  pcl::Indices kept;
  thinning.filter(kept);
  ASSERT_FALSE(kept.empty());
  const std::set<pcl::index_t> allowed(left->begin(), left->end());
  for (const auto i : kept)
    EXPECT_TRUE(allowed.count(i)) << "index " << i << " is outside setIndices";

  // The same as thinning the left half on its own.
  pcl::PointCloud<pcl::PointXYZRGB>::Ptr half(new pcl::PointCloud<pcl::PointXYZRGB>);
  pcl::copyPointCloud(*input, *left, *half);
  auto alone = atLeaf<pcl::PointXYZRGB>(half);
  pcl::PointCloud<pcl::PointXYZRGB> expected, output;
  alone.filter(expected);
  thinning.filter(output);
  ASSERT_EQ(output.size(), expected.size());
  for (std::size_t i = 0; i < output.size(); ++i)
    EXPECT_TRUE(sameBytes(output[i], expected[i])) << "point " << i;
}

// Kept, negative and removed indices: kept and negative split the finite considered points,
// kept and removed split all considered points (NaNs are removed, never in the negative).
TEST(CloudThinningFilter, NegativeAndRemovedIndicesPartitionTheInput) {
  const auto input = tiltedScan<pcl::PointXYZL>();
  pcl::IndicesPtr considered(new pcl::Indices);
  for (std::size_t i = 0; i < input->size(); i += 2)
    considered->push_back(static_cast<pcl::index_t>(i));
  std::set<pcl::index_t> finite_considered;
  for (const auto i : *considered)
    if (std::isfinite((*input)[i].x))
      finite_considered.insert(i);

  auto thinning = atLeaf<pcl::PointXYZL>(input, true); // extract removed indices
  thinning.setIndices(considered);
  pcl::Indices kept;
  thinning.filter(kept);
  const pcl::Indices removed = *thinning.getRemovedIndices();
  ASSERT_FALSE(kept.empty());
  EXPECT_EQ(kept.size() + removed.size(), considered->size());
  std::set<pcl::index_t> all(kept.begin(), kept.end());
  all.insert(removed.begin(), removed.end());
  EXPECT_EQ(all, std::set<pcl::index_t>(considered->begin(), considered->end()));

  thinning.setNegative(true);
  pcl::Indices negative;
  thinning.filter(negative);
  EXPECT_EQ(kept.size() + negative.size(), finite_considered.size());
  std::set<pcl::index_t> split(kept.begin(), kept.end());
  split.insert(negative.begin(), negative.end());
  EXPECT_EQ(split, finite_considered);
  // The negative's removed indices are the kept points and the NaNs.
  EXPECT_EQ(thinning.getRemovedIndices()->size(), considered->size() - negative.size());
}

TEST(CloudThinningFilter, DropsNaNsAndGivesADenseCloud) {
  const auto input = tiltedScan<pcl::PointXYZRGBNormal>();
  ASSERT_FALSE(input->is_dense);
  CloudThinning<pcl::PointXYZRGBNormal> thinning;
  thinning.setInputCloud(input);
  thinning.setTargetSamples(input->size()); // more than the finite points: all of them
  pcl::PointCloud<pcl::PointXYZRGBNormal> output;
  thinning.filter(output);
  std::size_t finite_points = 0;
  for (const auto& p : *input)
    finite_points += std::isfinite(p.x) ? 1 : 0;
  EXPECT_EQ(output.size(), finite_points);
  EXPECT_TRUE(output.is_dense);
  EXPECT_EQ(output.height, 1u);
  for (const auto& p : output)
    EXPECT_TRUE(std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z));
}

TEST(CloudThinningFilter, KeepOrganizedReplacesRemovedPointsByNaN) {
  const auto input = tiltedScan<pcl::PointXYZRGB>();
  auto thinning = atLeaf<pcl::PointXYZRGB>(input);
  pcl::Indices kept;
  thinning.filter(kept);
  ASSERT_FALSE(kept.empty());

  thinning.setKeepOrganized(true);
  pcl::PointCloud<pcl::PointXYZRGB> output;
  thinning.filter(output);
  ASSERT_EQ(output.width, input->width);
  ASSERT_EQ(output.height, input->height);
  EXPECT_FALSE(output.is_dense);
  const std::set<pcl::index_t> keep(kept.begin(), kept.end());
  std::size_t finite_points = 0;
  for (std::size_t i = 0; i < output.size(); ++i) {
    const auto& p = output[i];
    const bool is_finite = std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z);
    finite_points += is_finite ? 1 : 0;
    EXPECT_EQ(is_finite, keep.count(static_cast<pcl::index_t>(i)) == 1) << "point " << i;
    if (is_finite) {
      EXPECT_TRUE(sameBytes(p, (*input)[i])) << "point " << i;
    }
    EXPECT_EQ(p.rgba, (*input)[i].rgba) << "only xyz is overwritten, as in pcl::FilterIndices";
  }
  EXPECT_EQ(finite_points, kept.size());
}

TEST(CloudThinningFilter, FiltersInPlace) {
  const auto input = tiltedScan<pcl::PointXYZL>();
  auto thinning = atLeaf<pcl::PointXYZL>(input);
  pcl::PointCloud<pcl::PointXYZL> expected;
  thinning.filter(expected);
  thinning.filter(*input); // input and output are the same cloud
  ASSERT_EQ(input->size(), expected.size());
  for (std::size_t i = 0; i < expected.size(); ++i)
    EXPECT_TRUE(sameBytes((*input)[i], expected[i])) << "point " << i;
}

TEST(CloudThinningFilter, MissingOrEmptyInputGivesEmptyOutputAndAnError) {
  pcl::PointCloud<pcl::PointXYZRGB> output;
  const auto stale = [&] {
    output.clear();
    output.push_back(pcl::PointXYZRGB(1.f, 2.f, 3.f, 255, 0, 0));
  };

  CloudThinning<pcl::PointXYZRGB> no_input;
  stale();
  ::testing::internal::CaptureStderr();
  no_input.filter(output);
  EXPECT_NE(::testing::internal::GetCapturedStderr().find("No input"), std::string::npos);
  EXPECT_TRUE(output.empty());

  CloudThinning<pcl::PointXYZRGB> empty_input;
  empty_input.setInputCloud(
      pcl::PointCloud<pcl::PointXYZRGB>::Ptr(new pcl::PointCloud<pcl::PointXYZRGB>));
  stale();
  ::testing::internal::CaptureStderr();
  empty_input.filter(output);
  EXPECT_NE(::testing::internal::GetCapturedStderr().find("CloudThinning"), std::string::npos);
  EXPECT_TRUE(output.empty());

  // Only NaNs: an error, an empty output, and every point reported removed.
  const auto input = tiltedScan<pcl::PointXYZRGB>();
  for (auto& p : *input)
    p.x = std::numeric_limits<float>::quiet_NaN();
  auto all_nan = atLeaf<pcl::PointXYZRGB>(input, true);
  stale();
  ::testing::internal::CaptureStderr();
  all_nan.filter(output);
  EXPECT_NE(::testing::internal::GetCapturedStderr().find("no finite point"), std::string::npos);
  EXPECT_TRUE(output.empty());
  EXPECT_EQ(all_nan.getRemovedIndices()->size(), input->size());
  EXPECT_EQ(all_nan.getEffectiveSpacing(), 0.f);
}

} // namespace
