#include <pcl/filters/uniform_sampling.h>
#include <pcl/ibs/filters/impl/cloud_thinning.hpp>
#include <pcl/impl/instantiate.hpp>
#include <pcl/kdtree/kdtree_flann.h>

namespace pcl {
namespace ibs {
namespace detail {

bool leafFits(const Eigen::Vector4f& min, const Eigen::Vector4f& max, double leaf) {
  if (!(leaf > 0.0) || !std::isfinite(leaf))
    return false;
  double cells = 1.0;
  for (int d = 0; d < 3; ++d)
    cells *= std::floor(max[d] / leaf) - std::floor(min[d] / leaf) + 1.0;
  return cells < static_cast<double>(std::numeric_limits<int>::max());
}

void thinCarriers(const pcl::PointCloud<pcl::PointXYZL>::ConstPtr& carriers, float leaf,
                  float min_separation_ratio, pcl::Indices& kept) {
  pcl::PointCloud<pcl::PointXYZL> voxel_kept;
  pcl::UniformSampling<pcl::PointXYZL> us;
  us.setInputCloud(carriers);
  us.setRadiusSearch(leaf);
  us.filter(voxel_kept);

  kept.clear();
  const float min_sep = min_separation_ratio * leaf;
  if (!(min_sep > 0.f) || voxel_kept.size() < 2) {
    for (const auto& p : voxel_kept)
      kept.push_back(static_cast<pcl::index_t>(p.label));
    return;
  }
  // Visit points nearest their voxel centre first, so the ones dropped are those that only
  // represent a corner of their voxel and crowd a neighbour.
  std::vector<float> off_centre(voxel_kept.size());
  const float inverse_leaf = 1.f / leaf; // UniformSampling's own voxel arithmetic
  for (std::size_t i = 0; i < voxel_kept.size(); ++i) {
    const Eigen::Vector3f p = voxel_kept[i].getVector3fMap();
    const Eigen::Vector3f centre = ((p * inverse_leaf).array().floor() + 0.5f).matrix() * leaf;
    off_centre[i] = (p - centre).squaredNorm();
  }
  std::vector<std::size_t> order(voxel_kept.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return off_centre[a] < off_centre[b]; });

  pcl::PointCloud<pcl::PointXYZ>::Ptr candidates(new pcl::PointCloud<pcl::PointXYZ>);
  pcl::copyPointCloud(voxel_kept, *candidates);
  pcl::KdTreeFLANN<pcl::PointXYZ> tree;
  tree.setInputCloud(candidates);
  std::vector<char> removed(candidates->size(), 0);
  pcl::Indices nn;
  std::vector<float> nn_sq;
  kept.reserve(candidates->size());
  for (const auto i : order) {
    if (removed[i])
      continue;
    kept.push_back(static_cast<pcl::index_t>(voxel_kept[i].label));
    tree.radiusSearch((*candidates)[i], min_sep, nn, nn_sq);
    for (const auto j : nn)
      removed[j] = 1;
  }
}

} // namespace detail
} // namespace ibs
} // namespace pcl

// Every PCL point type with x, y, z; others compile the template with PCL_NO_PRECOMPILE.
PCL_INSTANTIATE(CloudThinning, PCL_XYZ_POINT_TYPES)
