// Descriptors of a whole pair data set: computed in parallel they equal the serial, one-pair
// pipeline exactly; a second run reads them back from the cache bit for bit; other parameters
// or a rewritten data set invalidate the cache; a broken pair is reported, not fatal.
#include <pcl/ibs/analysis/dataset_features.h>
#include <pcl/ibs/generators/pair_dataset.h>
#include <pcl/ibs/scene_io.h>

#include "scratch_dir.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

namespace {

namespace fs = std::filesystem;
using pcl::ibs::PairDescriptionParameters;

PairDescriptionParameters smallParameters() {
  PairDescriptionParameters p;
  p.sampling.samples_per_object = 300;
  p.relation.ibs_samples = 200;
  return p;
}

class DatasetFeatures : public ::testing::Test {
protected:
  void SetUp() override {
    // One pair per class: 16 pairs, 5 complex.
    pcl::ibs::writePairDataset(pcl::ibs::generatePairDataset(16, 21, 5), dir_.string());
  }
  pcl_ibs_test::ScratchDir scratch_{"pcl_ibs_dataset_features"};
  const fs::path& dir_ = scratch_.path();
};

void expectSame(const pcl::ibs::RelationDescriptor& a, const pcl::ibs::RelationDescriptor& b,
                const std::string& what) {
  EXPECT_EQ(a.shape, b.shape) << what;
  EXPECT_EQ(a.direction, b.direction) << what;
  EXPECT_EQ(a.distance, b.distance) << what;
  EXPECT_EQ(a.betti, b.betti) << what;
  EXPECT_EQ(a.dis, b.dis) << what;
}

TEST_F(DatasetFeatures, ParallelRunEqualsTheOnePairPipelineAndTheCacheReturnsItExactly) {
  const auto params = smallParameters();
  std::size_t last_done = 0, calls = 0;
  const auto first =
      pcl::ibs::describeDataset(dir_.string(), params, 2, [&](std::size_t done, std::size_t total) {
        EXPECT_EQ(total, 16u);
        EXPECT_GE(done, last_done);
        last_done = done;
        ++calls;
      });
  EXPECT_EQ(last_done, 16u);
  EXPECT_GE(calls, 16u);
  ASSERT_EQ(first.index.pairs.size(), 16u);
  EXPECT_TRUE(first.failed.empty()) << first.failed.front();
  EXPECT_EQ(first.computed, 16u);
  EXPECT_EQ(first.from_cache, 0u);
  EXPECT_EQ(first.index.seed, 21);
  EXPECT_TRUE(fs::is_regular_file(dir_ / pcl::ibs::kFeatureCacheFile));

  // Serial, one pair at a time, through the same public pipeline.
  for (std::size_t i : {std::size_t(0), std::size_t(7), std::size_t(15)}) {
    const auto scene = pcl::ibs::loadScene((dir_ / first.index.pairs[i].scene_file).string());
    auto serial = params;
    serial.relation.shape_threads = 1;
    expectSame(first.descriptors[i], pcl::ibs::describeScenePair(scene, 1, 2, serial),
               first.index.pairs[i].scene_file);
  }

  // Both directions from one IBS equal the two one-direction calls.
  {
    const auto scene = pcl::ibs::loadScene((dir_ / first.index.pairs[2].scene_file).string());
    auto serial = params;
    serial.relation.shape_threads = 1;
    const auto both = pcl::ibs::describeScenePairBothWays(scene, 1, 2, serial);
    expectSame(both.first, first.descriptors[2], "a w.r.t. b");
    expectSame(both.second, pcl::ibs::describeScenePair(scene, 2, 1, serial), "b w.r.t. a");
    EXPECT_NE(both.first.direction, both.second.direction) << "directed: normals flip";
  }

  const auto second = pcl::ibs::describeDataset(dir_.string(), params, 1);
  EXPECT_EQ(second.from_cache, 16u);
  EXPECT_EQ(second.computed, 0u);
  for (std::size_t i = 0; i < 16; ++i)
    expectSame(first.descriptors[i], second.descriptors[i], first.index.pairs[i].scene_file);
}

TEST_F(DatasetFeatures, OtherParametersOrARewrittenDataSetInvalidateTheCache) {
  auto params = smallParameters();
  pcl::ibs::describeDataset(dir_.string(), params, 2);
  params.relation.ibs_samples = 150;
  EXPECT_EQ(pcl::ibs::describeDataset(dir_.string(), params, 2).from_cache, 0u);
  EXPECT_EQ(pcl::ibs::describeDataset(dir_.string(), params, 2).from_cache, 16u);
  // Another index (here: a class renamed by hand) is another data set, even with the cache left.
  {
    std::ifstream in(dir_ / "index.json");
    std::string text((std::istreambuf_iterator<char>(in)), {});
    const auto at = text.find("\"on_top_of\"");
    ASSERT_NE(at, std::string::npos);
    text.replace(at, 11, "\"resting_on\"");
    std::ofstream(dir_ / "index.json") << text;
  }
  ASSERT_TRUE(fs::exists(dir_ / pcl::ibs::kFeatureCacheFile));
  EXPECT_EQ(pcl::ibs::describeDataset(dir_.string(), params, 2).from_cache, 0u);
  // Regenerated with another seed: same file names, other scenes.
  pcl::ibs::writePairDataset(pcl::ibs::generatePairDataset(16, 22, 5), dir_.string());
  EXPECT_FALSE(fs::exists(dir_ / pcl::ibs::kFeatureCacheFile)) << "writePairDataset drops it";
  EXPECT_EQ(pcl::ibs::describeDataset(dir_.string(), params, 2).from_cache, 0u);
}

TEST_F(DatasetFeatures, ABrokenPairIsReportedAndTheOthersAreDescribed) {
  const auto index = pcl::ibs::readPairIndex(dir_.string());
  const std::string broken = index.pairs[3].scene_file;
  std::ofstream(dir_ / broken) << "{ not json";
  const auto f = pcl::ibs::describeDataset(dir_.string(), smallParameters(), 2);
  ASSERT_EQ(f.failed.size(), 1u);
  EXPECT_EQ(f.failed.front().rfind(broken, 0), 0u) << f.failed.front();
  EXPECT_TRUE(f.descriptors[3].shape.empty());
  EXPECT_EQ(f.computed, 15u);
  for (std::size_t i = 0; i < f.descriptors.size(); ++i) {
    if (i != 3) {
      EXPECT_EQ(f.descriptors[i].shape.size(), 250u);
    }
  }
}

TEST(PairIndex, MissingOrForeignFoldersAreErrors) {
  EXPECT_THROW(pcl::ibs::readPairIndex("/nonexistent/pcl_ibs"), std::runtime_error);
  const pcl_ibs_test::ScratchDir scratch("pcl_ibs_index");
  const std::string dir = scratch.path().string();
  std::ofstream(scratch.path() / "index.json") << R"({"pairs": []})";
  EXPECT_THROW(pcl::ibs::readPairIndex(dir), std::runtime_error);
  std::ofstream(scratch.path() / "index.json") << R"({"pairs": {"x.json": {"class_id": 0}}})";
  EXPECT_THROW(pcl::ibs::readPairIndex(dir), std::runtime_error);
}

} // namespace
