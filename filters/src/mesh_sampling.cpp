#include <pcl/common/io.h>
#include <pcl/conversions.h>
#include <pcl/ibs/filters/mesh_sampling.h>

#include <algorithm>
#include <cmath>
#include <random>

namespace pcl {
namespace ibs {
namespace {

struct Triangle {
  Eigen::Vector3d a, b, c;
  double area;
  std::uint32_t polygon;
};

/** Centroid of sub-triangle idx (0 <= idx < k^2) of the regular k x k split of a triangle.
 *
 * Grid point (i, j) is a + i/k (b - a) + j/k (c - a). Row j (0 <= j < k) is the strip between
 * grid lines j and j+1: k - j "up" triangles (i,j),(i+1,j),(i,j+1) interleaved with k - j - 1
 * "down" triangles (i+1,j),(i+1,j+1),(i,j+1), 2(k - j) - 1 in all, so row j starts at
 * j (2k - j). Consecutive indices are neighbours, which is what makes systematic selection
 * spread evenly. */
Eigen::Vector3d subCentroid(const Triangle& t, std::uint64_t k, std::uint64_t idx) {
  const auto start = [k](std::uint64_t j) { return j * (2 * k - j); };
  auto j = static_cast<std::uint64_t>(
      std::floor(static_cast<double>(k) - std::sqrt(static_cast<double>(k * k - idx))));
  j = std::min(j, k - 1);
  // The square root may be off by one for large k; settle it in integers.
  while (j > 0 && start(j) > idx)
    --j;
  while (j + 1 < k && start(j + 1) <= idx)
    ++j;
  const std::uint64_t q = idx - start(j);
  const std::uint64_t i = q / 2;
  const double off = (q % 2 == 0) ? 1.0 / 3.0 : 2.0 / 3.0; // up : down triangle
  const double s = (static_cast<double>(i) + off) / static_cast<double>(k);
  const double r = (static_cast<double>(j) + off) / static_cast<double>(k);
  return t.a + s * (t.b - t.a) + r * (t.c - t.a);
}

} // namespace

bool MeshSampling::filter(pcl::PointCloud<pcl::PointXYZ>& out) {
  std::vector<std::uint32_t> source_polygon;
  return filter(out, source_polygon);
}

bool MeshSampling::filter(pcl::PointCloud<pcl::PointXYZ>& out,
                          std::vector<std::uint32_t>& source_polygon) {
  out.clear();
  source_polygon.clear();
  effective_spacing_ = 0.f;

  if (!mesh_ || mesh_->polygons.empty() || mesh_->cloud.width * mesh_->cloud.height == 0) {
    PCL_ERROR("[pcl::ibs::MeshSampling::filter] Input mesh is missing or empty.\n");
    return false;
  }
  if (pcl::getFieldIndex(mesh_->cloud, "x") < 0 || pcl::getFieldIndex(mesh_->cloud, "y") < 0 ||
      pcl::getFieldIndex(mesh_->cloud, "z") < 0) {
    PCL_ERROR("[pcl::ibs::MeshSampling::filter] Mesh cloud has no x, y, z fields.\n");
    return false;
  }
  if (use_spacing_ ? !(std::isfinite(spacing_) && spacing_ > 0.f) : target_samples_ == 0) {
    PCL_ERROR("[pcl::ibs::MeshSampling::filter] Spacing must be positive and finite, or the "
              "target sample count non-zero.\n");
    return false;
  }

  pcl::PointCloud<pcl::PointXYZ> vertices;
  pcl::fromPCLPointCloud2(mesh_->cloud, vertices);

  std::vector<Triangle> triangles;
  triangles.reserve(mesh_->polygons.size());
  double total_area = 0.0;
  std::size_t bad_polygons = 0;
  for (std::size_t p = 0; p < mesh_->polygons.size(); ++p) {
    const auto& idx = mesh_->polygons[p].vertices;
    if (std::any_of(idx.begin(), idx.end(), [&](pcl::index_t i) {
          return i < 0 || static_cast<std::size_t>(i) >= vertices.size();
        })) {
      ++bad_polygons;
      continue;
    }
    for (std::size_t v = 1; v + 1 < idx.size(); ++v) {
      Triangle t;
      t.a = vertices[idx[0]].getVector3fMap().cast<double>();
      t.b = vertices[idx[v]].getVector3fMap().cast<double>();
      t.c = vertices[idx[v + 1]].getVector3fMap().cast<double>();
      if (!t.a.allFinite() || !t.b.allFinite() || !t.c.allFinite())
        continue;
      t.area = 0.5 * (t.b - t.a).cross(t.c - t.a).norm();
      if (!(t.area > 0.0) || !std::isfinite(t.area))
        continue;
      t.polygon = static_cast<std::uint32_t>(p);
      total_area += t.area;
      triangles.push_back(t);
    }
  }
  if (bad_polygons > 0)
    PCL_WARN("[pcl::ibs::MeshSampling::filter] Skipped %zu polygons with out-of-range vertex "
             "indices.\n",
             bad_polygons);
  if (triangles.empty() || !(total_area > 0.0)) {
    PCL_ERROR("[pcl::ibs::MeshSampling::filter] Mesh has no triangle of non-zero area.\n");
    return false;
  }

  // Target triangle: equilateral with edge h, area sqrt(3)/4 h^2 = A / n for a target count.
  const double sqrt3_4 = std::sqrt(3.0) / 4.0;
  double h, target_area;
  if (use_spacing_) {
    h = spacing_;
    target_area = sqrt3_4 * h * h;
  } else {
    target_area = total_area / static_cast<double>(target_samples_);
    h = std::sqrt(target_area / sqrt3_4);
  }
  const double expected = total_area / target_area;
  if (expected > static_cast<double>(kMaxSamples)) {
    PCL_ERROR("[pcl::ibs::MeshSampling::filter] Spacing %g on area %g would give %.3g samples "
              "(limit %zu).\n",
              h, total_area, expected, kMaxSamples);
    return false;
  }

  const std::size_t reserve = static_cast<std::size_t>(expected * 1.05) + 64;
  out.reserve(reserve);
  source_polygon.reserve(reserve);
  std::mt19937 rng(seed_);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  // Keeps k^2 in 64 bits for absurd slivers; such a triangle is then split a little coarser.
  const double max_k = 2147483648.0;

  // How many samples each triangle gets: jittered systematic sampling of the cumulative expected
  // count, in mesh order. Slot j sits at j + u_j (u_j uniform); a triangle owns the slots in its
  // interval of the cumulative count. A triangle smaller than the target thus gets a sample with
  // probability area / target_area, as independent draws would, but the total is the target
  // exactly (independent draws scatter it by sqrt(n)) and any run of consecutive triangles
  // (a box face) is within 2 of its share. Every seed gives a different sampling.
  double cumulative = 0.0;
  double next_slot = unit(rng);
  std::uint64_t slot = 0;
  std::uint64_t carry = 0;
  for (const auto& t : triangles) {
    const double longest = std::max({(t.b - t.a).norm(), (t.c - t.b).norm(), (t.a - t.c).norm()});
    const auto k = static_cast<std::uint64_t>(std::clamp(std::ceil(longest / h), 1.0, max_k));
    const std::uint64_t cells = k * k;
    cumulative += t.area / target_area;
    std::uint64_t count = carry;
    while (next_slot < cumulative) {
      ++count;
      next_slot = static_cast<double>(++slot) + unit(rng);
    }
    // area <= sqrt(3)/4 longest^2 <= k^2 target_area, so the share fits one sample per
    // sub-triangle; only jitter can overfill, and the surplus goes to the next triangle.
    carry = count > cells ? count - cells : 0;
    count -= carry;
    if (count == 0)
      continue;
    // Spread the triangle's samples evenly over its sub-triangles (systematic, random phase);
    // stride >= 1, so no two samples share a sub-triangle and no point is duplicated.
    const double stride = static_cast<double>(cells) / static_cast<double>(count);
    const double phase = unit(rng);
    for (std::uint64_t s = 0; s < count; ++s) {
      const auto idx = std::min(static_cast<std::uint64_t>((phase + s) * stride), cells - 1);
      const Eigen::Vector3d c = subCentroid(t, k, idx);
      out.push_back(pcl::PointXYZ(static_cast<float>(c.x()), static_cast<float>(c.y()),
                                  static_cast<float>(c.z())));
      source_polygon.push_back(t.polygon);
    }
  }

  out.header = mesh_->cloud.header;
  out.width = static_cast<std::uint32_t>(out.size());
  out.height = 1;
  out.is_dense = true;
  effective_spacing_ = static_cast<float>(h);
  if (out.empty()) {
    PCL_ERROR("[pcl::ibs::MeshSampling::filter] No sample fell on the mesh (area %g, target "
              "triangle area %g).\n",
              total_area, target_area);
    return false;
  }
  return true;
}

} // namespace ibs
} // namespace pcl
