#pragma once
/**
 * \file outside_cells.h
 * Cells of a watertight mesh's bounding box that lie wholly outside it, so that the penetration
 * check (placement_penetration.h) need not cast rays for a sample there.
 *
 * Why: hanging a bag through a new rack's peg (held_part_hanging.h) lets it down step by step,
 * each step a penetration check of 3,000 samples an object, 5 rays each (MeshInsideTest); a
 * generated seed of 5 racks and 5 bags spent 25-27 min so, most of it in those rays, though
 * nearly every sample of a bag lies centimetres from the thin rack. A cell whose centre is
 * outside and whose centre is farther from the surface than the cell's half diagonal holds no
 * surface, so every point in it is outside as its centre is (a ray's crossing count changes only
 * where the point crosses the surface): the answer is the inside test's, without its rays.
 */
#include <pcl/ibs/filters/mesh_inside_test.h>
#include <pcl/ibs/object_surface.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <Eigen/Geometry>

#include <vector>

namespace pcl {
namespace ibs {

/** \brief Which cells of a grid over an object's bounding box are wholly outside it (own frame). */
class OutsideCells {
public:
  /** Classifies a grid of at most `resolution` cells along the longest side of `points`'
   * bounding box (the object's surface samples) by `inside` and `surface`. Nothing is marked
   * when `inside` is not by rays (an open mesh's winding number can change away from the
   * surface, in its openings). */
  void build(const MeshInsideTest& inside, const ObjectSurface& surface,
             const pcl::PointCloud<pcl::PointXYZ>& points, int resolution = 32);
  /** \return true when `q` (own frame) lies in a cell wholly outside; false: not known */
  bool surelyOutside(const Eigen::Vector3f& q) const;
  /** \return the share of cells marked outside (0 when none built) */
  float outsideShare() const;

private:
  Eigen::AlignedBox3f box_;
  Eigen::Vector3f cell_ = Eigen::Vector3f::Ones();
  Eigen::Vector3i count_ = Eigen::Vector3i::Zero();
  std::vector<char> outside_;
};

} // namespace ibs
} // namespace pcl
