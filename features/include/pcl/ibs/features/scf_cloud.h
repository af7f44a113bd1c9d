#pragma once
/**
 * \file scf_cloud.h
 * The shape coverage feature of query points as one cloud pcl_viewer colours by any signature
 * dimension (what `pcl_ibs scf` writes): x y z, one float field per dimension, and per point
 * its status and whether it lies inside a closed mesh.
 */
#include <pcl/PCLPointCloud2.h>
#include <pcl/ibs/features/shape_coverage.h>

#include <Eigen/Core>

#include <cstdint>
#include <string>
#include <vector>

namespace pcl {
namespace ibs {

/** \brief The points and their signatures as one cloud.
 * \param[in] points the query points
 * \param[in] signatures one column per point (ShapeCoverage::compute)
 * \param[in] status per point (ShapeCoverage::compute)
 * \param[in] inside per point, 1 inside a closed mesh (insideClosedMeshes)
 * \return fields x, y, z, scf_0 .. scf_<n-1> (float32), status and inside (uint8); dense unless
 * a point is on a surface or not finite (NaN signature). */
pcl::PCLPointCloud2 scfSignatureCloud(const ShapeCoverage::Points& points,
                                      const Eigen::MatrixXf& signatures,
                                      const std::vector<SCFPointStatus>& status,
                                      const std::vector<std::uint8_t>& inside);

/** \brief What signature value k is.
 * \param[in] variant the SCF's variant
 * \param[in] k the dimension
 * \return "scf_k: |a(l,m)|" (PoleMagnitudes) or "scf_k: energy of degree k". */
std::string scfDimensionName(SCFVariant variant, int k);

} // namespace ibs
} // namespace pcl
