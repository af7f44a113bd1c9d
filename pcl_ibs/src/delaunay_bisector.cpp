// The IBS's Voronoi step through CGAL's Delaunay_triangulation_3 instead of Qhull: the same
// bisector (see voronoi_bisector.cpp for what each step means), about an order of magnitude
// faster on the few thousand sites of a motion frame, which is what lets the per-frame IBS of
// thesis ch. 5 stream. The two differ only where Qhull would merge cells within its round-off
// and CGAL's exact in-sphere test does not (or the reverse): nearly but not exactly co-spherical
// sites.
#include "delaunay_bisector.h"
#include "bisector_assembly.h"

#include <pcl/ibs/union_find.h>
#include <pcl/ibs/voronoi_bisector.h>

#include <CGAL/Delaunay_triangulation_3.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Spatial_sort_traits_adapter_3.h>
#include <CGAL/Triangulation_cell_base_with_info_3.h>
#include <CGAL/Triangulation_vertex_base_with_info_3.h>
#include <CGAL/property_map.h>
#include <CGAL/spatial_sort.h>

#include <pcl/console/print.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <tuple>
#include <utility>

namespace pcl {
namespace ibs {
namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using VertexBase = CGAL::Triangulation_vertex_base_with_info_3<std::uint32_t, Kernel>;
using CellBase =
    CGAL::Triangulation_cell_base_with_info_3<std::uint32_t, Kernel,
                                              CGAL::Delaunay_triangulation_cell_base_3<Kernel>>;
using Tds = CGAL::Triangulation_data_structure_3<VertexBase, CellBase, CGAL::Sequential_tag>;
using Delaunay = CGAL::Delaunay_triangulation_3<Kernel, Tds>;
using Point = Kernel::Point_3;
using Clock = std::chrono::steady_clock;
constexpr std::uint32_t kInfinite = std::numeric_limits<std::uint32_t>::max();

double msSince(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

/**
 * Inserts the sites [from, to) of xyz (vertex info: the site's index), spatially sorted, each
 * located from the cell of the last. A site at the place of a vertex already there is not a
 * vertex; the vertex keeps the lower index of the two, so which site a place stands for does not
 * depend on the order of insertion (CGAL's range insertion keeps the last one's).
 */
void insertSites(Delaunay& dt, const std::vector<double>& xyz, std::size_t from, std::size_t to) {
  std::vector<std::pair<Point, std::uint32_t>> points;
  points.reserve(to - from);
  for (std::size_t i = from; i < to; ++i)
    points.emplace_back(Point(xyz[3 * i], xyz[3 * i + 1], xyz[3 * i + 2]),
                        static_cast<std::uint32_t>(i));
  using PointOf = CGAL::First_of_pair_property_map<std::pair<Point, std::uint32_t>>;
  CGAL::spatial_sort(points.begin(), points.end(),
                     CGAL::Spatial_sort_traits_adapter_3<Kernel, PointOf>());
  Delaunay::Cell_handle hint;
  for (const auto& [p, i] : points) {
    const std::size_t before = dt.number_of_vertices();
    const Delaunay::Vertex_handle v = dt.insert(p, hint);
    v->info() = dt.number_of_vertices() > before ? i : std::min(v->info(), i);
    hint = v->cell();
  }
}

/** The bisector of the sites \a xyz (vertex info: their index) from their triangulation. */
void extractBisector(Delaunay& dt, const std::vector<double>& xyz,
                     const std::vector<std::uint32_t>& labels, BisectorResult& result) {
  const std::size_t num_sites = xyz.size() / 3;
  BisectorStats& stats = result.stats;
  const auto t1 = Clock::now();

  const auto isObject = [&](std::uint32_t site) { return site < labels.size(); };
  const auto site = [&](std::uint32_t i) {
    return Eigen::Vector3d(xyz[3 * i], xyz[3 * i + 1], xyz[3 * i + 2]);
  };
  // Finite cells numbered; cells whose circumspheres coincide exactly (a neighbour's far vertex
  // on the sphere) are one Voronoi vertex, as Qhull's merged facet is.
  std::vector<Delaunay::Cell_handle> cells;
  cells.reserve(dt.number_of_finite_cells());
  for (auto c = dt.all_cells_begin(); c != dt.all_cells_end(); ++c) {
    c->info() = dt.is_infinite(c) ? kInfinite : static_cast<std::uint32_t>(cells.size());
    if (!dt.is_infinite(c))
      cells.push_back(c);
  }
  detail::UnionFind groups(cells.size());
  for (const auto& c : cells)
    for (int i = 0; i < 4; ++i) {
      const auto n = c->neighbor(i);
      if (n->info() == kInfinite || n->info() < c->info())
        continue;
      if (dt.side_of_sphere(c, n->vertex(n->index(c))->point()) == CGAL::ON_BOUNDARY)
        groups.unite(c->info(), n->info());
    }
  // Each Voronoi vertex (group) is named by the sites of its cells, not by where CGAL keeps
  // them: the smallest sorted site quadruple of a cell of the group, and that cell gives the
  // vertex's position. CGAL's cell storage follows the history of insertions, so a triangulation
  // grown by the refinement's rounds keeps its cells in another order than a new one of the
  // same sites; starting each polygon from the group stored first made the same polygon start
  // from another corner, and so gave it another fan of triangles, which the relation
  // descriptors weigh one by one (TwoCopies.RelationsAreInvariantToTurnAndUnit, docs/speed.md).
  using Quad = std::array<std::uint32_t, 4>;
  std::vector<Quad> name(cells.size(), Quad{kInfinite, kInfinite, kInfinite, kInfinite});
  std::vector<std::uint32_t> named_by(cells.size(), 0);
  for (const auto& c : cells) {
    Quad q;
    for (int i = 0; i < 4; ++i)
      q[static_cast<std::size_t>(i)] = c->vertex(i)->info();
    std::sort(q.begin(), q.end());
    const std::uint32_t g = groups.find(c->info());
    if (q < name[g])
      name[g] = q, named_by[g] = c->info();
  }
  // A Voronoi vertex is mixed when its sites include two objects' (sphere sites do not count).
  constexpr std::uint32_t kNone = kInfinite;
  std::vector<std::uint32_t> first_label(cells.size(), kNone);
  std::vector<char> mixed(cells.size(), 0);
  for (const auto& c : cells) {
    const std::uint32_t g = groups.find(c->info());
    for (int i = 0; i < 4; ++i) {
      const std::uint32_t s = c->vertex(i)->info();
      if (!isObject(s))
        continue;
      if (first_label[g] == kNone)
        first_label[g] = labels[s];
      else if (labels[s] != first_label[g])
        mixed[g] = 1;
    }
  }
  const auto outside = static_cast<std::uint32_t>(num_sites);
  detail::UnionFind regions(num_sites + 1);
  std::vector<char> on_interface(num_sites, 0);
  std::vector<int> vertex_of_group(cells.size(), -1);
  for (auto c = dt.all_cells_begin(); c != dt.all_cells_end(); ++c) {
    if (c->info() == kInfinite) { // unbounded cells: joined at infinity
      for (int i = 0; i < 4; ++i)
        if (!dt.is_infinite(c->vertex(i)))
          regions.unite(c->vertex(i)->info(), outside);
      continue;
    }
    const std::uint32_t g = groups.find(c->info());
    if (vertex_of_group[g] < 0) {
      vertex_of_group[g] = -2; // counted; its mesh vertex is made when a polygon needs it
      ++stats.voronoi_vertices;
    }
    for (int i = 0; i < 4; ++i) {
      const std::uint32_t s = c->vertex(i)->info();
      if (mixed[g])
        on_interface[s] = 1;
      else
        regions.unite(c->vertex(0)->info(), s);
    }
  }
  for (std::size_t i = 0; i < num_sites; ++i)
    stats.interface_sites += on_interface[i];

  const auto meshVertex = [&](std::uint32_t g) {
    int& v = vertex_of_group[g];
    if (v < 0) {
      const Point p = dt.dual(cells[named_by[g]]); // the circumcentre of the naming cell
      v = static_cast<int>(result.mesh.vertices.size());
      result.mesh.vertices.push_back(pcl::PointXYZ(
          static_cast<float>(p.x()), static_cast<float>(p.y()), static_cast<float>(p.z())));
    }
    return static_cast<std::uint32_t>(v);
  };
  // Every Delaunay edge at an interface site is a Voronoi ridge (once its cells are merged into
  // at least three Voronoi vertices): an IBS polygon between two objects' sites, else a passage
  // joining two cells' regions of space, as in computeVoronoiBisector.
  //
  // The order in which CGAL's edge iterator reports the edges (and the cell each one starts
  // from) is not a function of the input alone: two calls on the same grid pair gave 183 of
  // its 202 IBS vertices in another order (test_ibs_pcl_contract on CGAL). The ridges are
  // therefore collected first and the mesh is built in an order of their own (site pairs, each
  // ring from its smallest-named Voronoi vertex), so the same sites give the same mesh, vertex for
  // vertex, in every call.
  struct Ridge {
    std::uint32_t sa, sb;
    std::vector<std::uint32_t> ring;
  };
  //
  // Only edges at an interface site matter, so they are found from those sites' vertices
  // (each edge once: from its lower interface end) rather than by CGAL's edge iterator, which
  // visits every edge of the triangulation and circulates around each to report it once.
  std::vector<Ridge> ridges;
  std::vector<std::uint32_t> ring;
  std::vector<Delaunay::Edge> edges, at_site;
  for (auto v = dt.finite_vertices_begin(); v != dt.finite_vertices_end(); ++v) {
    if (!on_interface[v->info()])
      continue;
    const Delaunay::Vertex_handle vh = v;
    at_site.clear();
    dt.finite_incident_edges(vh, std::back_inserter(at_site));
    for (const auto& e : at_site) {
      const auto a = e.first->vertex(e.second), b = e.first->vertex(e.third);
      const std::uint32_t other = (a == vh ? b : a)->info();
      if (!on_interface[other] || v->info() < other)
        edges.push_back(e);
    }
  }
  for (const auto& edge : edges) {
    const std::uint32_t sa = edge.first->vertex(edge.second)->info();
    const std::uint32_t sb = edge.first->vertex(edge.third)->info();
    ring.clear();
    bool unbounded = false;
    auto cc = dt.incident_cells(edge);
    const auto done = cc;
    do {
      if (cc->info() == kInfinite) {
        unbounded = true;
      } else {
        const std::uint32_t g = groups.find(cc->info());
        if (ring.empty() || ring.back() != g)
          ring.push_back(g);
      }
    } while (++cc != done);
    if (ring.size() > 1 && ring.front() == ring.back())
      ring.pop_back();
    if (!unbounded && ring.size() < 3)
      continue; // inside one merged cell: no ridge
    const bool separating = isObject(sa) && isObject(sb) && labels[sa] != labels[sb];
    if (separating && !unbounded) {
      ridges.push_back({std::min(sa, sb), std::max(sa, sb), ring});
      continue;
    }
    if (separating)
      ++stats.unbounded_dropped; // trimming too coarse to close it; it is not part of the IBS
    regions.unite(sa, sb);
    if (unbounded)
      regions.unite(sa, outside);
  }

  std::sort(ridges.begin(), ridges.end(), [](const Ridge& a, const Ridge& b) {
    return std::tie(a.sa, a.sb) < std::tie(b.sa, b.sb);
  });
  std::vector<std::uint32_t> corners;
  for (Ridge& r : ridges) {
    // One cyclic order whichever way the circulator went and wherever CGAL keeps the cells:
    // from the group of the smallest name, toward the smaller-named of its two neighbours
    // (appendRidgePolygon then orients it from a toward b).
    const auto byName = [&](std::uint32_t x, std::uint32_t y) { return name[x] < name[y]; };
    std::rotate(r.ring.begin(), std::min_element(r.ring.begin(), r.ring.end(), byName),
                r.ring.end());
    if (byName(r.ring.back(), r.ring[1]))
      std::reverse(r.ring.begin() + 1, r.ring.end());
    corners.clear();
    for (const std::uint32_t g : r.ring)
      corners.push_back(meshVertex(g));
    detail::appendRidgePolygon(r.sa, r.sb, labels[r.sa], labels[r.sb], site(r.sa), site(r.sb),
                               corners, result.mesh);
  }

  std::vector<char> is_site(num_sites, 0);
  for (auto v = dt.finite_vertices_begin(); v != dt.finite_vertices_end(); ++v)
    is_site[v->info()] = 1;
  detail::numberRegions(regions, outside, is_site, labels.size(), result.mesh);
  result.mesh.vertices.width = static_cast<std::uint32_t>(result.mesh.vertices.size());
  result.mesh.vertices.height = 1;
  stats.extraction_ms = msSince(t1);
}

} // namespace

namespace detail {

struct IncrementalDelaunayBisector::Triangulation {
  Delaunay dt;
  std::vector<Delaunay::Vertex_handle> trimming; ///< the vertices of the non-object sites
};

IncrementalDelaunayBisector::IncrementalDelaunayBisector() = default;
IncrementalDelaunayBisector::~IncrementalDelaunayBisector() = default;

BisectorResult IncrementalDelaunayBisector::build(const std::vector<double>& xyz,
                                                  const std::vector<std::uint32_t>& labels) {
  dt_.reset();
  object_sites_ = all_sites_ = 0;
  BisectorResult result;
  const std::size_t num_sites = xyz.size() / 3;
  if (num_sites < 5 || labels.size() > num_sites) {
    result.error = "need at least 5 points in general position";
    return result;
  }
  result.stats.sites = num_sites;
  const auto t0 = Clock::now();
  auto t = std::make_unique<Triangulation>();
  insertSites(t->dt, xyz, 0, num_sites);
  if (t->dt.dimension() < 3) {
    result.error = "the sites span only " + std::to_string(t->dt.dimension()) +
                   " dimensions; need at least 5 points in general position";
    return result;
  }
  result.stats.qhull_ms = msSince(t0);
  for (auto v = t->dt.finite_vertices_begin(); v != t->dt.finite_vertices_end(); ++v)
    if (v->info() >= labels.size())
      t->trimming.push_back(v);
  extractBisector(t->dt, xyz, labels, result);
  dt_ = std::move(t);
  object_sites_ = labels.size();
  all_sites_ = num_sites;
  return result;
}

BisectorResult IncrementalDelaunayBisector::insert(const std::vector<double>& xyz,
                                                   const std::vector<std::uint32_t>& labels) {
  const std::size_t num_sites = xyz.size() / 3;
  const std::size_t added = labels.size() - std::min(labels.size(), object_sites_);
  if (!dt_ || labels.size() < object_sites_ || num_sites != all_sites_ + added)
    return build(xyz, labels);
  BisectorResult result;
  result.stats.sites = num_sites;
  const auto t0 = Clock::now();
  // The trimming sites move up by the number of new object sites (the layout keeps the object
  // sites first); then the new ones go in, spatially sorted, each located from the last.
  for (const auto& v : dt_->trimming)
    v->info() += static_cast<std::uint32_t>(added);
  insertSites(dt_->dt, xyz, object_sites_, labels.size());
  result.stats.qhull_ms = msSince(t0);
  object_sites_ = labels.size();
  all_sites_ = num_sites;
  extractBisector(dt_->dt, xyz, labels, result);
  return result;
}

} // namespace detail

BisectorResult computeDelaunayBisector(const std::vector<double>& xyz,
                                       const std::vector<std::uint32_t>& labels) {
  return detail::IncrementalDelaunayBisector().build(xyz, labels);
}

VoronoiEngine defaultVoronoiEngine() {
  static const VoronoiEngine engine = [] {
    const char* value = std::getenv("PCL_IBS_VORONOI_ENGINE");
    // CGAL: the faster engine (docs/speed.md), and it passes the suite Qhull passes.
    if (value == nullptr || *value == '\0' || std::strcmp(value, "cgal") == 0)
      return VoronoiEngine::CGAL;
    if (std::strcmp(value, "qhull") == 0)
      return VoronoiEngine::Qhull;
    PCL_ERROR("[pcl::ibs] PCL_IBS_VORONOI_ENGINE=%s is neither qhull nor cgal; using cgal\n",
              value);
    return VoronoiEngine::CGAL;
  }();
  return engine;
}

const char* voronoiEngineName(VoronoiEngine engine) {
  return engine == VoronoiEngine::CGAL ? "cgal" : "qhull";
}

BisectorResult computeBisector(VoronoiEngine engine, const std::vector<double>& xyz,
                               const std::vector<std::uint32_t>& labels) {
  return engine == VoronoiEngine::CGAL ? computeDelaunayBisector(xyz, labels)
                                       : computeVoronoiBisector(xyz, labels);
}

} // namespace ibs
} // namespace pcl
