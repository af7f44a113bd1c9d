// The generated relationship classes have the IBS topology their geometry implies (thesis 3.4.1,
// 4.1.1): the IBS is computed on every pair of a small generated set, and the Betti numbers of
// IBS(a, b) must follow from how each class is built -- independently of the classifier.
#include <pcl/ibs/betti_numbers.h>
#include <pcl/ibs/generators/pair_dataset.h>

#include "ibs_fixtures.h"

#include <gtest/gtest.h>

namespace {

pcl::ibs::BettiNumbers pairBetti(const pcl::ibs::Scene& scene) {
  const auto r = pcl_ibs_test::sceneIBS(scene, 1500, 1, 4);
  return pcl::ibs::computeBettiNumbers(r.ibs, r.ibs.polygonsOfPair(1, 2));
}

TEST(PairDatasetTopology, EveryClassHasTheTopologyOfItsConstruction) {
  // 3 pairs per class (mirrored classes share geometry, so they must agree too).
  const auto pairs = pcl::ibs::generatePairDataset(48, 11, 15);
  ASSERT_GE(pairs.size(), 48u);
  for (const auto& p : pairs) {
    const auto b = pairBetti(p.scene);
    const std::string what = p.id + " (" + p.class_name + "): got (" + std::to_string(b.b0) + "," +
                             std::to_string(b.b1) + "," + std::to_string(b.b2) + ")";
    EXPECT_EQ(b.b0, 1) << what << ": two objects close together share one connected IBS";
    switch (p.class_id) {
    case 1:
    case 2: // b closed around a: the IBS is a closed surface around a, one cavity, no loop
      EXPECT_EQ(b.b1, 0) << what;
      EXPECT_EQ(b.b2, 1) << what;
      break;
    case 3:
    case 4: // b around a laterally only: a band around the pole, open above and below
      EXPECT_EQ(b.b1, 1) << what;
      EXPECT_EQ(b.b2, 0) << what;
      break;
    case 5: // two linked rings cannot be separated by a surface without a loop
      EXPECT_GE(b.b1, 1) << what;
      EXPECT_EQ(b.b2, 0) << what;
      break;
    default: // simple relations (thesis 4.1.1): b1 = b2 = 0
      EXPECT_EQ(b.b1, 0) << what;
      EXPECT_EQ(b.b2, 0) << what;
    }
  }
}

} // namespace
