#pragma once
/**
 * \file paired_ibs.h
 * An IBS read back from a file, each polygon given the object pair it separates. A saved IBS
 * (`pcl_ibs compute`'s ibs.ply) holds the geometry and colours only; the pair is recovered from
 * the scene: by the IBS's definition a polygon's two nearest objects are the pair whose bisector
 * it is, and its distance to them is what the thesis's importance weight falls off with
 * (eq. 3.3).
 */
#include <pcl/PolygonMesh.h>
#include <pcl/ibs/scene.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <Eigen/Geometry>

#include <cstdint>
#include <utility>
#include <vector>

namespace pcl {
namespace ibs {

/** Two object labels, the lower first. */
using ObjectPair = std::pair<std::uint32_t, std::uint32_t>;

/** \brief A polygon mesh of an IBS with the object pair and distance of every polygon. */
struct PairedIBS {
  pcl::PointCloud<pcl::PointXYZ> vertices; ///< the mesh's vertices
  std::vector<pcl::Vertices> polygons;     ///< the mesh's polygons
  std::vector<ObjectPair> pair;            ///< per polygon: the two objects nearest its centroid
  std::vector<float> distance;             ///< per polygon: centroid to the nearest object (metres)

  /** \brief Some polygons as a mesh of their own. \param polygon_subset indices into polygons
   * \return the mesh, unused vertices dropped */
  pcl::PolygonMesh meshOf(const std::vector<std::size_t>& polygon_subset) const;
  /** \brief Area of one polygon (fan triangulation: IBS polygons are convex Voronoi faces).
   * \param k index into polygons \return its area */
  double area(std::size_t k) const;
  /** \brief Bounds of some polygons. \param polygon_subset indices into polygons
   * \return the bounds of their vertices */
  Eigen::AlignedBox3f bounds(const std::vector<std::size_t>& polygon_subset) const;
};

/** \brief Pairs every polygon of a mesh with the scene's objects, in parallel over polygons.
 * \param ibs the mesh (any cloud with x, y, z)
 * \param scene its scene, two or more objects
 * \return per polygon, the two objects nearest its centroid and the distance to the nearest
 * \throws std::runtime_error (one line) if the mesh has no xyz vertices or the scene fewer than
 * two objects with a surface */
PairedIBS pairPolygons(const pcl::PolygonMesh& ibs, const pcl::ibs::Scene& scene);

/** \brief The distance term of the importance weight (thesis eq. 3.3).
 * \param d distance to the objects \param half_diagonal D, half the scene's diagonal
 * \param n the exponent, 20 as in IBSImportanceSampling
 * \return (1 - d / D)^n, clamped at 0 */
double distanceWeight(double d, double half_diagonal, double n = 20.0);

} // namespace ibs
} // namespace pcl
