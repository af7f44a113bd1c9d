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
  std::size_t sites = 0;             ///< points given to Qhull
  std::size_t voronoi_vertices = 0;  ///< lower Delaunay facets (Voronoi vertices)
  std::size_t interface_sites = 0;   ///< sites in a Delaunay cell that mixes objects
  std::size_t unbounded_dropped = 0; ///< object-object ridges left open by the trimming
  double qhull_ms = 0.0;             ///< time inside Qhull
  double extraction_ms = 0.0;        ///< time collecting ridges and regions
};

/**
 * Computes the bisector surface between labelled point sets.
 *
 * \param xyz        3 * n coordinates: first the object samples, then the non-object
 *                   (bounding sphere) samples that trim the surface.
 * \param labels     object label per object sample (size = number of object samples).
 * \param out        the IBS; polygon sample indices refer to positions in xyz.
 * \param stats      optional counters.
 * \param error      set to a one-line reason when false is returned.
 *
 * Degenerate input (cospherical or coplanar samples, duplicates) is handled by Qhull's facet
 * merging ('Qbb', no 'Qt'/'QJ'): cospherical sites share one Voronoi vertex instead of a cluster
 * of coincident ones, so the mesh stays a proper cell complex.
 */
bool computeVoronoiBisector(const std::vector<double>& xyz,
                            const std::vector<std::uint32_t>& labels, IBSMesh& out,
                            BisectorStats* stats = nullptr, std::string* error = nullptr);

/**
 * Bare Qhull Delaunay triangulation of the same points with the same options, and nothing
 * else: the baseline the IBS benchmark compares against. Returns the number of Delaunay cells,
 * or -1 on failure.
 */
long delaunayBaseline(const std::vector<double>& xyz);

} // namespace ibs
} // namespace pcl
