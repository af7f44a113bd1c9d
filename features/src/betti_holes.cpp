#include <pcl/ibs/features/betti_holes.h>
#include <pcl/ibs/union_find.h>

#include <algorithm>
#include <cstdint>
#include <limits>
#include <map>

namespace pcl {
namespace ibs {

namespace {

/** An edge (lower vertex first) and the polygon it was seen in. */
struct Edge {
  std::uint32_t a = 0, b = 0;
  std::size_t polygon = 0;
  bool sameAs(const Edge& o) const { return a == o.a && b == o.b; }
};

/** The edges used by exactly one polygon of the subset. */
std::vector<Edge> boundaryEdges(const IBSMesh& ibs, const std::vector<std::size_t>& subset) {
  std::vector<Edge> edges;
  for (const auto k : subset) {
    const auto& v = ibs.polygons[k].vertices;
    for (std::size_t i = 0; i < v.size(); ++i) {
      const std::uint32_t a = v[i], b = v[(i + 1) % v.size()];
      edges.push_back({std::min(a, b), std::max(a, b), k});
    }
  }
  std::sort(edges.begin(), edges.end(),
            [](const Edge& x, const Edge& y) { return x.a != y.a ? x.a < y.a : x.b < y.b; });
  std::vector<Edge> boundary;
  for (std::size_t i = 0; i < edges.size();) {
    std::size_t j = i;
    while (j < edges.size() && edges[j].sameAs(edges[i]))
      ++j;
    if (j - i == 1)
      boundary.push_back(edges[i]);
    i = j;
  }
  return boundary;
}

} // namespace

int pinchLoops(const IBSMesh& ibs, const std::vector<std::size_t>& polygon_subset) {
  // Corners: one per (polygon, vertex). Two corners of one vertex are in one fan when their
  // polygons share an edge at that vertex; splitting each vertex into its fans leaves a surface
  // whose Betti numbers are those of the generic sites.
  struct CornerEdge {
    std::uint32_t a, b;               // the edge, a < b
    std::uint32_t corner_a, corner_b; // its polygon's corners at a and at b
  };
  std::vector<CornerEdge> edges;
  std::vector<std::uint32_t> corner_vertex;
  for (const auto k : polygon_subset) {
    const auto& v = ibs.polygons[k].vertices;
    const auto base = static_cast<std::uint32_t>(corner_vertex.size());
    for (std::size_t i = 0; i < v.size(); ++i) {
      const std::size_t j = (i + 1) % v.size();
      const auto vi = static_cast<std::uint32_t>(v[i]), vj = static_cast<std::uint32_t>(v[j]);
      corner_vertex.push_back(vi);
      const auto ci = base + static_cast<std::uint32_t>(i),
                 cj = base + static_cast<std::uint32_t>(j);
      if (vi < vj)
        edges.push_back({vi, vj, ci, cj});
      else
        edges.push_back({vj, vi, cj, ci});
    }
  }
  std::sort(edges.begin(), edges.end(), [](const CornerEdge& x, const CornerEdge& y) {
    return x.a != y.a ? x.a < y.a : x.b < y.b;
  });
  detail::UnionFind fans(corner_vertex.size());
  for (std::size_t i = 1; i < edges.size(); ++i)
    if (edges[i].a == edges[i - 1].a && edges[i].b == edges[i - 1].b) {
      fans.unite(edges[i].corner_a, edges[i - 1].corner_a);
      fans.unite(edges[i].corner_b, edges[i - 1].corner_b);
    }
  // Components after the split: the fans, joined along each polygon's own corners.
  detail::UnionFind split(corner_vertex.size());
  for (std::uint32_t c = 0; c < corner_vertex.size(); ++c)
    split.unite(c, fans.find(c));
  std::size_t offset = 0;
  for (const auto k : polygon_subset) {
    const auto n = ibs.polygons[k].vertices.size();
    for (std::size_t i = 1; i < n; ++i)
      split.unite(static_cast<std::uint32_t>(offset), static_cast<std::uint32_t>(offset + i));
    offset += n;
  }
  long extra_vertices = 0, split_components = 0;
  std::vector<char> vertex_seen(ibs.vertices.size(), 0);
  for (std::uint32_t c = 0; c < corner_vertex.size(); ++c) {
    if (fans.find(c) == c)
      ++extra_vertices;
    if (!vertex_seen[corner_vertex[c]]) {
      vertex_seen[corner_vertex[c]] = 1;
      --extra_vertices;
    }
    split_components += split.find(c) == c;
  }
  // b1' = b0' + b2 - chi' with chi' = chi + extra vertices (b2 unchanged: a point does not
  // separate space), so b1 falls by extra_vertices - (b0' - b0).
  return static_cast<int>(extra_vertices -
                          (split_components - connectedComponents(ibs, polygon_subset)));
}

std::vector<IBSRim> boundaryRims(const IBSMesh& ibs,
                                 const std::vector<std::size_t>& polygon_subset) {
  // Components of the subset (over all its edges) and rims (over its boundary edges alone).
  detail::UnionFind sheets(ibs.vertices.size());
  for (const auto k : polygon_subset) {
    const auto& v = ibs.polygons[k].vertices;
    for (std::size_t i = 0; i < v.size(); ++i)
      sheets.unite(v[i], v[(i + 1) % v.size()]);
  }
  const std::vector<Edge> boundary = boundaryEdges(ibs, polygon_subset);
  detail::UnionFind rims(ibs.vertices.size());
  for (const Edge& e : boundary)
    rims.unite(e.a, e.b);

  std::map<std::uint32_t, IBSRim> by_root;
  std::map<std::uint32_t, std::size_t> component_index;
  for (const Edge& e : boundary) {
    const auto inserted = by_root.emplace(rims.find(e.a), IBSRim());
    IBSRim& rim = inserted.first->second;
    if (inserted.second)
      rim.distance = std::numeric_limits<double>::infinity();
    rim.length += (ibs.vertices[e.a].getVector3fMap() - ibs.vertices[e.b].getVector3fMap()).norm();
    rim.distance = std::min(rim.distance, static_cast<double>(ibs.info[e.polygon].distance));
    ++rim.edges;
    const std::uint32_t sheet = sheets.find(e.a);
    const auto it = component_index.emplace(sheet, component_index.size()).first;
    rim.component = it->second;
  }
  std::vector<IBSRim> out;
  out.reserve(by_root.size());
  for (const auto& entry : by_root)
    out.push_back(entry.second);
  return out;
}

BettiNumbers bettiNumbersWithoutSmallHoles(const IBSMesh& ibs,
                                           const std::vector<std::size_t>& polygon_subset,
                                           double rim_ratio, int* capped) {
  BettiNumbers b = computeBettiNumbers(ibs, polygon_subset);
  int holes = 0;
  if (rim_ratio > 0.0 && b.b1 > 0) {
    // A loop closed through a pinch vertex has a neck of length 0: shorter than any rim.
    holes = std::min(pinchLoops(ibs, polygon_subset), b.b1);
    b.b1 -= holes;
  }
  if (rim_ratio > 0.0 && b.b1 > 0) {
    const std::vector<IBSRim> rims = boundaryRims(ibs, polygon_subset);
    // The longest rim of each sheet is its outer edge: never capped.
    std::map<std::size_t, std::size_t> outer;
    for (std::size_t r = 0; r < rims.size(); ++r) {
      const auto it = outer.find(rims[r].component);
      if (it == outer.end() || rims[r].length > rims[it->second].length)
        outer[rims[r].component] = r;
    }
    int capped_rims = 0;
    for (std::size_t r = 0; r < rims.size(); ++r)
      capped_rims +=
          outer.at(rims[r].component) != r && rims[r].length < rim_ratio * rims[r].distance;
    // Capping a hole removes one loop; never below the loops the Euler characteristic shows.
    const int small = std::min(capped_rims, b.b1);
    b.b1 -= small;
    holes += small;
  }
  if (capped)
    *capped = holes;
  return b;
}

} // namespace ibs
} // namespace pcl
