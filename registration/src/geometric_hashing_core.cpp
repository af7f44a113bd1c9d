#include <pcl/ibs/registration/geometric_hashing_core.h>
#include <pcl/ibs/registration/oriented_pair.h>
#include <pcl/ibs/registration/reverse_refinement.h>
#include <pcl/ibs/registration/similarity_scale.h>
#include <pcl/ibs/registration/transformation_change.h>
#include <pcl/kdtree/kdtree_flann.h>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <cmath>
#include <random>
#include <unordered_set>

namespace pcl {
namespace ibs {

namespace {

/** Squared feature distances, source rows x target columns (|a|^2 + |b|^2 - 2 a.b, clamped at
 * 0; invalid features infinitely far). */
Eigen::MatrixXf squaredFeatureDistances(const FeatureVectors& source, const FeatureVectors& target,
                                        std::size_t source_size, std::size_t target_size) {
  const int d = source.dimensions;
  const Eigen::Map<const Eigen::MatrixXf> a(source.values.data(), d,
                                            static_cast<Eigen::Index>(source_size));
  const Eigen::Map<const Eigen::MatrixXf> b(target.values.data(), d,
                                            static_cast<Eigen::Index>(target_size));
  Eigen::MatrixXf sqr = -2.f * (a.transpose() * b);
  sqr.colwise() += a.colwise().squaredNorm().transpose();
  sqr.rowwise() += b.colwise().squaredNorm();
  sqr = sqr.cwiseMax(0.f);
  for (std::size_t s = 0; s < source_size; ++s)
    if (!source.valid[s])
      sqr.row(static_cast<Eigen::Index>(s)).setConstant(std::numeric_limits<float>::infinity());
  for (std::size_t t = 0; t < target_size; ++t)
    if (!target.valid[t])
      sqr.col(static_cast<Eigen::Index>(t)).setConstant(std::numeric_limits<float>::infinity());
  return sqr;
}

/** The k-th smallest value of each row (column when `columns`) of m: the rank threshold. */
std::vector<float> kthSmallest(const Eigen::MatrixXf& m, int k, bool columns) {
  const Eigen::Index n = columns ? m.cols() : m.rows(), len = columns ? m.rows() : m.cols();
  std::vector<float> out(static_cast<std::size_t>(n), -1.f);
  if (len == 0)
    return out;
  const auto at = static_cast<std::size_t>(std::min<Eigen::Index>(k, len) - 1);
  std::vector<float> line(static_cast<std::size_t>(len));
  for (Eigen::Index i = 0; i < n; ++i) {
    for (Eigen::Index j = 0; j < len; ++j)
      line[static_cast<std::size_t>(j)] = columns ? m(j, i) : m(i, j);
    std::nth_element(line.begin(), line.begin() + at, line.end());
    out[static_cast<std::size_t>(i)] = line[at];
  }
  return out;
}

} // namespace

void FeatureCompatibility::build(const FeatureVectors& source, const FeatureVectors& target,
                                 float max_distance, std::size_t source_size,
                                 std::size_t target_size, int neighbours) {
  all_ = source.empty() && target.empty();
  target_size_ = target_size;
  compatible_.clear();
  any_.clear();
  nearest_.clear();
  if (all_)
    return;
  compatible_.assign(source_size * target_size, 0);
  any_.assign(source_size, 0);
  const float max_sqr = max_distance * max_distance;
  const Eigen::MatrixXf sqr = squaredFeatureDistances(source, target, source_size, target_size);
  std::vector<float> row_k, col_k;
  if (neighbours > 0) {
    row_k = kthSmallest(sqr, neighbours, false);
    col_k = kthSmallest(sqr, neighbours, true);
    nearest_.resize(source_size);
    std::vector<std::uint32_t> order(target_size);
    for (std::size_t s = 0; s < source_size; ++s) {
      for (std::size_t t = 0; t < target_size; ++t)
        order[t] = static_cast<std::uint32_t>(t);
      const auto n = std::min<std::size_t>(static_cast<std::size_t>(neighbours), target_size);
      const auto row = sqr.row(static_cast<Eigen::Index>(s));
      std::partial_sort(order.begin(), order.begin() + n, order.end(),
                        [&](std::uint32_t a, std::uint32_t b) { return row(a) < row(b); });
      for (std::size_t i = 0; i < n; ++i)
        if (std::isfinite(row(order[i])))
          nearest_[s].push_back(order[i]);
    }
  }
  for (std::size_t s = 0; s < source_size; ++s)
    for (std::size_t t = 0; t < target_size; ++t) {
      const float d = sqr(static_cast<Eigen::Index>(s), static_cast<Eigen::Index>(t));
      if (!(d <= max_sqr) || !std::isfinite(d))
        continue;
      if (neighbours > 0 && d > row_k[s] && d > col_k[t])
        continue;
      compatible_[s * target_size + t] = 1;
      any_[s] = 1;
    }
}

bool TargetNeighbours::build(const std::vector<Eigen::Vector3f>& points) {
  auto cloud = pcl::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
  auto tree_to_point = std::make_shared<std::vector<int>>();
  for (std::size_t i = 0; i < points.size(); ++i)
    if (points[i].allFinite()) {
      cloud->push_back(pcl::PointXYZ(points[i].x(), points[i].y(), points[i].z()));
      tree_to_point->push_back(static_cast<int>(i));
    }
  if (cloud->size() < 3)
    return false;
  auto tree = std::make_shared<pcl::KdTreeFLANN<pcl::PointXYZ>>();
  tree->setInputCloud(cloud);
  return build(points, [tree, tree_to_point](const Eigen::Vector3f& q, int k, pcl::Indices& nn,
                                             std::vector<float>& sqr) {
    const int found = tree->nearestKSearch(pcl::PointXYZ(q.x(), q.y(), q.z()), k, nn, sqr);
    for (auto& i : nn)
      i = (*tree_to_point)[i];
    return found;
  });
}

bool TargetNeighbours::build(const std::vector<Eigen::Vector3f>& points,
                             NearestTargetSearch search) {
  forgetSymmetries(); // they belong to the points being replaced
  points_ = points;
  search_ = std::move(search);
  std::vector<float> spacing;
  pcl::Indices nn;
  std::vector<float> sqr;
  for (const auto& p : points)
    if (p.allFinite() && search_(p, 2, nn, sqr) == 2)
      spacing.push_back(std::sqrt(sqr[1]));
  if (spacing.size() < 3)
    return false;
  std::nth_element(spacing.begin(), spacing.begin() + spacing.size() / 2, spacing.end());
  spacing_ = spacing[spacing.size() / 2];
  return true;
}

GeometricHashTable hashTarget(const std::vector<Eigen::Vector3f>& points,
                              const GeometricHashingParameters& params) {
  std::mt19937 rng(params.seed);
  auto bases = sampleLocalBases(
      points, [&](int i) { return points[i].allFinite(); }, params.basis_neighbours,
      params.max_target_bases, params.basis_shape, rng);
  GeometricHashTable table;
  table.build(points, std::move(bases), params.quantisation);
  return table;
}

int TargetNeighbours::nearestCompatible(const Eigen::Vector3f& q, std::size_t s,
                                        const FeatureCompatibility& compatible,
                                        float radius) const {
  pcl::Indices nn;
  std::vector<float> sqr;
  const int found = search_(q, kCompatibleNeighbours, nn, sqr);
  for (int i = 0; i < found && sqr[i] <= radius * radius; ++i)
    if (compatible(s, nn[i]))
      return nn[i];
  return -1;
}

int TargetNeighbours::nearest(const Eigen::Vector3f& q, float& sqr_distance) const {
  pcl::Indices nn;
  std::vector<float> sqr;
  if (!q.allFinite() || search_(q, 1, nn, sqr) < 1)
    return -1;
  sqr_distance = sqr[0];
  return nn[0];
}

namespace {

struct Candidate {
  int votes = 0;
  std::size_t source_basis = 0, target_basis = 0;
  bool seeded = false;                                 ///< target basis not in the table
  Eigen::Matrix4f start = Eigen::Matrix4f::Identity(); ///< when seeded: the basis pair's map
};

/** Keeps the `capacity` candidates with the most votes, sorted by votes, descending. */
void keepBest(std::vector<Candidate>& best, const Candidate& c, std::size_t capacity) {
  const auto at =
      std::upper_bound(best.begin(), best.end(), c,
                       [](const Candidate& a, const Candidate& b) { return a.votes > b.votes; });
  best.insert(at, c);
  if (best.size() > capacity)
    best.pop_back();
}

/** Which cells of a grid hold a target point: the seeded recognition's hash of the target in
 * its own frame (a point of a hashed basis frame, mapped back, votes where the target is). */
class Occupancy {
public:
  Occupancy(const std::vector<Eigen::Vector3f>& points, float cell) : cell_(cell) {
    for (const auto& p : points)
      if (p.allFinite())
        cells_.insert(keyOf(p));
  }
  /** A target point in the cell of q or, per axis, the adjacent one q is nearer to. */
  bool near(const Eigen::Vector3f& q) const { return occupiedNear(q, nullptr); }
  /** As near(q), also giving the key of the occupied cell found. */
  bool occupiedNear(const Eigen::Vector3f& q, std::uint64_t* found) const {
    std::array<std::array<std::int64_t, 2>, 3> c{};
    for (int axis = 0; axis < 3; ++axis) {
      const float at = q[axis] / cell_;
      const auto i = static_cast<std::int64_t>(std::floor(at));
      c[axis] = {{i, at - static_cast<float>(i) < 0.5f ? i - 1 : i + 1}};
    }
    for (int corner = 0; corner < 8; ++corner) {
      const std::uint64_t key =
          pack(c[0][corner >> 2 & 1], c[1][corner >> 1 & 1], c[2][corner & 1]);
      if (cells_.count(key)) {
        if (found)
          *found = key;
        return true;
      }
    }
    return false;
  }

private:
  static std::uint64_t pack(std::int64_t x, std::int64_t y, std::int64_t z) {
    constexpr std::int64_t offset = 1 << 20;
    return (static_cast<std::uint64_t>(x + offset) << 42) |
           (static_cast<std::uint64_t>(y + offset) << 21) | static_cast<std::uint64_t>(z + offset);
  }
  std::uint64_t keyOf(const Eigen::Vector3f& p) const {
    return pack(static_cast<std::int64_t>(std::floor(p.x() / cell_)),
                static_cast<std::int64_t>(std::floor(p.y() / cell_)),
                static_cast<std::int64_t>(std::floor(p.z() / cell_)));
  }
  float cell_;
  std::unordered_set<std::uint64_t> cells_;
};

/** A candidate of seeded recognition: source basis (or pair) s mapped by `start`, not voted yet. */
Candidate seededCandidate(std::size_t s, const Eigen::Matrix4f& start) {
  Candidate cand;
  cand.source_basis = s;
  cand.seeded = true;
  cand.start = start;
  return cand;
}

/// How far the scale of a seeded basis pair may fall outside the scale range: its vertices are
/// independent samples, a voxel or so off their twins.
constexpr float kBasisScaleSlack = 1.25f;

/** The similarity that takes frame `from` onto frame `to` (vertex i onto vertex i). */
Eigen::Matrix4f frameToFrame(const SimilarityBasis& from, const SimilarityBasis& to) {
  const float scale = to.scale / from.scale;
  const Eigen::Matrix3f r = to.rotation * from.rotation.transpose();
  Eigen::Matrix4f t = Eigen::Matrix4f::Identity();
  t.topLeftCorner<3, 3>() = scale * r;
  t.topRightCorner<3, 1>() = to.origin - scale * r * from.origin;
  return t;
}

/** Up to n usable source points spread over the whole source (every (size / n)-th), the same
 * for every basis pair. Points near the basis alone do not tell pairs apart (measured: wrong
 * pairs got 41-48 of 48 votes): any smooth patch of the target takes a small source patch onto
 * occupied cells; the whole source does not fit a wrong map. */
std::vector<int> spreadVoters(const std::vector<std::uint8_t>& usable, std::size_t n) {
  std::vector<int> voters;
  for (std::size_t p = 0; p < usable.size(); ++p)
    if (usable[p])
      voters.push_back(static_cast<int>(p));
  if (voters.size() > n) {
    const std::size_t all = voters.size();
    for (std::size_t i = 0; i < n; ++i)
      voters[i] = voters[i * all / n];
    voters.resize(n);
  }
  return voters;
}

/** How many voters the map puts near a target point. */
int occupancyVotes(const Occupancy& occupancy, const Eigen::Matrix4f& map,
                   const std::vector<Eigen::Vector3f>& source, const std::vector<int>& voters) {
  const Eigen::Matrix3f m = map.topLeftCorner<3, 3>();
  const Eigen::Vector3f t = map.topRightCorner<3, 1>();
  int votes = 0;
  for (const int p : voters)
    votes += occupancy.near(m * source[p] + t);
  return votes;
}

/** When distance > 0: hypotheses that take `centre` (the source's) within `distance` of each
 * other, with a rotation and a scale alike, are one (GeometricHashingParameters::distinct_poses).
 */
struct DistinctPoses {
  Eigen::Vector3f centre = Eigen::Vector3f::Zero();
  float distance = 0.f;
};

/** Whether two maps put the source about the same place: they take `centre` within `distance`
 * of each other and differ by at most `max_degrees` of rotation and 5 % of scale. */
bool samePose(const Eigen::Matrix4f& a, const Eigen::Matrix4f& b, const Eigen::Vector3f& centre,
              float distance, float max_degrees) {
  const float sa = similarityScale(a), sb = similarityScale(b);
  if (!(std::abs(sa / sb - 1.f) <= 0.05f))
    return false;
  const Eigen::Vector3f ca = a.topLeftCorner<3, 3>() * centre + a.topRightCorner<3, 1>(),
                        cb = b.topLeftCorner<3, 3>() * centre + b.topRightCorner<3, 1>();
  if ((ca - cb).norm() > distance)
    return false;
  const Eigen::Matrix3f r =
      (a.topLeftCorner<3, 3>() / sa) * (b.topLeftCorner<3, 3>() / sb).transpose();
  const float cosine = std::clamp(0.5f * (r.trace() - 1.f), -1.f, 1.f);
  return std::acos(cosine) <= max_degrees * static_cast<float>(M_PI / 180.0);
}

/** Drops, from a list sorted best first, every candidate whose map is the same pose (samePose)
 * as a better one's, then keeps the best `keep`: the verified hypotheses are distinct poses. */
void keepDistinctPoses(std::vector<Candidate>& best, const Eigen::Vector3f& centre, float distance,
                       std::size_t keep) {
  std::vector<Candidate> distinct;
  for (const Candidate& c : best) {
    if (distinct.size() >= keep)
      break;
    if (std::none_of(distinct.begin(), distinct.end(), [&](const Candidate& d) {
          return samePose(c.start, d.start, centre, distance, 10.f);
        }))
      distinct.push_back(c);
  }
  best = std::move(distinct);
}

/** Second round, on the shortlist: votes are the distinct occupied cells that all usable source
 * points reach. A map that shrinks the source lands its points on a few cells (a small source
 * patch fits anywhere); the voters of the first round are too sparse to tell. Keeps the best
 * `keep`. */
void rankByCoverage(std::vector<Candidate>& best, const Occupancy& occupancy,
                    const std::vector<Eigen::Vector3f>& source,
                    const std::vector<std::uint8_t>& usable, std::size_t keep,
                    const DistinctPoses& distinct) {
  std::vector<std::uint64_t> reached;
  for (Candidate& cand : best) {
    reached.clear();
    const Eigen::Matrix3f m = cand.start.topLeftCorner<3, 3>();
    const Eigen::Vector3f t = cand.start.topRightCorner<3, 1>();
    std::uint64_t key;
    for (std::size_t p = 0; p < source.size(); ++p)
      if (usable[p] && occupancy.occupiedNear(m * source[p] + t, &key))
        reached.push_back(key);
    std::sort(reached.begin(), reached.end());
    cand.votes = static_cast<int>(std::unique(reached.begin(), reached.end()) - reached.begin());
  }
  std::stable_sort(best.begin(), best.end(),
                   [](const Candidate& a, const Candidate& b) { return a.votes > b.votes; });
  if (distinct.distance > 0.f)
    keepDistinctPoses(best, distinct.centre, distinct.distance, keep);
  else if (best.size() > keep)
    best.resize(keep);
}

/** The k nearest target features of source point s (at most k of nearestTargets). */
std::vector<std::uint32_t> featureCandidates(const FeatureCompatibility& compatible, int s, int k) {
  const auto& all = compatible.nearestTargets(s);
  return std::vector<std::uint32_t>(
      all.begin(), all.begin() + std::min<std::size_t>(all.size(), static_cast<std::size_t>(k)));
}

/**
 * Seeded recognition (GeometricHashingParameters::seeded_candidates): for each source basis,
 * the triangles of its vertices' nearest target features (vertex i among the candidates of
 * vertex i) of the same shape and a plausible scale, each hashed on the spot: its votes are the
 * voters that the basis pair's map puts on the target's occupancy grid. Keeps the best-voted
 * basis pairs, as the table's recognition does.
 */
std::vector<Candidate>
seededCandidates(const TargetNeighbours& target, const std::vector<SimilarityBasis>& source_bases,
                 const std::vector<Eigen::Vector3f>& source,
                 const std::vector<std::uint8_t>& usable, const FeatureCompatibility& compatible,
                 const GeometricHashingParameters& params, const Occupancy& occupancy,
                 const DistinctPoses& distinct, std::size_t& rejected) {
  const auto& tp = target.points();
  const std::size_t shortlist = 4 * params.verified_candidates; // of the first round of votes
  std::vector<Candidate> best;
  const std::vector<int> voters = spreadVoters(usable, params.seeded_voters);
  for (std::size_t s = 0; s < source_bases.size(); ++s) {
    const SimilarityBasis& sb = source_bases[s];
    const int k = params.seeded_candidates;
    const auto c0 = featureCandidates(compatible, sb.vertices[0], k),
               c1 = featureCandidates(compatible, sb.vertices[1], k),
               c2 = featureCandidates(compatible, sb.vertices[2], k);
    bool any = false;
    for (const auto a : c0)
      for (const auto b : c1)
        for (const auto c : c2) {
          if (a == b || b == c || a == c)
            continue;
          // The target triangle in the source basis's vertex order: a noisy twin may order its
          // own sides differently.
          const SimilarityBasis tb = orderedSimilarityBasis(
              static_cast<int>(a), static_cast<int>(b), static_cast<int>(c), tp[a], tp[b], tp[c]);
          if (!tb.shape.allFinite() ||
              (sb.shape - tb.shape).cwiseAbs().maxCoeff() > params.shape_tolerance)
            continue;
          // The basis pair's scale, within the range widened by its noise (the refined fit is
          // checked against the range itself).
          const float scale = tb.scale / sb.scale;
          if (!(scale >= params.min_scale / kBasisScaleSlack &&
                scale <= params.max_scale * kBasisScaleSlack))
            continue;
          any = true;
          Candidate cand = seededCandidate(s, frameToFrame(sb, tb));
          cand.votes = occupancyVotes(occupancy, cand.start, source, voters);
          if (best.size() < shortlist || cand.votes > best.back().votes)
            keepBest(best, cand, shortlist);
        }
    rejected += !any;
  }
  rankByCoverage(best, occupancy, source, usable, params.verified_candidates, distinct);
  return best;
}

/**
 * Recognition from oriented pairs (GeometricHashingParameters::oriented_pairs): for each source
 * pair, the pairs of its two points' nearest target features whose angles (OrientedPair) agree
 * and whose length gives a scale near the range; voted and ranked as seededCandidates does.
 */
std::vector<Candidate> orientedPairCandidates(
    const TargetNeighbours& target, const std::vector<OrientedPair>& pairs,
    const std::vector<Eigen::Vector3f>& source, const std::vector<std::uint8_t>& usable,
    const FeatureCompatibility& compatible, const GeometricHashingParameters& params,
    const Occupancy& occupancy, const DistinctPoses& distinct, std::size_t& rejected) {
  const auto& tp = target.points();
  const auto& tn = target.normals();
  const std::vector<int> voters = spreadVoters(usable, params.seeded_voters);
  std::vector<std::uint32_t> every_target;
  if (params.pair_partner_by_distance)
    for (std::size_t t = 0; t < tp.size(); ++t)
      if (tp[t].allFinite() && tn[t].allFinite())
        every_target.push_back(static_cast<std::uint32_t>(t));
  const std::vector<int> first_voters(voters.begin(), voters.begin() + voters.size() / 4),
      other_voters(voters.begin() + voters.size() / 4, voters.end());
  const std::size_t shortlist = 4 * params.verified_candidates;
  std::vector<Candidate> best;
  for (std::size_t s = 0; s < pairs.size(); ++s) {
    const OrientedPair& sp = pairs[s];
    const int k = params.seeded_candidates;
    const auto c0 = featureCandidates(compatible, sp.first, k);
    const auto by_features = params.pair_partner_by_distance
                                 ? std::vector<std::uint32_t>()
                                 : featureCandidates(compatible, sp.second, k);
    const auto& c1 = params.pair_partner_by_distance ? every_target : by_features;
    // The partner's distance from the first point's twin: the pair's length at a scale of the
    // range, give or take the sampling's error in each point.
    const float shortest = params.min_scale * sp.length / kBasisScaleSlack,
                longest = params.max_scale * sp.length * kBasisScaleSlack;
    bool any = false;
    for (const auto a : c0)
      for (const auto b : c1) {
        if (a == b)
          continue;
        const float length = (tp[b] - tp[a]).squaredNorm();
        if (!(length >= shortest * shortest && length <= longest * longest))
          continue;
        // The normals' signs the target pair is tried with: as given, or (unsigned normals)
        // each reversed too; the angles keep only the combinations the source pair's match.
        for (int signs = 0; signs < (params.pair_unsigned_normals ? 4 : 1); ++signs) {
          const float sa = signs & 1 ? -1.f : 1.f, sb = signs & 2 ? -1.f : 1.f;
          OrientedPair tpair;
          if (!makeOrientedPair(static_cast<int>(a), static_cast<int>(b), tp[a], sa * tn[a], tp[b],
                                sb * tn[b], tpair) ||
              !similarPairs(sp, tpair, params.pair_cosine_tolerance))
            continue;
          any = true;
          Candidate cand = seededCandidate(s, pairToPair(sp, tpair));
          // Votes in two stages: a quarter of the voters first, the rest only for a pair that
          // may still reach the shortlist (most pairs found by distance are wrong).
          const int need = best.size() < shortlist ? 0 : best.back().votes;
          cand.votes = occupancyVotes(occupancy, cand.start, source, first_voters);
          if (4 * cand.votes < need)
            continue;
          cand.votes += occupancyVotes(occupancy, cand.start, source, other_voters);
          if (best.size() < shortlist || cand.votes > best.back().votes)
            keepBest(best, cand, shortlist);
        }
      }
    rejected += !any;
  }
  rankByCoverage(best, occupancy, source, usable, params.verified_candidates, distinct);
  return best;
}

Eigen::Matrix4f similarityOf(const std::vector<Eigen::Vector3f>& source,
                             const std::vector<Eigen::Vector3f>& target,
                             const std::vector<std::pair<int, int>>& pairs) {
  Eigen::Matrix3Xf from(3, pairs.size()), to(3, pairs.size());
  for (std::size_t i = 0; i < pairs.size(); ++i) {
    from.col(i) = source[pairs[i].first];
    to.col(i) = target[pairs[i].second];
  }
  return Eigen::umeyama(from, to, true);
}

Eigen::Vector3f apply(const Eigen::Matrix4f& t, const Eigen::Vector3f& p) {
  return t.topLeftCorner<3, 3>() * p + t.topRightCorner<3, 1>();
}

/** Pairs (source point, target point) the hash table gives for one basis pair: each source
 * point with the compatible target point of the same bin closest in frame coordinates. */
std::vector<std::pair<int, int>>
hashedPairs(const TargetNeighbours& target, const GeometricHashTable& table,
            const std::vector<Eigen::Vector3f>& source, const std::vector<std::uint8_t>& usable,
            const FeatureCompatibility& compatible, const SimilarityBasis& sb, std::size_t t) {
  const SimilarityBasis& tb = table.bases()[t];
  std::vector<std::pair<int, int>> pairs;
  for (int v = 0; v < 3; ++v)
    pairs.push_back({sb.vertices[v], tb.vertices[v]});
  for (std::size_t p = 0; p < source.size(); ++p) {
    std::uint64_t key;
    const Eigen::Vector3f c = sb.toFrame(source[p]);
    if (!usable[p] || !table.key(c, key))
      continue;
    int best = -1;
    float best_sqr = std::numeric_limits<float>::infinity();
    for (auto [e, end] = table.bin(key); e != end; ++e)
      if (e->basis == t && compatible(p, e->point)) {
        const float d = (tb.toFrame(target.points()[e->point]) - c).squaredNorm();
        if (d < best_sqr) {
          best_sqr = d;
          best = static_cast<int>(e->point);
        }
      }
    if (best >= 0)
      pairs.push_back({static_cast<int>(p), best});
  }
  return pairs;
}

/** How many distinct target points the pairs reach. */
std::size_t coveredTargets(const std::vector<std::pair<int, int>>& pairs) {
  std::vector<int> targets;
  targets.reserve(pairs.size());
  for (const auto& pair : pairs)
    targets.push_back(pair.second);
  std::sort(targets.begin(), targets.end());
  return static_cast<std::size_t>(std::unique(targets.begin(), targets.end()) - targets.begin());
}

float rmsOf(const std::vector<Eigen::Vector3f>& source, const std::vector<Eigen::Vector3f>& target,
            const std::vector<std::pair<int, int>>& pairs, const Eigen::Matrix4f& t) {
  double sum = 0.;
  for (const auto& [s, q] : pairs)
    sum += (apply(t, source[s]) - target[q]).squaredNorm();
  return pairs.empty() ? 0.f : static_cast<float>(std::sqrt(sum / pairs.size()));
}

/** The half turns about the three principal axes of the finite points through their centroid
 * (none if fewer than 3 are finite). */
std::vector<Eigen::Matrix4f>
halfTurnsAboutPrincipalAxes(const std::vector<Eigen::Vector3f>& points) {
  Eigen::Vector3f centroid = Eigen::Vector3f::Zero();
  std::size_t n = 0;
  for (const auto& p : points)
    if (p.allFinite()) {
      centroid += p;
      ++n;
    }
  if (n < 3)
    return {};
  centroid /= static_cast<float>(n);
  Eigen::Matrix3f covariance = Eigen::Matrix3f::Zero();
  for (const auto& p : points)
    if (p.allFinite())
      covariance += (p - centroid) * (p - centroid).transpose();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3f> axes(covariance);
  std::vector<Eigen::Matrix4f> turns;
  for (int i = 0; i < 3; ++i) {
    const Eigen::Vector3f a = axes.eigenvectors().col(i).normalized();
    const Eigen::Matrix3f r = 2.f * a * a.transpose() - Eigen::Matrix3f::Identity(); // by pi
    Eigen::Matrix4f turn = Eigen::Matrix4f::Identity();
    turn.topLeftCorner<3, 3>() = r;
    turn.topRightCorner<3, 1>() = centroid - r * centroid;
    turns.push_back(turn);
  }
  return turns;
}

} // namespace

namespace {

/** TargetNeighbours::nearSymmetries without the keeping: ranked by the target points reached. */
std::vector<Eigen::Matrix4f> searchNearSymmetries(const TargetNeighbours& target, std::size_t k,
                                                  float inlier_distance,
                                                  const GeometricHashingParameters& params) {
  std::vector<Eigen::Vector3f> sample;
  Eigen::Vector3f centroid = Eigen::Vector3f::Zero();
  std::size_t finite = 0;
  for (std::size_t i = 0; i < target.points().size(); ++i)
    if (target.points()[i].allFinite()) {
      centroid += target.points()[i];
      if (finite++ % 4 == 0)
        sample.push_back(target.points()[i]);
    }
  if (sample.size() < 3)
    return {};
  centroid /= static_cast<float>(finite);
  const std::vector<std::uint8_t> usable(sample.size(), 1);
  const FeatureCompatibility any_feature;
  std::vector<std::pair<std::size_t, Eigen::Matrix4f>> found;
  constexpr int n = 32;
  for (int d = 0; d < n; ++d) { // Fibonacci points on the upper hemisphere
    const float z = (d + 0.5f) / n, r = std::sqrt(1.f - z * z);
    const float phi = d * 2.39996323f;
    const Eigen::Vector3f a(r * std::cos(phi), r * std::sin(phi), z);
    const Eigen::Matrix3f turn = 2.f * a * a.transpose() - Eigen::Matrix3f::Identity();
    Eigen::Matrix4f start = Eigen::Matrix4f::Identity();
    start.topLeftCorner<3, 3>() = turn;
    start.topRightCorner<3, 1>() = centroid - turn * centroid;
    const auto refined = refineSimilarity(
        target, sample, usable, any_feature, start, inlier_distance, params.refinement_iterations,
        params.transformation_epsilon, params.transformation_rotation_epsilon);
    const Eigen::Matrix3f rot = refined.transform.topLeftCorner<3, 3>() /
                                std::max(1e-6f, similarityScale(refined.transform));
    const float cosine = std::clamp((rot.trace() - 1.f) / 2.f, -1.f, 1.f);
    if (!refined.transform.allFinite() ||
        std::acos(cosine) < 30.f * static_cast<float>(M_PI) / 180.f)
      continue;
    found.emplace_back(coveredTargets(refined.inliers), refined.transform);
  }
  std::stable_sort(found.begin(), found.end(),
                   [](const auto& x, const auto& y) { return x.first > y.first; });
  std::vector<Eigen::Matrix4f> kept;
  for (const auto& [score, t] : found) {
    if (kept.size() >= k)
      break;
    bool distinct = true;
    for (const auto& u : kept) {
      const Eigen::Matrix3f delta = t.topLeftCorner<3, 3>() * u.topLeftCorner<3, 3>().transpose() /
                                    (similarityScale(t) * similarityScale(u));
      const float cosine = std::clamp((delta.trace() - 1.f) / 2.f, -1.f, 1.f);
      distinct = distinct && std::acos(cosine) > 10.f * static_cast<float>(M_PI) / 180.f;
    }
    if (distinct)
      kept.push_back(t);
  }
  return kept;
}

} // namespace

const std::vector<Eigen::Matrix4f>&
TargetNeighbours::nearSymmetries(std::size_t k, float inlier_distance,
                                 const GeometricHashingParameters& params) const {
  const bool same = symmetries_ && symmetries_->k == k &&
                    symmetries_->inlier_distance == inlier_distance &&
                    symmetries_->iterations == params.refinement_iterations &&
                    symmetries_->epsilon == params.transformation_epsilon &&
                    symmetries_->rotation_epsilon == params.transformation_rotation_epsilon;
  if (!same) {
    symmetries_ = Symmetries{k,
                             inlier_distance,
                             params.refinement_iterations,
                             params.transformation_epsilon,
                             params.transformation_rotation_epsilon,
                             searchNearSymmetries(*this, k, inlier_distance, params)};
    ++symmetry_searches_;
  }
  return symmetries_->turns;
}

void TargetNeighbours::forgetSymmetries() {
  symmetries_.reset();
}

std::vector<std::pair<int, int>> nearestCompatiblePairs(const TargetNeighbours& target,
                                                        const std::vector<Eigen::Vector3f>& source,
                                                        const std::vector<std::uint8_t>& usable,
                                                        const FeatureCompatibility& compatible,
                                                        const Eigen::Matrix4f& t, float radius) {
  std::vector<std::pair<int, int>> pairs;
  for (std::size_t p = 0; p < source.size(); ++p)
    if (usable[p]) {
      const int q = target.nearestCompatible(apply(t, source[p]), p, compatible, radius);
      if (q >= 0)
        pairs.push_back({static_cast<int>(p), q});
    }
  return pairs;
}

RefinedSimilarity
refineSimilarity(const TargetNeighbours& target, const std::vector<Eigen::Vector3f>& source,
                 const std::vector<std::uint8_t>& usable, const FeatureCompatibility& compatible,
                 const Eigen::Matrix4f& start, float inlier_distance, int iterations,
                 double transformation_epsilon, double rotation_epsilon) {
  Eigen::Matrix4f t = start;
  for (int k = 0; k < iterations; ++k) {
    const float radius = inlier_distance * std::max(1.f, 4.f - k);
    const auto near = nearestCompatiblePairs(target, source, usable, compatible, t, radius);
    if (near.size() < 3)
      break;
    const Eigen::Matrix4f next = similarityOf(source, target.points(), near);
    if (!next.allFinite())
      break;
    const bool settled =
        radius == inlier_distance &&
        ((next - t).norm() < 1e-6f * (1.f + t.norm()) ||
         smallTransformationChange(next * t.inverse(), transformation_epsilon, rotation_epsilon));
    t = next;
    if (settled)
      break;
  }
  RefinedSimilarity refined;
  refined.transform = t;
  refined.inliers = nearestCompatiblePairs(target, source, usable, compatible, t, inlier_distance);
  refined.inlier_rms = rmsOf(source, target.points(), refined.inliers, t);
  return refined;
}

GeometricHashingMatch matchGeometricHashing(const TargetNeighbours& target,
                                            const GeometricHashTable& table,
                                            const std::vector<Eigen::Vector3f>& source,
                                            const FeatureCompatibility& compatible,
                                            const GeometricHashingParameters& params,
                                            const Eigen::Matrix4f* guess,
                                            const std::vector<Eigen::Vector3f>* source_normals) {
  GeometricHashingMatch match;
  if (params.oriented_pairs && params.seeded_candidates > 0 &&
      (!source_normals || source_normals->size() != source.size() ||
       target.normals().size() != target.points().size())) {
    match.error = "oriented pairs need a normal per source and per target point";
    return match;
  }
  std::vector<std::uint8_t> usable(source.size());
  std::size_t n_usable = 0;
  for (std::size_t p = 0; p < source.size(); ++p)
    n_usable += usable[p] = source[p].allFinite() && compatible.any(p);
  if (n_usable < 3 || n_usable < params.min_feature_match_fraction * source.size()) {
    match.error = "feature similarity too low: " + std::to_string(n_usable) + " of " +
                  std::to_string(source.size()) + " source points have a compatible target feature";
    return match;
  }

  // Recognition (fig. G.2): vote with each sampled source basis for the target bases of the
  // same shape whose vertices' features are compatible with its own.
  const bool pairs = params.oriented_pairs && params.seeded_candidates > 0;
  std::mt19937 rng(params.seed + 1);
  const auto source_bases =
      pairs ? std::vector<SimilarityBasis>()
            : sampleLocalBases(
                  source, [&](int i) { return usable[i] != 0; }, params.basis_neighbours,
                  params.max_source_bases, params.basis_shape, rng);
  match.source_bases = source_bases.size();
  std::vector<int> votes(table.bases().size(), 0);
  std::vector<std::uint32_t> stamp(table.bases().size(), 0);
  std::vector<std::uint32_t> admissible;
  const float inlier_distance =
      params.inlier_distance > 0.f ? params.inlier_distance : 1.5f * target.medianSpacing();
  std::vector<Candidate> best; // sorted by votes, descending
  if (params.seeded_candidates > 0) {
    // Cells of inlier_distance / sqrt(2): with the 8 nearest cells looked up, a voter counts
    // when a target point is within about the inlier distance of where the pair's map puts it.
    const Occupancy occupancy(target.points(), inlier_distance / std::sqrt(2.f));
    DistinctPoses distinct;
    if (params.distinct_poses) {
      for (std::size_t p = 0; p < source.size(); ++p)
        if (usable[p])
          distinct.centre += source[p];
      distinct.centre /= static_cast<float>(n_usable);
      // In target units: two inlier distances, about two of the target's voxels.
      distinct.distance = 2.f * inlier_distance;
    }
    if (pairs) {
      const auto source_pairs = sampleOrientedPairs(
          source, source_normals ? *source_normals : std::vector<Eigen::Vector3f>(), usable,
          params.basis_neighbours, params.max_source_bases, rng);
      match.source_bases = source_pairs.size();
      best = orientedPairCandidates(target, source_pairs, source, usable, compatible, params,
                                    occupancy, distinct, match.rejected_bases);
    } else {
      best = seededCandidates(target, source_bases, source, usable, compatible, params, occupancy,
                              distinct, match.rejected_bases);
    }
  }
  for (std::size_t s = 0; s < source_bases.size() && params.seeded_candidates <= 0; ++s) {
    const SimilarityBasis& sb = source_bases[s];
    const auto id = static_cast<std::uint32_t>(s + 1);
    admissible.clear();
    for (std::size_t t = 0; t < table.bases().size(); ++t) {
      const SimilarityBasis& tb = table.bases()[t];
      if ((sb.shape - tb.shape).cwiseAbs().maxCoeff() <= params.shape_tolerance &&
          compatible(sb.vertices[0], tb.vertices[0]) &&
          compatible(sb.vertices[1], tb.vertices[1]) &&
          compatible(sb.vertices[2], tb.vertices[2])) {
        stamp[t] = id;
        admissible.push_back(static_cast<std::uint32_t>(t));
      }
    }
    if (admissible.empty()) { // early rejection of this basis
      ++match.rejected_bases;
      continue;
    }
    for (std::size_t p = 0; p < source.size(); ++p) {
      const auto& v = sb.vertices;
      std::uint64_t key;
      if (!usable[p] || static_cast<int>(p) == v[0] || static_cast<int>(p) == v[1] ||
          static_cast<int>(p) == v[2] || !table.key(sb.toFrame(source[p]), key))
        continue;
      for (auto [e, end] = table.bin(key); e != end; ++e)
        if (stamp[e->basis] == id && compatible(p, e->point))
          ++votes[e->basis];
    }
    Candidate c;
    c.source_basis = s;
    for (const auto t : admissible) {
      if (votes[t] > c.votes) {
        c.votes = votes[t];
        c.target_basis = t;
      }
      votes[t] = 0;
    }
    if (c.votes == 0)
      continue;
    keepBest(best, c, params.verified_candidates);
  }
  if (best.empty() && !guess) {
    match.error = "no basis pair received a vote (" + std::to_string(source_bases.size()) +
                  " source bases, " + std::to_string(match.rejected_bases) +
                  " without a compatible target basis)";
    return match;
  }

  // Verification: each start (the guess first, as SAC-IA scores it, then the least-squares
  // similarity of each best-voted basis pair's hashed pairs) refined on nearest compatible
  // neighbours with a shrinking radius, scored by its inliers.
  match.inlier_distance = inlier_distance;
  const FeatureCompatibility any_feature; // every pair: verification by geometry alone
  const FeatureCompatibility& verifying =
      params.feature_gated_verification ? compatible : any_feature;
  std::size_t best_score = 0;
  std::vector<std::pair<std::size_t, Eigen::Matrix4f>> fits; // (score, fit) of each accepted
  // A fit within the scale range and the tilt limit.
  const auto allowedFit = [&](const Eigen::Matrix4f& fit) {
    const float fitted_scale = similarityScale(fit);
    if (!(fitted_scale >= params.min_scale && fitted_scale <= params.max_scale))
      return false;
    if (params.source_up.norm() > 0.f && params.target_up.norm() > 0.f) {
      const Eigen::Vector3f turned = (fit.topLeftCorner<3, 3>() * params.source_up).normalized();
      const float cosine = turned.dot(params.target_up.normalized());
      if (cosine < std::cos(params.max_tilt_degrees * static_cast<float>(M_PI / 180.0)))
        return false;
    }
    return true;
  };
  const auto verify = [&](const Eigen::Matrix4f& start, int votes) {
    if (!start.allFinite())
      return;
    auto refined = refineSimilarity(target, source, usable, verifying, start, inlier_distance,
                                    params.refinement_iterations, params.transformation_epsilon,
                                    params.transformation_rotation_epsilon);
    if (!allowedFit(refined.transform))
      return;
    const std::size_t score =
        params.coverage_score ? coveredTargets(refined.inliers) : refined.inliers.size();
    fits.emplace_back(score, refined.transform);
    if (score > best_score || (score == best_score && refined.inlier_rms < match.inlier_rms)) {
      best_score = score;
      match.transform = refined.transform;
      match.inliers = std::move(refined.inliers);
      match.inlier_rms = refined.inlier_rms;
      match.votes = votes;
      match.from_guess = votes < 0;
    }
  };
  if (guess)
    verify(*guess, -1);
  for (const Candidate& c : best)
    verify(c.seeded ? c.start
                    : similarityOf(source, target.points(),
                                   hashedPairs(target, table, source, usable, compatible,
                                               source_bases[c.source_basis], c.target_basis)),
           c.votes);
  if (params.turned_fits > 0 && !fits.empty()) {
    std::stable_sort(fits.begin(), fits.end(),
                     [](const auto& a, const auto& b) { return a.first > b.first; });
    fits.resize(std::min(fits.size(), params.turned_fits));
    const auto tried = fits; // verify() appends to fits
    const auto turns = halfTurnsAboutPrincipalAxes(target.points());
    for (const auto& fit : tried)
      for (const Eigen::Matrix4f& turn : turns)
        verify(turn * fit.second, match.from_guess ? -1 : match.votes);
    if (params.symmetry_turns > 0) {
      for (const Eigen::Matrix4f& turn :
           target.nearSymmetries(params.symmetry_turns, inlier_distance, params))
        for (const auto& fit : tried)
          verify(turn * fit.second, match.from_guess ? -1 : match.votes);
    }
  }
  if (params.reverse_refinement_iterations > 0 && !match.inliers.empty()) {
    auto polished =
        refineSimilarityReverse(target, source, usable, verifying, match.transform, inlier_distance,
                                params.reverse_refinement_iterations, params.transformation_epsilon,
                                params.transformation_rotation_epsilon);
    if (allowedFit(polished.transform) && !polished.inliers.empty()) {
      match.transform = polished.transform;
      match.inliers = std::move(polished.inliers);
      match.inlier_rms = polished.inlier_rms;
    }
  }
  if (match.from_guess)
    match.votes = 0;
  match.scale = similarityScale(match.transform);
  if (match.inliers.empty()) {
    match.error = "none of the best-voted basis pairs refined to a match with inliers (within "
                  "the scale range and the tilt limit)";
    return match;
  }
  const auto needed = std::max<std::size_t>(
      3, static_cast<std::size_t>(std::ceil(params.min_inlier_fraction * n_usable)));
  match.found = match.inliers.size() >= needed;
  if (!match.found)
    match.error = "best match has " + std::to_string(match.inliers.size()) + " inliers, " +
                  std::to_string(needed) + " needed";
  return match;
}

} // namespace ibs
} // namespace pcl
