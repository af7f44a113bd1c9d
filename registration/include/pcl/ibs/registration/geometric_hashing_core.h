#pragma once
/**
 * \file geometric_hashing_core.h
 * Geometric hashing of two point sets under a similarity (thesis 6.4.1, appendix G in 3-D),
 * on plain positions and flattened features, so it does not depend on the point types:
 * GeometricHashingRegistration is the pcl::Registration over it.
 */
#include <pcl/ibs/registration/feature_vectors.h>
#include <pcl/ibs/registration/geometric_hash_table.h>
#include <pcl/ibs/registration/similarity_basis.h>
#include <pcl/types.h>

#include <Eigen/Core>

#include <cstddef>
#include <cstdint>
#include <functional>
#include <limits>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace pcl {
namespace ibs {

struct GeometricHashingParameters {
  BasisShapeLimits basis_shape;
  HashQuantisation quantisation;
  /// A basis is a point and two of its this many nearest neighbours (both clouds).
  int basis_neighbours = 24;
  std::size_t max_target_bases = 3000; ///< bases hashed from the target
  /// source bases voted with: the default of GeometricHashingRegistration::setMaximumIterations
  std::size_t max_source_bases = 500;
  /// Two bases may correspond only if their side ratios (SimilarityBasis::shape) differ by at
  /// most this much: a similarity keeps a triangle's shape.
  float shape_tolerance = 0.05f;
  /// Features farther apart than this (Euclidean, in the representation's space) are
  /// incompatible: their points neither vote for each other nor correspond.
  float feature_distance = std::numeric_limits<float>::infinity();
  /// When > 0, features are compatible only if, besides being within feature_distance, the
  /// target feature is among the source feature's this many nearest target features or the
  /// source feature among the target feature's this many nearest source features (thesis
  /// 6.4.1 takes the n = 10 most similar points per IBS point). A rank, unlike a distance, needs
  /// no knowledge of the feature's spread, which differs between features computed on a clean
  /// model and on a noisy partial scan. 0 (the default): the distance alone.
  int feature_neighbours = 0;
  /// Early rejection (6.4.1): fewer source points than this fraction having any compatible
  /// target feature means the source cannot match; nothing is voted.
  float min_feature_match_fraction = 0.1f;
  /// Whether verification pairs a source point only with feature-compatible target points
  /// (default) or with the nearest target point whatever its feature: features computed on
  /// each cloud itself are compatible for a minority of the true pairs, which would leave the
  /// refinement few pairs and make the inlier count a count of feature agreements.
  bool feature_gated_verification = true;
  /// When > 0, recognition compares each source basis not with the target bases sampled into
  /// the table but with the triangles its vertices' this many nearest target features form
  /// (vertex i among the candidates of vertex i; same shape within shape_tolerance, a scale
  /// near the range), each hashed when it is seen: the basis pair's map takes seeded_voters
  /// source points into the target, and each votes if it lands in an occupied cell of the
  /// target's grid (about the inlier distance). Independent samplings of a shape share almost no
  /// triangles of points, so a sampled table rarely holds the twin of a source basis; the
  /// features name where the twin is. Large source bases (setBasisNeighbours in the hundreds)
  /// give accurate maps, as no table has to hold their twins. 0 (the default): the table.
  int seeded_candidates = 0;
  /// With seeded_candidates > 0: recognition from pairs of oriented points (OrientedPair: a
  /// source point and one of its basis_neighbours nearest, with their normals; their target twins
  /// among each one's seeded_candidates nearest target features, the pair angles alike) instead
  /// of triangles. Two right feature matches are needed per hypothesis instead of three: with
  /// features of each cloud, where a point's true match is among its 5 nearest target features for
  /// 3-7 % of points, that is some 20-30 times more right hypotheses per hypothesis drawn.
  /// Needs normals on both sides. Off by default (appendix G's triangles).
  bool oriented_pairs = false;
  /// Largest difference of the cosines of a source pair's and a target pair's angles
  /// (OrientedPair::angles) for them to correspond; 0.2 is about 12 degrees near a right angle,
  /// as noisy scan normals (1 % noise, radius 2 voxels) are off by that much.
  float pair_cosine_tolerance = 0.2f;
  /// With oriented_pairs: the twin of a source pair's second point is any target point at the
  /// pair's length times a scale of the range from the first point's twin (which the features
  /// name), not one of its own nearest features. One right feature match per hypothesis instead
  /// of two; the pair angles prune the many wrong partners. Useful when the scale range is
  /// narrow (a known unit): with a free scale every target point is at a possible distance.
  bool pair_partner_by_distance = false;
  /// With oriented_pairs: a target pair is also tried with either normal (or both) reversed, so
  /// pairs correspond whatever the signs of the two clouds' normals. Normals estimated on a
  /// cloud are oriented by a rule (toward a sensor, away from a centroid) that a non-convex
  /// object breaks differently on each cloud: on issue 22's chair the scan's and the model's
  /// normals agree in sign at 36 % of the scan's points (72 % on the bunny and the teapot,
  /// whose back faces a position-cut view includes), so both normals of a pair are right for
  /// about 13 %. Off by default (the signs are trusted).
  bool pair_unsigned_normals = false;
  /// Source points that vote for a seeded basis pair (spread over the source; 128).
  std::size_t seeded_voters = 128;
  /// Verified fits are ranked by the number of distinct target points their inliers reach
  /// instead of the number of inliers. A source shrunk onto a patch of the target puts most of
  /// its points near some target point, so its inliers can outnumber the true fit's when the
  /// scale is free (measured: 4 of 6 unknown-scale bunny problems chose scales 0.15-0.36 of the
  /// truth); shrunk, they reach few target points. Off by default (the inlier count).
  bool coverage_score = false;
  std::size_t verified_candidates = 8; ///< best-voted basis pairs checked by least squares
  /// With seeded_candidates > 0: the verified candidates are distinct poses. Of the shortlist
  /// (4 times verified_candidates, by votes, then ranked by coverage), a candidate whose map
  /// takes the source's centroid within two inlier distances of a better one's, turned by at
  /// most 10 degrees more and scaled by at most 5 % more, is dropped. The best-voted maps of a
  /// near-symmetric shape are many copies of a few wrong poses, so fewer distinct poses than
  /// candidates were verified (issue 22's chair at scale 0.5-2, seeds 7000-7019: its 3 wrong
  /// turns were failures of recognition, the score keeping the truth when given it; distinct
  /// poses verified the truth in 1 of the 3. A shortlist of 16 times: all 3, chair 20/20, but
  /// teapot 17/20 against 19/20; not kept). Off by default.
  bool distinct_poses = false;
  /// When > 0, the this many best verified fits are also verified turned by a half turn about
  /// each principal axis of the target through its centroid. A shape that nearly maps onto
  /// itself under such a turn (a teapot's body about its axis) lets a partial scan fit both
  /// ways, and the voted hypotheses often hold only the turned one (measured on issue 22's
  /// teapot at scale 0.5-2: 5 of its 7 failures were 173-178 degrees off, and given the truth
  /// as the guess, the score kept it in 3 of those 5). 0 (the default): appendix G's
  /// verification of the voted candidates only.
  std::size_t turned_fits = 0;
  /// With turned_fits > 0: the turned fits are also verified composed with this many of the
  /// target's own near-symmetries: half turns about directions spread over a hemisphere through
  /// the target's centroid, each refined from the target onto itself, the best self-overlaps
  /// kept (distinct and at least 30 degrees from the identity). A chair's seat and back swap
  /// under a half turn about an axis between them, which is none of its principal axes. 0 (the
  /// default): none.
  std::size_t symmetry_turns = 0;
  int refinement_iterations = 15;
  /// When > 0, the chosen fit is polished by up to this many rounds of least squares from the
  /// target's points onto the source's nearest points, inverted (refineSimilarityReverse), and
  /// kept if it stays within the scale range and the tilt limit. The source -> target rounds of
  /// the refinement shrink a noisy scan (the noise is in their regressor): issue 22's chair
  /// settles at 0.96-0.98 of the true scale from the truth, where success allows 5 %; reversed,
  /// at 0.98-1.01. 0 (the default): appendix G's refinement only.
  int reverse_refinement_iterations = 0;
  /// A transformed source point within this distance of a compatible target point is an
  /// inlier (target units); 0: 1.5 times the target's median nearest-neighbour spacing.
  float inlier_distance = 0.f;
  /// The match is accepted with at least this fraction of the usable source points as inliers
  /// (and never fewer than 3).
  float min_inlier_fraction = 0.1f;
  /// Source -> target scales allowed: verified fits outside are dropped. Without bounds a
  /// partial match may shrink the source onto a few target points (many cheap inliers). Not
  /// applied to the basis pairs: their scale ratio follows the two clouds' sampling densities,
  /// which need not be alike (open-space candidates against IBS feature points).
  float min_scale = 0.f;
  float max_scale = std::numeric_limits<float>::infinity();
  /// Orientation prior: verified fits that turn source_up more than max_tilt_degrees away from
  /// target_up are dropped (objects that stand upright). Off when either axis is zero.
  Eigen::Vector3f source_up = Eigen::Vector3f::Zero();
  Eigen::Vector3f target_up = Eigen::Vector3f::Zero();
  float max_tilt_degrees = 180.f;
  unsigned seed = 0;
  /// The refinement of a start stops when the change of the transform between two rounds is
  /// small in PCL's sense (smallTransformationChange: squared translation, rotation cosine);
  /// 0, the default, leaves only the fixed point and refinement_iterations to stop it.
  double transformation_epsilon = 0.0, transformation_rotation_epsilon = 0.0;
};

/** Whether source point s and target point t have compatible features. */
class FeatureCompatibility {
public:
  /** Without features (both empty) every pair is compatible. With `neighbours` > 0 only pairs
   * where one is among the other's `neighbours` nearest features (both directions) and within
   * max_distance are (GeometricHashingParameters::feature_neighbours). */
  void build(const FeatureVectors& source, const FeatureVectors& target, float max_distance,
             std::size_t source_size, std::size_t target_size, int neighbours = 0);
  bool operator()(std::size_t s, std::size_t t) const {
    return all_ || compatible_[s * target_size_ + t];
  }
  /** Source point s has at least one compatible target point. */
  bool any(std::size_t s) const { return all_ || any_[s]; }
  /** The `neighbours` (of build) nearest target features of source point s, nearest first
   * (empty without features or neighbours). */
  const std::vector<std::uint32_t>& nearestTargets(std::size_t s) const {
    static const std::vector<std::uint32_t> none;
    return s < nearest_.size() ? nearest_[s] : none;
  }

private:
  bool all_ = true;
  std::size_t target_size_ = 0;
  std::vector<std::uint8_t> compatible_, any_;
  std::vector<std::vector<std::uint32_t>> nearest_;
};

/** The k nearest target points of q, nearest first: indices into the target's points and squared
 * distances; returns how many were found. */
using NearestTargetSearch = std::function<int(const Eigen::Vector3f& q, int k,
                                              pcl::Indices& indices, std::vector<float>& sqr)>;

/** The target's points with a nearest-neighbour search: the nearest compatible neighbours that
 * verification pairs source points with, and the spacing that sets the default inlier distance. */
class TargetNeighbours {
public:
  static constexpr int kCompatibleNeighbours = 8;

  /** With a kd-tree of its own over the finite points. False if fewer than 3 are finite. */
  bool build(const std::vector<Eigen::Vector3f>& points);
  /** With the caller's search over the same points (a kd-tree it has already, so the target is
   * not indexed twice); it must skip non-finite points. False if fewer than 3 are finite. */
  bool build(const std::vector<Eigen::Vector3f>& points, NearestTargetSearch search);
  const std::vector<Eigen::Vector3f>& points() const { return points_; }
  /** One normal per point (oriented-pair recognition); empty when not given. */
  void setNormals(std::vector<Eigen::Vector3f> normals) { normals_ = std::move(normals); }
  const std::vector<Eigen::Vector3f>& normals() const { return normals_; }
  /** Target point nearest to q among its kCompatibleNeighbours nearest that is compatible
   * with source point s (by `compatible`) and within `radius`; -1 if none. */
  int nearestCompatible(const Eigen::Vector3f& q, std::size_t s,
                        const FeatureCompatibility& compatible, float radius) const;
  /** The nearest target point of q and its squared distance; -1 if none. */
  int nearest(const Eigen::Vector3f& q, float& sqr_distance) const;
  /** Median distance of a target point to its nearest neighbour. */
  float medianSpacing() const { return spacing_; }
  /**
   * \brief Up to k near-symmetries of the target (GeometricHashingParameters::symmetry_turns):
   * half turns about 32 directions of a hemisphere through its centroid, each refined from
   * (every 4th point of) the target onto itself, the best self-overlaps kept (at least 30
   * degrees from the identity and 10 degrees from a better one).
   *
   * They depend on the target alone, so they are kept with it until the next build(): a second
   * match against the same target with the same settings does not search again (the search is
   * most of the cost of symmetry turns). Not for concurrent matches against one object.
   * \param k how many to keep
   * \param inlier_distance the self-registration's inlier distance, in target units
   * \param params refinement rounds and convergence thresholds of the self-registration
   * \return the near-symmetries, best first
   */
  const std::vector<Eigen::Matrix4f>&
  nearSymmetries(std::size_t k, float inlier_distance,
                 const GeometricHashingParameters& params) const;
  /** \brief How many times nearSymmetries searched (not answered from what it kept).
   * \return the number of searches since construction */
  std::size_t symmetrySearches() const { return symmetry_searches_; }

private:
  /** What nearSymmetries was last asked for, and its answer. */
  struct Symmetries {
    std::size_t k = 0;
    float inlier_distance = 0.f;
    int iterations = 0;
    double epsilon = 0., rotation_epsilon = 0.;
    std::vector<Eigen::Matrix4f> turns;
  };
  void forgetSymmetries();

  std::vector<Eigen::Vector3f> points_, normals_;
  NearestTargetSearch search_;
  float spacing_ = 0.f;
  mutable std::optional<Symmetries> symmetries_;
  mutable std::size_t symmetry_searches_ = 0;
};

/** The target's hash table for params' seed, basis sampling and quantisation: the bases drawn
 * with std::mt19937(params.seed) among the finite points (empty if none is usable). */
GeometricHashTable hashTarget(const std::vector<Eigen::Vector3f>& points,
                              const GeometricHashingParameters& params);

struct GeometricHashingMatch {
  bool found = false;
  Eigen::Matrix4f transform = Eigen::Matrix4f::Identity(); ///< source -> target similarity
  float scale = 1.f;
  std::vector<std::pair<int, int>> inliers; ///< (source, target) point indices
  float inlier_rms = 0.f;                   ///< RMS distance of the inlier pairs
  int votes = 0;                            ///< votes of the basis pair it came from
  std::size_t source_bases = 0;             ///< source bases sampled
  std::size_t rejected_bases =
      0;                       ///< source bases with no shape- and feature-compatible target basis
  std::string error;           ///< why not found
  bool from_guess = false;     ///< the refined guess beat every hashed basis pair
  float inlier_distance = 0.f; ///< the inlier distance used (params' or the automatic one)
};

/** Nearest compatible target point of every usable source point (usable[p] != 0) moved by t,
 * within radius: the (source, target) pairs verification fits and counts as inliers. */
std::vector<std::pair<int, int>> nearestCompatiblePairs(const TargetNeighbours& target,
                                                        const std::vector<Eigen::Vector3f>& source,
                                                        const std::vector<std::uint8_t>& usable,
                                                        const FeatureCompatibility& compatible,
                                                        const Eigen::Matrix4f& t, float radius);

struct RefinedSimilarity {
  Eigen::Matrix4f transform = Eigen::Matrix4f::Identity();
  std::vector<std::pair<int, int>> inliers; ///< nearest compatible pairs within inlier_distance
  float inlier_rms = 0.f;                   ///< RMS distance of the inlier pairs
};

/**
 * Least-squares refinement of a similarity `start` (the verification of matchGeometricHashing,
 * public so that other estimators of the start can end the same way): up to `iterations` rounds
 * of Umeyama with scaling on nearestCompatiblePairs, the radius shrinking from 4 to 1 times
 * inlier_distance, then the inliers at inlier_distance. Once the radius is inlier_distance it
 * stops at a fixed point or when smallTransformationChange(next * current^-1,
 * transformation_epsilon, rotation_epsilon) holds. Returns `start` when no round had 3 pairs.
 */
RefinedSimilarity
refineSimilarity(const TargetNeighbours& target, const std::vector<Eigen::Vector3f>& source,
                 const std::vector<std::uint8_t>& usable, const FeatureCompatibility& compatible,
                 const Eigen::Matrix4f& start, float inlier_distance, int iterations,
                 double transformation_epsilon = 0.0, double rotation_epsilon = 0.0);

/** Matches `source` to the target (its neighbours and its hash table for params). With
 * params.oriented_pairs, `source_normals` (one per source point) and the target's normals
 * (TargetNeighbours::setNormals) are needed. With a
 * `guess`, the guess is the first start verified: refined and scored as the hashed basis pairs
 * are (inliers, then their RMS), and kept if none does better, even when no basis pair got a
 * vote. At most params.max_source_bases source bases are sampled and voted with. */
GeometricHashingMatch matchGeometricHashing(
    const TargetNeighbours& target, const GeometricHashTable& table,
    const std::vector<Eigen::Vector3f>& source, const FeatureCompatibility& compatible,
    const GeometricHashingParameters& params, const Eigen::Matrix4f* guess = nullptr,
    const std::vector<Eigen::Vector3f>* source_normals = nullptr);

} // namespace ibs
} // namespace pcl
