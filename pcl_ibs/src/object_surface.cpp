#include <pcl/conversions.h>
#include <pcl/ibs/cloud_blob.h>
#include <pcl/ibs/object_surface.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <unordered_map>

namespace pcl {
namespace ibs {
namespace {

using V3 = Eigen::Vector3f;

/** Closest point of triangle abc to p (Ericson, Real-Time Collision Detection, 5.1.5): the
 * Voronoi region of p among the triangle's vertices, edges and face, in barycentric terms. */
V3 closestOnTriangle(const V3& p, const V3& a, const V3& b, const V3& c) {
  const V3 ab = b - a, ac = c - a, ap = p - a;
  const float d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0.f && d2 <= 0.f)
    return a;
  const V3 bp = p - b;
  const float d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0.f && d4 <= d3)
    return b;
  const float vc = d1 * d4 - d3 * d2;
  if (vc <= 0.f && d1 >= 0.f && d3 <= 0.f)
    return a + ab * (d1 / (d1 - d3));
  const V3 cp = p - c;
  const float d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0.f && d5 <= d6)
    return c;
  const float vb = d5 * d2 - d1 * d6;
  if (vb <= 0.f && d2 >= 0.f && d6 <= 0.f)
    return a + ac * (d2 / (d2 - d6));
  const float va = d3 * d6 - d5 * d4;
  if (va <= 0.f && (d4 - d3) >= 0.f && (d5 - d6) >= 0.f)
    return b + (c - b) * ((d4 - d3) / ((d4 - d3) + (d5 - d6)));
  const float denom = 1.f / (va + vb + vc);
  return a + ab * (vb * denom) + ac * (vc * denom);
}

/** Squared distance from p to the box (0 inside). */
float boxDistance2(const Eigen::AlignedBox3f& box, const V3& p) {
  return (box.min() - p).cwiseMax(p - box.max()).cwiseMax(0.f).squaredNorm();
}

/** Ray (origin, 1/dir) against the box: does it enter at t >= 0? */
bool rayHitsBox(const Eigen::AlignedBox3f& box, const V3& o, const V3& inv) {
  const V3 t0 = (box.min() - o).cwiseProduct(inv), t1 = (box.max() - o).cwiseProduct(inv);
  const float tmin = t0.cwiseMin(t1).maxCoeff(), tmax = t0.cwiseMax(t1).minCoeff();
  return tmax >= std::max(tmin, 0.f);
}

/** Moeller-Trumbore: does the ray o + t d (t > 0) cross triangle abc? Edges count half-open
 * (u >= 0, v >= 0, u + v < 1), so a ray through a shared edge crosses one of its triangles. */
bool rayCrossesTriangle(const V3& o, const V3& d, const V3& a, const V3& b, const V3& c) {
  const V3 e1 = b - a, e2 = c - a, h = d.cross(e2);
  const float det = e1.dot(h);
  if (std::abs(det) < 1e-20f)
    return false;
  const float inv = 1.f / det;
  const V3 s = o - a;
  const float u = inv * s.dot(h);
  if (u < 0.f || u > 1.f)
    return false;
  const V3 q = s.cross(e1);
  const float v = inv * d.dot(q);
  if (v < 0.f || u + v >= 1.f)
    return false;
  return inv * e2.dot(q) > 0.f;
}

constexpr std::uint32_t kLeafSize = 4;

} // namespace

ObjectSurface::Ptr ObjectSurface::fromMesh(const pcl::PolygonMesh& mesh) {
  if (!xyzBlobProblem(mesh.cloud).empty())
    return nullptr; // fromPCLPointCloud2 would read an empty or short buffer
  pcl::PointCloud<pcl::PointXYZ> cloud;
  pcl::fromPCLPointCloud2(mesh.cloud, cloud);
  auto s = pcl::make_shared<ObjectSurface>();
  std::vector<std::array<std::uint32_t, 3>> index;
  for (const auto& poly : mesh.polygons) {
    const auto& v = poly.vertices;
    for (std::size_t k = 1; k + 1 < v.size(); ++k) {
      // Unsigned on purpose: a negative index wraps past cloud.size() and is skipped below.
      const std::array<std::uint32_t, 3> t = {static_cast<std::uint32_t>(v[0]),
                                              static_cast<std::uint32_t>(v[k]),
                                              static_cast<std::uint32_t>(v[k + 1])};
      if (t[0] >= cloud.size() || t[1] >= cloud.size() || t[2] >= cloud.size())
        continue;
      Triangle tri{cloud[t[0]].getVector3fMap(), cloud[t[1]].getVector3fMap(),
                   cloud[t[2]].getVector3fMap(), V3::Zero()};
      if (!tri.a.allFinite() || !tri.b.allFinite() || !tri.c.allFinite())
        continue;
      const V3 n = (tri.b - tri.a).cross(tri.c - tri.a);
      if (!(n.norm() > 0.f))
        continue; // no area, no direction: it adds nothing a neighbour does not
      tri.normal = n.normalized();
      s->tri_.push_back(tri);
      index.push_back(t);
    }
  }
  if (s->tri_.empty())
    return nullptr;
  // Closed: every directed edge appears once and its reverse once.
  std::unordered_map<std::uint64_t, int> directed;
  for (const auto& t : index)
    for (int e = 0; e < 3; ++e)
      ++directed[std::uint64_t(t[e]) << 32 | t[(e + 1) % 3]];
  s->closed_ = true;
  for (const auto& [key, count] : directed) {
    const auto rev = directed.find((key << 32) | (key >> 32));
    if (count != 1 || rev == directed.end() || rev->second != 1) {
      s->closed_ = false;
      break;
    }
  }
  if (s->closed_) {
    double volume = 0.0;
    for (const auto& t : s->tri_)
      volume += t.a.cast<double>().dot(t.b.cast<double>().cross(t.c.cast<double>()));
    if (volume < 0.0)
      for (auto& t : s->tri_)
        std::swap(t.b, t.c), t.normal = -t.normal;
  }
  s->order_.resize(s->tri_.size());
  s->centroids_.resize(s->tri_.size());
  for (std::uint32_t i = 0; i < s->tri_.size(); ++i) {
    s->order_[i] = i;
    s->centroids_[i] = (s->tri_[i].a + s->tri_[i].b + s->tri_[i].c) / 3.f;
  }
  s->build(0, static_cast<std::uint32_t>(s->tri_.size()), 0);
  s->bounds_ = s->nodes_[0].box;
  return s;
}

ObjectSurface::Ptr ObjectSurface::fromPoints(const pcl::PointCloud<pcl::PointXYZ>& points) {
  auto s = pcl::make_shared<ObjectSurface>();
  s->points_only_ = true;
  for (const auto& p : points)
    if (p.getVector3fMap().allFinite())
      s->tri_.push_back({p.getVector3fMap(), p.getVector3fMap(), p.getVector3fMap(), V3::Zero()});
  if (s->tri_.empty())
    return nullptr;
  s->order_.resize(s->tri_.size());
  s->centroids_.resize(s->tri_.size());
  for (std::uint32_t i = 0; i < s->tri_.size(); ++i)
    s->order_[i] = i, s->centroids_[i] = s->tri_[i].a;
  s->build(0, static_cast<std::uint32_t>(s->tri_.size()), 0);
  s->bounds_ = s->nodes_[0].box;
  return s;
}

std::uint32_t ObjectSurface::build(std::uint32_t first, std::uint32_t count, int depth) {
  const auto id = static_cast<std::uint32_t>(nodes_.size());
  nodes_.emplace_back();
  Eigen::AlignedBox3f box, centres;
  for (std::uint32_t i = first; i < first + count; ++i) {
    const Triangle& t = tri_[order_[i]];
    box.extend(t.a).extend(t.b).extend(t.c);
    centres.extend(centroids_[order_[i]]);
  }
  nodes_[id].box = box;
  if (count <= kLeafSize || depth > 60 || centres.sizes().maxCoeff() <= 0.f) {
    nodes_[id].first = first;
    nodes_[id].count = count;
    return id;
  }
  int axis = 0;
  centres.sizes().maxCoeff(&axis);
  const std::uint32_t half = count / 2;
  std::nth_element(
      order_.begin() + first, order_.begin() + first + half, order_.begin() + first + count,
      [&](std::uint32_t x, std::uint32_t y) { return centroids_[x][axis] < centroids_[y][axis]; });
  const std::uint32_t left = build(first, half, depth + 1);
  const std::uint32_t right = build(first + half, count - half, depth + 1);
  nodes_[id].left = left;
  nodes_[id].right = right;
  return id;
}

SurfacePoint ObjectSurface::nearest(const V3& q, float max_distance) const {
  SurfacePoint best;
  float best2 = std::isfinite(max_distance) ? max_distance * max_distance
                                            : std::numeric_limits<float>::infinity();
  std::uint32_t stack[128];
  int top = 0;
  stack[top++] = 0;
  while (top > 0) {
    const Node& n = nodes_[stack[--top]];
    if (boxDistance2(n.box, q) > best2)
      continue;
    if (n.count > 0) {
      for (std::uint32_t i = n.first; i < n.first + n.count; ++i) {
        const Triangle& t = tri_[order_[i]];
        const V3 c = points_only_ ? t.a : closestOnTriangle(q, t.a, t.b, t.c);
        const float d2 = (c - q).squaredNorm();
        if (d2 <= best2) {
          best2 = d2;
          best.point = c;
          best.normal = t.normal;
          best.found = true;
        }
      }
      continue;
    }
    // Nearer child last, so it is popped first and tightens the bound early.
    const float dl = boxDistance2(nodes_[n.left].box, q), dr = boxDistance2(nodes_[n.right].box, q);
    if (top + 2 > 128)
      continue; // cannot happen with a depth limit of 60; never overflow regardless
    if (dl < dr) {
      stack[top++] = n.right;
      stack[top++] = n.left;
    } else {
      stack[top++] = n.left;
      stack[top++] = n.right;
    }
  }
  if (best.found)
    best.distance = std::sqrt(best2);
  return best;
}

int ObjectSurface::crossings(const V3& origin, const V3& dir) const {
  const V3 inv = dir.cwiseInverse();
  int hits = 0;
  std::uint32_t stack[128];
  int top = 0;
  stack[top++] = 0;
  while (top > 0) {
    const Node& n = nodes_[stack[--top]];
    if (!rayHitsBox(n.box, origin, inv))
      continue;
    if (n.count > 0) {
      for (std::uint32_t i = n.first; i < n.first + n.count; ++i) {
        const Triangle& t = tri_[order_[i]];
        hits += rayCrossesTriangle(origin, dir, t.a, t.b, t.c);
      }
    } else if (top + 2 <= 128) {
      stack[top++] = n.left;
      stack[top++] = n.right;
    }
  }
  return hits;
}

bool ObjectSurface::contains(const V3& q) const {
  if (!closed_ || !bounds_.contains(q))
    return false;
  // Three directions far from the axes and from each other, so no ray runs along the faces of
  // an axis-aligned mesh; a ray grazing an edge or vertex can miscount, the majority cannot.
  static const std::array<V3, 3> dirs = {V3(0.5773f, 0.5774f, 0.5775f).normalized(),
                                         V3(-0.2673f, 0.8018f, -0.5345f).normalized(),
                                         V3(0.8729f, -0.2182f, 0.4364f).normalized()};
  int inside = 0;
  for (const auto& d : dirs)
    inside += crossings(q, d) % 2;
  return inside >= 2;
}

} // namespace ibs
} // namespace pcl
