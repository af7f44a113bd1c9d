// Dynamic time warping (thesis 5.4.2): a hand-computed matrix; the least cost over every warping
// path, enumerated, on small random matrices; and on keyframe sequences of described frames,
// under each frame measure: a sequence against itself (0, the diagonal), against itself
// time-warped (0), reversed or another (more), either way round (the same); on a real clip, the
// same interaction sampled at other frames is nearer than the same motion with the object in the
// other hand.
#include "motion_fixtures.h"

#include <pcl/ibs/motion/keyframes.h>
#include <pcl/ibs/motion/motion_distance.h>

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

namespace {

using namespace pcl::ibs;
using Path = std::vector<std::pair<std::size_t, std::size_t>>;

bool validPath(const Path& path, std::size_t n, std::size_t m) {
  if (path.empty() || path.front() != std::make_pair<std::size_t, std::size_t>(0, 0) ||
      path.back() != std::make_pair(n - 1, m - 1))
    return false;
  for (std::size_t k = 1; k < path.size(); ++k) {
    const std::size_t di = path[k].first - path[k - 1].first;
    const std::size_t dj = path[k].second - path[k - 1].second;
    if (di > 1 || dj > 1 || di + dj == 0)
      return false;
  }
  return true;
}

double pathCost(const Eigen::MatrixXd& c, const Path& path) {
  double sum = 0.0;
  for (const auto& [i, j] : path)
    sum += c(i, j);
  return sum;
}

// D(i, j) by hand:      costs:
//   1  4  8 10          1 3 4 2
//   3  2  7  8          2 1 5 1
//   9  4  3  6          6 2 1 3
// The path (0,0) (1,1) (2,2) (2,3): 1 + 1 + 1 + 3 = 6, 4 cells, mean 1.5.
TEST(DynamicTimeWarping, HandComputedMatrix) {
  Eigen::MatrixXd c(3, 4);
  c << 1, 3, 4, 2, 2, 1, 5, 1, 6, 2, 1, 3;
  DTWResult r = dynamicTimeWarping(c);
  EXPECT_DOUBLE_EQ(r.distance, 6.0);
  EXPECT_DOUBLE_EQ(r.cost, 6.0);
  EXPECT_EQ(r.path, (Path{{0, 0}, {1, 1}, {2, 2}, {2, 3}}));
  DTWParameters mean;
  mean.normalisation = DTWParameters::Normalisation::PathLength;
  r = dynamicTimeWarping(c, mean);
  EXPECT_DOUBLE_EQ(r.distance, 1.5);
  EXPECT_DOUBLE_EQ(r.cost, 6.0);
  // One row: the only path crosses it.
  Eigen::MatrixXd row(1, 3);
  row << 0.5, 0.25, 2.0;
  r = dynamicTimeWarping(row);
  EXPECT_DOUBLE_EQ(r.distance, 2.75);
  EXPECT_EQ(r.path, (Path{{0, 0}, {0, 1}, {0, 2}}));
  EXPECT_THROW(dynamicTimeWarping(Eigen::MatrixXd(0, 3)), std::invalid_argument);
  c(1, 2) = NAN;
  EXPECT_THROW(dynamicTimeWarping(c), std::invalid_argument);
  c(1, 2) = -1.0;
  EXPECT_THROW(dynamicTimeWarping(c), std::invalid_argument);
}

/** Every warping path from (i, j) to the end: the least (cost, length), lexicographically. */
void enumerate(const Eigen::MatrixXd& c, std::size_t i, std::size_t j, double cost,
               std::size_t length, std::pair<double, std::size_t>& best) {
  cost += c(i, j);
  ++length;
  if (i + 1 == static_cast<std::size_t>(c.rows()) && j + 1 == static_cast<std::size_t>(c.cols())) {
    best = std::min(best, std::make_pair(cost, length));
    return;
  }
  if (i + 1 < static_cast<std::size_t>(c.rows()))
    enumerate(c, i + 1, j, cost, length, best);
  if (j + 1 < static_cast<std::size_t>(c.cols()))
    enumerate(c, i, j + 1, cost, length, best);
  if (i + 1 < static_cast<std::size_t>(c.rows()) && j + 1 < static_cast<std::size_t>(c.cols()))
    enumerate(c, i + 1, j + 1, cost, length, best);
}

// The recurrence against brute force: every warping path of random matrices up to 6 x 7
// (3,653 paths), costs 0, 1 or 2 so that equal totals are common and the shortest must be found.
TEST(DynamicTimeWarping, LeastCostOfEveryWarpingPath) {
  std::mt19937 rng(3);
  std::uniform_int_distribution<int> value(0, 2);
  DTWParameters mean;
  mean.normalisation = DTWParameters::Normalisation::PathLength;
  for (int trial = 0; trial < 420; ++trial) {
    const int n = 1 + trial % 6, m = 1 + (trial / 6) % 7;
    Eigen::MatrixXd c(n, m);
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < m; ++j)
        c(i, j) = value(rng);
    std::pair<double, std::size_t> best{std::numeric_limits<double>::infinity(), 0};
    enumerate(c, 0, 0, 0.0, 0, best);
    const DTWResult r = dynamicTimeWarping(c), rm = dynamicTimeWarping(c, mean);
    EXPECT_EQ(r.distance, best.first) << "trial " << trial;
    ASSERT_TRUE(validPath(r.path, n, m)) << "trial " << trial;
    EXPECT_EQ(pathCost(c, r.path), best.first) << "trial " << trial;
    EXPECT_EQ(r.path.size(), best.second) << "trial " << trial;
    EXPECT_DOUBLE_EQ(rm.distance, best.first / best.second) << "trial " << trial;
    // Transposed: the same value either way.
    const Eigen::MatrixXd ct = c.transpose();
    EXPECT_EQ(dynamicTimeWarping(ct).distance, r.distance);
    EXPECT_EQ(dynamicTimeWarping(ct, mean).distance, rm.distance);
  }
}

/** A described frame: V from \a seed (each level a distribution), a shape descriptor (means a
 * distribution), POS+OBJ of 6 values. */
FrameDescription frame(unsigned seed) {
  std::mt19937 rng(seed);
  std::gamma_distribution<double> gamma(0.5, 1.0);
  const std::size_t sizes[kBodyLevels] = {2, 6, 14, 28, 38};
  FrameDescription f;
  f.frame = seed;
  for (int level = 0; level < kBodyLevels; ++level) {
    f.V.level[level].resize(sizes[level]);
    for (auto& x : f.V.level[level])
      x = gamma(rng) + 1e-9;
    f.V.level[level] /= f.V.level[level].sum();
  }
  f.shape.resize(250);
  for (auto& x : f.shape)
    x = static_cast<float>(gamma(rng));
  f.shape.head(125) /= f.shape.head(125).sum();
  f.pos_obj.resize(6);
  for (auto& x : f.pos_obj)
    x = static_cast<float>(gamma(rng));
  return f;
}

const FrameMeasure kMeasures[] = {FrameMeasure::Relation, FrameMeasure::Multi, FrameMeasure::Shape,
                                  FrameMeasure::PosObj};

std::vector<std::size_t> all(std::size_t n) {
  std::vector<std::size_t> keys(n);
  for (std::size_t k = 0; k < n; ++k)
    keys[k] = k;
  return keys;
}

// Keyframe sequences of described frames, under every measure and both normalisations.
TEST(MotionDistance, SelfWarpedReversedAndSymmetric) {
  std::vector<FrameDescription> x, warped, reversed, other;
  for (unsigned s = 0; s < 5; ++s)
    x.push_back(frame(s));
  const std::size_t repeats[] = {1, 3, 1, 2, 4};
  for (std::size_t k = 0; k < x.size(); ++k)
    warped.insert(warped.end(), repeats[k], x[k]);
  reversed.assign(x.rbegin(), x.rend());
  for (unsigned s = 100; s < 106; ++s)
    other.push_back(frame(s));
  for (FrameMeasure measure : kMeasures)
    for (auto normalisation :
         {DTWParameters::Normalisation::None, DTWParameters::Normalisation::PathLength}) {
      MotionDistanceParameters p;
      p.measure = measure;
      p.dtw.normalisation = normalisation;
      const std::string what = std::string(frameMeasureName(measure)) +
                               (normalisation == DTWParameters::Normalisation::None ? "" : " mean");
      const DTWResult self = motionDistance(x, all(5), x, all(5), p);
      EXPECT_EQ(self.distance, 0.0) << what;
      EXPECT_EQ(self.path, (Path{{0, 0}, {1, 1}, {2, 2}, {3, 3}, {4, 4}})) << what;
      // Time-warped: 0, each repeat aligned with its original.
      const DTWResult w = motionDistance(x, all(5), warped, all(warped.size()), p);
      EXPECT_EQ(w.distance, 0.0) << what;
      EXPECT_EQ(w.path.size(), warped.size()) << what;
      for (const auto& [i, j] : w.path)
        EXPECT_EQ(warped[j].frame, x[i].frame) << what;
      // Keyframes picked out of a longer sequence: only those are compared.
      const DTWResult picked = motionDistance(warped, {0, 1, 4, 6, 7}, x, all(5), p);
      EXPECT_EQ(picked.distance, 0.0) << what;
      const double rev = motionDistance(x, all(5), reversed, all(5), p).distance;
      const double oth = motionDistance(x, all(5), other, all(6), p).distance;
      EXPECT_GT(rev, 0.0) << what;
      EXPECT_GT(oth, 0.0) << what;
      EXPECT_EQ(motionDistance(reversed, all(5), x, all(5), p).distance, rev) << what;
      EXPECT_EQ(motionDistance(other, all(6), x, all(5), p).distance, oth) << what;
      EXPECT_EQ(motionDistance(warped, all(warped.size()), other, all(6), p).distance,
                motionDistance(other, all(6), warped, all(warped.size()), p).distance)
          << what;
      // The cost is the measure's: a one-frame sequence against another is their distance.
      EXPECT_DOUBLE_EQ(motionDistance(x, {2}, other, {3}, p).distance,
                       frameDistance(x[2], other[3], p))
          << what;
    }
  // The measures are the thesis's distances.
  MotionDistanceParameters p;
  EXPECT_DOUBLE_EQ(frameDistance(x[0], x[1], p),
                   multiresolutionDistance(x[0].V, x[1].V) + shapeDistance(x[0].shape, x[1].shape));
  p.measure = FrameMeasure::PosObj;
  EXPECT_DOUBLE_EQ(frameDistance(x[0], x[1], p), posObjDistance(x[0].pos_obj, x[1].pos_obj));
}

TEST(MotionDistance, RefusesWhatItCannotCompare) {
  std::vector<FrameDescription> x = {frame(1), frame(2)};
  EXPECT_THROW(motionDistance(x, {}, x, {0}), std::invalid_argument);
  EXPECT_THROW(motionDistance(x, {0, 2}, x, {0}), std::invalid_argument);
  x[1].shape.setConstant(NAN); // an IBS that could not be described
  try {
    motionDistance(x, {0, 1}, x, {0});
    ADD_FAILURE() << "a NaN shape was compared";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("multi+pfh of frame 2 (clip a) and frame 1 (clip b)"),
              std::string::npos)
        << e.what();
  }
  MotionDistanceParameters p;
  p.measure = FrameMeasure::Multi; // d_multi does not need the shape
  EXPECT_NO_THROW(motionDistance(x, {0, 1}, x, {0}, p));
  for (FrameMeasure m : kMeasures)
    EXPECT_EQ(parseFrameMeasure(frameMeasureName(m)), m);
  EXPECT_THROW(parseFrameMeasure("pos"), std::invalid_argument);
}

// CMU 01_01 with a 12 cm cube in the right hand, described every 115th frame from 0 and again
// from 57 (the same interaction, other frames), and with the cube in the left hand instead: by
// d_multi, whose V^r say which side of the body holds the cube, the right hand's clips are nearer
// each other than to the left hand's. Printed, not asserted: PFH and POS+OBJ do not tell the hands
// apart here (a mirrored IBS has a like shape; POS+OBJ is mostly the pose, which differs more
// between the frames of one clip than between the hands), and with w1 = w2 = 1 d_PFH (about 0.25
// between frames, 200 shape samples) outweighs d_multi (about 0.08) in d_relation, so neither
// does d_relation: the weights are for retrieval's evaluation (item 6) to set.
TEST(MotionDistance, RealClipTellsTheHandsApart) {
  BodyModelParameters body;
  body.samples = 600;
  MotionIBSParameters params;
  params.object_samples = 200;
  params.ibs.max_refinement_rounds = 0;
  const auto describe = [&](bool left, std::size_t first) {
    const auto clip = pcl_ibs_test::cmuClipWithCubeInRightHand(0.12f, left);
    const MotionIBS ibs(clip, std::make_shared<BodyModel>(clip->motion.skeleton, clip->pose, body),
                        params);
    ClipDescriptionParameters range;
    range.first = first;
    range.step = 115;
    range.threads = 2;
    return describeClip(ibs, clip->motion.frameCount(), range);
  };
  const auto right = describe(false, 0), shifted = describe(false, 57), left = describe(true, 0);
  KeyframeParameters k;
  k.threshold = 0.05;
  const auto kr = selectKeyframes(right, k).indices, ks = selectKeyframes(shifted, k).indices,
             kl = selectKeyframes(left, k).indices;
  std::printf("keyframes at 0.05: right %zu, shifted %zu, left %zu\n", kr.size(), ks.size(),
              kl.size());
  for (FrameMeasure measure : kMeasures) {
    MotionDistanceParameters p;
    p.measure = measure;
    for (auto normalisation :
         {DTWParameters::Normalisation::None, DTWParameters::Normalisation::PathLength}) {
      p.dtw.normalisation = normalisation;
      const double same = motionDistance(right, kr, shifted, ks, p).distance;
      const double other = motionDistance(right, kr, left, kl, p).distance;
      const bool mean = normalisation == DTWParameters::Normalisation::PathLength;
      std::printf("%-9s %s DTW: right-shifted %.4f, right-left %.4f\n", frameMeasureName(measure),
                  mean ? "mean " : "total", same, other);
      if (measure == FrameMeasure::Multi) {
        EXPECT_LT(same, other) << (mean ? "mean" : "total");
      }
    }
  }
}

} // namespace
