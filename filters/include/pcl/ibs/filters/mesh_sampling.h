#pragma once
/**
 * \file mesh_sampling.h
 * Uniform point samples on a polygon mesh, the way the thesis turns its mesh models into the
 * point clouds the IBS is computed from (fig. 3.2): subdivide the mesh into triangles of similar
 * size and take the centre of each.
 */
#include <pcl/PolygonMesh.h>
#include <pcl/pcl_macros.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

namespace pcl {
namespace ibs {

/**
 * Samples a mesh at a target triangle edge length h, or at whatever h gives about n samples.
 *
 * Every triangle (polygons with more than 3 vertices are fan-triangulated) is split regularly
 * into k * k similar sub-triangles, k = ceil(longest_edge / h), so no sub-triangle is longer than
 * h and none is larger than the target triangle (area sqrt(3)/4 h^2). The samples are centroids
 * of sub-triangles. Taking all k^2 of them would make the density depend on the triangle's shape
 * (a right isosceles triangle gets 1.7x as many samples per area as an equilateral one, a sliver
 * many more), so a triangle of area a gets about a / target_area of them, evenly spread over its
 * sub-triangles, never two in one. The per-triangle counts come from jittered systematic
 * sampling of the cumulative count in mesh order, drawn with a seeded std::mt19937: a triangle
 * smaller than the target gets one sample at its centroid with probability area / target_area
 * (the thesis's rule, so dense meshes are not oversampled), while the total hits the target
 * exactly and any run of consecutive triangles (a box face) is within 2 samples of its share.
 * Same seed, same samples.
 *
 * Degenerate (zero-area) triangles and triangles with non-finite vertices are skipped. The
 * mesh's cloud may be of any type with x, y, z fields.
 */
class MeshSampling {
public:
  using Ptr = std::shared_ptr<MeshSampling>; ///< shared pointer
  using ConstPtr = std::shared_ptr<const MeshSampling>; ///< shared pointer to const

  /** More samples than this is refused (about 0.8 GB of PointXYZ): a spacing typo, not a job. */
  static constexpr std::size_t kMaxSamples = 50000000;

  MeshSampling() = default;

  /** \brief The mesh to sample. \param mesh any mesh whose cloud has x, y, z */
  void setInputMesh(const pcl::PolygonMesh::ConstPtr& mesh) { mesh_ = mesh; }
  /** \brief The value set by setInputMesh. \return it */
  const pcl::PolygonMesh::ConstPtr& getInputMesh() const { return mesh_; }

  /** Aim for about n samples over the whole mesh; overrides an earlier setSpacing. */
  void setTargetSamples(std::size_t n) {
    target_samples_ = n;
    use_spacing_ = false;
  }
  /** \brief The value set by setTargetSamples. \return it */
  std::size_t getTargetSamples() const { return target_samples_; }

  /** Sample at target triangle edge length h; overrides an earlier setTargetSamples. */
  void setSpacing(float h) {
    spacing_ = h;
    use_spacing_ = true;
  }
  /** \brief The value set by setSpacing. \return it */
  float getSpacing() const { return spacing_; }

  /** Seed of the std::mt19937 that draws the sub-triangle offsets. */
  void setSeed(unsigned seed) { seed_ = seed; }
  /** \brief The value set by setSeed. \return it */
  unsigned getSeed() const { return seed_; }

  /** The edge length h used by the last successful filter() call. */
  float getEffectiveSpacing() const { return effective_spacing_; }

  /** Sample the mesh. False (and an empty cloud) on an empty or zero-area mesh or bad settings. */
  bool filter(pcl::PointCloud<pcl::PointXYZ>& out);

  /** As filter(out), also giving for each sample the index of the input polygon it lies on. */
  bool filter(pcl::PointCloud<pcl::PointXYZ>& out, std::vector<std::uint32_t>& source_polygon);

private:
  pcl::PolygonMesh::ConstPtr mesh_;
  std::size_t target_samples_ = 10000;
  float spacing_ = 0.f;
  bool use_spacing_ = false;
  unsigned seed_ = 0;
  float effective_spacing_ = 0.f;
};

} // namespace ibs
} // namespace pcl
