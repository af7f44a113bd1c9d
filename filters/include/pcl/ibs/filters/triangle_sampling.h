#pragma once
/**
 * \file triangle_sampling.h
 * The sampling core shared by MeshSampling (thesis fig. 3.2) and IBSImportanceSampling (eq.
 * 3.1-3.3): polygons as triangles (fans for meshes, centroid triangles for the IBS), N samples
 * allocated over per-triangle weights by systematic sampling, and points drawn inside a triangle.
 */
#include <pcl/PolygonMesh.h>
#include <pcl/Vertices.h>
#include <pcl/pcl_macros.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <Eigen/Core>

#include <cstddef>
#include <cstdint>
#include <limits>
#include <random>

namespace pcl {
namespace ibs {
namespace triangle_sampling {

/** True if every vertex index of the polygon names one of `vertex_count` vertices. */
PCL_EXPORTS bool verticesInRange(const pcl::Vertices& polygon, std::size_t vertex_count);

/** Fan triangulation from the polygon's first vertex (exact for the convex polygons of meshes
 * and IBS faces): calls f(v0, v_i, v_{i+1}) with the corners' positions, for i = 1 .. size - 2.
 * The polygon's indices must be in range (verticesInRange). */
template <typename Function>
void forEachFanTriangle(const pcl::Vertices& polygon,
                        const pcl::PointCloud<pcl::PointXYZ>& vertices, Function&& f) {
  const auto& idx = polygon.vertices;
  for (std::size_t i = 1; i + 1 < idx.size(); ++i)
    f(vertices[idx[0]].getVector3fMap(), vertices[idx[i]].getVector3fMap(),
      vertices[idx[i + 1]].getVector3fMap());
}

/**
 * Triangulation from the corners' mean (exact for convex polygons): a triangle is itself, a
 * polygon of n > 3 corners gives the n triangles (centre, v_i, v_{i+1}). Unlike a fan it does not
 * depend on which corner the polygon lists first or on its winding, so anything weighed per
 * triangle (eq. 3.1-3.3 weigh each triangle by its centre's distance and angle) is a property of
 * the polygon itself: the same IBS face listed by another engine, or by the same engine from
 * another corner, weighs the same. Calls f(a, b, c) with the triangles' corner positions.
 */
template <typename Function>
void forEachCentroidTriangle(const pcl::Vertices& polygon,
                             const pcl::PointCloud<pcl::PointXYZ>& vertices, Function&& f) {
  const auto& idx = polygon.vertices;
  const auto at = [&](std::size_t i) -> Eigen::Vector3f {
    return vertices[idx[i]].getVector3fMap();
  };
  if (idx.size() == 3)
    f(at(0), at(1), at(2));
  if (idx.size() <= 3)
    return;
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < idx.size(); ++i)
    sum += at(i).template cast<double>();
  const Eigen::Vector3f centre = (sum / static_cast<double>(idx.size())).cast<float>();
  for (std::size_t i = 0; i < idx.size(); ++i)
    f(centre, at(i), at((i + 1) % idx.size()));
}

/**
 * Systematic sampling of a cumulative expected count: slot j (j = 0, 1, ...) sits at j + u_j on
 * the cumulative count C, and the triangle whose interval [C_{i-1}, C_i) holds a slot gets a
 * sample for it. With one offset u for every slot, triangle i gets floor or ceil of its share,
 * expectation its share exactly, and C_last = N gives N in all; with a fresh u_j per slot
 * (jittered) a triangle smaller than one sample still gets one with probability equal to its
 * share, and any run of consecutive triangles is within 2 of its share. The offsets are drawn
 * from the caller's generator as the walk reaches them, so a caller may draw its own numbers
 * between triangles and stay reproducible.
 */
class PCL_EXPORTS SystematicAllocation {
public:
  /** \brief Where in its interval each count is drawn. */
  enum class Offsets {
    kOne,    ///< one offset for every slot
    kPerSlot ///< a fresh offset per slot (jittered systematic sampling)
  };
  /** \brief No capacity bound. */
  static constexpr std::uint64_t kUnlimited = std::numeric_limits<std::uint64_t>::max();

  /** Draws the first slot's offset from rng, which must outlive this object. */
  SystematicAllocation(std::mt19937& rng, Offsets offsets);

  /** Samples of the next triangle, whose interval of the cumulative count ends at `cumulative`
   * (non-decreasing over calls). At most `capacity`: the surplus goes to the next triangle. */
  std::uint64_t next(double cumulative, std::uint64_t capacity = kUnlimited);

private:
  std::mt19937& rng_;
  std::uniform_real_distribution<double> unit_{0.0, 1.0};
  Offsets offsets_;
  double offset_;
  double next_slot_;
  std::uint64_t slot_ = 0;
  std::uint64_t carry_ = 0;
};

/** The point (1 - r) a + r (1 - q) b + r q c, r = sqrt(u1), q = u2: uniform in the triangle abc
 * for u1, u2 uniform in [0, 1). */
PCL_EXPORTS Eigen::Vector3d uniformPointInTriangle(const Eigen::Vector3d& a,
                                                   const Eigen::Vector3d& b,
                                                   const Eigen::Vector3d& c, double u1, double u2);

/** Centroid of sub-triangle idx (0 <= idx < k^2) of the regular k x k split of triangle abc,
 * numbered row by row so that consecutive indices are neighbours. */
PCL_EXPORTS Eigen::Vector3d subTriangleCentroid(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                                                const Eigen::Vector3d& c, std::uint64_t k,
                                                std::uint64_t idx);

} // namespace triangle_sampling
} // namespace ibs
} // namespace pcl
