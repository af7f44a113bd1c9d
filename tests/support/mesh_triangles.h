#pragma once
// A mesh's triangles in the world, for tests that ask where points are against a written mesh
// (inside by the parity of a ray's crossings, the surface straight below), computed here from the
// triangles alone, not from how the mesh was made.
#include <pcl/PolygonMesh.h>

#include <Eigen/Geometry>

#include <array>
#include <vector>

namespace pcl_ibs_test {

struct Triangles {
  std::vector<std::array<Eigen::Vector3f, 3>> t;

  /** The mesh's polygons (fan-triangulated) placed by \a pose. */
  Triangles(const pcl::PolygonMesh& mesh, const Eigen::Isometry3f& pose);

  /** The ray's parameter at each triangle it crosses (Moller-Trumbore). */
  std::vector<float> hits(const Eigen::Vector3f& from, const Eigen::Vector3f& dir) const;

  /** Inside the closed surface(s): an odd number of crossings along a ray in a direction no
   * face or edge of the boxes is parallel to. */
  bool inside(const Eigen::Vector3f& p) const;

  /** How far straight down the surface is (infinity if nothing is below). */
  float below(const Eigen::Vector3f& p) const;
};

} // namespace pcl_ibs_test
