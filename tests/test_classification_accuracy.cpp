// The claim of thesis 4.1 on the project's data, at a size CI can afford: a PDDB classifier
// trained on pairs of one generator seed labels pairs of another seed (never seen in training)
// far better than the DIS baseline (Fisher & Hanrahan's two numbers). The full-size figures
// (1,382 pairs) come from `pcl_ibs classify report`; see docs/relations.md.
#include <pcl/ibs/analysis/confusion_matrix.h>
#include <pcl/ibs/analysis/dataset_features.h>
#include <pcl/ibs/analysis/relation_classifier.h>
#include <pcl/ibs/analysis/relation_experiment.h>
#include <pcl/ibs/generators/pair_dataset.h>

#include <gtest/gtest.h>

#include "scratch_dir.h"

#include <cstdio>
#include <filesystem>

namespace {

namespace fs = std::filesystem;
using pcl::ibs::FeatureSet;

pcl::ibs::LabelledDescriptors describe(const fs::path& dir, std::size_t count, unsigned seed) {
  pcl::ibs::writePairDataset(pcl::ibs::generatePairDataset(count, seed, 40), dir.string());
  pcl::ibs::PairDescriptionParameters params;
  params.sampling.samples_per_object = 500;
  params.relation.ibs_samples = 500;
  const auto f = pcl::ibs::describeDataset(dir.string(), params, 0);
  EXPECT_TRUE(f.failed.empty()) << f.failed.front();
  return pcl::ibs::labelledDescriptors(f);
}

double heldOutAccuracy(FeatureSet set, const pcl::ibs::LabelledDescriptors& train,
                       const pcl::ibs::LabelledDescriptors& test) {
  pcl::ibs::RelationClassifier c;
  c.setFeatureSet(set);
  pcl::ibs::GridSearchParameters grid;
  grid.max_rounds = 2;
  c.setGridSearchParameters(grid);
  pcl::ibs::GridSearchResult search;
  EXPECT_TRUE(c.train(train.descriptors, train.labels, &search));
  const pcl::ibs::ConfusionMatrix m =
      pcl::ibs::evaluateClassifier(c, test.descriptors, test.labels);
  std::printf("%s: cross-validation %.3f, held-out %.3f on %zu pairs\n", pcl::ibs::toString(set),
              search.best.accuracy, m.accuracy(), m.total());
  return m.accuracy();
}

TEST(ClassificationAccuracy, PDDBLabelsPairsOfAnUnseenSeedFarBetterThanDIS) {
  const pcl_ibs_test::ScratchDir scratch("pcl_ibs_accuracy");
  const fs::path& root = scratch.path();
  const auto train = describe(root / "train", 400, 11);
  const auto test = describe(root / "test", 200, 12);
  ASSERT_GE(train.labels.size(), 400u);
  const double pddb = heldOutAccuracy(FeatureSet::PDDB, train, test);
  const double dis = heldOutAccuracy(FeatureSet::DIS, train, test);
  // 16 classes: chance is about 0.06. The full-size data reach 0.96 vs 0.42 (docs/relations.md).
  EXPECT_GE(pddb, 0.90);
  EXPECT_LE(dis, 0.60);
  EXPECT_GE(pddb - dis, 0.30);
}

} // namespace
