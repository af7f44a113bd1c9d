#pragma once
// An IBS read back from a file, each polygon given the object pair it separates. compute's
// ibs.ply holds the geometry and colours only; the pair is recovered from the scene: by the IBS's
// definition a polygon's two nearest objects are the pair whose bisector it is, and its distance
// to them is what the thesis's importance weight falls off with (eq. 3.3).
#include <pcl/PolygonMesh.h>
#include <pcl/ibs/scene.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <Eigen/Geometry>

#include <cstdint>
#include <utility>
#include <vector>

namespace pcl_ibs_cli {

/** Two object labels, the lower first. */
using ObjectPair = std::pair<std::uint32_t, std::uint32_t>;

struct PairedIBS {
  pcl::PointCloud<pcl::PointXYZ> vertices;
  std::vector<pcl::Vertices> polygons;
  std::vector<ObjectPair> pair; ///< per polygon: the two objects nearest its centroid
  std::vector<float> distance;  ///< per polygon: centroid to the nearest object (metres)

  /** The polygons of one pair, as a mesh of its own (unused vertices dropped). */
  pcl::PolygonMesh meshOf(const std::vector<std::size_t>& polygon_subset) const;
  /** Area of polygon k (fan triangulation: IBS polygons are convex Voronoi faces). */
  double area(std::size_t k) const;
  /** Bounds of the given polygons' vertices. */
  Eigen::AlignedBox3f bounds(const std::vector<std::size_t>& polygon_subset) const;
};

/** Pairs every polygon of \a ibs with the scene's objects (two or more). Throws
 * std::runtime_error (one line) if the mesh has no xyz vertices. */
PairedIBS pairPolygons(const pcl::PolygonMesh& ibs, const pcl::ibs::Scene& scene);

/** The distance term of the importance weight, (1 - d / D)^n clamped at 0 (thesis eq. 3.3; D is
 * half the scene's diagonal, n = 20 as in IBSImportanceSampling). */
double distanceWeight(double d, double half_diagonal, double n = 20.0);

} // namespace pcl_ibs_cli
