// Keyframes by the farthest-point strategy on d_multi (thesis 5.4.1): on correspondence vectors
// along a line, whose distances are known by hand; on a clip that repeats a few poses (one
// keyframe per pose); the rule's guarantees on random vectors; on a real CMU clip, more keyframes
// as the threshold shrinks.
#include "motion_fixtures.h"

#include <pcl/ibs/motion/keyframes.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

namespace {

using namespace pcl::ibs;

const std::size_t kSizes[kBodyLevels] = {2, 6, 14, 28, 38};

/** All the weight on region \a region % n_r of each level. */
CorrespondenceVectors oneHot(std::size_t region) {
  CorrespondenceVectors v;
  for (int level = 0; level < kBodyLevels; ++level) {
    v.level[level] = Eigen::VectorXd::Zero(kSizes[level]);
    v.level[level][region % kSizes[level]] = 1.0;
  }
  return v;
}

/** (1 - t) a + t b. */
CorrespondenceVectors blend(const CorrespondenceVectors& a, const CorrespondenceVectors& b,
                            double t) {
  CorrespondenceVectors v;
  for (int level = 0; level < kBodyLevels; ++level)
    v.level[level] = (1.0 - t) * a.level[level] + t * b.level[level];
  return v;
}

/** d_multi of two one-hot vectors on different regions at every level: sqrt(2) sum w_r / n_r. */
double oneHotDistance() {
  double d = 0.0;
  for (int level = 0; level < kBodyLevels; ++level)
    d += std::pow(0.5, level + 1) / kSizes[level] * std::sqrt(2.0);
  return d;
}

// Frames on the segment from a to b: d_multi(V(s), V(t)) = |s - t| d(a, b) (the norms are of
// scaled differences), d(a, b) = 0.4294 (one-hot on regions 0 and 1). So keyframes are those of
// points on a line, by hand. t = 0.5, 0, 0.25, 1, 0.75, 0.6:
// threshold 0.15: the pair (t=0, t=1) at d, then t=0.5 at 0.5 d = 0.215; t=0.25 and 0.75 are then
// 0.25 d = 0.107 from a keyframe: stop. Threshold 0.1: those two join (t=0.25 first, the earlier
// of a tie), t=0.6 is then 0.1 d = 0.043 from t=0.5.
TEST(Keyframes, PointsOnALineByHand) {
  const double d = oneHotDistance();
  ASSERT_NEAR(d, 0.4294, 1e-4);
  const CorrespondenceVectors a = oneHot(0), b = oneHot(1);
  ASSERT_NEAR(multiresolutionDistance(a, b), d, 1e-12);
  std::vector<CorrespondenceVectors> frames;
  for (double t : {0.5, 0.0, 0.25, 1.0, 0.75, 0.6})
    frames.push_back(blend(a, b, t));

  KeyframeSelection k = selectKeyframes(frames); // the thesis's 0.15
  EXPECT_EQ(k.chosen, (std::vector<std::size_t>{1, 3, 0}));
  EXPECT_EQ(k.indices, (std::vector<std::size_t>{0, 1, 3}));
  ASSERT_EQ(k.distance.size(), 3u);
  EXPECT_NEAR(k.distance[0], d, 1e-12);
  EXPECT_NEAR(k.distance[1], d, 1e-12);
  EXPECT_NEAR(k.distance[2], 0.5 * d, 1e-12);
  EXPECT_NEAR(k.coverage, 0.25 * d, 1e-12);

  KeyframeParameters finer;
  finer.threshold = 0.1;
  k = selectKeyframes(frames, finer);
  EXPECT_EQ(k.chosen, (std::vector<std::size_t>{1, 3, 0, 2, 4}));
  EXPECT_EQ(k.indices, (std::vector<std::size_t>{0, 1, 2, 3, 4}));
  EXPECT_NEAR(k.distance[3], 0.25 * d, 1e-12);
  EXPECT_NEAR(k.distance[4], 0.25 * d, 1e-12);
  EXPECT_NEAR(k.coverage, 0.1 * d, 1e-12);

  // No pair farther apart than the threshold: one keyframe, the earlier of the farthest pair.
  KeyframeParameters coarse;
  coarse.threshold = 0.5;
  k = selectKeyframes(frames, coarse);
  EXPECT_EQ(k.indices, (std::vector<std::size_t>{1}));
  EXPECT_NEAR(k.distance[0], d, 1e-12);
  EXPECT_NEAR(k.coverage, d, 1e-12);
  // The threshold is strict: at exactly d the pair is not taken.
  coarse.threshold = multiresolutionDistance(frames[1], frames[3]);
  EXPECT_EQ(selectKeyframes(frames, coarse).indices.size(), 1u);

  // keep_pair (the thesis's wording): the ends of the segment, t = 0 and t = 1, are keyframes at
  // any threshold; the later ones still need it: at 0.5 none (t = 0.5 is 0.5 d = 0.215 from an
  // end), at 0.15 the same three as without the option (the pair passed it anyway).
  coarse.threshold = 0.5;
  coarse.keep_pair = true;
  k = selectKeyframes(frames, coarse);
  EXPECT_EQ(k.indices, (std::vector<std::size_t>{1, 3}));
  EXPECT_NEAR(k.coverage, 0.5 * d, 1e-12);
  KeyframeParameters pair;
  pair.keep_pair = true;
  EXPECT_EQ(selectKeyframes(frames, pair).indices, (std::vector<std::size_t>{0, 1, 3}));
  // No two frames differ: one keyframe, with the option too.
  const std::vector<CorrespondenceVectors> same(4, a);
  EXPECT_EQ(selectKeyframes(same, pair).indices, (std::vector<std::size_t>{0}));
}

/** Pose k of 4: level 1 (1 - k/3, k/3), levels 2-5 all on region k. Two poses differ by at
 * least 1/3 sqrt(2) 0.25 (level 1) + 0.076 (levels 2-5) = 0.19. */
CorrespondenceVectors pose(std::size_t k) {
  CorrespondenceVectors v = oneHot(k);
  v.level[0] << 1.0 - k / 3.0, k / 3.0;
  return v;
}

// A clip that holds four poses, each for a while, and comes back to them: exactly one keyframe
// per pose, the pose's first frame. The four are pairwise farther apart than the thesis's 0.15.
TEST(Keyframes, OnePerRepeatedPose) {
  const std::vector<CorrespondenceVectors> poses = {pose(0), pose(1), pose(2), pose(3)};
  for (std::size_t i = 0; i < poses.size(); ++i)
    for (std::size_t j = i + 1; j < poses.size(); ++j)
      ASSERT_GT(multiresolutionDistance(poses[i], poses[j]), 0.15) << i << " " << j;
  const std::size_t sequence[] = {2, 2, 2, 0, 0, 1, 1, 1, 1, 2, 3, 3, 0, 3, 1};
  std::vector<CorrespondenceVectors> frames;
  for (std::size_t p : sequence)
    frames.push_back(poses[p]);
  const KeyframeSelection k = selectKeyframes(frames);
  EXPECT_EQ(k.indices, (std::vector<std::size_t>{0, 3, 5, 10}));
  EXPECT_EQ(k.coverage, 0.0);
  // A clip that holds one pose: one keyframe, its first frame; no frame: none.
  const std::vector<CorrespondenceVectors> still(7, poses[1]);
  EXPECT_EQ(selectKeyframes(still).indices, (std::vector<std::size_t>{0}));
  EXPECT_TRUE(selectKeyframes(std::vector<CorrespondenceVectors>{}).indices.empty());
  // FrameDescriptions give the same.
  std::vector<FrameDescription> described(frames.size());
  for (std::size_t f = 0; f < frames.size(); ++f)
    described[f].V = frames[f];
  EXPECT_EQ(selectKeyframes(described).indices, k.indices);
}

/** n random correspondence vectors (each level a distribution), seeded. */
std::vector<CorrespondenceVectors> randomVectors(std::size_t n, unsigned seed) {
  std::mt19937 rng(seed);
  std::gamma_distribution<double> gamma(0.3, 1.0); // sparse, as real V^r are
  std::vector<CorrespondenceVectors> out(n);
  for (auto& v : out)
    for (int level = 0; level < kBodyLevels; ++level) {
      v.level[level].resize(kSizes[level]);
      for (std::size_t i = 0; i < kSizes[level]; ++i)
        v.level[level][i] = gamma(rng) + 1e-12;
      v.level[level] /= v.level[level].sum();
    }
  return out;
}

// What the rule promises, on random vectors and several thresholds: no two keyframes within the
// threshold of each other, every frame within it of a keyframe (coverage is the largest such
// distance), distances not increasing in the order chosen, and a smaller threshold keeps the
// larger one's keyframes and adds to them.
TEST(Keyframes, RuleHoldsOnRandomVectors) {
  const auto frames = randomVectors(120, 7);
  std::vector<std::size_t> previous;
  for (double threshold : {0.3, 0.15, 0.1, 0.07, 0.05, 0.0}) {
    KeyframeParameters p;
    p.threshold = threshold;
    const KeyframeSelection k = selectKeyframes(frames, p);
    ASSERT_FALSE(k.indices.empty());
    EXPECT_TRUE(std::is_sorted(k.indices.begin(), k.indices.end()));
    EXPECT_TRUE(std::is_sorted(k.distance.rbegin(), k.distance.rend())) << threshold;
    for (std::size_t a = 0; a < k.indices.size(); ++a)
      for (std::size_t b = a + 1; b < k.indices.size(); ++b)
        EXPECT_GT(multiresolutionDistance(frames[k.indices[a]], frames[k.indices[b]]), threshold);
    double coverage = 0.0;
    for (const auto& f : frames) {
      double nearest = INFINITY;
      for (std::size_t key : k.indices)
        nearest = std::min(nearest, multiresolutionDistance(f, frames[key]));
      EXPECT_LE(nearest, threshold);
      coverage = std::max(coverage, nearest);
    }
    EXPECT_NEAR(k.coverage, coverage, 1e-12);
    EXPECT_TRUE(std::includes(k.indices.begin(), k.indices.end(), previous.begin(), previous.end()))
        << threshold;
    EXPECT_GE(k.indices.size(), previous.size());
    previous = k.indices;
  }
  // Threshold 0: every frame (all differ).
  EXPECT_EQ(previous.size(), frames.size());
  KeyframeParameters bad;
  bad.threshold = -0.1;
  EXPECT_THROW(selectKeyframes(frames, bad), std::invalid_argument);
  bad.threshold = NAN;
  EXPECT_THROW(selectKeyframes(frames, bad), std::invalid_argument);
  EXPECT_THROW(selectKeyframes(
                   3, [](std::size_t, std::size_t) { return NAN; }, 0.15),
               std::invalid_argument);
}

// CMU 01_01 with a 12 cm cube in the right hand (as test_motion_ibs), 24 frames over the whole
// clip, a light IBS: the keyframes grow (and keep the coarser ones) as the threshold shrinks,
// from few at the thesis's 0.15 to every frame at 0.
TEST(Keyframes, RealClipMoreAsTheThresholdShrinks) {
  const auto clip = pcl_ibs_test::cmuClipWithCubeInRightHand();
  BodyModelParameters body;
  body.samples = 600;
  MotionIBSParameters params;
  params.object_samples = 200;
  params.ibs.max_refinement_rounds = 0;
  params.shape_samples = 0;
  const MotionIBS ibs(clip, std::make_shared<BodyModel>(clip->motion.skeleton, clip->pose, body),
                      params);
  ClipDescriptionParameters range;
  range.step = clip->motion.frameCount() / 24 + 1;
  range.threads = 2;
  const auto frames = describeClip(ibs, clip->motion.frameCount(), range);
  ASSERT_EQ(frames.size(), 24u);
  std::vector<std::size_t> previous, counts;
  for (double threshold : {0.15, 0.05, 0.02, 0.01, 0.005, 0.0}) {
    KeyframeParameters p;
    p.threshold = threshold;
    const KeyframeSelection k = selectKeyframes(frames, p);
    EXPECT_TRUE(std::includes(k.indices.begin(), k.indices.end(), previous.begin(), previous.end()))
        << threshold;
    EXPECT_LE(k.coverage, threshold);
    counts.push_back(k.indices.size());
    previous = k.indices;
  }
  for (std::size_t c : counts)
    std::printf("%zu ", c);
  std::printf("keyframes at thresholds 0.15 .. 0\n");
  EXPECT_TRUE(std::is_sorted(counts.begin(), counts.end()));
  EXPECT_LT(counts.front(), counts.back());
  EXPECT_EQ(counts.back(), frames.size());
}

} // namespace
