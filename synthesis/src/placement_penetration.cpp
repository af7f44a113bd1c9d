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
  // Samples in a cell known to be outside b need no rays (outside_cells.h); the rest are
  // tested, on threads only when there are enough of them to pay for starting threads.
  std::vector<Eigen::Vector3f> tested;
  tested.reserve(a.samples.size());
  for (const auto& s : a.samples) {
    const Eigen::Vector3f q = (a_to_b * s.getVector3fMap().homogeneous()).head<3>();
    if (!b.outside.surelyOutside(q))
      tested.push_back(q);
  }
  std::vector<float> depth(tested.size(), 0.f);
  const auto test = [&](std::size_t i) {
    if (b.inside.isInside(tested[i]))
      depth[i] = b.surface->nearest(tested[i]).distance * scale_b;
  };
  constexpr std::size_t kSerialBelow = 256;
  if (tested.size() < kSerialBelow)
    for (std::size_t i = 0; i < tested.size(); ++i)
      test(i);
  else
    parallelFor(tested.size(), threads, test);
  Penetration out;
  if (a.samples.empty())
    return out;
  out.depth = depth.empty() ? 0.f : *std::max_element(depth.begin(), depth.end());
  out.fraction = static_cast<float>(std::count_if(depth.begin(), depth.end(),
                                                  [&](float d) { return d > contact; })) /
                 a.samples.size();
  return out;
}

Penetration mutualPenetration(const CandidateSolid& a, const Eigen::Matrix4f& placement_a,
                              const CandidateSolid& b, const Eigen::Matrix4f& placement_b,
                              float contact, unsigned threads) {
  const Penetration ab = penetrationOf(a, placement_a, b, placement_b, contact, threads);
  const Penetration ba = penetrationOf(b, placement_b, a, placement_a, contact, threads);
  return {std::max(ab.depth, ba.depth), std::max(ab.fraction, ba.fraction)};
}

namespace {

/** No sample of `a` inside `b` deeper than `depth` (scene units); stops at the first one. */
bool clearInside(const CandidateSolid& a, const Eigen::Matrix4f& placement_a,
                 const CandidateSolid& b, const Eigen::Matrix4f& placement_b, float depth) {
  const Eigen::Matrix4f a_to_b = placement_b.inverse() * placement_a;
  const float limit = depth / similarityScale(placement_b); // in b's own frame
  for (const auto& s : a.samples) {
    const Eigen::Vector3f q = (a_to_b * s.getVector3fMap().homogeneous()).head<3>();
    if (b.outside.surelyOutside(q) || !b.inside.isInside(q))
      continue;
    // Within `limit` of the surface it is found; beyond it, not: deeper than `depth`.
    if (!b.surface->nearest(q, limit).found)
      return false;
  }
  return true;
}

} // namespace

bool clearOf(const CandidateSolid& a, const Eigen::Matrix4f& placement_a, const CandidateSolid& b,
             const Eigen::Matrix4f& placement_b, float depth) {
  return clearInside(a, placement_a, b, placement_b, depth) &&
         clearInside(b, placement_b, a, placement_a, depth);
}

float penetrationDepth(const CandidateSolid& a, const Eigen::Matrix4f& placement_a,
                       const CandidateSolid& b, const Eigen::Matrix4f& placement_b,
                       unsigned threads) {
  return mutualPenetration(a, placement_a, b, placement_b, 0.f, threads).depth;
}

} // namespace ibs
} // namespace pcl
