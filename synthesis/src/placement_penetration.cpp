#include <pcl/ibs/parallel_for.h>
#include <pcl/ibs/synthesis/placement_penetration.h>
#include <pcl/ibs/synthesis/similarity.h>

#include <algorithm>
#include <vector>

namespace pcl {
namespace ibs {

float depthInside(const CandidateSolid& a, const Eigen::Matrix4f& placement_a,
                  const CandidateSolid& b, const Eigen::Matrix4f& placement_b, unsigned threads) {
  const Eigen::Matrix4f a_to_b = placement_b.inverse() * placement_a;
  const float scale_b = similarityScale(placement_b);
  std::vector<float> depth(a.samples.size(), 0.f);
  parallelFor(depth.size(), threads, [&](std::size_t i) {
    const Eigen::Vector3f q = (a_to_b * a.samples[i].getVector3fMap().homogeneous()).head<3>();
    if (b.inside.isInside(q))
      depth[i] = b.surface->nearest(q).distance * scale_b;
  });
  return depth.empty() ? 0.f : *std::max_element(depth.begin(), depth.end());
}

float penetrationDepth(const CandidateSolid& a, const Eigen::Matrix4f& placement_a,
                       const CandidateSolid& b, const Eigen::Matrix4f& placement_b,
                       unsigned threads) {
  return std::max(depthInside(a, placement_a, b, placement_b, threads),
                  depthInside(b, placement_b, a, placement_a, threads));
}

} // namespace ibs
} // namespace pcl
