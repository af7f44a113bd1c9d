#pragma once
/**
 * \file distance_field.h
 * The unsigned distance from a point to an object's surface and its gradient, exact (nearest
 * surface point through ObjectSurface's bounding-volume hierarchy or kd-tree) or from a regular
 * grid of exact distances with trilinear interpolation (thesis 6.4.2: "we pre-compute the
 * distance field of the new object").
 */
#include <pcl/ibs/object_surface.h>

#include <Eigen/Geometry>

#include <memory>
#include <vector>

namespace pcl {
namespace ibs {

class DistanceField {
public:
  using Ptr = std::shared_ptr<DistanceField>;
  using ConstPtr = std::shared_ptr<const DistanceField>;

  struct Sample {
    float distance = 0.f;
    /// Unit direction of steepest increase (away from the nearest surface point).
    Eigen::Vector3f gradient = Eigen::Vector3f::Zero();
    bool valid = false; ///< false only without a surface
  };

  explicit DistanceField(ObjectSurface::ConstPtr surface) : surface_(std::move(surface)) {}

  /** Fills a grid over `bounds`, `cells` cells along its longest side (cubic cells), with exact
   * distances at the nodes, on `threads` threads (0: all cores). Queries inside the grid are
   * then interpolated, outside it exact. cells = 0 removes the grid. */
  void buildGrid(const Eigen::AlignedBox3f& bounds, int cells, unsigned threads = 0);
  bool hasGrid() const { return !values_.empty(); }
  const Eigen::AlignedBox3f& gridBounds() const { return bounds_; }

  /** Distance and gradient at q: trilinear inside the grid, exact elsewhere. Thread-safe. */
  Sample at(const Eigen::Vector3f& q) const;
  /** The exact distance and gradient at q, whatever the grid. */
  Sample exact(const Eigen::Vector3f& q) const;

  const ObjectSurface::ConstPtr& surface() const { return surface_; }

private:
  float node(int i, int j, int k) const { return values_[(k * dims_[1] + j) * dims_[0] + i]; }

  ObjectSurface::ConstPtr surface_;
  Eigen::AlignedBox3f bounds_;
  Eigen::Vector3i dims_ = Eigen::Vector3i::Zero(); ///< nodes per axis
  float cell_ = 0.f;
  std::vector<float> values_;
};

} // namespace ibs
} // namespace pcl
