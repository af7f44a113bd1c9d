#pragma once
/**
 * \file ibs_mesh.h
 * The Interaction Bisector Surface as data: a polygon mesh with shared vertices, and for every
 * polygon the object pair and the sample pair whose Voronoi ridge it is (thesis 3.2).
 */
#include <pcl/PolygonMesh.h>
#include <pcl/Vertices.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <cstdint>
#include <set>
#include <utility>
#include <vector>

namespace pcl {
namespace ibs {

/** What one IBS polygon is: the Voronoi ridge between two samples of two different objects. */
struct IBSPolygon {
  std::uint32_t label_a = 0;  ///< object label of the lower-labelled side (label_a < label_b)
  std::uint32_t label_b = 0;  ///< object label of the other side
  std::uint32_t sample_a = 0; ///< index (into the sample cloud) of the generating sample on label_a
  std::uint32_t sample_b = 0; ///< index of the generating sample on label_b
  float distance = 0.f;       ///< distance from the polygon's centroid to either generating sample
  float area = 0.f;           ///< polygon area
};

/**
 * An IBS: vertices shared between polygons (a connected mesh, not a soup), polygons oriented so
 * their normal points from object label_a toward label_b, and per-polygon provenance.
 *
 * It also keeps, for every sample, which region of space (a connected component of the
 * complement of the whole IBS) its Voronoi cell lies in. That is what lets the Betti numbers of
 * any subset IBS(i, j) be found without recomputing the Voronoi diagram (see betti_numbers.h).
 */
class IBSMesh {
public:
  pcl::PointCloud<pcl::PointXYZ> vertices; ///< Voronoi vertices, shared between polygons
  std::vector<pcl::Vertices> polygons;      ///< Voronoi ridges, as indices into vertices
  std::vector<IBSPolygon> info;             ///< parallel to polygons

  /// For each sample: the complement region its Voronoi cell belongs to, or -1 when the sample
  /// is not a Voronoi site (an exact duplicate of another sample).
  std::vector<int> sample_region;
  int num_regions = 0; ///< regions of the complement of the whole IBS

  /** \brief Number of polygons. \return polygons.size() */
  std::size_t size() const { return polygons.size(); }
  /** \brief Whether there is no polygon. \return polygons.empty() */
  bool empty() const { return polygons.empty(); }

  /** The ordered object pairs (label_a < label_b) that share at least one polygon. */
  std::vector<std::pair<std::uint32_t, std::uint32_t>> pairs() const;

  /** Polygons of IBS(i, j), in either order of i and j. */
  std::vector<std::size_t> polygonsOfPair(std::uint32_t i, std::uint32_t j) const;

  /** Polygons of IBS(g_x, g_y) = union of IBS(i, j), i in g_x, j in g_y (thesis 3.2). */
  std::vector<std::size_t> polygonsBetween(const std::set<std::uint32_t>& group_x,
                                           const std::set<std::uint32_t>& group_y) const;

  /** Total area of the given polygons. */
  double area(const std::vector<std::size_t>& polygon_subset) const;

  /** The given polygons as a self-contained mesh (unused vertices dropped, indices remapped). */
  pcl::PolygonMesh toPolygonMesh(const std::vector<std::size_t>& polygon_subset) const;
  /** The whole IBS as a mesh pcl_viewer can show. */
  pcl::PolygonMesh toPolygonMesh() const;

  /** Outward unit normal of a polygon (Newell's method), pointing from label_a toward label_b. */
  Eigen::Vector3f normal(std::size_t polygon) const;
  /** Centroid of a polygon's vertices. */
  Eigen::Vector3f centroid(std::size_t polygon) const;

  /** Every polygon index, 0..size()-1. */
  std::vector<std::size_t> allPolygons() const;
};

} // namespace ibs
} // namespace pcl
