#pragma once
/**
 * \file point_types.h
 * Point types of pcl_ibs, registered with PCL so clouds of them save to PCD with every field
 * (pcl_viewer can colour an IBS sample cloud by weight, label_a, distance) and convert with
 * pcl::fromPCLPointCloud2 / toPCLPointCloud2.
 */
#include <pcl/point_types.h>
#include <pcl/register_point_struct.h>

#include <cstdint>

namespace pcl {
namespace ibs {

/** A sample on the IBS (thesis 3.4.2): position, unit normal pointing toward the reference
 * object label_a, the object pair, its importance weight and its distance to the objects. */
struct EIGEN_ALIGN16 IBSSample {
  PCL_ADD_POINT4D;  ///< x, y, z
  PCL_ADD_NORMAL4D; ///< normal_x, normal_y, normal_z: unit, toward label_a
  std::uint32_t label_a; ///< the reference object: the normal points toward it
  std::uint32_t label_b; ///< the other object
  float weight;          ///< W(T) of eq. 3.1 of the triangle it was drawn from
  float distance;        ///< distance from the sample to either generating object sample
  PCL_MAKE_ALIGNED_OPERATOR_NEW
};

} // namespace ibs
} // namespace pcl

POINT_CLOUD_REGISTER_POINT_STRUCT(
    pcl::ibs::IBSSample,
    (float, x, x)(float, y, y)(float, z, z)(float, normal_x, normal_x)(float, normal_y, normal_y)(
        float, normal_z, normal_z)(std::uint32_t, label_a, label_a)(
        std::uint32_t, label_b, label_b)(float, weight, weight)(float, distance, distance))
