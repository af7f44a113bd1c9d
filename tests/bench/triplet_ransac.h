#pragma once
// The brute-force baseline bench_registration measures GeometricHashingRegistration against:
// RANSAC on triplets of feature-compatible correspondences, as an engineer without a hash table
// would match a source to a target under an unknown similarity. It shares with geometric hashing
// what is not the method: the feature compatibility (same threshold), the inlier definition and
// radius (nearest compatible target point within 1.5 x the target's median spacing), and the
// final least-squares refinement (pcl::ibs::refineSimilarity), so that only the search for the
// start differs. Not in the library: it exists to be beaten.
#include <pcl/ibs/registration/geometric_hashing_core.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <random>
#include <utility>
#include <vector>

namespace pcl_ibs_bench {

struct TripletRansacParameters {
  float feature_distance = 0.f;         ///< compatible features: Euclidean distance at most this
  double confidence = 0.99;             ///< of having drawn one all-correct triplet (adaptive stop)
  std::size_t max_iterations = 1000000; ///< triplets drawn at most
  /// Prerejection (before counting inliers): a similarity scales every edge alike, so the three
  /// target/source edge ratios must agree within this factor (as SampleConsensusPrerejective's
  /// edge-length test, for a similarity). Loose, because the target is an independent sampling:
  /// a correct target point is up to an inlier distance from the true position.
  float edge_ratio_tolerance = 0.25f;
  /// Source triangles with a smaller angle (radians) are skipped: the rotation about a nearly
  /// straight triplet is decided by the noise.
  float min_angle = 0.2f;
  float inlier_distance = 0.f;      ///< 0: 1.5 x the target's median spacing, as geometric hashing
  int refinement_iterations = 15;   ///< as geometric hashing's default
  float min_inlier_fraction = 0.1f; ///< of the usable source points, as geometric hashing
  unsigned seed = 0;
};

struct TripletRansacResult {
  bool found = false;
  Eigen::Matrix4f transform = Eigen::Matrix4f::Identity(); ///< source -> target
  std::vector<std::pair<int, int>> inliers;                ///< after refinement
  std::size_t iterations = 0; ///< triplets drawn (prerejected ones included)
  std::size_t scored = 0;     ///< triplets that passed prerejection and had their inliers counted
};

namespace detail {

/** Smallest interior angle of the triangle abc (0 if degenerate). */
inline float smallestAngle(const Eigen::Vector3f& a, const Eigen::Vector3f& b,
                           const Eigen::Vector3f& c) {
  const Eigen::Vector3f* v[3] = {&a, &b, &c};
  float smallest = static_cast<float>(M_PI);
  for (int i = 0; i < 3; ++i) {
    const Eigen::Vector3f u = *v[(i + 1) % 3] - *v[i], w = *v[(i + 2) % 3] - *v[i];
    const float n = u.norm() * w.norm();
    if (n <= 0.f)
      return 0.f;
    smallest = std::min(smallest, std::acos(std::clamp(u.dot(w) / n, -1.f, 1.f)));
  }
  return smallest;
}

} // namespace detail

/**
 * RANSAC on triplets: draw 3 distinct usable source points (uniformly), for each a target point
 * uniformly among those with a compatible feature; skip the triplet if its source triangle is too
 * thin or its edge ratios disagree; else the similarity of the three pairs (Eigen::umeyama with
 * scaling), scored by its inliers. Keeps the best; stops after
 *   N = log(1 - confidence) / log(1 - w^3)
 * draws, where w, the probability that one drawn pair is a correct correspondence, is estimated
 * from the best hypothesis: (1 / usable) x sum over its inlier source points s of 1 / |C(s)|,
 * C(s) the target points compatible with s (each inlier has one correct target among them).
 * This is the standard rule with the inlier ratio of the set sampled from (the compatible
 * pairs); the inlier ratio of the source points alone would stop after a few dozen draws. Then
 * the best is refined by least squares on its inliers, as geometric hashing ends.
 */
inline TripletRansacResult tripletRansac(const std::vector<Eigen::Vector3f>& source,
                                         const std::vector<Eigen::Vector3f>& target,
                                         const pcl::ibs::FeatureVectors& source_features,
                                         const pcl::ibs::FeatureVectors& target_features,
                                         const TripletRansacParameters& params) {
  TripletRansacResult result;
  pcl::ibs::FeatureCompatibility compatible;
  compatible.build(source_features, target_features, params.feature_distance, source.size(),
                   target.size());
  pcl::ibs::TargetNeighbours neighbours;
  if (!neighbours.build(target))
    return result;
  std::vector<std::vector<int>> candidates(source.size());
  std::vector<std::uint8_t> usable(source.size(), 0);
  std::vector<int> usable_points;
  for (std::size_t s = 0; s < source.size(); ++s) {
    if (!source[s].allFinite())
      continue;
    for (std::size_t t = 0; t < target.size(); ++t)
      if (target[t].allFinite() && compatible(s, t))
        candidates[s].push_back(static_cast<int>(t));
    if (!candidates[s].empty()) {
      usable[s] = 1;
      usable_points.push_back(static_cast<int>(s));
    }
  }
  if (usable_points.size() < 3)
    return result;
  const float inlier_distance =
      params.inlier_distance > 0.f ? params.inlier_distance : 1.5f * neighbours.medianSpacing();

  std::mt19937 rng(params.seed);
  std::uniform_int_distribution<std::size_t> any_usable(0, usable_points.size() - 1);
  std::size_t needed = params.max_iterations, best_inliers = 0;
  Eigen::Matrix4f best = Eigen::Matrix4f::Identity();
  Eigen::Matrix3f from, to;
  int s[3], t[3];
  while (result.iterations < std::min(needed, params.max_iterations)) {
    ++result.iterations;
    for (int k = 0; k < 3; ++k) {
      s[k] = usable_points[any_usable(rng)];
      const auto& c = candidates[s[k]];
      t[k] = c[std::uniform_int_distribution<std::size_t>(0, c.size() - 1)(rng)];
      from.col(k) = source[s[k]];
      to.col(k) = target[t[k]];
    }
    if (s[0] == s[1] || s[0] == s[2] || s[1] == s[2] || t[0] == t[1] || t[0] == t[2] ||
        t[1] == t[2])
      continue;
    if (detail::smallestAngle(from.col(0), from.col(1), from.col(2)) < params.min_angle)
      continue;
    float lo = INFINITY, hi = 0.f;
    for (int k = 0; k < 3; ++k) {
      const float ratio =
          (to.col((k + 1) % 3) - to.col(k)).norm() / (from.col((k + 1) % 3) - from.col(k)).norm();
      lo = std::min(lo, ratio);
      hi = std::max(hi, ratio);
    }
    if (!(hi <= lo * (1.f + params.edge_ratio_tolerance)))
      continue;
    const Eigen::Matrix4f hypothesis = Eigen::umeyama(from, to, true);
    if (!hypothesis.allFinite())
      continue;
    ++result.scored;
    const auto inliers = pcl::ibs::nearestCompatiblePairs(neighbours, source, usable, compatible,
                                                          hypothesis, inlier_distance);
    if (inliers.size() <= best_inliers)
      continue;
    best_inliers = inliers.size();
    best = hypothesis;
    double w = 0.;
    for (const auto& pair : inliers)
      w += 1.0 / static_cast<double>(candidates[pair.first].size());
    w /= static_cast<double>(usable_points.size());
    const double all_correct = w * w * w;
    if (all_correct >= 1.0)
      needed = result.iterations;
    else if (all_correct > 0.0)
      needed = static_cast<std::size_t>(
          std::min(static_cast<double>(params.max_iterations),
                   std::ceil(std::log(1.0 - params.confidence) / std::log1p(-all_correct))));
  }
  if (best_inliers < 3)
    return result;
  auto refined = pcl::ibs::refineSimilarity(neighbours, source, usable, compatible, best,
                                            inlier_distance, params.refinement_iterations);
  result.transform = refined.transform;
  result.inliers = std::move(refined.inliers);
  const auto minimum = std::max<std::size_t>(
      3, static_cast<std::size_t>(std::ceil(params.min_inlier_fraction * usable_points.size())));
  result.found = result.inliers.size() >= minimum;
  return result;
}

} // namespace pcl_ibs_bench
