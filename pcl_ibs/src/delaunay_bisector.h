#pragma once
// CGAL's Delaunay triangulation kept alive between bisectors of a growing site set: the
// refinement rounds of computeIBS (ibs_computation.cpp) insert their new samples into the
// triangulation of the previous round instead of triangulating every sample again (issue 20).
// Private to core: the CGAL types stay in delaunay_bisector.cpp.
#include <pcl/ibs/voronoi_bisector.h>

#include <cstdint>
#include <memory>
#include <vector>

namespace pcl {
namespace ibs {
namespace detail {

/**
 * The bisector of sites laid out as computeVoronoiBisector's (the labels.size() object sites
 * first, then the trimming sites), from one triangulation that grows: build() triangulates,
 * insert() adds object sites. The IBS extracted after an insertion is the one a new
 * triangulation of the same sites gives (same polygons and regions, corners within 1e-6), since
 * the Delaunay triangulation of a point set does not depend on the order of insertion (CGAL's
 * exact predicates and symbolic perturbation make it unique even for cospherical sites).
 */
class IncrementalDelaunayBisector {
public:
  /** On `threads` threads (0: every core): more than one extracts in parallel and, with
   * `parallel_triangulation` (and TBB built in), triangulates with CGAL's Parallel_tag; the
   * bisector is the same either way. */
  explicit IncrementalDelaunayBisector(unsigned threads = 1, bool parallel_triangulation = false);
  ~IncrementalDelaunayBisector();
  IncrementalDelaunayBisector(const IncrementalDelaunayBisector&) = delete;
  IncrementalDelaunayBisector& operator=(const IncrementalDelaunayBisector&) = delete;

  /** Triangulates every site anew and extracts the bisector (as computeDelaunayBisector). */
  BisectorResult build(const std::vector<double>& xyz, const std::vector<std::uint32_t>& labels);

  /**
   * Inserts the object sites [object_sites(), labels.size()) of \a xyz, whose first
   * object_sites() object sites and trimming sites are those of the last build()/insert() in
   * the same order, and extracts the bisector of all of them. stats.qhull_ms is the insertion.
   * Without a triangulation (no successful build) it builds.
   */
  BisectorResult insert(const std::vector<double>& xyz, const std::vector<std::uint32_t>& labels);

  /** Object sites of the current triangulation (0 before the first build). */
  std::size_t objectSites() const { return object_sites_; }

  /** Whether the triangulation is CGAL's parallel one (more than one thread, TBB built in). */
  bool parallelTriangulation() const;

private:
  struct Triangulation;
  std::unique_ptr<Triangulation> dt_;
  std::size_t object_sites_ = 0;
  std::size_t all_sites_ = 0;
  unsigned threads_ = 1;
  bool parallel_triangulation_ = false;
};

} // namespace detail
} // namespace ibs
} // namespace pcl
