#include <pcl/ibs/registration/similarity_basis.h>

#include <pcl/kdtree/kdtree_flann.h>
#include <pcl/point_types.h>

#include <Eigen/Geometry>

#include <unordered_set>

#include <algorithm>
#include <cmath>

namespace pcl {
namespace ibs {

bool makeSimilarityBasis(int i, int j, int k, const Eigen::Vector3f& pi, const Eigen::Vector3f& pj,
                         const Eigen::Vector3f& pk, const BasisShapeLimits& limits,
                         SimilarityBasis& basis) {
  const std::array<int, 3> index{{i, j, k}};
  const std::array<Eigen::Vector3f, 3> p{{pi, pj, pk}};
  // Side opposite vertex v joins the other two.
  std::array<float, 3> opposite{};
  for (int v = 0; v < 3; ++v)
    opposite[v] = (p[(v + 1) % 3] - p[(v + 2) % 3]).norm();
  std::array<int, 3> order{{0, 1, 2}};
  std::sort(order.begin(), order.end(), [&](int a, int b) { return opposite[a] > opposite[b]; });
  const float longest = opposite[order[0]];
  if (!(longest > 0.f) || !std::isfinite(longest))
    return false;
  if (opposite[order[0]] - opposite[order[1]] < limits.min_side_gap * longest ||
      opposite[order[1]] - opposite[order[2]] < limits.min_side_gap * longest)
    return false;
  // The smallest angle is opposite the shortest side (law of cosines).
  const float a = opposite[order[0]], b = opposite[order[1]], c = opposite[order[2]];
  const float cos_min = std::clamp((a * a + b * b - c * c) / (2.f * a * b), -1.f, 1.f);
  if (std::acos(cos_min) < limits.min_angle)
    return false;

  basis = orderedSimilarityBasis(index[order[0]], index[order[1]], index[order[2]], p[order[0]],
                                 p[order[1]], p[order[2]]);
  return true;
}

SimilarityBasis orderedSimilarityBasis(int i, int j, int k, const Eigen::Vector3f& v0,
                                       const Eigen::Vector3f& v1, const Eigen::Vector3f& v2) {
  SimilarityBasis basis;
  const Eigen::Vector3f centroid = (v0 + v1 + v2) / 3.f;
  const Eigen::Vector3f x = (v0 - centroid).normalized();
  const Eigen::Vector3f z = (v1 - v0).cross(v2 - v0).normalized();
  const Eigen::Vector3f y = z.cross(x);
  const float rms = std::sqrt(((v0 - centroid).squaredNorm() + (v1 - centroid).squaredNorm() +
                               (v2 - centroid).squaredNorm()) /
                              3.f);
  const float a = (v1 - v2).norm(), b = (v0 - v2).norm(), c = (v0 - v1).norm();
  basis.vertices = {{i, j, k}};
  basis.rotation.col(0) = x;
  basis.rotation.col(1) = y;
  basis.rotation.col(2) = z;
  basis.origin = centroid;
  basis.scale = rms;
  basis.shape = Eigen::Vector3f(1.f, b / a, c / a);
  return basis;
}

std::vector<SimilarityBasis> sampleLocalBases(const std::vector<Eigen::Vector3f>& points,
                                              const std::function<bool(int)>& usable, int k,
                                              std::size_t max_bases, const BasisShapeLimits& limits,
                                              std::mt19937& rng) {
  std::vector<SimilarityBasis> bases;
  auto cloud = pcl::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
  std::vector<int> original; // cloud index -> point index
  for (std::size_t i = 0; i < points.size(); ++i)
    if (usable(static_cast<int>(i)) && points[i].allFinite()) {
      cloud->push_back(pcl::PointXYZ(points[i].x(), points[i].y(), points[i].z()));
      original.push_back(static_cast<int>(i));
    }
  if (cloud->size() < 3 || max_bases == 0)
    return bases;
  pcl::KdTreeFLANN<pcl::PointXYZ> tree;
  tree.setInputCloud(cloud);
  const int neighbours = std::min<int>(k, static_cast<int>(cloud->size()) - 1);
  std::vector<pcl::Indices> knn(cloud->size());
  std::vector<float> sqr;
  std::uniform_int_distribution<std::size_t> pick_point(0, cloud->size() - 1);
  std::uniform_int_distribution<int> pick_neighbour(1, neighbours); // rank 0 is the point itself
  std::unordered_set<std::uint64_t> seen;
  for (std::size_t draw = 0; draw < 30 * max_bases && bases.size() < max_bases; ++draw) {
    const std::size_t a = pick_point(rng);
    if (knn[a].empty())
      tree.nearestKSearch(static_cast<int>(a), neighbours + 1, knn[a], sqr);
    const int rb = pick_neighbour(rng), rc = pick_neighbour(rng);
    if (rb == rc || rb >= static_cast<int>(knn[a].size()) || rc >= static_cast<int>(knn[a].size()))
      continue;
    std::array<std::uint64_t, 3> key{
        {a, static_cast<std::uint64_t>(knn[a][rb]), static_cast<std::uint64_t>(knn[a][rc])}};
    std::sort(key.begin(), key.end());
    if (!seen.insert((key[0] << 42) | (key[1] << 21) | key[2]).second)
      continue;
    const int i = original[a], j = original[knn[a][rb]], l = original[knn[a][rc]];
    SimilarityBasis basis;
    if (makeSimilarityBasis(i, j, l, points[i], points[j], points[l], limits, basis))
      bases.push_back(basis);
  }
  return bases;
}

} // namespace ibs
} // namespace pcl
