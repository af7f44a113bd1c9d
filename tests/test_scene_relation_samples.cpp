// pcl::ibs::gatherImportanceSamples (scene_relation_pipeline.h): the importance samples of a
// scene's relations in one cloud, as `pcl_ibs features --ibs-cloud` writes it. On relations made
// by hand: every sample of every pair, in the pairs' order, each with its own pair's labels; a
// pair without a descriptor or whose samples were not kept is an error, never a silent gap.
#include <pcl/ibs/analysis/scene_relation_pipeline.h>

#include <gtest/gtest.h>

#include <stdexcept>

namespace {

pcl::ibs::SceneRelation relation(std::uint32_t a, std::uint32_t b, int samples, float x0) {
  pcl::ibs::SceneRelation r;
  r.reference = a;
  r.other = b;
  r.importance_samples.reset(new pcl::PointCloud<pcl::ibs::IBSSample>);
  for (int i = 0; i < samples; ++i) {
    pcl::ibs::IBSSample s;
    s.x = x0 + static_cast<float>(i);
    s.y = s.z = 0.f;
    s.label_a = a;
    s.label_b = b;
    s.weight = 1.f;
    s.distance = 0.1f;
    r.importance_samples->push_back(s);
  }
  return r;
}

TEST(GatherImportanceSamples, EverySampleOfEveryPairInThePairsOrderWithItsLabels) {
  pcl::ibs::SceneRelations relations;
  relations.relations = {relation(1, 2, 3, 0.f), relation(1, 3, 2, 10.f)};
  const pcl::PointCloud<pcl::ibs::IBSSample> all = pcl::ibs::gatherImportanceSamples(relations);
  ASSERT_EQ(all.size(), 5u);
  const float xs[] = {0, 1, 2, 10, 11};
  for (std::size_t i = 0; i < all.size(); ++i) {
    EXPECT_EQ(all[i].x, xs[i]);
    EXPECT_EQ(all[i].label_a, 1u);
    EXPECT_EQ(all[i].label_b, i < 3 ? 2u : 3u);
  }
  EXPECT_TRUE(pcl::ibs::gatherImportanceSamples(pcl::ibs::SceneRelations{}).empty());
}

TEST(GatherImportanceSamples, APairWithoutDescriptorOrWithoutKeptSamplesIsAnError) {
  pcl::ibs::SceneRelations relations;
  relations.relations = {relation(1, 2, 3, 0.f), relation(1, 3, 0, 0.f)};
  relations.relations[1].error = "every IBS triangle of the pair has zero importance";
  try {
    pcl::ibs::gatherImportanceSamples(relations);
    FAIL() << "a pair without a descriptor was passed over";
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "every IBS triangle of the pair has zero importance");
  }
  relations.relations[1].error.clear();
  relations.relations[1].importance_samples.reset();
  EXPECT_THROW(pcl::ibs::gatherImportanceSamples(relations), std::runtime_error);
}

} // namespace
