#pragma once
/**
 * \file betti_holes.h
 * Betti numbers of IBS(a, b) weighted by cycle size (issue 23 item 4's "Betti numbers weighted
 * by cycle size"): a hole of the bisector too small to have any material of the two objects
 * pass through it is not a loop of the relation.
 *
 * Why. For a connected surface with genus g and k boundary loops, b1 = 2g + k - 1: every hole
 * in a sheet adds one loop. A ring around a peg makes a sleeve whose two rims go round the peg
 * (b1 = 1). A scan makes other holes: the thesis (3.4.4) expects none "as they are defined
 * between distinct separate objects", but a scan's objects are open shells, and where both are
 * far from the bisector (behind them, where the camera saw neither) other sites' cells (of two
 * objects alone: the bounding sphere's, the only other sites) reach between them and take a face or
 * two out of the sheet; the classifier reads b1 > 0 as `interlocked` (a box on a box of
 * mosd_test47: two holes of 10 edges each, 25-28 sample spacings around).
 *
 * The rule, with no tuned number. Every point of IBS(a, b) is at its distance d from both
 * objects (the polygon's IBSPolygon::distance). A loop of the IBS that goes round material of
 * either object stays at least d from it, and the shortest loop round a strand of material
 * that keeps a distance d is the tube's meridian, 2 pi d long. So a hole whose rim is shorter
 * than 2 pi d (d: the smallest distance of the polygons along the rim) has nothing of the two
 * objects through it: it is capped and not counted. The rims are the components of the
 * boundary-edge graph (edges used by exactly one polygon of the subset; a rim through a pinch
 * vertex counts once, which only makes it longer). In each connected component of the subset
 * the longest rim is the sheet's outer edge and is never capped (so a closed surface with a
 * small hole stays a disk: b2 is unchanged). b1 falls by one for each hole capped.
 *
 * Pinches. A loop can also close through a pinch, a vertex where the sheet meets itself at a
 * point (two fans of polygons sharing the vertex and no edge). Sites in general position never
 * make one (each Voronoi vertex of IBS(a, b) is where four cells meet, and its ridges of a and
 * b form one fan); cospherical sites do, as a scan's pixel grid and a completed table's 5 mm
 * grid have, and an infinitesimal move of the sites either joins the fans or parts them. Such
 * a loop's neck has length 0, below any rim: the rule splits every pinch vertex into its fans
 * before the holes are counted. b0 and b2 are reported as before (a point separates no space).
 */
#include <pcl/ibs/betti_numbers.h>
#include <pcl/ibs/ibs_mesh.h>

#include <cstddef>
#include <vector>

namespace pcl {
namespace ibs {

/** \brief The ratio of a hole's rim to its distance from the objects below which the hole is
 * capped: 2 pi (the meridian of the tube of radius d round a strand of material). */
constexpr double kHoleRimRatio = 6.283185307179586;

/** \brief One rim of a set of IBS polygons: a connected set of its boundary edges. */
struct IBSRim {
  double length = 0.0;       ///< summed edge lengths, scene units
  double distance = 0.0;     ///< smallest IBSPolygon::distance of the polygons along it
  std::size_t edges = 0;     ///< boundary edges
  std::size_t component = 0; ///< which connected component of the subset it bounds (0-based)
};

/** \brief The rims of a set of polygons, in no particular order.
 * \param ibs the IBS the polygons belong to
 * \param polygon_subset indices into ibs.polygons (e.g. IBSMesh::polygonsOfPair)
 * \return one entry per connected component of the boundary-edge graph */
std::vector<IBSRim> boundaryRims(const IBSMesh& ibs,
                                 const std::vector<std::size_t>& polygon_subset);

/** \brief The loops of a set of polygons that close only through pinch vertices: by how much
 * b1 falls when every vertex is split into its fans (see the file's comment).
 * \param ibs the IBS \param polygon_subset the polygons \return >= 0 */
int pinchLoops(const IBSMesh& ibs, const std::vector<std::size_t>& polygon_subset);

/** \brief Betti numbers with every pinch split and every hole whose rim is shorter than rim_ratio
 * times its distance from the objects capped (see the file's comment). \param ibs the IBS \param
 * polygon_subset the polygons (e.g. IBSMesh::polygonsOfPair) \param rim_ratio kHoleRimRatio for the
 * rule; 0 (or less) caps nothing: computeBettiNumbers \param capped if not null, receives the loops
 * removed (pinch loops and holes) \return (b0, b1 - capped, b2) */
BettiNumbers bettiNumbersWithoutSmallHoles(const IBSMesh& ibs,
                                           const std::vector<std::size_t>& polygon_subset,
                                           double rim_ratio, int* capped = nullptr);

} // namespace ibs
} // namespace pcl
