#pragma once
// The unrefined IBS of a frame from a subset of the body samples (private to motion/): what a
// stream reuses from the previous frame is which body samples face the objects.
//
// The body-object IBS is made of the Voronoi ridges between object samples and their body
// Delaunay neighbours; a body sample that is no neighbour of any object sample changes none of
// them. So the diagram is computed from the objects' samples and a guess of those neighbours (the
// previous frame's, with their neighbours on the bone), then checked: a left-out body sample b
// would take part iff it is nearer than the sites to some point of the objects' Voronoi cells.
// Along the segment from such a point toward b that stays true (the distance to the nearest site
// is 1-Lipschitz), so it holds at the boundary of the objects' cells, i.e. on an IBS polygon,
// and then (a half-space against a convex polygon) at one of its corners: an IBS vertex whose
// empty sphere contains b. Or b lies inside an object's cell. Left-out samples found either way
// are added with their neighbours and the diagram is made again, until none is found.
// Not covered: the part of an object's cell bounded by the trimming sphere's cells rather than
// by the IBS (a left-out sample could reach it only past the sphere sites, 0.25 of a scene
// diagonal outside the samples' box). The samples' bounding box, hence the trimming sphere and
// D of eq. 3.3, is kept by always keeping the body's extreme samples, and the sphere's sample
// count is that of the whole cloud.
#include <pcl/ibs/ibs_computation.h>

#include <cstdint>
#include <vector>

namespace pcl {
namespace ibs {
namespace detail {

struct CulledIBS {
  /** mesh: the IBS, its polygons' sample indices and sample_region in the whole cloud's
   * numbering (a left-out sample's region is -1: no IBS polygon needs it); samples: the whole
   * cloud; sample_origin: the identity. */
  IBSResult result;
  /** Body samples in the last diagram, and diagrams made (1 when the guess was right). */
  std::size_t body_sites = 0;
  unsigned rounds = 0;
};

/**
 * \param cloud      the frame's samples: \a body_count body samples (label \a body_label) first,
 *                   then the objects'.
 * \param neighbours per body sample, body samples near it on its bone (added with it).
 * \param guess      body samples (indices < body_count) to start from; empty: all of them.
 * \param params     the IBS's (unrefined: max_refinement_rounds is ignored, no surfaces).
 */
CulledIBS culledIBS(const pcl::PointCloud<pcl::PointXYZL>& cloud, std::size_t body_count,
                    std::uint32_t body_label,
                    const std::vector<std::vector<std::uint32_t>>& neighbours,
                    const std::vector<std::uint32_t>& guess, const IBSParameters& params);

} // namespace detail
} // namespace ibs
} // namespace pcl
