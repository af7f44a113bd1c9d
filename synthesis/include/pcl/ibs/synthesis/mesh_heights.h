#pragma once
/**
 * \file mesh_heights.h
 * Heights of a mesh along an up axis: where an object stands (its lowest point, on the floor or
 * on a support), for the synthesis that puts it there and the oracle that checks it.
 */
#include <pcl/PolygonMesh.h>

#include <Eigen/Core>

namespace pcl {
namespace ibs {

/** Lowest height (up . p, `up` unit) of the mesh's vertices placed by `placement`: a triangle's
 * lowest point is one of its vertices. +infinity for a mesh without vertices. */
float lowestHeight(const pcl::PolygonMesh& mesh, const Eigen::Vector3f& up,
                   const Eigen::Matrix4f& placement = Eigen::Matrix4f::Identity());

/** Extent of the mesh's vertices along `up` (unit): its highest height less its lowest; 0 for a
 * mesh without vertices. An object's height, which turning it about up does not change (its
 * bounding box's diagonal does, by up to 1.4 x). */
float heightAlong(const pcl::PolygonMesh& mesh, const Eigen::Vector3f& up);

} // namespace ibs
} // namespace pcl
