#pragma once
/**
 * \file reverse_refinement.h
 * A least-squares similarity fitted from the target's points onto the scan's nearest points and
 * inverted: the final polish of geometric hashing's match
 * (GeometricHashingParameters::reverse_refinement_iterations).
 *
 * Why reversed: Umeyama's scale is a least-squares regression of the target on the source, and
 * noise in the regressor (a scan's points) biases a regression's slope toward zero (attenuation):
 * on issue 22's chair one step from the true pose gives 0.993-0.996 of the true scale. Where a
 * surface lets the scan slide along itself (flat boards, smooth patches) nothing restores the
 * scale, so the rounds of refineSimilarity compound the bias: from the truth they settle at
 * 0.96-0.98 (bench_registration_real, PCL_IBS_BENCH_VERBOSE=3, seeds 7000-7019), where success
 * allows 5 %. Regressing the target's points (samples of the model, without the scan's noise) on
 * the scan's puts the noise in the dependent variable, where least squares is not biased: from
 * the truth the same problems settle at 0.98-1.01.
 */
#include <pcl/ibs/registration/geometric_hashing_core.h>

#include <Eigen/Core>

#include <cstdint>
#include <vector>

namespace pcl {
namespace ibs {

/**
 * Up to `iterations` rounds, from `start`: each target point within `inlier_distance` of the
 * usable source points (usable[p] != 0) moved by the current transform is paired with its
 * nearest usable source point (if `compatible`); Umeyama with scaling from those target points
 * onto their source points, inverted, is the next transform. Stops at a fixed point or when
 * smallTransformationChange holds. The returned inliers and RMS are refineSimilarity's (nearest
 * compatible target point of each usable source point within inlier_distance), so a polished fit
 * is scored as the fits it competed with. Returns `start` (with its inliers) when fewer than 3
 * source points are usable or no round had 3 pairs.
 */
RefinedSimilarity refineSimilarityReverse(const TargetNeighbours& target,
                                          const std::vector<Eigen::Vector3f>& source,
                                          const std::vector<std::uint8_t>& usable,
                                          const FeatureCompatibility& compatible,
                                          const Eigen::Matrix4f& start, float inlier_distance,
                                          int iterations, double transformation_epsilon = 0.0,
                                          double rotation_epsilon = 0.0);

} // namespace ibs
} // namespace pcl
