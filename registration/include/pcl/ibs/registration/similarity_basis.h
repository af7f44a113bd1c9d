#pragma once
/**
 * \file similarity_basis.h
 * The frame of a basis of three points in which coordinates are invariant to rotation, uniform
 * scale and translation: geometric hashing in 3-D (thesis appendix G) stores and looks up points
 * in such frames.
 */
#include <Eigen/Core>

#include <array>
#include <cstddef>
#include <functional>
#include <random>
#include <vector>

namespace pcl {
namespace ibs {

/** Which triangles make a basis: well-conditioned and with a canonical vertex order. */
struct BasisShapeLimits {
  /// Smallest interior angle (radians): thin triangles give frames that noise rotates a lot.
  float min_angle = 0.3f;
  /// Smallest gap between sorted side lengths, relative to the longest side: the vertex order
  /// comes from the side lengths, so nearly equal sides would make it a coin toss under noise.
  float min_side_gap = 0.05f;
};

/**
 * A similarity-invariant frame of three points. The vertices are ordered canonically (by the
 * length of the opposite side, longest first), so the frame does not depend on the order the
 * points were given in. Origin: the centroid; x: toward the first vertex; z: the triangle's
 * normal (right-handed in the canonical order, so mirror images do not match); unit: the RMS
 * distance of the vertices to the centroid.
 */
struct SimilarityBasis {
  std::array<int, 3> vertices{{-1, -1, -1}};              ///< point indices, canonical order
  Eigen::Matrix3f rotation = Eigen::Matrix3f::Identity(); ///< columns: the frame's axes
  Eigen::Vector3f origin = Eigen::Vector3f::Zero();
  float scale = 1.f;
  /// Side lengths opposite the canonical vertices over the longest one (shape[0] = 1):
  /// similarity-invariant, so corresponding bases of two clouds have nearly the same shape.
  Eigen::Vector3f shape = Eigen::Vector3f::Ones();

  /** Coordinates of p in this frame. */
  Eigen::Vector3f toFrame(const Eigen::Vector3f& p) const {
    return rotation.transpose() * (p - origin) / scale;
  }
};

/**
 * The basis of points i, j, k at positions pi, pj, pk, or false if the triangle is outside the
 * limits (degenerate, too thin, or without a clear vertex order).
 */
bool makeSimilarityBasis(int i, int j, int k, const Eigen::Vector3f& pi, const Eigen::Vector3f& pj,
                         const Eigen::Vector3f& pk, const BasisShapeLimits& limits,
                         SimilarityBasis& basis);

/**
 * The frame of points i, j, k in the order given (the first is the frame's first vertex, and so
 * on), without the limits' checks: the frame of a triangle whose vertices are known to correspond
 * to those of a canonical basis (the i-th to its i-th), whatever order its own sides would give.
 */
SimilarityBasis orderedSimilarityBasis(int i, int j, int k, const Eigen::Vector3f& v0,
                                       const Eigen::Vector3f& v1, const Eigen::Vector3f& v2);

/**
 * Up to max_bases distinct bases of nearby points: a random usable point a, and two points among
 * its k nearest usable neighbours. Bases of nearby points are what a partial, independently
 * sampled copy of the cloud shares with it; rank neighbourhoods (not radii) keep the choice
 * independent of scale. Gives up after 30 * max_bases draws (small or degenerate clouds).
 * `usable(i)` says whether point i may be a vertex (finite, with a feature worth matching).
 */
std::vector<SimilarityBasis> sampleLocalBases(const std::vector<Eigen::Vector3f>& points,
                                              const std::function<bool(int)>& usable, int k,
                                              std::size_t max_bases, const BasisShapeLimits& limits,
                                              std::mt19937& rng);

} // namespace ibs
} // namespace pcl
