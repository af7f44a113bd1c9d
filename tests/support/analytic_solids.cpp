#include "analytic_solids.h"

#include <algorithm>
#include <limits>

namespace pcl_ibs_test {
using V = Eigen::Vector3f;

Depth boxDepth(const V& lo, const V& hi) {
  return [=](const V& p) { return std::min((p - lo).minCoeff(), (hi - p).minCoeff()); };
}

Depth ballDepth(const V& c, float r) {
  return [=](const V& p) { return r - (p - c).norm(); };
}

Depth tubeDepth(const V& base, float ri, float ro, float h) {
  return [=](const V& p) {
    const float rho = (p - base).head<2>().norm();
    const float z = p.z() - base.z();
    return std::min({rho - ri, ro - rho, z, h - z});
  };
}

DepthCheck deepestInside(const pcl::ibs::IBSMesh& ibs, const std::vector<Depth>& solids) {
  DepthCheck c;
  auto visit = [&](const V& p) {
    float d = -std::numeric_limits<float>::infinity();
    for (const auto& solid : solids)
      d = std::max(d, solid(p));
    ++c.points;
    if (d > 0.f)
      ++c.inside, c.deepest = std::max(c.deepest, d);
  };
  for (const auto& v : ibs.vertices)
    visit(v.getVector3fMap());
  for (std::size_t k = 0; k < ibs.size(); ++k)
    visit(ibs.centroid(k));
  return c;
}

} // namespace pcl_ibs_test
