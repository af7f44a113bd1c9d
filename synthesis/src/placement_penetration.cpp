#include <pcl/ibs/parallel_for.h>
#include <pcl/ibs/registration/similarity_scale.h>
#include <pcl/ibs/synthesis/placement_penetration.h>

#include <algorithm>
#include <vector>

namespace pcl {
namespace ibs {

Penetration penetrationOf(const CandidateSolid& a, const Eigen::Matrix4f& placement_a,
                          const CandidateSolid& b, const Eigen::Matrix4f& placement_b,
                          float contact, unsigned threads) {
  const Eigen::Matrix4f a_to_b = placement_b.inverse() * placement_a;
  const float scale_b = similarityScale(placement_b);
  std::vector<float> depth(a.samples.size(), 0.f);
  parallelFor(depth.size(), threads, [&](std::size_t i) {
    const Eigen::Vector3f q = (a_to_b * a.samples[i].getVector3fMap().homogeneous()).head<3>();
    if (b.inside.isInside(q))
      depth[i] = b.surface->nearest(q).distance * scale_b;
  });
  Penetration out;
  if (depth.empty())
    return out;
  out.depth = *std::max_element(depth.begin(), depth.end());
  out.fraction = static_cast<float>(std::count_if(depth.begin(), depth.end(),
                                                  [&](float d) { return d > contact; })) /
                 depth.size();
  return out;
}

Penetration mutualPenetration(const CandidateSolid& a, const Eigen::Matrix4f& placement_a,
                              const CandidateSolid& b, const Eigen::Matrix4f& placement_b,
                              float contact, unsigned threads) {
  const Penetration ab = penetrationOf(a, placement_a, b, placement_b, contact, threads);
  const Penetration ba = penetrationOf(b, placement_b, a, placement_a, contact, threads);
  return {std::max(ab.depth, ba.depth), std::max(ab.fraction, ba.fraction)};
}

float penetrationDepth(const CandidateSolid& a, const Eigen::Matrix4f& placement_a,
                       const CandidateSolid& b, const Eigen::Matrix4f& placement_b,
                       unsigned threads) {
  return mutualPenetration(a, placement_a, b, placement_b, 0.f, threads).depth;
}

} // namespace ibs
} // namespace pcl
