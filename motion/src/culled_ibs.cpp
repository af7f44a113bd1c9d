#include "culled_ibs.h"

#include <pcl/kdtree/kdtree_flann.h>

#include <algorithm>
#include <limits>

namespace pcl {
namespace ibs {
namespace detail {

namespace {

/** Keeps a body sample and its neighbours on the bone. */
void keepWith(std::uint32_t sample, const std::vector<std::vector<std::uint32_t>>& neighbours,
              std::vector<char>& keep) {
  keep[sample] = 1;
  if (sample < neighbours.size())
    for (const std::uint32_t n : neighbours[sample])
      keep[n] = 1;
}

pcl::PointXYZ xyz(const pcl::PointXYZL& p) {
  return pcl::PointXYZ(p.x, p.y, p.z);
}

/** Left-out body samples the diagram of the kept ones is wrong without (see culled_ibs.h). */
std::vector<std::uint32_t> missing(const pcl::PointCloud<pcl::PointXYZL>& cloud,
                                   std::size_t body_count, std::uint32_t body_label,
                                   const std::vector<char>& keep, const IBSResult& res) {
  std::vector<std::uint32_t> out_index;
  pcl::PointCloud<pcl::PointXYZ>::Ptr out(new pcl::PointCloud<pcl::PointXYZ>);
  for (std::uint32_t i = 0; i < body_count; ++i)
    if (!keep[i]) {
      out_index.push_back(i);
      out->push_back(xyz(cloud[i]));
    }
  std::vector<char> found(out_index.size(), 0);
  if (out->empty())
    return {};
  pcl::KdTreeFLANN<pcl::PointXYZ> left_out;
  left_out.setInputCloud(out);
  // An IBS vertex's empty sphere: the distance to the sites of a polygon it is a corner of.
  const IBSMesh& mesh = res.mesh;
  std::vector<float> r2(mesh.vertices.size(), -1.f);
  for (std::size_t p = 0; p < mesh.size(); ++p) {
    const Eigen::Vector3f s = res.samples[mesh.info[p].sample_a].getVector3fMap();
    for (const auto v : mesh.polygons[p].vertices)
      if (r2[v] < 0.f)
        r2[v] = (mesh.vertices[v].getVector3fMap() - s).squaredNorm();
  }
  pcl::Indices nn(1);
  std::vector<float> d2(1);
  for (std::size_t v = 0; v < r2.size(); ++v) {
    if (r2[v] < 0.f || left_out.nearestKSearch(mesh.vertices[v], 1, nn, d2) != 1)
      continue;
    // Generous by 1e-4 of the radius: a sample on the sphere (or off it by round-off) is
    // taken, which costs a few sites and never an error.
    if (d2[0] <= r2[v] * (1.f + 2e-4f))
      found[nn[0]] = 1;
  }
  // Inside an object's cell: its nearest kept site is an object's.
  pcl::PointCloud<pcl::PointXYZ>::Ptr kept(new pcl::PointCloud<pcl::PointXYZ>);
  std::vector<std::uint32_t> kept_label;
  for (std::size_t i = 0; i < cloud.size(); ++i)
    if (i >= body_count || keep[i]) {
      kept->push_back(xyz(cloud[i]));
      kept_label.push_back(cloud[i].label);
    }
  pcl::KdTreeFLANN<pcl::PointXYZ> sites;
  sites.setInputCloud(kept);
  for (std::size_t k = 0; k < out->size(); ++k)
    if (!found[k] && sites.nearestKSearch((*out)[k], 1, nn, d2) == 1 &&
        kept_label[nn[0]] != body_label)
      found[k] = 1;
  std::vector<std::uint32_t> result;
  for (std::size_t k = 0; k < found.size(); ++k)
    if (found[k])
      result.push_back(out_index[k]);
  return result;
}

/** The result of the diagram of the kept samples in the whole cloud's numbering. */
bool renumber(const std::vector<std::uint32_t>& kept, const pcl::PointCloud<pcl::PointXYZL>& cloud,
              IBSResult& res) {
  std::vector<int> region(cloud.size(), -1);
  for (auto& info : res.mesh.info)
    for (std::uint32_t* s : {&info.sample_a, &info.sample_b}) {
      const std::int64_t o = res.sample_origin.at(*s);
      if (o < 0)
        return false; // a point refinement placed: not in the cloud
      *s = kept[static_cast<std::size_t>(o)];
    }
  for (std::size_t i = 0; i < res.mesh.sample_region.size(); ++i) {
    const std::int64_t o = res.sample_origin.at(i);
    if (o >= 0)
      region[kept[static_cast<std::size_t>(o)]] = res.mesh.sample_region[i];
  }
  res.mesh.sample_region = std::move(region);
  res.samples = cloud;
  res.sample_origin.resize(cloud.size());
  for (std::size_t i = 0; i < cloud.size(); ++i)
    res.sample_origin[i] = static_cast<std::int64_t>(i);
  return true;
}

} // namespace

CulledIBS culledIBS(const pcl::PointCloud<pcl::PointXYZL>& cloud, std::size_t body_count,
                    std::uint32_t body_label,
                    const std::vector<std::vector<std::uint32_t>>& neighbours,
                    const std::vector<std::uint32_t>& guess, const IBSParameters& params) {
  CulledIBS out;
  IBSParameters p = params;
  p.max_refinement_rounds = 0;
  // The trimming sphere as the whole cloud would have it: its sample count from the whole
  // cloud's size (its centre and radius from the box, kept by the extreme samples below).
  if (p.bounding_sphere_samples == 0)
    p.bounding_sphere_samples = std::max<std::size_t>(256, cloud.size() / 8);
  std::vector<char> keep(body_count, guess.empty() ? 1 : 0);
  for (const std::uint32_t g : guess)
    if (g < body_count)
      keepWith(g, neighbours, keep);
  for (int axis = 0; axis < 3; ++axis) {
    std::size_t lo = 0, hi = 0;
    for (std::size_t i = 1; i < body_count; ++i) {
      const float c = cloud[i].getVector3fMap()[axis];
      lo = c < cloud[lo].getVector3fMap()[axis] ? i : lo;
      hi = c > cloud[hi].getVector3fMap()[axis] ? i : hi;
    }
    if (body_count > 0)
      keep[lo] = keep[hi] = 1;
  }
  constexpr unsigned kMaxRounds = 8; // then every body sample: the whole diagram
  for (;;) {
    ++out.rounds;
    if (out.rounds > kMaxRounds)
      std::fill(keep.begin(), keep.end(), 1);
    pcl::PointCloud<pcl::PointXYZL> subset;
    std::vector<std::uint32_t> kept;
    subset.reserve(cloud.size());
    for (std::size_t i = 0; i < cloud.size(); ++i)
      if (i >= body_count || keep[i]) {
        subset.push_back(cloud[i]);
        kept.push_back(static_cast<std::uint32_t>(i));
      }
    out.body_sites = kept.size() - (cloud.size() - body_count);
    out.result = computeIBS(subset, nullptr, nullptr, p);
    if (!out.result.ok())
      return out;
    const std::vector<std::uint32_t> add =
        out.body_sites == body_count ? std::vector<std::uint32_t>()
                                     : missing(cloud, body_count, body_label, keep, out.result);
    if (add.empty()) {
      if (!renumber(kept, cloud, out.result))
        out.result.error = "a culled IBS sample is not one of the frame's";
      return out;
    }
    for (const std::uint32_t a : add)
      keepWith(a, neighbours, keep);
  }
}

} // namespace detail
} // namespace ibs
} // namespace pcl
