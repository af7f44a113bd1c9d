#pragma once
/**
 * \file placement_penetration.h
 * How deep two placed candidates run into each other (thesis 6.4.3: "check if the new scene
 * contains any penetration"). Criterion: surface samples of one object (CandidateSolid::samples)
 * that the other's inside test (MeshInsideTest, 5 rays, majority; parity on open meshes) puts
 * inside it; the depth of such a sample is its distance to the other's surface, in scene units.
 */
#include <pcl/ibs/synthesis/candidate_object.h>

#include <Eigen/Core>

namespace pcl {
namespace ibs {

/** Deepest sample of `a` inside `b` (0 if none); placements map each object's own frame into
 * the scene (similarities). */
float depthInside(const CandidateSolid& a, const Eigen::Matrix4f& placement_a,
                  const CandidateSolid& b, const Eigen::Matrix4f& placement_b, unsigned threads);

/** The deeper of a in b and b in a. */
float penetrationDepth(const CandidateSolid& a, const Eigen::Matrix4f& placement_a,
                       const CandidateSolid& b, const Eigen::Matrix4f& placement_b,
                       unsigned threads);

} // namespace ibs
} // namespace pcl
