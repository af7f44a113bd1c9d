#include "surface_refinement.h"
#include "parallel_chunks.h"

#include <pcl/ibs/union_find.h>

#include <flann/flann.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <tuple>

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

/** body(i) for every i in [0, n), on `threads` threads (0: every core), 512 items a job. */
template <typename F>
void parallelChunks(std::size_t n, unsigned threads, F&& body) {
  parallelForChunks(n, 512, threads, [&](std::size_t begin, std::size_t end, std::size_t) {
    for (std::size_t i = begin; i < end; ++i)
      body(i);
  });
}

} // namespace

namespace {
/** Median distance from a sample to its nearest distinct sample (0 with fewer than 2). */
float medianSpacing(std::vector<float>& xyz) {
  const std::size_t n = xyz.size() / 3;
  if (n < 2)
    return 0.f;
  // k neighbours, so a few coincident copies of a point do not hide its real neighbour.
  const std::size_t k = std::min<std::size_t>(n, 8);
  flann::Matrix<float> pts(xyz.data(), n, 3);
  flann::Index<flann::L2_Simple<float>> tree(pts, flann::KDTreeSingleIndexParams(15));
  tree.buildIndex();
  std::vector<int> nn(n * k);
  std::vector<float> d2(n * k);
  flann::Matrix<int> nn_m(nn.data(), n, k);
  flann::Matrix<float> d2_m(d2.data(), n, k);
  tree.knnSearch(pts, nn_m, d2_m, k, flann::SearchParams(flann::FLANN_CHECKS_UNLIMITED));
  std::vector<float> nearest;
  nearest.reserve(n);
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = 0; j < k; ++j)
      if (nn[i * k + j] >= 0 && d2[i * k + j] > 0.f) {
        nearest.push_back(std::sqrt(d2[i * k + j]));
        break;
      }
  if (nearest.empty())
    return 0.f;
  std::nth_element(nearest.begin(), nearest.begin() + nearest.size() / 2, nearest.end());
  return nearest[nearest.size() / 2];
}
} // namespace

PairContacts::PairContacts(const pcl::PointCloud<pcl::PointXYZL>& samples, float spacing_ratio,
                           float length, float diagonal_fraction, float diagonal,
                           float tolerance_ratio, float band_ratio)
    : tolerance_ratio_(tolerance_ratio), band_ratio_(band_ratio) {
  std::map<std::uint32_t, std::vector<float>> by_label;
  for (const auto& p : samples)
    by_label[p.label].insert(by_label[p.label].end(), {p.x, p.y, p.z});
  for (auto& [label, xyz] : by_label)
    spacing_[label] = medianSpacing(xyz);
  if (length > 0.f)
    rule_ = "absolute";
  else if (diagonal_fraction > 0.f)
    rule_ = "scene diagonal";
  bool first = true;
  for (auto a = spacing_.begin(); a != spacing_.end(); ++a)
    for (auto b = std::next(a); b != spacing_.end(); ++b) {
      float c = length;
      if (!(length > 0.f) && diagonal_fraction > 0.f)
        c = diagonal_fraction * diagonal;
      else if (!(length > 0.f)) {
        // The finer object sets it: refinement brings the coarser one to that spacing where
        // they come near. An object without a spacing (one sample) leaves it to the other.
        const float sa = a->second, sb = b->second;
        const float s = sa > 0.f && sb > 0.f ? std::min(sa, sb) : std::max(sa, sb);
        c = spacing_ratio * s;
      }
      pair_[{a->first, b->first}] = c;
      for (const auto l : {a->first, b->first}) {
        const auto it = smallest_for_.find(l);
        if (it == smallest_for_.end() || c < it->second)
          smallest_for_[l] = c;
      }
      smallest_ = first ? c : std::min(smallest_, c);
      largest_ = first ? c : std::max(largest_, c);
      first = false;
    }
}

float PairContacts::of(std::uint32_t a, std::uint32_t b) const {
  if (a == b)
    return smallestFor(a);
  const auto it = pair_.find({std::min(a, b), std::max(a, b)});
  return it == pair_.end() ? smallest_ : it->second;
}

float PairContacts::smallestFor(std::uint32_t a) const {
  const auto it = smallest_for_.find(a);
  return it == smallest_for_.end() ? smallest_ : it->second;
}

std::vector<SurfaceOffender>
findSurfaceOffenders(const IBSMesh& ibs, const std::vector<double>& sites,
                     const ObjectSurfaces& surfaces, const PairContacts& contacts,
                     float relative_tolerance, const VertexFilter* accept, unsigned threads) {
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
  auto surfaceOf = [&](std::uint32_t label) -> const ObjectSurface* {
    const auto it = surfaces.find(label);
    return it == surfaces.end() ? nullptr : it->second.get();
  };

  std::vector<std::vector<SurfaceOffender>> found(nv);
  parallelChunks(nv, threads, [&](std::size_t v) {
    if (site_of[v] == std::numeric_limits<std::uint32_t>::max())
      return;
    const auto& labels = labels_of[v];
    const V3 x = ibs.vertices[v].getVector3fMap();
    const std::size_t s = site_of[v];
    const V3 site{static_cast<float>(sites[3 * s]), static_cast<float>(sites[3 * s + 1]),
                  static_cast<float>(sites[3 * s + 2])};
    const float r = (x - site).norm();
    if (accept && !(*accept)(x, r))
      return;
    // The pair's contact: the smallest among the objects it separates.
    float contact = std::numeric_limits<float>::infinity();
    for (std::size_t i = 0; i < labels.size(); ++i)
      for (std::size_t j = i + 1; j < labels.size(); ++j)
        contact = std::min(contact, contacts.of(labels[i], labels[j]));
    if (!std::isfinite(contact))
      contact = contacts.smallest();
    const float tolerance = contacts.tolerance(contact);
    const float band = contacts.band(contact);

    // Inside a solid: never exempt, except the overlap of every solid the vertex separates.
    bool in_all_own = !labels.empty();
    for (const auto lab : labels) {
      const ObjectSurface* o = surfaceOf(lab);
      in_all_own = in_all_own && o && o->contains(x);
    }
    for (const auto& [label, surface] : all) {
      const bool own = std::find(labels.begin(), labels.end(), label) != labels.end();
      if ((own && in_all_own) || !surface->contains(x))
        continue;
      const SurfacePoint p = surface->nearest(x);
      if (p.found && p.distance > 0.5f * tolerance) {
        SurfaceOffender o{static_cast<std::uint32_t>(v), label, p.point, p.distance, true, x, r};
        o.inside_solid = true;
        found[v].push_back(o);
      }
    }

    // In the band: signed distances to the objects it separates must agree.
    struct Signed {
      std::uint32_t label;
      SurfacePoint p;
      float d;
    };
    std::vector<Signed> own;
    bool in_band = labels.size() >= 2;
    for (const auto lab : labels) {
      const ObjectSurface* o = surfaceOf(lab);
      if (!o) {
        in_band = false;
        break;
      }
      const bool inside = o->contains(x);
      const SurfacePoint p = o->nearest(x, inside ? std::numeric_limits<float>::infinity() : band);
      if (!p.found) {
        in_band = false;
        break;
      }
      own.push_back({lab, p, inside ? -p.distance : p.distance});
    }
    if (in_band) {
      const auto [lo, hi] = std::minmax_element(
          own.begin(), own.end(), [](const Signed& a, const Signed& b) { return a.d < b.d; });
      const float gap = hi->d - lo->d;
      if (gap > tolerance)
        found[v].push_back(
            {static_cast<std::uint32_t>(v), lo->label, lo->p.point, gap, true, x, r});
      return;
    }
    // Elsewhere: every object nearer than the sites is a candidate; the vertex offends if one
    // is nearer by more than the tolerance, and then all of them get the nearest point, so a
    // narrow gap is refined from both sides in the same round.
    bool offends = !found[v].empty();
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
                                 const ObjectSurfaces& surfaces, const PairContacts& contacts,
                                 float offset_ratio, unsigned threads) {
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
  parallelChunks(end - from, threads, [&](std::size_t k) {
    const auto& s = samples[from + k];
    const V3 p = s.getVector3fMap();
    float best = std::numeric_limits<float>::infinity();
    SurfacePoint best_q;
    std::uint32_t best_label = 0;
    for (const auto& [label, surface] : surfaces) {
      if (label == s.label || !surface)
        continue;
      const float contact_distance = contacts.of(s.label, label);
      if (!(contact_distance > 0.f) || boxDistance(surface->bounds(), p) > contact_distance)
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
    const float contact_distance = contacts.of(s.label, best_label);
    const float offset = offset_ratio * contact_distance;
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
  // Exact copies first, by sorting: k copies of one point (an organized cloud's invalid points
  // at the origin) are one position, so the radius search below never returns k^2 pairs.
  std::vector<std::uint32_t> order(n);
  for (std::uint32_t i = 0; i < n; ++i)
    order[i] = i;
  const auto key = [&](std::uint32_t i) {
    return std::make_tuple(samples[i].x, samples[i].y, samples[i].z);
  };
  std::stable_sort(order.begin(), order.end(),
                   [&](std::uint32_t a, std::uint32_t b) { return key(a) < key(b); });
  std::vector<std::uint32_t> group_of(n), first_of; // group: one distinct position
  std::vector<char> group_mixed;                    // several labels in the group
  std::vector<std::uint32_t> group_label;
  for (std::size_t k = 0; k < n; ++k) {
    const std::uint32_t i = order[k];
    if (k == 0 || key(i) != key(order[k - 1])) {
      first_of.push_back(i);
      group_mixed.push_back(0);
      group_label.push_back(samples[i].label);
    }
    const std::size_t g = first_of.size() - 1;
    group_of[i] = static_cast<std::uint32_t>(g);
    group_mixed[g] = group_mixed[g] || samples[i].label != group_label[g];
  }
  const std::size_t m = first_of.size();
  std::vector<float> xyz(3 * n);
  for (std::size_t i = 0; i < n; ++i)
    for (int a = 0; a < 3; ++a)
      xyz[3 * i + a] = samples[i].data[a];
  std::vector<float> distinct(3 * m);
  for (std::size_t g = 0; g < m; ++g)
    for (int a = 0; a < 3; ++a)
      distinct[3 * g + a] = xyz[3 * first_of[g] + a];
  flann::Matrix<float> pts(xyz.data(), n, 3);
  flann::Index<flann::L2_Simple<float>> tree(pts, flann::KDTreeSingleIndexParams(15));
  tree.buildIndex();
  const flann::SearchParams params(flann::FLANN_CHECKS_UNLIMITED, 0.f, true);
  detail::UnionFind uf(n);
  std::vector<char> mixed(n, 0);
  // Within a group: with two labels every member has a partner of another label.
  for (std::size_t i = 0; i < n; ++i)
    if (group_mixed[group_of[i]]) {
      uf.unite(static_cast<std::uint32_t>(i), first_of[group_of[i]]);
      mixed[i] = 1;
    }
  // Between distinct positions within the radius: a bounded search (distinct positions that near
  // are few on any sampled surface; 64 is far beyond that), so memory stays O(n).
  {
    flann::Matrix<float> dpts(distinct.data(), m, 3);
    flann::Index<flann::L2_Simple<float>> dtree(dpts, flann::KDTreeSingleIndexParams(15));
    dtree.buildIndex();
    flann::SearchParams bounded(flann::FLANN_CHECKS_UNLIMITED, 0.f, true);
    bounded.max_neighbors = 64;
    std::vector<std::vector<int>> hits;
    std::vector<std::vector<float>> d2;
    dtree.radiusSearch(dpts, hits, d2, radius * radius, bounded);
    std::vector<std::vector<std::uint32_t>> members(m);
    for (std::size_t i = 0; i < n; ++i)
      members[group_of[i]].push_back(static_cast<std::uint32_t>(i));
    for (std::size_t g = 0; g < m; ++g)
      for (const int h : hits[g]) {
        const auto o = static_cast<std::size_t>(h);
        // Two single-label groups of one object are not a conflict; anything else is.
        if (o == g || (!group_mixed[g] && !group_mixed[o] && group_label[g] == group_label[o]))
          continue;
        // o's members join g's first when o's own turn comes (the search is symmetric).
        for (const auto i : members[g])
          uf.unite(i, members[o].front()), mixed[i] = mixed[members[o].front()] = 1;
      }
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
