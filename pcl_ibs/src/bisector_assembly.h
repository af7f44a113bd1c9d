#pragma once
// What the two Voronoi engines (Qhull in voronoi_bisector.cpp, CGAL in delaunay_bisector.cpp)
// share once they have found a ridge or the regions of space: one way to make an IBS polygon
// and one way to number the regions, so both give the same mesh for the same diagram.
#include <pcl/ibs/ibs_mesh.h>
#include <pcl/ibs/union_find.h>

#include <Eigen/Core>

#include <cstdint>
#include <vector>

namespace pcl {
namespace ibs {
namespace detail {

/** Appends the IBS polygon of the ridge between sites sa and sb (labels la, lb), its corners
 * the mesh vertices \a corners in cyclic order: oriented from the lower label toward the
 * higher, with its area (Newell, double precision) and the distance of its centroid to the
 * lower label's site. */
void appendRidgePolygon(std::size_t sa, std::size_t sb, std::uint32_t la, std::uint32_t lb,
                        const Eigen::Vector3d& site_a, const Eigen::Vector3d& site_b,
                        const std::vector<std::uint32_t>& corners, IBSMesh& out);

/** appendRidgePolygon's polygon and its provenance, made into the given slots instead of
 * appended, so a mesh's polygons can be made in parallel (its vertices already in place). */
void makeRidgePolygon(std::size_t sa, std::size_t sb, std::uint32_t la, std::uint32_t lb,
                      const Eigen::Vector3d& site_a, const Eigen::Vector3d& site_b,
                      const std::vector<std::uint32_t>& corners,
                      const pcl::PointCloud<pcl::PointXYZ>& vertices, pcl::Vertices& poly,
                      IBSPolygon& info);

/** Numbers the regions of space (components of the complement of the IBS, \a outside the node
 * of the unbounded one, region 0) densely and stores them per object site (the first
 * \a object_sites; sites that are not vertices of the diagram, duplicates, get -1). */
void numberRegions(UnionFind& regions, std::uint32_t outside, const std::vector<char>& is_site,
                   std::size_t object_sites, IBSMesh& out);

} // namespace detail
} // namespace ibs
} // namespace pcl
