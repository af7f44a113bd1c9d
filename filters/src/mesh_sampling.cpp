#include <pcl/common/io.h>
#include <pcl/conversions.h>
#include <pcl/ibs/filters/mesh_sampling.h>
#include <pcl/ibs/filters/triangle_sampling.h>

#include <algorithm>
#include <cmath>
#include <random>

namespace pcl {
namespace ibs {
namespace {

namespace ts = triangle_sampling;

struct Triangle {
  Eigen::Vector3d a, b, c;
  double area;
  std::uint32_t polygon;
};

/** The target triangle: equilateral with edge h, area sqrt(3)/4 h^2. */
struct TargetTriangle {
  double edge;
  double area;
};

bool validInput(const pcl::PolygonMesh::ConstPtr& mesh, bool use_spacing, float spacing,
                std::size_t target_samples) {
  if (!mesh || mesh->polygons.empty() || mesh->cloud.width * mesh->cloud.height == 0) {
    PCL_ERROR("[pcl::ibs::MeshSampling::filter] Input mesh is missing or empty.\n");
    return false;
  }
  if (pcl::getFieldIndex(mesh->cloud, "x") < 0 || pcl::getFieldIndex(mesh->cloud, "y") < 0 ||
      pcl::getFieldIndex(mesh->cloud, "z") < 0) {
    PCL_ERROR("[pcl::ibs::MeshSampling::filter] Mesh cloud has no x, y, z fields.\n");
    return false;
  }
  if (use_spacing ? !(std::isfinite(spacing) && spacing > 0.f) : target_samples == 0) {
    PCL_ERROR("[pcl::ibs::MeshSampling::filter] Spacing must be positive and finite, or the "
              "target sample count non-zero.\n");
    return false;
  }
  return true;
}

/** The fan triangles of non-zero area with finite corners, weighed by their area; polygons with
 * out-of-range vertex indices are skipped with a warning. */
std::vector<Triangle> weighedTriangles(const pcl::PolygonMesh& mesh, double& total_area) {
  pcl::PointCloud<pcl::PointXYZ> vertices;
  pcl::fromPCLPointCloud2(mesh.cloud, vertices);
  std::vector<Triangle> triangles;
  triangles.reserve(mesh.polygons.size());
  total_area = 0.0;
  std::size_t bad_polygons = 0;
  for (std::size_t p = 0; p < mesh.polygons.size(); ++p) {
    if (!ts::verticesInRange(mesh.polygons[p], vertices.size())) {
      ++bad_polygons;
      continue;
    }
    ts::forEachFanTriangle(mesh.polygons[p], vertices,
                           [&](const auto& a, const auto& b, const auto& c) {
                             Triangle t;
                             t.a = a.template cast<double>();
                             t.b = b.template cast<double>();
                             t.c = c.template cast<double>();
                             if (!t.a.allFinite() || !t.b.allFinite() || !t.c.allFinite())
                               return;
                             t.area = 0.5 * (t.b - t.a).cross(t.c - t.a).norm();
                             if (!(t.area > 0.0) || !std::isfinite(t.area))
                               return;
                             t.polygon = static_cast<std::uint32_t>(p);
                             total_area += t.area;
                             triangles.push_back(t);
                           });
  }
  if (bad_polygons > 0)
    PCL_WARN("[pcl::ibs::MeshSampling::filter] Skipped %zu polygons with out-of-range vertex "
             "indices.\n",
             bad_polygons);
  return triangles;
}

/** Regular k x k split of t with no sub-triangle edge longer than h. Keeps k^2 in 64 bits for
 * absurd slivers; such a triangle is then split a little coarser. */
std::uint64_t subdivision(const Triangle& t, double h) {
  const double max_k = 2147483648.0;
  const double longest = std::max({(t.b - t.a).norm(), (t.c - t.b).norm(), (t.a - t.c).norm()});
  return static_cast<std::uint64_t>(std::clamp(std::ceil(longest / h), 1.0, max_k));
}

/** `count` centroids of t's k x k sub-triangles, spread evenly over them (systematic, random
 * phase); count <= k^2 makes the stride >= 1, so no two share a sub-triangle. */
void drawSpreadCentroids(const Triangle& t, std::uint64_t k, std::uint64_t count, double phase,
                         pcl::PointCloud<pcl::PointXYZ>& out,
                         std::vector<std::uint32_t>& source_polygon) {
  const std::uint64_t cells = k * k;
  const double stride = static_cast<double>(cells) / static_cast<double>(count);
  for (std::uint64_t s = 0; s < count; ++s) {
    const auto idx = std::min(static_cast<std::uint64_t>((phase + s) * stride), cells - 1);
    const Eigen::Vector3d c = ts::subTriangleCentroid(t.a, t.b, t.c, k, idx);
    out.push_back(pcl::PointXYZ(static_cast<float>(c.x()), static_cast<float>(c.y()),
                                static_cast<float>(c.z())));
    source_polygon.push_back(t.polygon);
  }
}

/** Allocate and draw, triangle by triangle in mesh order. Jittered systematic sampling of the
 * cumulative expected count gives a triangle smaller than the target a sample with probability
 * area / target_area, as independent draws would, but the total is the target exactly and a box
 * face is within 2 of its share. A triangle holds at most one sample per sub-triangle (its share
 * always fits, as area <= sqrt(3)/4 longest^2 <= k^2 target area; only jitter can overfill, and
 * the surplus goes to the next triangle). The allocation's offsets and each triangle's phase come
 * from one generator in this interleaved order: same seed, same samples. */
void sampleTriangles(const std::vector<Triangle>& triangles, const TargetTriangle& target,
                     unsigned seed, pcl::PointCloud<pcl::PointXYZ>& out,
                     std::vector<std::uint32_t>& source_polygon) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  ts::SystematicAllocation allocation(rng, ts::SystematicAllocation::Offsets::kPerSlot);
  double cumulative = 0.0;
  for (const auto& t : triangles) {
    const std::uint64_t k = subdivision(t, target.edge);
    cumulative += t.area / target.area;
    const std::uint64_t count = allocation.next(cumulative, k * k);
    if (count > 0)
      drawSpreadCentroids(t, k, count, unit(rng), out, source_polygon);
  }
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
  if (!validInput(mesh_, use_spacing_, spacing_, target_samples_))
    return false;

  double total_area = 0.0;
  const std::vector<Triangle> triangles = weighedTriangles(*mesh_, total_area);
  if (triangles.empty() || !(total_area > 0.0)) {
    PCL_ERROR("[pcl::ibs::MeshSampling::filter] Mesh has no triangle of non-zero area.\n");
    return false;
  }

  // Target triangle area sqrt(3)/4 h^2 = A / n for a target count.
  const double sqrt3_4 = std::sqrt(3.0) / 4.0;
  TargetTriangle target;
  if (use_spacing_) {
    target.edge = spacing_;
    target.area = sqrt3_4 * target.edge * target.edge;
  } else {
    target.area = total_area / static_cast<double>(target_samples_);
    target.edge = std::sqrt(target.area / sqrt3_4);
  }
  const double expected = total_area / target.area;
  if (expected > static_cast<double>(kMaxSamples)) {
    PCL_ERROR("[pcl::ibs::MeshSampling::filter] Spacing %g on area %g would give %.3g samples "
              "(limit %zu).\n",
              target.edge, total_area, expected, kMaxSamples);
    return false;
  }

  const std::size_t reserve = static_cast<std::size_t>(expected * 1.05) + 64;
  out.reserve(reserve);
  source_polygon.reserve(reserve);
  sampleTriangles(triangles, target, seed_, out, source_polygon);

  out.header = mesh_->cloud.header;
  out.width = static_cast<std::uint32_t>(out.size());
  out.height = 1;
  out.is_dense = true;
  effective_spacing_ = static_cast<float>(target.edge);
  if (out.empty()) {
    PCL_ERROR("[pcl::ibs::MeshSampling::filter] No sample fell on the mesh (area %g, target "
              "triangle area %g).\n",
              total_area, target.area);
    return false;
  }
  return true;
}

} // namespace ibs
} // namespace pcl
