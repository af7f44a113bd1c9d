#pragma once
/**
 * \file voronoi_bisector.h
 * The Qhull step of the IBS (thesis 3.2): the Voronoi diagram of all samples, keeping the
 * ridges whose two sites belong to different objects. Non-template so that Qhull and its
 * bookkeeping compile once; InteractionBisectorSurface wraps it for PCL point types.
 */
#include <pcl/ibs/ibs_mesh.h>

#include <cstdint>
#include <string>
#include <vector>

namespace pcl {
namespace ibs {

/** Counters of one Voronoi bisector computation. */
struct BisectorStats {
  std::size_t sites = 0;               ///< points given to Qhull
  std::size_t voronoi_vertices = 0;    ///< lower Delaunay facets (Voronoi vertices)
  std::size_t interface_sites = 0;     ///< sites in a Delaunay cell that mixes objects
  std::size_t unbounded_dropped = 0;   ///< object-object ridges left open by the trimming
  double qhull_ms = 0.0;               ///< time inside Qhull
  double extraction_ms = 0.0;          ///< time collecting ridges and regions
  unsigned threads = 1;                ///< threads of the CGAL engine's steps (Qhull: 1)
  bool parallel_triangulation = false; ///< CGAL's Parallel_tag triangulation (TBB) was used
};

/** What computeVoronoiBisector gives: the IBS, its counters, and why it failed if it did. */
struct BisectorResult {
  IBSMesh mesh; ///< polygon sample indices refer to positions in the input xyz
  BisectorStats stats;
  std::string error; ///< one line; empty on success (the mesh is then empty on failure)
  bool ok() const { return error.empty(); }
};

/**
 * Computes the bisector surface between labelled point sets.
 *
 * \param xyz        3 * n coordinates: first the object samples, then the non-object
 *                   (bounding sphere) samples that trim the surface.
 * \param labels     object label per object sample (size = number of object samples).
 *
 * Degenerate input (cospherical or coplanar samples, duplicates) is handled by Qhull's facet
 * merging ('Qbb', no 'Qt'/'QJ'): cospherical sites share one Voronoi vertex instead of a cluster
 * of coincident ones, so the mesh stays a proper cell complex.
 */
BisectorResult computeVoronoiBisector(const std::vector<double>& xyz,
                                      const std::vector<std::uint32_t>& labels);

/** Which program computes the Delaunay tetrahedralisation under the bisector. */
enum class VoronoiEngine {
  /** Qhull ('qhull v Qbb'): the thesis's (and PCL's) Voronoi program. */
  Qhull,
  /** CGAL's Delaunay_triangulation_3 (exact predicates, spatially sorted insertion): the same
   * diagram in general position, 2-4x faster (docs/speed.md); the default, since it passes the
   * suite Qhull passes. Refinement inserts its samples into one triangulation. Co-spherical
   * cells are merged by the exact in-sphere test, where Qhull merges within its round-off. */
  CGAL
};

/**
 * \brief The engine a default-constructed IBSParameters uses.
 *
 * CGAL, unless the environment variable `PCL_IBS_VORONOI_ENGINE` is `qhull` (or `cgal`) when
 * the program first asks. It switches every IBS of a program (a command, a test) without a
 * rebuild, which is how the suite runs its topology and geometry tests on both engines
 * (tests/CMakeLists.txt, the `*_qhull` entries); code that sets IBSParameters::engine itself is
 * not affected. An unknown value is reported once (PCL_ERROR) and CGAL is used.
 * \return the engine, read from the environment once per process
 */
VoronoiEngine defaultVoronoiEngine();

/** \brief The engine's name as `PCL_IBS_VORONOI_ENGINE` spells it: "qhull" or "cgal".
 * \param engine the engine
 * \return its name */
const char* voronoiEngineName(VoronoiEngine engine);

/**
 * computeVoronoiBisector through CGAL (VoronoiEngine::CGAL): the same inputs, the same IBS
 * polygons (same site pairs, corners, orientation, area, distance; the order of polygons and
 * vertices in the mesh differs), the same regions of space.
 *
 * \param threads more than 1 (0: every core) extracts the polygons in parallel
 * \param parallel_triangulation with more than one thread, triangulate with CGAL's
 * Parallel_tag (when the library was built with TBB; else sequentially). The mesh is the same,
 * vertex for vertex and corner for corner, on any number of threads and either triangulation.
 */
BisectorResult computeDelaunayBisector(const std::vector<double>& xyz,
                                       const std::vector<std::uint32_t>& labels,
                                       unsigned threads = 1, bool parallel_triangulation = false);

/** The bisector by the given engine (`threads`, `parallel_triangulation`: CGAL's, see
 * computeDelaunayBisector; Qhull runs on one thread). */
BisectorResult computeBisector(VoronoiEngine engine, const std::vector<double>& xyz,
                               const std::vector<std::uint32_t>& labels, unsigned threads = 1,
                               bool parallel_triangulation = false);

} // namespace ibs
} // namespace pcl
