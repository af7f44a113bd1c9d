#include "surface_refinement.h"

#include <pcl/ibs/union_find.h>

#include <flann/flann.hpp>
#include <pcl/ibs/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

namespace pcl {
namespace ibs {
namespace detail {
namespace {

using V3 = Eigen::Vector3f;

/** cos 45 degrees: normals at least this opposed face each other. */
constexpr float kFacing = 0.70710678f;

float boxDistance(const Eigen::AlignedBox3f& box, const V3& p) {
  return (box.min() - p).cwiseMax(p - box.max()).cwiseMax(0.f).norm();
}

/** Removes the marked samples (and their origins), keeping the order of the rest. */
std::size_t removeMarked(pcl::PointCloud<pcl::PointXYZL>& samples,
                         std::vector<std::int64_t>& origin, const std::vector<char>& marked) {
  std::size_t w = 0;
  for (std::size_t i = 0; i < samples.size(); ++i)
    if (!marked[i]) {
      samples[w] = samples[i];
      origin[w] = origin[i];
      ++w;
    }
  const std::size_t removed = samples.size() - w;
  samples.resize(w);
  origin.resize(w);
  return removed;
}

/** Jobs of this many items each, so parallelFor's per-job cost stays negligible. */
template <typename F>
void parallelChunks(std::size_t n, F&& body) {
  constexpr std::size_t kChunk = 512;
  const std::size_t jobs = (n + kChunk - 1) / kChunk;
  parallelFor(jobs, 0, [&](std::size_t j) {
    const std::size_t end = std::min(n, (j + 1) * kChunk);
    for (std::size_t i = j * kChunk; i < end; ++i)
      body(i);
  });
}

} // namespace

std::vector<SurfaceOffender> findSurfaceOffenders(const IBSMesh& ibs,
                                                  const std::vector<double>& sites,
                                                  const ObjectSurfaces& surfaces, float tolerance,
                                                  float relative_tolerance, float contact_distance,
                                                  const VertexFilter* accept) {
  // Per vertex: the objects it separates and one generating sample (all its polygons' samples
  // are equidistant from it: it is a Voronoi vertex).
  const std::size_t nv = ibs.vertices.size();
  std::vector<std::uint32_t> site_of(nv, std::numeric_limits<std::uint32_t>::max());
  std::vector<std::vector<std::uint32_t>> labels_of(nv);
  for (std::size_t k = 0; k < ibs.size(); ++k)
    for (const auto v : ibs.polygons[k].vertices) {
      site_of[v] = ibs.info[k].sample_a;
      auto& l = labels_of[v];
      for (const auto lab : {ibs.info[k].label_a, ibs.info[k].label_b})
        if (std::find(l.begin(), l.end(), lab) == l.end())
          l.push_back(lab);
    }
  std::vector<std::pair<std::uint32_t, const ObjectSurface*>> all;
  for (const auto& [label, s] : surfaces)
    if (s)
      all.emplace_back(label, s.get());

  std::vector<std::vector<SurfaceOffender>> found(nv);
  parallelChunks(nv, [&](std::size_t v) {
    if (site_of[v] == std::numeric_limits<std::uint32_t>::max())
      return;
    const V3 x = ibs.vertices[v].getVector3fMap();
    const std::size_t s = site_of[v];
    const V3 site{static_cast<float>(sites[3 * s]), static_cast<float>(sites[3 * s + 1]),
                  static_cast<float>(sites[3 * s + 2])};
    const float r = (x - site).norm();
    // On a contact: within contact distance of every object it separates.
    bool on_contact = true;
    for (const auto lab : labels_of[v]) {
      const auto it = surfaces.find(lab);
      if (it == surfaces.end() || !it->second || !it->second->nearest(x, contact_distance).found) {
        on_contact = false;
        break;
      }
    }
    if (on_contact)
      return;
    if (accept && !(*accept)(x, r))
      return;
    // Every object nearer than the sites is a candidate; the vertex offends if one is nearer by
    // more than the tolerance, and then all of them get the nearest point, so a narrow gap is
    // refined from both sides in the same round.
    bool offends = false;
    const float allowed = std::max(tolerance, relative_tolerance * r);
    for (const auto& [label, surface] : all) {
      if (boxDistance(surface->bounds(), x) >= r)
        continue;
      const SurfacePoint p = surface->nearest(x, r);
      if (!p.found)
        continue;
      const float excess = r - p.distance;
      offends = offends || excess > allowed;
      found[v].push_back(
          {static_cast<std::uint32_t>(v), label, p.point, excess, excess > allowed, x, r});
    }
    if (!offends)
      found[v].clear();
  });
  std::vector<SurfaceOffender> out;
  for (auto& f : found)
    out.insert(out.end(), f.begin(), f.end());
  return out;
}

ContactResult pairContactSamples(pcl::PointCloud<pcl::PointXYZL>& samples,
                                 std::vector<std::int64_t>& origin, std::size_t from,
                                 const ObjectSurfaces& surfaces, float contact_distance,
                                 float offset) {
  enum class Action { Keep, Pair, Move, Drop };
  struct Pair {
    Action action = Action::Keep;
    V3 own, other;
    std::uint32_t other_label = 0;
  };
  const std::size_t end = samples.size();
  if (from >= end)
    return {};
  std::vector<Pair> pairs(end - from);
  parallelChunks(end - from, [&](std::size_t k) {
    const auto& s = samples[from + k];
    const V3 p = s.getVector3fMap();
    float best = std::numeric_limits<float>::infinity();
    SurfacePoint best_q;
    std::uint32_t best_label = 0;
    for (const auto& [label, surface] : surfaces) {
      if (label == s.label || !surface || boxDistance(surface->bounds(), p) > contact_distance)
        continue;
      const bool inside = surface->contains(p);
      const SurfacePoint q =
          surface->nearest(p, inside ? std::numeric_limits<float>::infinity() : contact_distance);
      // Depth inside counts as closeness: the deeper overlap is the one to resolve.
      const float score = inside ? -q.distance : q.distance;
      if (q.found && score < best)
        best = score, best_q = q, best_label = label;
    }
    if (!std::isfinite(best))
      return;
    // Only surfaces that face each other are paired, along the mean of their normals. Where
    // they meet at an angle (a box standing on a table: its side and the table top) there is
    // no common direction to mirror across, and a sample lying on the other object would own a
    // Voronoi cell reaching into it: it slides along its own surface, away from the other
    // object, to just beyond the contact distance (a table point beside the box moves away from
    // the box's side); where that fails it is dropped. The IBS there is the angle's bisector,
    // resolved to the contact distance by the samples around.
    pairs[k].action = Action::Drop;
    const auto own_it = surfaces.find(s.label);
    if (own_it == surfaces.end() || !own_it->second)
      return;
    const SurfacePoint own = own_it->second->nearest(p);
    if (!own.found || own.normal.squaredNorm() == 0.f || best_q.normal.squaredNorm() == 0.f)
      return; // point sets have no normals
    const V3 pq = best_q.point - p;
    const bool facing = own.normal.dot(best_q.normal) <= -kFacing;
    const V3 n = (own.normal - best_q.normal).normalized(); // from this object toward the other
    if (facing &&
        (pq.norm() <= 0.05f * contact_distance || std::abs(pq.normalized().dot(n)) >= kFacing)) {
      const V3 c = 0.5f * (p + best_q.point);
      pairs[k] = {Action::Pair, c - offset * n, c + offset * n, best_label};
      return;
    }
    const V3 away = -pq - own.normal * own.normal.dot(-pq); // tangent, away from the other
    if (away.norm() <= 0.f)
      return;
    const V3 moved =
        own_it->second->nearest(p + away.normalized() * (1.1f * contact_distance)).point;
    const auto other = surfaces.find(best_label)->second;
    if (!other->nearest(moved, contact_distance).found && !other->contains(moved))
      pairs[k] = {Action::Move, moved, V3::Zero(), 0};
  });
  ContactResult result;
  for (std::size_t k = 0; k < pairs.size(); ++k) {
    if (pairs[k].action == Action::Move) {
      samples[from + k].getVector3fMap() = pairs[k].own;
      ++result.moved;
    }
    if (pairs[k].action != Action::Pair)
      continue;
    auto& s = samples[from + k];
    s.getVector3fMap() = pairs[k].own;
    pcl::PointXYZL q;
    q.getVector3fMap() = pairs[k].other;
    q.label = pairs[k].other_label;
    samples.push_back(q);
    origin.push_back(-1);
    ++result.paired;
  }
  // Drop last, so the indices above stay valid.
  std::vector<char> drop(samples.size(), 0);
  for (std::size_t k = 0; k < pairs.size(); ++k)
    drop[from + k] = pairs[k].action == Action::Drop;
  result.dropped = removeMarked(samples, origin, drop);
  return result;
}

std::size_t resolveCoincidentSamples(pcl::PointCloud<pcl::PointXYZL>& samples,
                                     std::vector<std::int64_t>& origin, float radius,
                                     std::vector<std::pair<std::int64_t, std::int64_t>>& mapping) {
  const std::size_t n = samples.size();
  if (n < 2)
    return 0;
  std::vector<float> xyz(3 * n);
  for (std::size_t i = 0; i < n; ++i)
    for (int a = 0; a < 3; ++a)
      xyz[3 * i + a] = samples[i].data[a];
  flann::Matrix<float> pts(xyz.data(), n, 3);
  flann::Index<flann::L2_Simple<float>> tree(pts, flann::KDTreeSingleIndexParams(15));
  tree.buildIndex();
  flann::SearchParams params(flann::FLANN_CHECKS_UNLIMITED, 0.f, true);
  std::vector<std::vector<int>> hits;
  std::vector<std::vector<float>> d2;
  tree.radiusSearch(pts, hits, d2, radius * radius, params);
  detail::UnionFind uf(n);
  std::vector<char> mixed(n, 0);
  for (std::size_t i = 0; i < n; ++i)
    for (const int j : hits[i])
      if (samples[static_cast<std::size_t>(j)].label != samples[i].label) {
        uf.unite(static_cast<std::uint32_t>(i), static_cast<std::uint32_t>(j));
        mixed[i] = mixed[static_cast<std::size_t>(j)] = 1;
      }
  std::map<std::uint32_t, std::vector<std::size_t>> clusters;
  for (std::size_t i = 0; i < n; ++i)
    if (mixed[i])
      clusters[uf.find(static_cast<std::uint32_t>(i))].push_back(i);
  if (clusters.empty())
    return 0;
  std::vector<char> remove(n, 0);
  for (auto& [root, members] : clusters) {
    // Members are in index order, so "first" does not depend on where the cluster's root is.
    const std::size_t k = std::min<std::size_t>(n, members.size() + 8);
    std::vector<int> nn(k);
    std::vector<float> nd(k);
    flann::Matrix<float> q(&xyz[3 * members.front()], 1, 3);
    flann::Matrix<int> nn_m(nn.data(), 1, k);
    flann::Matrix<float> nd_m(nd.data(), 1, k);
    tree.knnSearch(q, nn_m, nd_m, k, params);
    std::map<std::uint32_t, int> votes; // only the cluster's own objects can win it
    for (const auto i : members)
      votes.emplace(samples[i].label, 0);
    for (const int j : nn)
      if (j >= 0 && uf.find(static_cast<std::uint32_t>(j)) != root)
        if (auto it = votes.find(samples[static_cast<std::size_t>(j)].label); it != votes.end())
          ++it->second;
    std::uint32_t winner = votes.begin()->first;
    int most = -1;
    for (const auto& [label, count] : votes) // ascending labels: ties keep the lower
      if (count > most)
        most = count, winner = label;
    std::size_t kept = n;
    for (const auto i : members)
      if (samples[i].label == winner && kept == n)
        kept = i;
    for (const auto i : members)
      if (i != kept)
        remove[i] = 1, mapping.emplace_back(origin[i], origin[kept]);
  }
  return removeMarked(samples, origin, remove);
}

} // namespace detail
} // namespace ibs
} // namespace pcl
