#pragma once
/**
 * \file placement_penetration.h
 * How deep two placed candidates run into each other (thesis 6.4.3: "check if the new scene
 * contains any penetration"). Criterion: surface samples of one object (CandidateSolid::samples)
 * that the other's inside test (MeshInsideTest, 5 rays, majority) puts inside it; the depth of
 * such a sample is its distance to the other's surface, in scene units. A watertight mesh (no
 * boundary edge; non-manifold edges allowed) has the inside the rays find; a mesh with holes
 * (the desk, whose panels lack their undersides; the lamp, the laptop, the plant, the bags) the
 * inside its generalized winding number bounds (SynthesisParameters::penetrate_open_meshes).
 * (Parity along rays on open meshes was tried first: on the bag hung on the rack it put the
 * rack's peg 2 cm inside the open bag; the winding number puts it outside, and it finds the
 * laptop sunk 1 cm into the desk's top, which left a watertight-only check blind.)
 * Depth alone misses thin parts crossing (a stool's seat through a desk's top is at most half the
 * top's thickness deep), so the share of samples deeper than a contact band is measured too.
 */
#include <pcl/ibs/synthesis/candidate_object.h>

#include <Eigen/Core>

namespace pcl {
namespace ibs {

/** \brief How far one placed object reaches into another. */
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

/** \brief Whether mutualPenetration(a, placement_a, b, placement_b, ...).depth <= `depth`,
 * answered on one thread and stopped at the first sample deeper: letting a hung object down onto
 * its holder (hangOnHolder) asks only this, dozens of times a try. */
bool clearOf(const CandidateSolid& a, const Eigen::Matrix4f& placement_a, const CandidateSolid& b,
             const Eigen::Matrix4f& placement_b, float depth);

/** mutualPenetration's depth. */
float penetrationDepth(const CandidateSolid& a, const Eigen::Matrix4f& placement_a,
                       const CandidateSolid& b, const Eigen::Matrix4f& placement_b,
                       unsigned threads);

} // namespace ibs
} // namespace pcl
