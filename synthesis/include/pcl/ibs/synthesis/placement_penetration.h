#pragma once
/**
 * \file placement_penetration.h
 * How deep two placed candidates run into each other (thesis 6.4.3: "check if the new scene
 * contains any penetration"). Criterion: surface samples of one object (CandidateSolid::samples)
 * that the other's inside test (MeshInsideTest, 5 rays, majority) puts inside it; the depth of
 * such a sample is its distance to the other's surface, in scene units. Only a watertight mesh
 * (no boundary edge; non-manifold edges allowed) has an inside: samples are tested against each
 * object of the pair that is watertight (a chair, a rack, a coat rack), and a pair of two open
 * meshes is not checked. (Parity on open meshes was tried: on the
 * bag hung on the rack it put the rack's peg 2 cm inside the open bag.)
 * Depth alone misses thin parts crossing (a stool's seat through a desk's top is at most half the
 * top's thickness deep), so the share of samples deeper than a contact band is measured too.
 */
#include <pcl/ibs/synthesis/candidate_object.h>

#include <Eigen/Core>

namespace pcl {
namespace ibs {

struct Penetration {
  float depth = 0.f;    ///< deepest sample inside the other object (0 if none), scene units
  float fraction = 0.f; ///< share of the samples inside deeper than the contact band
};

/** Samples of `a` inside `b`; placements map each object's own frame into the scene
 * (similarities); `contact` is the band (scene units) within which a sample inside counts as
 * touching, not penetrating. */
Penetration penetrationOf(const CandidateSolid& a, const Eigen::Matrix4f& placement_a,
                          const CandidateSolid& b, const Eigen::Matrix4f& placement_b,
                          float contact, unsigned threads);

/** a in b and b in a: the larger depth and the larger fraction. */
Penetration mutualPenetration(const CandidateSolid& a, const Eigen::Matrix4f& placement_a,
                              const CandidateSolid& b, const Eigen::Matrix4f& placement_b,
                              float contact, unsigned threads);

/** mutualPenetration's depth. */
float penetrationDepth(const CandidateSolid& a, const Eigen::Matrix4f& placement_a,
                       const CandidateSolid& b, const Eigen::Matrix4f& placement_b,
                       unsigned threads);

} // namespace ibs
} // namespace pcl
