#pragma once
// Not installed: what the benchmarks (tests/bench) compare the IBS against, kept beside the code
// they mirror so that the baseline runs Qhull exactly as the IBS does.
#include <pcl/ibs/ibs_computation.h>

#include <vector>

namespace pcl {
namespace ibs {

/** What computeIBS hands Qhull for these samples: their xyz, then the bounding sphere's. */
std::vector<double> voronoiSites(const pcl::PointCloud<pcl::PointXYZL>& samples,
                                 const IBSParameters& params);

/**
 * Bare Qhull Delaunay triangulation of the same points with the same options, and nothing
 * else: the baseline the IBS benchmark compares against. Returns the number of Delaunay cells,
 * or -1 on failure.
 */
long delaunayBaseline(const std::vector<double>& xyz);

} // namespace ibs
} // namespace pcl
