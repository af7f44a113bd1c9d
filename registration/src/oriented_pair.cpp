#include <pcl/ibs/registration/oriented_pair.h>
#include <pcl/kdtree/kdtree_flann.h>

#include <cmath>
#include <cstdint>
#include <unordered_set>

namespace pcl {
namespace ibs {

bool makeOrientedPair(int i, int j, const Eigen::Vector3f& pi, const Eigen::Vector3f& ni,
                      const Eigen::Vector3f& pj, const Eigen::Vector3f& nj, OrientedPair& pair) {
  const Eigen::Vector3f v = pj - pi;
  const float length = v.norm();
  if (!(length > 0.f) || !ni.allFinite() || !nj.allFinite() || !(ni.norm() > 0.f) ||
      !(nj.norm() > 0.f))
    return false;
  const Eigen::Vector3f d = v / length, a = ni.normalized(), b = nj.normalized();
  Eigen::Vector3f y = (a - a.dot(d) * d) + (b - b.dot(d) * d);
  // Normals within about 25 degrees of d (or cancelling across it) leave the turn about d to
  // noise.
  if (!(y.norm() > 0.4f))
    return false;
  y.normalize();
  pair.first = i;
  pair.second = j;
  pair.rotation.col(0) = d;
  pair.rotation.col(1) = y;
  pair.rotation.col(2) = d.cross(y);
  pair.origin = 0.5f * (pi + pj);
  pair.length = length;
  pair.angles = Eigen::Vector3f(a.dot(d), b.dot(d), a.dot(b));
  return true;
}

Eigen::Matrix4f pairToPair(const OrientedPair& from, const OrientedPair& to) {
  const float scale = to.length / from.length;
  const Eigen::Matrix3f r = to.rotation * from.rotation.transpose();
  Eigen::Matrix4f t = Eigen::Matrix4f::Identity();
  t.topLeftCorner<3, 3>() = scale * r;
  t.topRightCorner<3, 1>() = to.origin - scale * r * from.origin;
  return t;
}

std::vector<OrientedPair> sampleOrientedPairs(const std::vector<Eigen::Vector3f>& points,
                                              const std::vector<Eigen::Vector3f>& normals,
                                              const std::vector<std::uint8_t>& usable, int k,
                                              std::size_t max_pairs, std::mt19937& rng) {
  std::vector<OrientedPair> pairs;
  auto cloud = pcl::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
  std::vector<int> original; // cloud index -> point index
  for (std::size_t i = 0; i < points.size() && i < normals.size(); ++i)
    if (usable[i] && points[i].allFinite() && normals[i].allFinite()) {
      cloud->push_back(pcl::PointXYZ(points[i].x(), points[i].y(), points[i].z()));
      original.push_back(static_cast<int>(i));
    }
  if (cloud->size() < 2 || max_pairs == 0)
    return pairs;
  pcl::KdTreeFLANN<pcl::PointXYZ> tree;
  tree.setInputCloud(cloud);
  const int neighbours = std::min<int>(std::max(k, 2), static_cast<int>(cloud->size()) - 1);
  std::vector<pcl::Indices> knn(cloud->size());
  std::vector<float> sqr;
  std::uniform_int_distribution<std::size_t> pick_point(0, cloud->size() - 1);
  std::uniform_int_distribution<int> pick_neighbour((neighbours + 1) / 2, neighbours);
  std::unordered_set<std::uint64_t> seen;
  for (std::size_t draw = 0; draw < 30 * max_pairs && pairs.size() < max_pairs; ++draw) {
    const std::size_t a = pick_point(rng);
    if (knn[a].empty())
      tree.nearestKSearch(static_cast<int>(a), neighbours + 1, knn[a], sqr);
    const int rank = pick_neighbour(rng);
    if (rank >= static_cast<int>(knn[a].size()))
      continue;
    const int i = original[a], j = original[knn[a][rank]];
    if (!seen.insert((static_cast<std::uint64_t>(i) << 32) | static_cast<std::uint32_t>(j)).second)
      continue;
    OrientedPair pair;
    if (makeOrientedPair(i, j, points[i], normals[i], points[j], normals[j], pair))
      pairs.push_back(pair);
  }
  return pairs;
}

} // namespace ibs
} // namespace pcl
