#pragma once
/**
 * \file betti_numbers.h
 * Betti numbers of an IBS or of a subset IBS(i, j) (thesis 3.4.1).
 *
 * b0 counts connected components, b1 independent loops (a cylinder has 1, a torus with a disk
 * removed 2), b2 closed cavities (a closed surface around a ball has 1).
 *
 * The thesis uses Delfinado and Edelsbrunner's incremental algorithm, whose key step is that in
 * 3-space b2 is the number of bounded components of the complement (Alexander duality). We use
 * the same fact directly: an IBS is a union of Voronoi faces, so the complement's components are
 * unions of Voronoi cells, which IBSMesh::sample_region records for the whole IBS. For a subset,
 * the faces left out merge the regions on their two sides. b0 comes from the polygons' vertex
 * graph, and b1 from the Euler characteristic: chi = V - E + F = b0 - b1 + b2.
 */
#include <pcl/ibs/ibs_mesh.h>

#include <cstddef>
#include <vector>

namespace pcl {
namespace ibs {

struct BettiNumbers {
  int b0 = 0;
  int b1 = 0;
  int b2 = 0;
  bool operator==(const BettiNumbers& o) const { return b0 == o.b0 && b1 == o.b1 && b2 == o.b2; }
  bool operator!=(const BettiNumbers& o) const { return !(*this == o); }
};

/** Euler characteristic V - E + F of the given polygons (vertices and edges they use). */
long eulerCharacteristic(const IBSMesh& ibs, const std::vector<std::size_t>& polygon_subset);

/** Number of connected components of the given polygons. */
int connectedComponents(const IBSMesh& ibs, const std::vector<std::size_t>& polygon_subset);

/** Betti numbers of the given polygons of an IBS. */
BettiNumbers computeBettiNumbers(const IBSMesh& ibs,
                                 const std::vector<std::size_t>& polygon_subset);

/** Betti numbers of the whole IBS. */
BettiNumbers computeBettiNumbers(const IBSMesh& ibs);

} // namespace ibs
} // namespace pcl
