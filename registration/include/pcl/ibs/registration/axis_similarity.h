#pragma once
/**
 * \file axis_similarity.h
 * Least-squares fit of a rotation about a fixed axis (with an optional uniform scale) and a
 * translation taking one set of points to another: Umeyama's problem with the rotation held to
 * one degree of freedom. DistanceFieldICP::setRotationAxis uses it to refine an object that must
 * stay upright.
 */
#include <Eigen/Core>

namespace pcl {
namespace ibs {

/**
 * The transform T = [c R(axis, theta) | t] minimising sum |T from_i - to_i|^2, for unit `axis`.
 * With the points centred on their centroids, the projections across the axis give theta =
 * atan2(sum axis . (p_i x q_i), sum p_i . q_i); c = sum q_i . R p_i / sum |p_i|^2 when
 * with_scale (else 1); t = centroid(to) - c R centroid(from). Non-finite if `from` has no extent
 * or the best scale is not positive.
 *
 * keep_height: the motion keeps every point's height along the axis (a planar motion: no scale,
 * t across the axis). The rotation about the axis leaves heights alone, so the constrained
 * optimum is the free one with t's component along the axis dropped. An object stood on the
 * floor stays on it.
 */
Eigen::Matrix4f similarityAboutAxis(const Eigen::Matrix3Xf& from, const Eigen::Matrix3Xf& to,
                                    const Eigen::Vector3f& axis, bool with_scale,
                                    bool keep_height = false);

/**
 * The transform T = [c R(axis, theta) | t] minimising sum |T from_i - to_i|^2 among those that
 * keep the plane {x : axis . x = height} in place: heights over it scale by c with the rest, t
 * lies across the axis but for axis . t = height (1 - c). An object stood on the floor stays on
 * it and may grow or shrink about it, so a fit whose height is wrong corrects it by its size
 * rather than by leaving the floor. theta is the free one (the along-axis residuals do not
 * depend on it); with p, q the points centred across the axis on their centroids and h the
 * heights over the plane, c = (sum q_across . R p_across + sum h(p) h(q)) / (sum |p_across|^2
 * + sum h(p)^2). Non-finite if `from` has no extent or c is not positive.
 */
Eigen::Matrix4f similarityAboutPlane(const Eigen::Matrix3Xf& from, const Eigen::Matrix3Xf& to,
                                     const Eigen::Vector3f& axis, float height);

} // namespace ibs
} // namespace pcl
