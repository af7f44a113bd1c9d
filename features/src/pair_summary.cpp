#include <pcl/ibs/features/pair_summary.h>

#include <algorithm>
#include <limits>

namespace pcl {
namespace ibs {

std::vector<PairSummary> summarisePairs(const IBSMesh& ibs) {
  std::vector<PairSummary> out;
  for (const auto& [a, b] : ibs.pairs()) {
    PairSummary s;
    s.label_a = a;
    s.label_b = b;
    const auto polys = ibs.polygonsOfPair(a, b);
    s.polygons = polys.size();
    s.min_distance = std::numeric_limits<double>::infinity();
    double weighted = 0.0;
    for (const auto k : polys) {
      const auto& p = ibs.info[k];
      s.area += p.area;
      weighted += static_cast<double>(p.area) * p.distance;
      s.min_distance = std::min(s.min_distance, static_cast<double>(p.distance));
    }
    s.mean_distance = s.area > 0.0 ? weighted / s.area : 0.0;
    s.betti = computeBettiNumbers(ibs, polys);
    out.push_back(s);
  }
  return out;
}

} // namespace ibs
} // namespace pcl
