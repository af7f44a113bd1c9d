#pragma once
/**
 * \file oriented_pair.h
 * A basis of two points with normals: the pair's direction and their normals fix a frame, so two
 * matched points (not three) make a hypothesis. With features computed on each cloud itself a
 * point's true match is among its 5 nearest target features for 3-7 % of the points (FPFH,
 * issue 22's problems): a triple of matches is drawn with a probability of that cubed, a pair
 * squared, so pairs give some 20-30 times more right hypotheses for the same number drawn.
 */
#include <Eigen/Core>

#include <cstddef>
#include <cstdint>
#include <random>
#include <vector>

namespace pcl {
namespace ibs {

/** Two oriented points and the similarity-invariant description of the pair (Drost et al.'s
 * point pair feature without its distance: the angles survive a change of scale). */
struct OrientedPair {
  int first = -1, second = -1;
  Eigen::Matrix3f rotation = Eigen::Matrix3f::Identity(); ///< columns: the frame's axes
  Eigen::Vector3f origin = Eigen::Vector3f::Zero();       ///< the pair's midpoint
  float length = 0.f;                                     ///< distance between the points
  /// cosines of (n1, d), (n2, d), (n1, n2), d the unit direction from the first to the second
  Eigen::Vector3f angles = Eigen::Vector3f::Zero();
};

/**
 * The pair's frame: x along d, y the normals' mean component across d, z = x cross y. False when
 * the points coincide, a normal is not finite, or the normals lie (nearly) along d, where the
 * turn about d is undetermined.
 */
bool makeOrientedPair(int i, int j, const Eigen::Vector3f& pi, const Eigen::Vector3f& ni,
                      const Eigen::Vector3f& pj, const Eigen::Vector3f& nj, OrientedPair& pair);

/** Whether two pairs may correspond: each of their angles' cosines within `cosine_tolerance`. */
inline bool similarPairs(const OrientedPair& a, const OrientedPair& b, float cosine_tolerance) {
  return (a.angles - b.angles).cwiseAbs().maxCoeff() <= cosine_tolerance;
}

/** The similarity taking pair `from` onto pair `to` (first onto first). */
Eigen::Matrix4f pairToPair(const OrientedPair& from, const OrientedPair& to);

/**
 * Up to max_pairs pairs: a random usable point and one of its k nearest usable points, drawn
 * among the farther half of them (long pairs: a voxel of error in a point turns a short pair's
 * frame more, and its length gives the scale less accurately). Gives up after 30 * max_pairs draws.
 */
std::vector<OrientedPair> sampleOrientedPairs(const std::vector<Eigen::Vector3f>& points,
                                              const std::vector<Eigen::Vector3f>& normals,
                                              const std::vector<std::uint8_t>& usable, int k,
                                              std::size_t max_pairs, std::mt19937& rng);

} // namespace ibs
} // namespace pcl
