#pragma once
/**
 * \file geometric_hashing.h
 * Partial matching of two point clouds under a similarity (rotation, uniform scale,
 * translation) by geometric hashing, as a pcl::Registration (thesis 6.4.1, appendix G).
 */
#include <pcl/ibs/registration/feature_vectors.h>
#include <pcl/ibs/registration/geometric_hashing_core.h>
#include <pcl/registration/registration.h>

#include <algorithm>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace pcl {
namespace ibs {

/**
 * Geometric hashing in 3-D, with features gating the votes.
 *
 * Preprocessing (once per target): bases of three nearby target points (a point and two of its
 * setBasisNeighbours nearest neighbours; at most setMaxTargetBases, drawn with a seeded
 * std::mt19937), each with a similarity-invariant frame (SimilarityBasis); every target point
 * within the hash radius of a basis is quantised in its frame into a hash table of (basis,
 * point). Recognition: for each sampled source basis, the target bases of the same shape whose
 * three vertices have features compatible with the source basis's are admissible (none: the basis
 * is rejected early); every source point, in the source basis's frame, votes for the admissible
 * target bases that have a compatible point in its bin. The best-voted basis pairs give
 * correspondences, a least-squares similarity (Eigen::umeyama with scaling), refined on nearest
 * compatible neighbours and scored by its inliers; the best becomes the final transformation.
 *
 * Features: one per point on each side, any point type with a pcl::PointRepresentation (SCF,
 * FPFH, ...), compared by Euclidean distance against setFeatureDistanceThreshold. Without
 * features on either side every pair is compatible (pure geometric hashing). Early rejection
 * (6.4.1): when fewer than setMinFeatureMatchFraction of the source points have any compatible
 * target feature, align() gives up before voting, hasConverged() false, getLastError() says why.
 *
 * Costs: the feature compatibility is a source x target table of bytes; the hash table has an
 * entry per target basis and target point within its radius (200 points, 3000 bases: 170 000).
 * Meant for hundreds to a few thousand points per side.
 *
 * Registration's parameters, as PCL's SampleConsensusInitialAlignment and ICP read them:
 * - the guess of align(output, guess), unless it is the identity (within 1 %, as SAC-IA tests
 *   it), is the first hypothesis: refined and scored as the hashed basis pairs are, and kept
 *   when none of them scores better (getMatch().from_guess), also when no basis pair got a vote;
 * - setMaximumIterations: the number of source bases sampled and voted with (one hypothesis
 *   each, as SAC-IA's iterations are samples; default 500, the same as setMaxSourceBases);
 * - setTransformationEpsilon / setTransformationRotationEpsilon: the least-squares refinement of
 *   each start stops when the change of the transform between two rounds is that small
 *   (squared translation, rotation cosine; default 0: at a fixed point or after
 *   setRefinementIterations rounds);
 * - setMaxCorrespondenceDistance: the inlier distance (below);
 * - getCorrespondences(): the inliers of the final transformation, source index -> nearest
 *   compatible target index within the inlier distance, distance squared (as PCL's
 *   CorrespondenceEstimation stores it).
 *
 * One kd-tree per target: Registration's own (built by align() when the target changes) serves
 * the verification, getFitnessScore and the correspondences. Hash tables are kept per seed for
 * the current target and table parameters (basis sampling, quantisation): a seed used before
 * reuses its table (getHashTableBuilds counts the builds); setInputTarget or a table parameter
 * drops them. The cache knows the target by its pointer, as Registration's kd-tree does: after
 * changing the points behind it, call setInputTarget again.
 *
 * PCL 1.13's Registration::align compiles only with one point type for both sides;
 * precompiled: PointXYZ, PointNormal, IBSSample.
 *
 * getFitnessScore(max_range) is Registration's (mean squared distance to the nearest target
 * point); with outliers or partial overlap pass max_range, or read getInliers().
 */
template <typename PointSource, typename PointTarget, typename Scalar = float>
class GeometricHashingRegistration : public pcl::Registration<PointSource, PointTarget, Scalar> {
public:
  using Base = pcl::Registration<PointSource, PointTarget, Scalar>;
  using typename Base::Matrix4;
  using typename Base::PointCloudSource;
  using typename Base::PointCloudTarget;
  using PointCloudTargetConstPtr = typename PointCloudTarget::ConstPtr;
  using Ptr = std::shared_ptr<GeometricHashingRegistration<PointSource, PointTarget, Scalar>>;
  using ConstPtr =
      std::shared_ptr<const GeometricHashingRegistration<PointSource, PointTarget, Scalar>>;

  GeometricHashingRegistration() {
    Base::reg_name_ = "GeometricHashingRegistration";
    Base::corr_dist_threshold_ = 0.; // automatic: see setMaxCorrespondenceDistance
    Base::max_iterations_ = static_cast<int>(params_.max_source_bases); // the one cap
  }

  /** The target (refused, as by Registration, when empty); its neighbours and hash tables are
   * built again by the next align(). */
  void setInputTarget(const PointCloudTargetConstPtr& cloud) override {
    Base::setInputTarget(cloud);
    if (Base::target_ == cloud)
      dropTarget();
  }

  /** One feature per source point (as many as the source cloud), through `representation`
   * (FeatureT's default representation when null). Copied. */
  template <typename FeatureT>
  void setSourceFeatures(
      const pcl::PointCloud<FeatureT>& features,
      typename pcl::PointRepresentation<FeatureT>::ConstPtr representation = nullptr) {
    source_features_ = FeatureVectors::of(features, representation);
  }
  /** One feature per target point, as setSourceFeatures. */
  template <typename FeatureT>
  void setTargetFeatures(
      const pcl::PointCloud<FeatureT>& features,
      typename pcl::PointRepresentation<FeatureT>::ConstPtr representation = nullptr) {
    target_features_ = FeatureVectors::of(features, representation);
  }
  /** Largest Euclidean distance between compatible features (default: infinite). */
  void setFeatureDistanceThreshold(float d) { params_.feature_distance = d; }
  float getFeatureDistanceThreshold() const { return params_.feature_distance; }
  /** Compatible features are also among each other's k nearest (either direction; default 0:
   * off). For features computed on each cloud itself (FPFH of a scan against FPFH of a model),
   * whose distances have no common scale: see GeometricHashingParameters::feature_neighbours. */
  void setFeatureNeighbours(int k) { params_.feature_neighbours = k; }
  int getFeatureNeighbours() const { return params_.feature_neighbours; }
  /** Early rejection when fewer source points than this fraction have a compatible target
   * feature (default 0.1). */
  void setMinFeatureMatchFraction(float f) { params_.min_feature_match_fraction = f; }
  float getMinFeatureMatchFraction() const { return params_.min_feature_match_fraction; }

  /** Target bases hashed (default 3000). */
  void setMaxTargetBases(std::size_t n) { setTableParameter(params_.max_target_bases, n); }
  std::size_t getMaxTargetBases() const { return params_.max_target_bases; }
  /** Source bases voted with (default 500): Registration's setMaximumIterations. */
  void setMaxSourceBases(std::size_t n) { Base::setMaximumIterations(static_cast<int>(n)); }
  std::size_t getMaxSourceBases() const {
    return static_cast<std::size_t>(std::max(0, Base::max_iterations_));
  }
  /** Basis vertices are a point and two of its k nearest neighbours (default 24). */
  void setBasisNeighbours(int k) { setTableParameter(params_.basis_neighbours, k); }
  int getBasisNeighbours() const { return params_.basis_neighbours; }
  /** Which triangles make a basis (default: smallest angle 0.3 rad, sides 5 % apart). */
  void setBasisShapeLimits(const BasisShapeLimits& l) { setTableParameter(params_.basis_shape, l); }
  const BasisShapeLimits& getBasisShapeLimits() const { return params_.basis_shape; }
  /** Largest difference of side ratios between corresponding bases (default 0.05). */
  void setShapeTolerance(float t) { params_.shape_tolerance = t; }
  float getShapeTolerance() const { return params_.shape_tolerance; }
  /** Hash bin size and radius in basis units (defaults 0.4 and 3). */
  void setQuantisation(const HashQuantisation& q) { setTableParameter(params_.quantisation, q); }
  const HashQuantisation& getQuantisation() const { return params_.quantisation; }
  /** Verification pairs points with feature-compatible targets only (default true) or with the
   * nearest target point (features of a scan and of a model rarely agree on every true pair). */
  void setFeatureGatedVerification(bool on) { params_.feature_gated_verification = on; }
  bool getFeatureGatedVerification() const { return params_.feature_gated_verification; }
  /** Seeded recognition from each source vertex's k nearest target features (default 0: the
   * sampled table); see GeometricHashingParameters::seeded_candidates. Needs feature
   * neighbours (setFeatureNeighbours >= k). */
  void setSeededCandidates(int k) { params_.seeded_candidates = k; }
  int getSeededCandidates() const { return params_.seeded_candidates; }
  /** Seeded recognition from pairs of oriented points instead of triangles (default off; needs
   * setSeededCandidates > 0 and point types with normals, e.g. PointNormal, whose normals both
   * clouds must carry); see GeometricHashingParameters::oriented_pairs. */
  void setOrientedPairs(bool on) { params_.oriented_pairs = on; }
  bool getOrientedPairs() const { return params_.oriented_pairs; }
  /** With oriented pairs, find the second point's twin by distance from the first's instead of
   * by features (default off); see GeometricHashingParameters::pair_partner_by_distance. */
  void setPairPartnerByDistance(bool on) { params_.pair_partner_by_distance = on; }
  bool getPairPartnerByDistance() const { return params_.pair_partner_by_distance; }
  /** With oriented pairs, let target pairs correspond with either normal reversed (default off);
   * see GeometricHashingParameters::pair_unsigned_normals. */
  void setPairUnsignedNormals(bool on) { params_.pair_unsigned_normals = on; }
  bool getPairUnsignedNormals() const { return params_.pair_unsigned_normals; }
  /** Largest difference of pair angle cosines for two oriented pairs to correspond (0.2). */
  void setPairCosineTolerance(float t) { params_.pair_cosine_tolerance = t; }
  float getPairCosineTolerance() const { return params_.pair_cosine_tolerance; }
  /** Source points voting for each seeded basis pair (default 128). */
  void setSeededVoters(std::size_t n) { params_.seeded_voters = n; }
  std::size_t getSeededVoters() const { return params_.seeded_voters; }
  /** Rank verified fits by the target points their inliers reach (default off: by inliers);
   * see GeometricHashingParameters::coverage_score. */
  void setCoverageScore(bool on) { params_.coverage_score = on; }
  bool getCoverageScore() const { return params_.coverage_score; }
  /** Verified candidates are distinct poses, from the same 4x shortlist (default off); see
   * GeometricHashingParameters::distinct_poses. */
  void setDistinctPoses(bool on) { params_.distinct_poses = on; }
  bool getDistinctPoses() const { return params_.distinct_poses; }
  /** Best-voted basis pairs verified by least squares (default 8). */
  void setVerifiedCandidates(std::size_t n) { params_.verified_candidates = n; }
  std::size_t getVerifiedCandidates() const { return params_.verified_candidates; }
  /** The best n verified fits also verified half-turned about each of the target's principal
   * axes (GeometricHashingParameters::turned_fits; default 0, off). */
  void setTurnedFits(std::size_t n) { params_.turned_fits = n; }
  std::size_t getTurnedFits() const { return params_.turned_fits; }
  /** With setTurnedFits(n > 0): also verify the turned fits composed with k of the target's
   * own near-symmetries (GeometricHashingParameters::symmetry_turns; default 0, none). */
  void setSymmetryTurns(std::size_t k) { params_.symmetry_turns = k; }
  std::size_t getSymmetryTurns() const { return params_.symmetry_turns; }
  /** Least-squares refinement rounds per verified candidate (default 15). */
  void setRefinementIterations(int n) { params_.refinement_iterations = n; }
  /** Rounds of the final polish from the target's points onto the source's (default 0, off);
   * see GeometricHashingParameters::reverse_refinement_iterations. */
  void setReverseRefinement(int iterations) { params_.reverse_refinement_iterations = iterations; }
  int getReverseRefinement() const { return params_.reverse_refinement_iterations; }
  /** Accept a match with at least this fraction of usable source points as inliers (0.1). */
  void setMinInlierFraction(float f) { params_.min_inlier_fraction = f; }
  float getMinInlierFraction() const { return params_.min_inlier_fraction; }
  /** Source -> target scales allowed (default: any). */
  void setScaleRange(float min_scale, float max_scale) {
    params_.min_scale = min_scale;
    params_.max_scale = max_scale;
  }
  float getMinScale() const { return params_.min_scale; }
  /** Only fits that keep `source_up` (source frame) within `max_degrees` of `target_up` (target
   * frame) are verified (default: any orientation). For upright objects: the best match is
   * then the best upright one, not a tilted one that a later check would discard. */
  void setUprightConstraint(const Eigen::Vector3f& source_up, const Eigen::Vector3f& target_up,
                            float max_degrees) {
    params_.source_up = source_up;
    params_.target_up = target_up;
    params_.max_tilt_degrees = max_degrees;
  }
  float getMaxScale() const { return params_.max_scale; }
  /** Seed of the basis sampling (target bases from seed, source bases from seed + 1); the
   * target's table for a seed is built once and kept (see above). */
  void setSeed(unsigned seed) { params_.seed = seed; }
  unsigned getSeed() const { return params_.seed; }
  // setMaxCorrespondenceDistance (Registration's) is the inlier distance in target units;
  // 0, the default here, means 1.5 x the target's median nearest-neighbour spacing.

  /** Source indices of the inliers of the final transformation. */
  const pcl::Indices& getInliers() const { return inliers_; }
  /** The (source, target) inlier pairs of the final transformation. */
  const std::vector<std::pair<int, int>>& getInlierPairs() const { return match_.inliers; }
  /** Scale of the final transformation. */
  float getFinalScale() const { return match_.scale; }
  /** The whole outcome of the last align(): votes, bases sampled and rejected, RMS. */
  const GeometricHashingMatch& getMatch() const { return match_; }
  /** The (source, target) inlier pairs of the final transformation as PCL correspondences. */
  const pcl::Correspondences& getCorrespondences() const { return *Base::correspondences_; }
  /** The target's hash table for the current seed (empty before an align() built it). */
  const GeometricHashTable& getHashTable() const;
  /** Hash tables built since construction: a new (target, seed, table parameters) builds one,
   * a seed seen before with the same target and parameters reuses it. */
  std::size_t getHashTableBuilds() const { return table_builds_; }
  /** Searches for the target's near-symmetries since construction (setSymmetryTurns): one per
   * target and settings, kept until setInputTarget; a second align() reuses them. */
  std::size_t getSymmetrySearches() const { return neighbours_.symmetrySearches(); }
  /** Why the last align() did not converge (empty if it did). */
  const std::string& getLastError() const { return error_; }

protected:
  void computeTransformation(PointCloudSource& output, const Matrix4& guess) override;

private:
  template <typename T, typename V>
  void setTableParameter(T& parameter, const V& value) {
    parameter = value;
    tables_.clear();
  }
  void dropTarget() {
    neighbours_tree_.reset();
    tables_.clear();
  }
  bool fail(const std::string& reason);
  /** The neighbours (over Registration's kd-tree) and the current seed's table. */
  const GeometricHashTable* prepareTarget();

  GeometricHashingParameters params_;
  FeatureVectors source_features_, target_features_;
  TargetNeighbours neighbours_;
  typename Base::KdTreePtr neighbours_tree_; ///< the tree neighbours_ searches (null: not built)
  std::map<unsigned, GeometricHashTable> tables_; ///< by seed
  std::size_t table_builds_ = 0;
  GeometricHashingMatch match_;
  pcl::Indices inliers_;
  std::string error_;
};

} // namespace ibs
} // namespace pcl

#ifdef PCL_NO_PRECOMPILE
#include <pcl/ibs/registration/impl/geometric_hashing.hpp>
#endif
