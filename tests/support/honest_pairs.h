#pragma once
// The honest pair generator (honest_pair_dataset.h) on the shipped meshes, as the generator and
// benchmark tests draw it.
#include <pcl/ibs/generators/honest_pair_dataset.h>

#include <cstddef>
#include <vector>

namespace pcl_ibs_test {

/** generateHonestPairDataset with `count` plain pairs, `hard` hard groups, data seed `seed` and
 * the meshes of ../shared/data/meshes. */
std::vector<pcl::ibs::PairSample> honestPairs(std::size_t count, std::size_t hard, unsigned seed);

} // namespace pcl_ibs_test
