#include "honest_pairs.h"

#include "test_paths.h"

namespace pcl_ibs_test {

std::vector<pcl::ibs::PairSample> honestPairs(std::size_t count, std::size_t hard, unsigned seed) {
  pcl::ibs::HonestDatasetParameters g;
  g.count = count;
  g.hard_groups = hard;
  g.seed = seed;
  g.mesh_dir = dataDir() + "/meshes";
  return pcl::ibs::generateHonestPairDataset(g);
}

} // namespace pcl_ibs_test
