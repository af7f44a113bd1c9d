#include <pcl/console/print.h>
#include <pcl/ibs/filters/winding_number.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <unordered_map>
#include <utility>

namespace pcl {
namespace ibs {
namespace {

using Triangle = std::array<std::uint32_t, 3>;

/** Does t run from a to b (rather than from b to a)? t has both as corners. */
bool runs(const Triangle& t, std::uint32_t a, std::uint32_t b) {
  for (int e = 0; e < 3; ++e)
    if (t[e] == a && t[(e + 1) % 3] == b)
      return true;
  return false;
}

/** For each triangle, whether to reverse it so that every patch is consistently wound, keeping
 * each patch's majority (by area) winding. A patch is grown breadth first through manifold
 * edges; a neighbour reached along a cycle that contradicts it (a Moebius strip) keeps the
 * first decision. */
std::vector<bool> consistentWinding(const WeldedTriangles& mesh) {
  const auto& tris = mesh.triangles;
  std::unordered_map<std::uint64_t, std::vector<std::uint32_t>> edge_triangles;
  for (std::uint32_t t = 0; t < tris.size(); ++t)
    for (int e = 0; e < 3; ++e) {
      const std::uint32_t a = tris[t][e], b = tris[t][(e + 1) % 3];
      edge_triangles[std::uint64_t(std::min(a, b)) << 32 | std::max(a, b)].push_back(t);
    }
  auto area = [&](std::uint32_t t) {
    const Eigen::Vector3f p = mesh.vertices[tris[t][0]].getVector3fMap();
    return double((mesh.vertices[tris[t][1]].getVector3fMap() - p)
                      .cross(mesh.vertices[tris[t][2]].getVector3fMap() - p)
                      .norm());
  };
  std::vector<bool> flip(tris.size(), false), seen(tris.size(), false);
  std::vector<std::uint32_t> patch;
  for (std::uint32_t seed = 0; seed < tris.size(); ++seed) {
    if (seen[seed])
      continue;
    patch.assign(1, seed);
    seen[seed] = true;
    for (std::size_t i = 0; i < patch.size(); ++i) {
      const std::uint32_t t = patch[i];
      for (int e = 0; e < 3; ++e) {
        std::uint32_t a = tris[t][e], b = tris[t][(e + 1) % 3];
        if (flip[t])
          std::swap(a, b); // the direction t runs along the edge once reversed
        const auto& shared = edge_triangles[std::uint64_t(std::min(a, b)) << 32 | std::max(a, b)];
        if (shared.size() != 2)
          continue; // a boundary or a non-manifold edge: nothing to agree with
        const std::uint32_t u = shared[0] == t ? shared[1] : shared[0];
        if (seen[u])
          continue;
        seen[u] = true;
        flip[u] = runs(tris[u], a, b); // it must run from b to a
        patch.push_back(u);
      }
    }
    double flipped_area = 0.0, total_area = 0.0;
    for (const auto t : patch) {
      total_area += area(t);
      flipped_area += flip[t] ? area(t) : 0.0;
    }
    if (2.0 * flipped_area > total_area)
      for (const auto t : patch)
        flip[t] = !flip[t];
  }
  return flip;
}

} // namespace

bool WindingNumber::setMesh(const pcl::PolygonMesh& mesh, double weld_tolerance) {
  triangles_.clear();
  bounds_.setEmpty();
  flipped_ = 0;
  const WeldedTriangles welded = weldTriangles(mesh, weld_tolerance);
  if (welded.triangles.empty()) {
    error_ = "the mesh has no triangle with three distinct finite corners";
    PCL_ERROR("[pcl::ibs::WindingNumber::setMesh] %s\n", error_.c_str());
    return false;
  }
  const std::vector<bool> flip = consistentWinding(welded);
  triangles_.reserve(welded.triangles.size());
  for (std::size_t t = 0; t < welded.triangles.size(); ++t) {
    std::array<Eigen::Vector3d, 3> corners;
    for (int k = 0; k < 3; ++k) {
      const auto& p = welded.vertices[welded.triangles[t][k]].getVector3fMap();
      corners[k] = p.cast<double>();
      bounds_.extend(p);
    }
    if (flip[t]) {
      std::swap(corners[1], corners[2]);
      ++flipped_;
    }
    triangles_.push_back(corners);
  }
  error_.clear();
  return true;
}

double WindingNumber::compute(const Eigen::Vector3f& q) const {
  const Eigen::Vector3d p = q.cast<double>();
  double sum = 0.0;
  for (const auto& t : triangles_) {
    const Eigen::Vector3d a = t[0] - p, b = t[1] - p, c = t[2] - p;
    const double la = a.norm(), lb = b.norm(), lc = c.norm();
    const double det = a.dot(b.cross(c));
    const double den = la * lb * lc + a.dot(b) * lc + b.dot(c) * la + c.dot(a) * lb;
    sum += 2.0 * std::atan2(det, den); // the triangle's signed solid angle at p
  }
  return sum / (4.0 * M_PI);
}

bool WindingNumber::isInside(const Eigen::Vector3f& q) const {
  return bounds_.contains(q) && std::abs(compute(q)) > 0.5;
}

} // namespace ibs
} // namespace pcl
