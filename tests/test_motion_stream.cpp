// MotionIBSStream (issue 19, item 7) against the per-frame IBS computed from scratch (MotionIBS
// set to Qhull) on real CMU frames: the stream computes each frame on its own with
// CGAL's Delaunay tetrahedralisation, so every frame must be the same IBS -- the same
// body-object Voronoi ridges (pairs of samples), the same areas and Betti numbers, V^r within
// what the weights' fan triangulation changes -- and frames must come out in the order they
// went in, whatever the workers.
#include "motion_fixtures.h"
#include "test_paths.h"

#include <pcl/ibs/betti_numbers.h>
#include <pcl/ibs/motion/bvh_reader.h>
#include <pcl/ibs/motion/motion_ibs_stream.h>

#include <gtest/gtest.h>

#include <limits>
#include <map>
#include <utility>

namespace {

using namespace pcl::ibs;

/** 01_01 (CMU, real capture) with a 12 cm cube held beyond the right hand. */
std::shared_ptr<const Clip> heldCube() {
  static const std::shared_ptr<const Clip> clip = pcl_ibs_test::cmuClipWithCubeInRightHand();
  return clip;
}

BodyModel::ConstPtr body() {
  static const auto b =
      std::make_shared<const BodyModel>(heldCube()->motion.skeleton, heldCube()->pose);
  return b;
}

BettiNumbers bodyBetti(const FrameIBS& f) {
  std::vector<std::size_t> polygons;
  for (std::size_t p = 0; p < f.ibs->size(); ++p)
    if (f.ibs->info[p].label_a == MotionIBS::kBodyLabel)
      polygons.push_back(p);
  return computeBettiNumbers(*f.ibs, polygons);
}

double vL1(const FrameIBS& a, const FrameIBS& b, int level) {
  return (a.V.level[level] - b.V.level[level]).lpNorm<1>();
}

/** Polygon area by its pair of generating samples. */
std::map<std::pair<std::uint32_t, std::uint32_t>, float> ridges(const FrameIBS& f) {
  std::map<std::pair<std::uint32_t, std::uint32_t>, float> out;
  for (const auto& info : f.ibs->info)
    out[{info.sample_a, info.sample_b}] = info.area;
  return out;
}

const std::size_t kFrames[] = {0, 450, 900, 1350, 1800, 2250, 2700}; // the walk, 7 poses

TEST(MotionIBSStream, UnrefinedFramesAreTheFromScratchIBS) {
  MotionIBSParameters plain;
  plain.ibs.max_refinement_rounds = 0;
  plain.ibs.engine = VoronoiEngine::Qhull; // the baseline on the other engine than the stream's
  const auto scratch = std::make_shared<const MotionIBS>(heldCube(), body(), plain);
  MotionIBSStreamParameters sp;
  sp.ibs = plain;
  sp.ibs.ibs.engine = VoronoiEngine::CGAL;
  sp.threads = 2;
  MotionIBSStream stream(heldCube(), body(), sp);
  for (const std::size_t f : kFrames)
    stream.push(f);
  for (const std::size_t f : kFrames) {
    FrameIBS s;
    ASSERT_TRUE(stream.pop(s));
    ASSERT_EQ(s.frame, f); // in push order
    const FrameIBS r = scratch->compute(f);
    // The same Voronoi ridges between body and cube samples, with the same areas.
    const auto rs = ridges(s), rr = ridges(r);
    ASSERT_EQ(rs.size(), rr.size()) << "frame " << f;
    for (const auto& [pair, area] : rr) {
      const auto it = rs.find(pair);
      ASSERT_NE(it, rs.end()) << "frame " << f << ": ridge " << pair.first << "-" << pair.second;
      EXPECT_NEAR(it->second, area, 1e-4f * area + 1e-9f) << "frame " << f;
    }
    // The eq. 3.1 weights are summed over triangles from each polygon's centre, with the
    // distance term (1 - d/D)^20 taken at each triangle's centroid, so a polygon weighs the same
    // whichever corner an engine lists first; with fans from the first corner V^r was up to
    // 0.025 apart in L1 on these frames (not re-measured since). The ridges and areas above are
    // what is the same to round-off.
    for (int level = 0; level < kBodyLevels; ++level)
      EXPECT_LT(vL1(s, r, level), 0.05) << "frame " << f << " level " << level + 1;
    EXPECT_LT(multiresolutionDistance(s.V, r.V), 0.01) << "frame " << f;
    EXPECT_EQ(bodyBetti(s), bodyBetti(r)) << "frame " << f;
    EXPECT_EQ(s.samples->size(), r.samples->size());
    // The shape descriptor's 200 importance samples are drawn over the polygons in mesh order,
    // which the engines do not share: the same IBS, another draw (a turned copy of a scene
    // differs by as much, test_motion_ibs).
    EXPECT_LT(shapeDistance(s.shape, r.shape), 0.1) << "frame " << f;
  }
  EXPECT_FALSE(stream.pending());
  EXPECT_EQ(stream.current().frame, kFrames[6]);
}

// A frame's diagram made from a guess of the body samples that face the cube (MotionIBS::compute
// with a guess, what the stream reuses): whatever the guess -- the frame's own sources, another
// frame's, a single sample on the left foot -- the body-cube ridges are those of the whole
// cloud's diagram (the same engine, so the same areas to round-off), and V^r is the same.
TEST(MotionIBSStream, CulledDiagramsGiveTheWholeCloudsIBS) {
  MotionIBSParameters plain;
  plain.ibs.max_refinement_rounds = 0;
  plain.ibs.engine = VoronoiEngine::CGAL;
  plain.shape_samples = 0;
  const auto ibs = std::make_shared<const MotionIBS>(heldCube(), body(), plain);
  const std::size_t body_count = body()->samples().size();
  const FrameIBS other = ibs->compute(1800);
  std::uint32_t foot = 0;
  while (body()->regionName(2, body()->samples()[foot].region[2]).find("left foot") ==
         std::string::npos)
    ++foot;
  for (const std::size_t f : {std::size_t(0), std::size_t(900), std::size_t(2700)}) {
    JointFrames frames;
    jointFrames(heldCube()->motion, f, heldCube()->pose, frames);
    const FrameIBS whole = ibs->compute(frames, f);
    EXPECT_EQ(whole.body_sites, body_count);
    const auto wr = ridges(whole);
    const std::vector<std::uint32_t> guesses[] = {whole.body_sources, other.body_sources, {foot}};
    for (const auto& guess : guesses) {
      const FrameIBS culled = ibs->compute(frames, f, guess);
      const auto cr = ridges(culled);
      ASSERT_EQ(cr.size(), wr.size()) << "frame " << f;
      for (const auto& [pair, area] : wr) {
        const auto it = cr.find(pair);
        ASSERT_NE(it, cr.end()) << "frame " << f << ": ridge " << pair.first << "-" << pair.second;
        EXPECT_NEAR(it->second, area, 1e-4f * area + 1e-9f) << "frame " << f;
      }
      // The same polygons, their corners possibly starting elsewhere (another diagram's cell
      // order), so the fan triangulation of the eq. 3.1 weights differs a little (measured: up
      // to 0.0011).
      EXPECT_LT(multiresolutionDistance(culled.V, whole.V), 5e-3) << "frame " << f;
      EXPECT_EQ(bodyBetti(culled), bodyBetti(whole)) << "frame " << f;
      EXPECT_EQ(culled.body_sources, whole.body_sources) << "frame " << f;
      EXPECT_EQ(culled.samples->size(), whole.samples->size());
      EXPECT_LT(culled.body_sites, body_count) << "frame " << f; // it left samples out
    }
    // The frame's own sources are a guess the check accepts at once.
    EXPECT_EQ(ibs->compute(frames, f, whole.body_sources).diagrams, 1u) << "frame " << f;
  }
}

TEST(MotionIBSStream, RefinedFramesMatchFromScratch) {
  // Refinement adds samples at offending IBS vertices, taken in order of their excess; the two
  // engines' circumcentres differ in the last bits, so near-ties can be taken in another order
  // and a few added samples differ. What must hold: the same interaction, as d_multi and the
  // Betti numbers see it.
  const auto scratch = std::make_shared<const MotionIBS>(heldCube(), body());
  MotionIBSStream stream(heldCube(), body()); // CGAL, refined by default
  const std::size_t frames[] = {0, 1350, 2700};
  for (const std::size_t f : frames)
    stream.push(f);
  for (const std::size_t f : frames) {
    FrameIBS s;
    ASSERT_TRUE(stream.pop(s));
    const FrameIBS r = scratch->compute(f);
    EXPECT_LT(multiresolutionDistance(s.V, r.V), 0.01) << "frame " << f;
    EXPECT_LT(vL1(s, r, 4), 0.1) << "frame " << f;
    EXPECT_EQ(bodyBetti(s), bodyBetti(r)) << "frame " << f;
    const double added_s = double(s.samples->size()) - 4000.0;
    const double added_r = double(r.samples->size()) - 4000.0;
    EXPECT_NEAR(added_s, added_r, 0.1 * added_r + 10.0) << "frame " << f;
  }
}

TEST(MotionIBSStream, PosesOfOnesOwnAndErrors) {
  MotionIBSParameters plain;
  plain.ibs.max_refinement_rounds = 0;
  plain.shape_samples = 0;
  auto ibs = std::make_shared<const MotionIBS>(heldCube(), body(), plain);
  MotionIBSStream stream(ibs, 1, 1);
  JointFrames frames;
  jointFrames(heldCube()->motion, 300, heldCube()->pose, frames);
  stream.push(frames, 300);
  FrameIBS a;
  ASSERT_TRUE(stream.pop(a));
  EXPECT_LT(multiresolutionDistance(a.V, ibs->compute(300).V), 1e-9);
  EXPECT_FALSE(stream.pop(a)); // nothing queued
  // A pose of NaN joints (a broken capture): no finite sample, no IBS, one clear error.
  for (auto& j : frames)
    j.translation() = Eigen::Vector3f::Constant(std::numeric_limits<float>::quiet_NaN());
  stream.push(frames, 0);
  EXPECT_THROW(stream.pop(a), std::runtime_error);
  EXPECT_THROW(MotionIBSStream(MotionIBS::ConstPtr()), std::invalid_argument);
}

} // namespace
