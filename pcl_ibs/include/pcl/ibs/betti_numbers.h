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

/** \brief The Betti numbers (b0, b1, b2) of a surface (thesis 3.4.1). */
struct BettiNumbers {
  int b0 = 0; ///< connected components
  int b1 = 0; ///< independent loops
  int b2 = 0; ///< closed cavities
  /** \brief All three equal. \param o the other numbers \return whether they are equal */
  bool operator==(const BettiNumbers& o) const { return b0 == o.b0 && b1 == o.b1 && b2 == o.b2; }
  /** \brief Any of the three differs. \param o the other numbers \return !(*this == o) */
  bool operator!=(const BettiNumbers& o) const { return !(*this == o); }
};

/** \brief Euler characteristic of a set of polygons.
 * \param ibs the IBS the polygons belong to
 * \param polygon_subset indices into ibs.polygons
 * \return V - E + F over the vertices and edges those polygons use */
long eulerCharacteristic(const IBSMesh& ibs, const std::vector<std::size_t>& polygon_subset);

/** \brief Number of connected components of a set of polygons (b0).
 * \param ibs the IBS the polygons belong to
 * \param polygon_subset indices into ibs.polygons
 * \return components of the polygons' vertex graph */
int connectedComponents(const IBSMesh& ibs, const std::vector<std::size_t>& polygon_subset);

/** \brief Betti numbers of a part of an IBS, e.g. IBS(i, j), without recomputing the Voronoi
 * diagram.
 * \param ibs the IBS (its sample_region holds the complement's regions)
 * \param polygon_subset indices into ibs.polygons, e.g. IBSMesh::polygonsOfPair
 * \return b2 by Alexander duality, b0 by union-find, b1 from the Euler characteristic */
BettiNumbers computeBettiNumbers(const IBSMesh& ibs,
                                 const std::vector<std::size_t>& polygon_subset);

/** \brief Betti numbers of the whole IBS.
 * \param ibs the IBS
 * \return as computeBettiNumbers(ibs, every polygon) */
BettiNumbers computeBettiNumbers(const IBSMesh& ibs);

} // namespace ibs
} // namespace pcl
