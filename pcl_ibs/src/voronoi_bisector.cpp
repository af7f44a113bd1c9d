#include "benchmark_baselines.h"
#include "bisector_assembly.h"
#include "qhull_guard.h"
#include <pcl/ibs/union_find.h>

#include <pcl/ibs/voronoi_bisector.h>

#include <Eigen/Geometry>
#include <libqhull_r/qhull_ra.h>

#include <chrono>
#include <cstdio>
#include <limits>

namespace pcl {
namespace ibs {
namespace {

// 'v' asks for Delaunay with Voronoi bookkeeping; 'Qbb' scales the lifted coordinate (Qhull's
// advice for Voronoi input). No 'Qt'/'QJ': those split degenerate cells into coincident Voronoi
// vertices. No 'Qz': with many exactly cospherical sites it makes Qhull merge one giant facet
// (measured: 1 s instead of 60 ms for 4,000 points on a sphere); the bounding sphere samples are
// jittered off the sphere instead (see boundingSphereSamples).
char kQhullOptions[] = "qhull v Qbb";

using Clock = std::chrono::steady_clock;
double msSince(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

/** Owns one reentrant Qhull run; frees it on every path out. */
class QhullRun {
public:
  QhullRun() : err_(open_memstream(&err_text_, &err_size_)) { qh_zero(&qh_, err_); }
  ~QhullRun() {
    int curlong = 0, totlong = 0;
    qh_freeqhull(&qh_, !qh_ALL);
    qh_memfreeshort(&qh_, &curlong, &totlong);
    if (err_)
      std::fclose(err_);
    std::free(err_text_);
  }
  QhullRun(const QhullRun&) = delete;
  QhullRun& operator=(const QhullRun&) = delete;

  bool run(const std::vector<double>& xyz, std::string& error) {
    const int n = static_cast<int>(xyz.size() / 3);
    // Qhull does not modify the input when ismalloc is False, but its API takes a non-const
    // pointer.
    auto* points = const_cast<coordT*>(xyz.data());
    const int code = qh_new_qhull(&qh_, 3, n, points, False, kQhullOptions, nullptr, err_);
    if (code != 0) {
      std::fflush(err_);
      std::string text = err_text_ ? std::string(err_text_, err_size_) : std::string();
      const auto nl = text.find('\n');
      error = "Qhull failed (code " + std::to_string(code) +
              "): " + (nl == std::string::npos ? text : text.substr(0, nl));
    }
    return code == 0;
  }
  qhT* qh() { return &qh_; }
  /** The first line Qhull wrote to its error stream. */
  std::string firstErrorLine() {
    std::fflush(err_);
    const std::string text = err_text_ ? std::string(err_text_, err_size_) : std::string();
    return text.substr(0, text.find('\n'));
  }

private:
  qhT qh_;
  char* err_text_ = nullptr;
  std::size_t err_size_ = 0;
  FILE* err_;
};

/** State shared with Qhull's ridge callback (passed through its FILE* argument, as documented
 * for qh_eachvoronoi: "fp == any pointer"). */
struct RidgeCollector {
  const std::vector<double>* xyz;
  const std::vector<std::uint32_t>* labels;
  std::size_t num_sites;
  detail::UnionFind regions;         // sites 0..num_sites-1, plus one node for "outside"
  std::vector<int> vertex_of_center; // Voronoi vertex index (facet visitid) -> mesh vertex
  IBSMesh* out;
  std::size_t unbounded_dropped = 0;

  RidgeCollector(const std::vector<double>& p, const std::vector<std::uint32_t>& l,
                 std::size_t centres, IBSMesh& o)
      : xyz(&p), labels(&l), num_sites(p.size() / 3), regions(p.size() / 3 + 1),
        vertex_of_center(centres, -1), out(&o) {}

  std::uint32_t outside() const { return static_cast<std::uint32_t>(num_sites); }
  /** Object sites come first; the rest (the bounding sphere) belong to no object. Decided by
   * index, never by a label value, so every uint32 label (PCL's invalid 0xFFFFFFFF too) is an
   * object like any other. */
  bool isObject(std::size_t site) const { return site < labels->size(); }
  std::uint32_t labelOf(std::size_t site) const { return (*labels)[site]; }
  Eigen::Vector3d site(std::size_t i) const {
    return {(*xyz)[3 * i], (*xyz)[3 * i + 1], (*xyz)[3 * i + 2]};
  }

  /** Circumcentre of a Delaunay cell. Non-simplicial (merged, cospherical) cells have more than
   * four sites; the best-spread four give the best-conditioned solve. */
  Eigen::Vector3d circumcentre(qhT* qh, facetT* facet) const {
    std::vector<Eigen::Vector3d> p;
    vertexT *vertex, **vertexp;
    FOREACHvertex_(facet->vertices) {
      const auto id = static_cast<std::size_t>(qh_pointid(qh, vertex->point));
      if (id < num_sites)
        p.push_back(site(id));
    }
    if (p.size() > 4) {
      auto farthest = [&](auto score) {
        std::size_t best = 0;
        double best_s = -1.0;
        for (std::size_t i = 0; i < p.size(); ++i)
          if (const double s = score(p[i]); s > best_s)
            best_s = s, best = i;
        return p[best];
      };
      const Eigen::Vector3d a = p[0];
      const Eigen::Vector3d b = farthest([&](const Eigen::Vector3d& q) { return (q - a).norm(); });
      const Eigen::Vector3d ab = (b - a).normalized();
      const Eigen::Vector3d c =
          farthest([&](const Eigen::Vector3d& q) { return ((q - a) - ab * ab.dot(q - a)).norm(); });
      const Eigen::Vector3d nrm = ab.cross(c - a).normalized();
      const Eigen::Vector3d d =
          farthest([&](const Eigen::Vector3d& q) { return std::abs(nrm.dot(q - a)); });
      p = {a, b, c, d};
    }
    if (p.size() < 4)
      return p.empty() ? Eigen::Vector3d::Zero() : p[0];
    // Closed form, relative to p0 for precision: with a, b, c the edges from p0,
    // x - p0 = (|a|^2 b x c + |b|^2 c x a + |c|^2 a x b) / (2 a . (b x c)).
    const Eigen::Vector3d a = p[1] - p[0], b = p[2] - p[0], c = p[3] - p[0];
    const Eigen::Vector3d bc = b.cross(c);
    const double det = 2.0 * a.dot(bc);
    if (det == 0.0)
      return p[0];
    return p[0] +
           (a.squaredNorm() * bc + b.squaredNorm() * c.cross(a) + c.squaredNorm() * a.cross(b)) /
               det;
  }

  std::uint32_t meshVertex(qhT* qh, facetT* facet) {
    int& v = vertex_of_center[facet->visitid];
    if (v < 0) {
      const Eigen::Vector3d c = circumcentre(qh, facet);
      v = static_cast<int>(out->vertices.size());
      out->vertices.push_back(pcl::PointXYZ(static_cast<float>(c.x()), static_cast<float>(c.y()),
                                            static_cast<float>(c.z())));
    }
    return static_cast<std::uint32_t>(v);
  }

  void addPolygon(qhT* qh, std::size_t sa, std::size_t sb, setT* centers) {
    std::vector<std::uint32_t> corners;
    facetT *facet, **facetp;
    FOREACHfacet_(centers) {
      corners.push_back(meshVertex(qh, facet));
    }
    detail::appendRidgePolygon(sa, sb, labelOf(sa), labelOf(sb), site(sa), site(sb), corners, *out);
  }

  /** A Voronoi ridge between sites sa and sb: an IBS polygon when the two belong to different
   * objects, otherwise a passage joining the two cells' regions of space. */
  bool separates(std::size_t sa, std::size_t sb) const {
    return isObject(sa) && isObject(sb) && labelOf(sa) != labelOf(sb);
  }

  void ridge(qhT* qh, std::size_t sa, std::size_t sb, setT* centers, bool unbounded) {
    const bool separating = separates(sa, sb);
    if (separating && !unbounded) {
      addPolygon(qh, sa, sb, centers);
      return;
    }
    if (separating)
      ++unbounded_dropped; // trimming too coarse to close it; it is not part of the IBS
    regions.unite(static_cast<std::uint32_t>(sa), static_cast<std::uint32_t>(sb));
    if (unbounded)
      regions.unite(static_cast<std::uint32_t>(sa), outside());
  }
};

void collectRidge(qhT* qh, FILE* fp, vertexT* vertex, vertexT* vertex_a, setT* centers,
                  boolT unbounded) {
  auto* c = reinterpret_cast<RidgeCollector*>(fp);
  const auto sa = static_cast<std::size_t>(qh_pointid(qh, vertex->point));
  const auto sb = static_cast<std::size_t>(qh_pointid(qh, vertex_a->point));
  if (sa >= c->num_sites || sb >= c->num_sites)
    return;
  if (!c->separates(sa, sb) || unbounded) {
    c->ridge(qh, sa, sb, centers, unbounded != 0);
    return;
  }
  // Only a face of the IBS needs its corners in cyclic order. qh_eachvoronoi would order every
  // ridge it visits (most of them join two cells of one object); ordering here, in the state
  // qh_eachvoronoi calls us in, is exactly what its 'inorder' option does.
  setT* ordered = qh_detvridge3(qh, vertex, vertex_a);
  c->ridge(qh, sa, sb, ordered, false);
  qh_settempfree(qh, &ordered);
}

} // namespace

BisectorResult computeVoronoiBisector(const std::vector<double>& xyz,
                                      const std::vector<std::uint32_t>& labels) {
  BisectorResult result;
  const std::size_t num_sites = xyz.size() / 3;
  if (num_sites < 5 || labels.size() > num_sites) {
    result.error = "need at least 5 points in general position";
    return result;
  }
  BisectorStats& local = result.stats;
  local.sites = num_sites;
  const auto t0 = Clock::now();
  QhullRun run;
  if (!run.run(xyz, result.error))
    return result;
  local.qhull_ms = msSince(t0);
  const auto t1 = Clock::now();
  qhT* qh = run.qh();

  // Set up what qh_eachvoronoi expects (as qh_eachvoronoi_all does): vertex neighbours, every
  // lower Delaunay cell numbered from 1 as a Voronoi vertex, upper cells 0 (at infinity).
  const auto qhullFailed = [&]() {
    BisectorResult failed;
    failed.error = "Qhull failed while reading its Voronoi diagram: " + run.firstErrorLine();
    return failed;
  };
  if (!detail::qhullGuarded(qh, [&] {
        qh_clearcenters(qh, qh_ASvoronoi);
        qh_vertexneighbors(qh);
      }))
    return qhullFailed();
  maximize_(qh->visit_id, static_cast<unsigned int>(qh->num_facets));
  facetT* facet;
  vertexT *vertex, **vertexp;
  unsigned int centres = 1;
  FORALLfacets {
    facet->seen = False;
    facet->seen2 = True;
    facet->visitid = facet->upperdelaunay ? 0 : centres++;
  }
  local.voronoi_vertices = centres - 1;
  RidgeCollector collector(xyz, labels, centres, result.mesh);

  // One pass over the Delaunay cells. A cell whose sites belong to at most one object (the rest
  // being sphere sites) carries no IBS ridge: its sites' Voronoi cells meet at its centre without
  // an IBS face there, so they lie in one region of space. Only sites of mixed cells can have an
  // IBS ridge; only those are handed to qh_eachvoronoi, which keeps the extraction far cheaper than
  // walking every ridge of the diagram.
  std::vector<char> on_interface(num_sites, 0);
  FORALLfacets {
    // Mixed = sites of two different objects; the sphere's sites do not count, as no IBS face
    // has one (and most cells near the sphere would otherwise look mixed).
    bool any = false, mixed = false;
    std::uint32_t first = 0;
    FOREACHvertex_(facet->vertices) {
      const auto id = static_cast<std::size_t>(qh_pointid(qh, vertex->point));
      if (id >= num_sites || !collector.isObject(id))
        continue;
      const auto c = collector.labelOf(id);
      if (!any)
        first = c, any = true;
      else if (c != first)
        mixed = true;
    }
    if (facet->upperdelaunay) { // unbounded cells: joined at infinity
      FOREACHvertex_(facet->vertices) {
        const auto id = static_cast<std::size_t>(qh_pointid(qh, vertex->point));
        if (id < num_sites)
          collector.regions.unite(static_cast<std::uint32_t>(id), collector.outside());
      }
      continue;
    }
    std::uint32_t anchor = std::numeric_limits<std::uint32_t>::max();
    FOREACHvertex_(facet->vertices) {
      const auto id = static_cast<std::size_t>(qh_pointid(qh, vertex->point));
      if (id >= num_sites)
        continue;
      if (mixed)
        on_interface[id] = 1;
      else if (anchor == std::numeric_limits<std::uint32_t>::max())
        anchor = static_cast<std::uint32_t>(id);
      else
        collector.regions.unite(anchor, static_cast<std::uint32_t>(id));
    }
  }
  FORALLvertices vertex->seen = False;
  FORALLvertices {
    const auto id = static_cast<std::size_t>(qh_pointid(qh, vertex->point));
    if (id < num_sites && on_interface[id]) {
      ++local.interface_sites;
      if (!detail::qhullGuarded(qh, [&] {
            qh_eachvoronoi(qh, reinterpret_cast<FILE*>(&collector), collectRidge, vertex, !qh_ALL,
                           qh_RIDGEall, False /* collectRidge orders the IBS faces */);
          }))
        return qhullFailed();
    }
  }
  local.unbounded_dropped = collector.unbounded_dropped;

  // Regions of space: components of the complement of the IBS, numbered densely.
  std::vector<char> is_site(num_sites, 0);
  FORALLvertices {
    const auto id = static_cast<std::size_t>(qh_pointid(qh, vertex->point));
    if (id < num_sites)
      is_site[id] = 1;
  }
  detail::numberRegions(collector.regions, collector.outside(), is_site, labels.size(),
                        result.mesh);
  result.mesh.vertices.width = static_cast<std::uint32_t>(result.mesh.vertices.size());
  result.mesh.vertices.height = 1;
  local.extraction_ms = msSince(t1);
  return result;
}

long delaunayBaseline(const std::vector<double>& xyz) {
  QhullRun run;
  std::string ignored; // the baseline reports failure as -1 only
  if (!run.run(xyz, ignored))
    return -1;
  return run.qh()->num_facets;
}

} // namespace ibs
} // namespace pcl
