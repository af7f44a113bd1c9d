#include <pcl/ibs/registration/reverse_refinement.h>
#include <pcl/ibs/registration/similarity_scale.h>
#include <pcl/ibs/registration/transformation_change.h>
#include <pcl/kdtree/kdtree_flann.h>
#include <pcl/point_types.h>

#include <Eigen/Geometry>

#include <utility>

namespace pcl {
namespace ibs {

namespace {

pcl::PointXYZ toPoint(const Eigen::Vector3f& p) {
  return pcl::PointXYZ(p.x(), p.y(), p.z());
}

/** (source, target) pairs of the target points within `radius` of the source moved by `t`, each
 * with its nearest usable source point. The search is in the source's own frame (t^-1 of the
 * target point, the radius divided by t's scale), so the source is indexed once. */
std::vector<std::pair<int, int>>
targetToSourcePairs(const TargetNeighbours& target, const FeatureCompatibility& compatible,
                    const pcl::KdTreeFLANN<pcl::PointXYZ>& source_tree,
                    const std::vector<int>& tree_to_source, const Eigen::Matrix4f& t,
                    float radius) {
  std::vector<std::pair<int, int>> pairs;
  const Eigen::Matrix4f back = t.inverse();
  const Eigen::Matrix3f m = back.topLeftCorner<3, 3>();
  const Eigen::Vector3f shift = back.topRightCorner<3, 1>();
  const float source_radius = radius / similarityScale(t);
  pcl::Indices nn(1);
  std::vector<float> sqr(1);
  const auto& tp = target.points();
  for (std::size_t q = 0; q < tp.size(); ++q) {
    if (!tp[q].allFinite() ||
        source_tree.nearestKSearch(toPoint(m * tp[q] + shift), 1, nn, sqr) != 1 ||
        sqr[0] > source_radius * source_radius)
      continue;
    const int p = tree_to_source[nn[0]];
    if (compatible(static_cast<std::size_t>(p), q))
      pairs.emplace_back(p, static_cast<int>(q));
  }
  return pairs;
}

} // namespace

RefinedSimilarity refineSimilarityReverse(const TargetNeighbours& target,
                                          const std::vector<Eigen::Vector3f>& source,
                                          const std::vector<std::uint8_t>& usable,
                                          const FeatureCompatibility& compatible,
                                          const Eigen::Matrix4f& start, float inlier_distance,
                                          int iterations, double transformation_epsilon,
                                          double rotation_epsilon) {
  auto cloud = pcl::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
  std::vector<int> tree_to_source;
  for (std::size_t p = 0; p < source.size(); ++p)
    if (usable[p] && source[p].allFinite()) {
      cloud->push_back(toPoint(source[p]));
      tree_to_source.push_back(static_cast<int>(p));
    }
  Eigen::Matrix4f t = start;
  if (cloud->size() >= 3 && start.allFinite() && similarityScale(start) > 0.f) {
    pcl::KdTreeFLANN<pcl::PointXYZ> tree;
    tree.setInputCloud(cloud);
    for (int k = 0; k < iterations; ++k) {
      const auto pairs =
          targetToSourcePairs(target, compatible, tree, tree_to_source, t, inlier_distance);
      if (pairs.size() < 3)
        break;
      Eigen::Matrix3Xf from(3, pairs.size()), to(3, pairs.size());
      for (std::size_t i = 0; i < pairs.size(); ++i) {
        from.col(static_cast<Eigen::Index>(i)) = target.points()[pairs[i].second];
        to.col(static_cast<Eigen::Index>(i)) = source[pairs[i].first];
      }
      const Eigen::Matrix4f next = Eigen::umeyama(from, to, true).inverse();
      if (!next.allFinite() || !(similarityScale(next) > 0.f))
        break;
      const bool settled =
          (next - t).norm() < 1e-6f * (1.f + t.norm()) ||
          smallTransformationChange(next * t.inverse(), transformation_epsilon, rotation_epsilon);
      t = next;
      if (settled)
        break;
    }
  }
  // No rounds: the inliers and their RMS at t, as the fits it competed with were scored.
  return refineSimilarity(target, source, usable, compatible, t, inlier_distance, 0);
}

} // namespace ibs
} // namespace pcl
