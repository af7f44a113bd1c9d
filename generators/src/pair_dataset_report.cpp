#include <pcl/ibs/generators/pair_dataset_report.h>

#include <algorithm>
#include <set>

namespace pcl {
namespace ibs {

std::size_t defaultComplexPairs(std::size_t count) {
  return std::min(count, std::max<std::size_t>(5, count * 92 / 1381));
}

std::string pairDatasetCounts(const std::vector<PairSample>& pairs) {
  std::set<int> classes;
  std::size_t complex = 0;
  for (const auto& p : pairs) {
    classes.insert(p.class_id);
    complex += p.complex;
  }
  return std::to_string(pairs.size()) + " pairs, " + std::to_string(complex) + " complex, " +
         std::to_string(classes.size()) + " classes";
}

std::string honestDatasetCounts(const std::vector<PairSample>& pairs) {
  const auto hard = std::count_if(pairs.begin(), pairs.end(),
                                  [](const PairSample& p) { return !p.hard.empty(); });
  return std::to_string(pairs.size()) + " pairs, " + std::to_string(hard) +
         " of them in hard-negative groups";
}

} // namespace ibs
} // namespace pcl
