// The IBS's Voronoi step through CGAL's Delaunay_triangulation_3 instead of Qhull: the same
// bisector (see voronoi_bisector.cpp for what each step means), about an order of magnitude
// faster on the few thousand sites of a motion frame, which is what lets the per-frame IBS of
// thesis ch. 5 stream. The two differ only where Qhull would merge cells within its round-off
// and CGAL's exact in-sphere test does not (or the reverse): nearly but not exactly co-spherical
// sites.
#include "delaunay_bisector.h"
#include "bisector_assembly.h"
#include "exact_place_hash.h"
#include "parallel_chunks.h"

#include <pcl/ibs/union_find.h>
#include <pcl/ibs/voronoi_bisector.h>

#include <CGAL/Delaunay_triangulation_3.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Spatial_sort_traits_adapter_3.h>
#include <CGAL/Triangulation_cell_base_with_info_3.h>
#include <CGAL/Triangulation_vertex_base_with_info_3.h>
#include <CGAL/property_map.h>
#include <CGAL/spatial_sort.h>
#ifdef CGAL_LINKED_WITH_TBB
#include <tbb/task_arena.h>
#endif

#include <pcl/console/print.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <iterator>
#include <limits>
#include <memory>
#include <tuple>
#include <unordered_map>
#include <utility>

namespace pcl {
namespace ibs {
namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using VertexBase = CGAL::Triangulation_vertex_base_with_info_3<std::uint32_t, Kernel>;
using CellBase =
    CGAL::Triangulation_cell_base_with_info_3<std::uint32_t, Kernel,
                                              CGAL::Delaunay_triangulation_cell_base_3<Kernel>>;
template <class Concurrency>
using DelaunayOf = CGAL::Delaunay_triangulation_3<
    Kernel, CGAL::Triangulation_data_structure_3<VertexBase, CellBase, Concurrency>>;
using SequentialDelaunay = DelaunayOf<CGAL::Sequential_tag>;
#ifdef CGAL_LINKED_WITH_TBB
// CGAL's concurrent triangulation: range insertion in parallel (TBB), each thread locking the
// cells of a grid over the sites' bounding box that its insertion touches. Used for an IBS on
// more than one thread; the triangulation is the same (the Delaunay triangulation of the sites).
using ParallelDelaunay = DelaunayOf<CGAL::Parallel_tag>;
#endif
using Point = Kernel::Point_3;
using Clock = std::chrono::steady_clock;
constexpr std::uint32_t kInfinite = std::numeric_limits<std::uint32_t>::max();

double msSince(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

/** The sites [from, to) of xyz, with their index as vertex info. */
std::vector<std::pair<Point, std::uint32_t>> sitePoints(const std::vector<double>& xyz,
                                                        std::size_t from, std::size_t to) {
  std::vector<std::pair<Point, std::uint32_t>> points;
  points.reserve(to - from);
  for (std::size_t i = from; i < to; ++i)
    points.emplace_back(Point(xyz[3 * i], xyz[3 * i + 1], xyz[3 * i + 2]),
                        static_cast<std::uint32_t>(i));
  return points;
}

/**
 * Inserts the sites [from, to) of xyz (vertex info: the site's index), spatially sorted, each
 * located from the cell of the last. A site at the place of a vertex already there is not a
 * vertex; the vertex keeps the lower index of the two, so which site a place stands for does not
 * depend on the order of insertion (CGAL's range insertion keeps the last one's).
 */
void insertSites(SequentialDelaunay& dt, const std::vector<double>& xyz, std::size_t from,
                 std::size_t to, unsigned) {
  auto points = sitePoints(xyz, from, to);
  using PointOf = CGAL::First_of_pair_property_map<std::pair<Point, std::uint32_t>>;
  CGAL::spatial_sort(points.begin(), points.end(),
                     CGAL::Spatial_sort_traits_adapter_3<Kernel, PointOf>());
  SequentialDelaunay::Cell_handle hint;
  for (const auto& [p, i] : points) {
    const std::size_t before = dt.number_of_vertices();
    const SequentialDelaunay::Vertex_handle v = dt.insert(p, hint);
    v->info() = dt.number_of_vertices() > before ? i : std::min(v->info(), i);
    hint = v->cell();
  }
}

#ifdef CGAL_LINKED_WITH_TBB
/**
 * The same insertion on `threads` threads: CGAL's parallel range insertion (its own spatial
 * sort). Which vertex survives two sites at one place is then a race, so when some site did not
 * become a vertex every vertex is given the lowest index of the sites at its place, which is
 * what the sequential insertion keeps.
 */
void insertSites(ParallelDelaunay& dt, const std::vector<double>& xyz, std::size_t from,
                 std::size_t to, unsigned threads) {
  const auto points = sitePoints(xyz, from, to);
  const std::size_t before = dt.number_of_vertices();
  tbb::task_arena arena(static_cast<int>(threads));
  arena.execute([&] { dt.insert(points.begin(), points.end()); });
  if (dt.number_of_vertices() - before == to - from)
    return;
  std::unordered_map<std::array<double, 3>, std::uint32_t, detail::ExactPlaceHash<double, 3>>
      lowest;
  const std::size_t n = xyz.size() / 3;
  lowest.reserve(n);
  for (std::size_t i = 0; i < n; ++i)
    lowest.emplace(std::array<double, 3>{xyz[3 * i], xyz[3 * i + 1], xyz[3 * i + 2]},
                   static_cast<std::uint32_t>(i)); // the first (lowest) index stays
  for (auto v = dt.finite_vertices_begin(); v != dt.finite_vertices_end(); ++v)
    v->info() = lowest.at({v->point().x(), v->point().y(), v->point().z()});
}
#endif

/** The cells around vertex v (its star), found without marking them: CGAL's incident_cells
 * marks cells in the triangulation, which two threads must not do at once. */
template <class DT>
void starOf(typename DT::Vertex_handle v, std::vector<typename DT::Cell_handle>& star) {
  star.clear();
  star.push_back(v->cell());
  for (std::size_t head = 0; head < star.size(); ++head) {
    const auto c = star[head];
    const int own = c->index(v);
    for (int i = 0; i < 4; ++i) {
      if (i == own)
        continue; // the facets at v are those opposite its other vertices
      const auto n = c->neighbor(i);
      if (std::find(star.begin(), star.end(), n) == star.end())
        star.push_back(n);
    }
  }
}

/** Cells per job in the loops over cells, sites per job in the loop over interface sites. */
constexpr std::size_t kCellChunk = 8192;
constexpr std::size_t kSiteChunk = 256;

/**
 * The bisector of the sites \a xyz (vertex info: their index) from their triangulation, on
 * `threads` threads (parallelFor). Every parallel step writes only its own slots or its chunk's
 * own list, and the lists are read in chunk order, so the mesh is the same on any count.
 */
template <class DT>
void extractBisector(DT& dt, const std::vector<double>& xyz,
                     const std::vector<std::uint32_t>& labels, unsigned threads,
                     BisectorResult& result) {
  using Cell = typename DT::Cell_handle;
  using Vertex = typename DT::Vertex_handle;
  const std::size_t num_sites = xyz.size() / 3;
  BisectorStats& stats = result.stats;
  const auto t1 = Clock::now();

  const auto isObject = [&](std::uint32_t site) { return site < labels.size(); };
  const auto site = [&](std::uint32_t i) {
    return Eigen::Vector3d(xyz[3 * i], xyz[3 * i + 1], xyz[3 * i + 2]);
  };
  // Finite cells numbered, infinite ones kept apart (their finite sites are outside).
  std::vector<Cell> cells, infinite;
  cells.reserve(dt.number_of_finite_cells());
  for (auto c = dt.all_cells_begin(); c != dt.all_cells_end(); ++c) {
    const bool unbounded = dt.is_infinite(c);
    c->info() = unbounded ? kInfinite : static_cast<std::uint32_t>(cells.size());
    (unbounded ? infinite : cells).push_back(c);
  }
  // Per cell its sorted site quadruple; and the pairs of neighbouring cells whose circumspheres
  // coincide exactly (a neighbour's far vertex on the sphere): one Voronoi vertex, as Qhull's
  // merged facet is.
  using Quad = std::array<std::uint32_t, 4>;
  std::vector<Quad> quad(cells.size());
  std::vector<std::vector<std::pair<std::uint32_t, std::uint32_t>>> cospherical(
      (cells.size() + kCellChunk - 1) / kCellChunk);
  detail::parallelForChunks(
      cells.size(), kCellChunk, threads,
      [&](std::size_t begin, std::size_t end, std::size_t chunk) {
        for (std::size_t k = begin; k < end; ++k) {
          const Cell c = cells[k];
          Quad& q = quad[k];
          for (int i = 0; i < 4; ++i) {
            q[static_cast<std::size_t>(i)] = c->vertex(i)->info();
            const Cell n = c->neighbor(i);
            if (n->info() != kInfinite && n->info() > k &&
                dt.side_of_sphere(c, n->vertex(n->index(c))->point()) == CGAL::ON_BOUNDARY)
              cospherical[chunk].emplace_back(static_cast<std::uint32_t>(k), n->info());
          }
          std::sort(q.begin(), q.end());
        }
      });
  detail::UnionFind groups(cells.size());
  for (const auto& pairs : cospherical)
    for (const auto& [a, b] : pairs)
      groups.unite(a, b);
  std::vector<std::uint32_t> group(cells.size());
  for (std::size_t k = 0; k < cells.size(); ++k)
    group[k] = groups.find(static_cast<std::uint32_t>(k));
  // Each Voronoi vertex (group) is named by the sites of its cells, not by where CGAL keeps
  // them: the smallest sorted site quadruple of a cell of the group, whose circumcentre, taken
  // from the four sites in that order, is the vertex's position (a cell's own vertex order is
  // storage too, and the rounding of a circumcentre depends on it). CGAL's cell storage follows the
  // history of insertions, so a triangulation grown by the refinement's rounds keeps its cells in
  // another order than a new one of the same sites; starting each polygon from the group stored
  // first made the same polygon start from another corner, and so gave it another fan of triangles,
  // which the relation descriptors weigh one by one (TwoCopies.RelationsAreInvariantToTurnAndUnit,
  // docs/speed.md).
  std::vector<Quad> name(cells.size(), Quad{kInfinite, kInfinite, kInfinite, kInfinite});
  // A Voronoi vertex is mixed when its sites include two objects' (sphere sites do not count).
  constexpr std::uint32_t kNone = kInfinite;
  std::vector<std::uint32_t> first_label(cells.size(), kNone);
  std::vector<char> mixed(cells.size(), 0);
  for (std::size_t k = 0; k < cells.size(); ++k) {
    const std::uint32_t g = group[k];
    name[g] = std::min(name[g], quad[k]);
    for (const std::uint32_t s : quad[k]) {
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
  for (const Cell& c : infinite) // unbounded cells: joined at infinity
    for (int i = 0; i < 4; ++i)
      if (!dt.is_infinite(c->vertex(i)))
        regions.unite(c->vertex(i)->info(), outside);
  std::vector<int> vertex_of_group(cells.size(), -1);
  for (std::size_t k = 0; k < cells.size(); ++k) {
    const std::uint32_t g = group[k];
    if (vertex_of_group[g] < 0) {
      vertex_of_group[g] = -2; // counted; its mesh vertex is made when a polygon needs it
      ++stats.voronoi_vertices;
    }
    for (const std::uint32_t s : quad[k]) {
      if (mixed[g])
        on_interface[s] = 1;
      else
        regions.unite(quad[k][0], s);
    }
  }
  std::vector<Vertex> interface;
  for (auto v = dt.finite_vertices_begin(); v != dt.finite_vertices_end(); ++v)
    if (on_interface[v->info()])
      interface.push_back(v);
  stats.interface_sites = interface.size();

  // Every Delaunay edge at an interface site is a Voronoi ridge (once its cells are merged into
  // at least three Voronoi vertices): an IBS polygon between two objects' sites, else a passage
  // joining two cells' regions of space, as in computeVoronoiBisector. Each edge is taken once,
  // from its lower interface end, from the star of that site (CGAL's edge iterator would visit
  // every edge of the triangulation).
  //
  // The order in which CGAL stores cells and vertices is not a function of the input alone (two
  // calls on the same grid pair gave 183 of its 202 IBS vertices in another order before this
  // was so, test_ibs_pcl_contract on CGAL), so the mesh is built in an order of its own: site
  // pairs, each ring from the group of the smallest name toward the smaller-named of its two
  // neighbours (appendRidgePolygon then orients it from a toward b). The same sites give the
  // same mesh, vertex for vertex, on any number of threads.
  struct Ridge {
    std::uint32_t sa, sb;
    std::vector<std::uint32_t> ring;
  };
  struct Found {
    std::vector<Ridge> ridges;
    std::vector<std::pair<std::uint32_t, std::uint32_t>> joins; ///< regions joined by passages
    std::size_t unbounded_dropped = 0;
  };
  std::vector<Found> found((interface.size() + kSiteChunk - 1) / kSiteChunk);
  const auto byName = [&](std::uint32_t x, std::uint32_t y) { return name[x] < name[y]; };
  detail::parallelForChunks(
      interface.size(), kSiteChunk, threads,
      [&](std::size_t begin, std::size_t end, std::size_t chunk) {
        Found& out = found[chunk];
        std::vector<Cell> star;
        std::vector<Vertex> others;
        std::vector<std::uint32_t> ring;
        for (std::size_t j = begin; j < end; ++j) {
          const Vertex v = interface[j];
          starOf<DT>(v, star);
          others.clear();
          for (const Cell& c : star)
            for (int i = 0; i < 4; ++i) {
              const Vertex w = c->vertex(i);
              if (w == v || dt.is_infinite(w) ||
                  std::find(others.begin(), others.end(), w) != others.end())
                continue;
              others.push_back(w);
              const std::uint32_t sa = v->info(), sb = w->info();
              if (on_interface[sb] && sb < sa)
                continue; // taken from its lower interface end
              ring.clear();
              bool unbounded = false;
              auto cc = dt.incident_cells(c, c->index(v), i);
              const auto done = cc;
              do {
                if (cc->info() == kInfinite) {
                  unbounded = true;
                } else {
                  const std::uint32_t g = group[cc->info()];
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
                std::rotate(ring.begin(), std::min_element(ring.begin(), ring.end(), byName),
                            ring.end());
                if (byName(ring.back(), ring[1]))
                  std::reverse(ring.begin() + 1, ring.end());
                out.ridges.push_back({std::min(sa, sb), std::max(sa, sb), ring});
                continue;
              }
              if (separating)
                ++out.unbounded_dropped; // trimming too coarse to close it; not part of the IBS
              out.joins.emplace_back(sa, sb);
              if (unbounded)
                out.joins.emplace_back(sa, outside);
            }
        }
      });
  std::vector<Ridge> ridges;
  for (Found& f : found) {
    for (const auto& [a, b] : f.joins)
      regions.unite(a, b);
    stats.unbounded_dropped += f.unbounded_dropped;
    std::move(f.ridges.begin(), f.ridges.end(), std::back_inserter(ridges));
  }
  std::sort(ridges.begin(), ridges.end(), [](const Ridge& a, const Ridge& b) {
    return std::tie(a.sa, a.sb) < std::tie(b.sa, b.sb);
  });

  // Mesh vertices numbered in the order the sorted rings first use them; then their positions
  // (the circumcentre of each group's name) and the polygons, in parallel.
  std::vector<std::uint32_t> group_of_vertex;
  std::vector<std::vector<std::uint32_t>> corners(ridges.size());
  for (std::size_t r = 0; r < ridges.size(); ++r)
    for (const std::uint32_t g : ridges[r].ring) {
      int& v = vertex_of_group[g];
      if (v < 0) {
        v = static_cast<int>(group_of_vertex.size());
        group_of_vertex.push_back(g);
      }
      corners[r].push_back(static_cast<std::uint32_t>(v));
    }
  IBSMesh& mesh = result.mesh;
  mesh.vertices.resize(group_of_vertex.size());
  detail::parallelForChunks(
      group_of_vertex.size(), kCellChunk, threads,
      [&](std::size_t begin, std::size_t end, std::size_t) {
        const auto point = [&](std::uint32_t i) {
          return Point(xyz[3 * i], xyz[3 * i + 1], xyz[3 * i + 2]);
        };
        const auto circumcentre = Kernel().construct_circumcenter_3_object();
        for (std::size_t k = begin; k < end; ++k) {
          const Quad& q = name[group_of_vertex[k]];
          const Point p = circumcentre(point(q[0]), point(q[1]), point(q[2]), point(q[3]));
          mesh.vertices[k] = pcl::PointXYZ(static_cast<float>(p.x()), static_cast<float>(p.y()),
                                           static_cast<float>(p.z()));
        }
      });
  mesh.polygons.resize(ridges.size());
  mesh.info.resize(ridges.size());
  detail::parallelForChunks(
      ridges.size(), kCellChunk, threads, [&](std::size_t begin, std::size_t end, std::size_t) {
        for (std::size_t r = begin; r < end; ++r) {
          const Ridge& e = ridges[r];
          detail::makeRidgePolygon(e.sa, e.sb, labels[e.sa], labels[e.sb], site(e.sa), site(e.sb),
                                   corners[r], mesh.vertices, mesh.polygons[r], mesh.info[r]);
        }
      });

  std::vector<char> is_site(num_sites, 0);
  for (auto v = dt.finite_vertices_begin(); v != dt.finite_vertices_end(); ++v)
    is_site[v->info()] = 1;
  detail::numberRegions(regions, outside, is_site, labels.size(), mesh);
  mesh.vertices.width = static_cast<std::uint32_t>(mesh.vertices.size());
  mesh.vertices.height = 1;
  stats.extraction_ms = msSince(t1);
}

} // namespace

namespace {

/** A triangulation that grows, with the vertices of its trimming sites. */
template <class DT>
struct Grown {
  std::shared_ptr<void> lock; ///< the parallel triangulation's lock grid (outlives dt)
  DT dt;
  std::vector<typename DT::Vertex_handle> trimming;
};

/** Triangulates the sites of xyz into t (empty) and extracts their bisector into result. */
template <class DT>
bool buildInto(Grown<DT>& t, const std::vector<double>& xyz,
               const std::vector<std::uint32_t>& labels, unsigned threads, BisectorResult& result) {
  const std::size_t num_sites = xyz.size() / 3;
  const auto t0 = Clock::now();
  insertSites(t.dt, xyz, 0, num_sites, threads);
  if (t.dt.dimension() < 3) {
    result.error = "the sites span only " + std::to_string(t.dt.dimension()) +
                   " dimensions; need at least 5 points in general position";
    return false;
  }
  result.stats.qhull_ms = msSince(t0);
  for (auto v = t.dt.finite_vertices_begin(); v != t.dt.finite_vertices_end(); ++v)
    if (v->info() >= labels.size())
      t.trimming.push_back(v);
  extractBisector(t.dt, xyz, labels, threads, result);
  return true;
}

/** Inserts the object sites [from, labels.size()) of xyz into t and extracts the bisector. */
template <class DT>
void growInto(Grown<DT>& t, const std::vector<double>& xyz,
              const std::vector<std::uint32_t>& labels, std::size_t from, unsigned threads,
              BisectorResult& result) {
  const auto t0 = Clock::now();
  // The trimming sites move up by the number of new object sites (the layout keeps the object
  // sites first); then the new ones go in.
  const auto added = static_cast<std::uint32_t>(labels.size() - from);
  for (const auto& v : t.trimming)
    v->info() += added;
  insertSites(t.dt, xyz, from, labels.size(), threads);
  result.stats.qhull_ms = msSince(t0);
  extractBisector(t.dt, xyz, labels, threads, result);
}

} // namespace

namespace detail {

struct IncrementalDelaunayBisector::Triangulation {
  std::unique_ptr<Grown<SequentialDelaunay>> sequential;
#ifdef CGAL_LINKED_WITH_TBB
  std::unique_ptr<Grown<ParallelDelaunay>> parallel;
#endif
  /** f(the triangulation), whichever kind it is. */
  template <class F>
  void visit(F&& f) {
#ifdef CGAL_LINKED_WITH_TBB
    if (parallel)
      return f(*parallel);
#endif
    f(*sequential);
  }
};

IncrementalDelaunayBisector::IncrementalDelaunayBisector(unsigned threads,
                                                         bool parallel_triangulation)
    : threads_(effectiveThreads(threads)), parallel_triangulation_(parallel_triangulation) {}
IncrementalDelaunayBisector::~IncrementalDelaunayBisector() = default;

bool IncrementalDelaunayBisector::parallelTriangulation() const {
#ifdef CGAL_LINKED_WITH_TBB
  return parallel_triangulation_ && threads_ > 1;
#else
  return false;
#endif
}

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
  result.stats.threads = threads_;
  result.stats.parallel_triangulation = parallelTriangulation();
  auto t = std::make_unique<Triangulation>();
  bool ok = false;
#ifdef CGAL_LINKED_WITH_TBB
  if (parallelTriangulation()) {
    t->parallel = std::make_unique<Grown<ParallelDelaunay>>();
    // The lock grid covers the sites' bounding box (the trimming sphere's, so every later
    // object site is inside it too); CGAL's example uses 50 cells an axis.
    CGAL::Bbox_3 box;
    for (std::size_t i = 0; i < num_sites; ++i)
      box += Point(xyz[3 * i], xyz[3 * i + 1], xyz[3 * i + 2]).bbox();
    auto lock = std::make_shared<ParallelDelaunay::Lock_data_structure>(box, 50);
    t->parallel->dt.set_lock_data_structure(lock.get());
    t->parallel->lock = lock;
  }
#endif
  if (!parallelTriangulation())
    t->sequential = std::make_unique<Grown<SequentialDelaunay>>();
  t->visit([&](auto& grown) { ok = buildInto(grown, xyz, labels, threads_, result); });
  if (!ok)
    return result;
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
  result.stats.threads = threads_;
  result.stats.parallel_triangulation = parallelTriangulation();
  dt_->visit([&](auto& grown) { growInto(grown, xyz, labels, object_sites_, threads_, result); });
  object_sites_ = labels.size();
  all_sites_ = num_sites;
  return result;
}

} // namespace detail

BisectorResult computeDelaunayBisector(const std::vector<double>& xyz,
                                       const std::vector<std::uint32_t>& labels, unsigned threads,
                                       bool parallel_triangulation) {
  return detail::IncrementalDelaunayBisector(threads, parallel_triangulation).build(xyz, labels);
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
                               const std::vector<std::uint32_t>& labels, unsigned threads,
                               bool parallel_triangulation) {
  return engine == VoronoiEngine::CGAL
             ? computeDelaunayBisector(xyz, labels, threads, parallel_triangulation)
             : computeVoronoiBisector(xyz, labels);
}

} // namespace ibs
} // namespace pcl
