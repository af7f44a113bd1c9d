// The generated relationship classes have the IBS topology their geometry implies (thesis 3.4.1,
// 4.1.1): the IBS is computed on every pair of a small generated set, and the Betti numbers of
// IBS(a, b) must follow from how each class is built -- independently of the classifier.
#include <pcl/ibs/analysis/pair_dataset.h>
#include <pcl/ibs/betti_numbers.h>
#include <pcl/ibs/filters/scene_sampler.h>
#include <pcl/ibs/interaction_bisector_surface.h>

#include <gtest/gtest.h>

namespace {

pcl::ibs::BettiNumbers pairBetti(const pcl::ibs::Scene& scene) {
  pcl::ibs::SceneSamplingParameters params;
  params.samples_per_object = 1500;
  const auto sampled = pcl::ibs::sampleScene(scene, params);
  pcl::ibs::InteractionBisectorSurface<pcl::PointXYZL> ibs;
  ibs.setInputCloud(sampled.samples);
  ibs.setReferenceCloud(sampled.reference);
  pcl::PolygonMesh mesh;
  ibs.reconstruct(mesh);
  return pcl::ibs::computeBettiNumbers(ibs.getIBS(), ibs.getIBS().polygonsOfPair(1, 2));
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
