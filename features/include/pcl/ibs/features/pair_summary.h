#pragma once
/**
 * \file pair_summary.h
 * Per object-pair description of an IBS: how much surface two objects share, how far it stands
 * from them, and its topology (thesis 3.2 IBS(i, j), 3.4.1 Betti numbers).
 */
#include <pcl/ibs/betti_numbers.h>
#include <pcl/ibs/ibs_mesh.h>

#include <cstdint>
#include <vector>

namespace pcl {
namespace ibs {

/** \brief Size, distance and topology of one IBS(a, b). */
struct PairSummary {
  std::uint32_t label_a = 0; ///< the lower label
  std::uint32_t label_b = 0; ///< the higher label
  std::size_t polygons = 0;  ///< polygons of IBS(a, b)
  double area = 0.0;         ///< their area
  double min_distance = 0.0;  ///< closest approach of the IBS(a, b) to the objects
  double mean_distance = 0.0; ///< area-weighted mean polygon-to-object distance
  BettiNumbers betti; ///< of IBS(a, b)
};

/** One summary for every object pair that shares IBS polygons, ordered by (label_a, label_b). */
std::vector<PairSummary> summarisePairs(const IBSMesh& ibs);

} // namespace ibs
} // namespace pcl
