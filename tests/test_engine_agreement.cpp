// Both Voronoi engines on a real scan (issue 20): the Voronoi diagram of a point set is unique,
// so on the same samples Qhull and CGAL must give the same IBS, polygon for polygon, whatever
// degeneracy the samples hold. The inputs are mOSD test16's two stacked boxes (the example of
// test_scan_synthesis): the Kinect's own points (a depth image's grid, depths quantised, so
// rows of nearly cospherical points), the samples of their seen surfaces, and those samples
// after a refinement round (contact pairs mirrored across the boxes' contact, surface points).
// What is known independently is the uniqueness; what is checked is each polygon's site pair,
// its area and the importance weight (thesis eq. 3.1) of each side.
#include "support/test_paths.h"

#include <pcl/ibs/analysis/relation_extraction.h>
#include <pcl/ibs/analysis/scene_ibs.h>
#include <pcl/ibs/filters/ibs_importance_sampling.h>
#include <pcl/ibs/ibs_computation.h>
#include <pcl/ibs/synthesis/scan_example.h>
#include <pcl/io/pcd_io.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <map>
#include <utility>

namespace {

using Cloud = pcl::PointCloud<pcl::PointXYZL>;
using pcl::ibs::VoronoiEngine;

const std::string& scanPath() {
  static const std::string path = pcl_ibs_test::dataDir() + "/scans/mosd_test16.pcd";
  return path;
}

/** The file's labels 20-29 are the bottom box, 30-39 the box on it (mOSD). */
const pcl::ibs::ScanExample& boxOnBox() {
  static const pcl::ibs::ScanExample scan = [] {
    pcl::ibs::ScanExampleParameters params;
    params.load.label_scheme = pcl::ibs::LabelScheme::MOSD;
    params.support_label = 1;
    params.objects = {{"top", 3}, {"bottom", 2}};
    return pcl::ibs::loadScanExample(scanPath(), params);
  }();
  return scan;
}

/** A polygon named by the places of its two sites (two coincident samples of one object are
 * one site, and the engines keep a different one of them as its name). */
using Place = std::array<float, 3>;
using SitePair = std::pair<Place, Place>;

std::map<SitePair, double> areaBySitePair(const pcl::ibs::IBSResult& r) {
  std::map<SitePair, double> out;
  const auto place = [&](std::uint32_t i) {
    const auto& p = r.samples[i];
    return Place{p.x, p.y, p.z};
  };
  for (const auto& info : r.mesh.info)
    out[{place(info.sample_a), place(info.sample_b)}] += info.area;
  return out;
}

/** W: the summed eq. 3.1 weight of `side`'s side of its IBS with `other`. */
double weightOfSide(const pcl::ibs::IBSResult& r, std::uint32_t side, std::uint32_t other) {
  pcl::ibs::IBSImportanceSampling sampler;
  sampler.setInputIBS(r.mesh);
  sampler.setInputSamples(std::make_shared<Cloud>(r.samples));
  sampler.setReferenceObject(side);
  sampler.setOtherObject(other);
  if (!sampler.weigh())
    return -1.0;
  double w = 0.0;
  for (const auto& t : sampler.getTriangles())
    w += t.raw_weight;
  return w;
}

/** The IBS of `samples` (no refinement) on both engines: the same polygons, areas, weights. */
void expectSameIBSOnBothEngines(const Cloud& samples, std::uint32_t a, std::uint32_t b) {
  pcl::ibs::IBSParameters params;
  params.max_refinement_rounds = 0;
  params.engine = VoronoiEngine::Qhull;
  const pcl::ibs::IBSResult q = pcl::ibs::computeIBS(samples, nullptr, nullptr, params);
  params.engine = VoronoiEngine::CGAL;
  const pcl::ibs::IBSResult g = pcl::ibs::computeIBS(samples, nullptr, nullptr, params);
  ASSERT_TRUE(q.ok()) << q.error;
  ASSERT_TRUE(g.ok()) << g.error;
  const auto on_q = areaBySitePair(q), on_g = areaBySitePair(g);
  double total = 0.0, only_one = 0.0, differ = 0.0;
  std::size_t only_q = 0, only_g = 0;
  for (const auto& [pair, area] : on_q) {
    total += area;
    const auto it = on_g.find(pair);
    if (it == on_g.end()) {
      ++only_q;
      only_one += area;
    } else {
      differ = std::max(differ, std::abs(it->second - area) / std::max(area, 1e-12));
    }
  }
  for (const auto& [pair, area] : on_g)
    if (!on_q.count(pair)) {
      ++only_g;
      only_one += area;
    }
  const double wq = weightOfSide(q, a, b), wg = weightOfSide(g, a, b);
  const double vq = weightOfSide(q, b, a), vg = weightOfSide(g, b, a);
  std::printf("%zu samples: %zu site pairs (Qhull), %zu (CGAL); only on Qhull %zu, only on CGAL "
              "%zu (area %.3g of %.4g); largest relative area difference %.2g; W %.6g / %.6g and "
              "%.6g / %.6g\n",
              samples.size(), on_q.size(), on_g.size(), only_q, only_g, only_one, total, differ, wq,
              wg, vq, vg);
  // One diagram: every site pair on both, each ridge's area the same to float round-off of its
  // corners (the corners are circumcentres, computed in double by both, stored as float).
  EXPECT_EQ(only_q + only_g, 0u);
  EXPECT_LT(differ, 1e-4);
  ASSERT_GT(wq, 0.0);
  ASSERT_GT(vq, 0.0);
  EXPECT_NEAR(wg, wq, 1e-5 * wq);
  EXPECT_NEAR(vg, vq, 1e-5 * vq);
}

// The Kinect's points themselves (pixels on rays of one grid, depths quantised by the sensor):
// the two boxes' labelled points as the IBS samples.
TEST(EngineAgreement, TheScansOwnGridGivesTheSameIBS) {
  Cloud file;
  ASSERT_EQ(pcl::io::loadPCDFile(scanPath(), file), 0);
  Cloud boxes;
  for (const auto& p : file)
    if (std::isfinite(p.x) && p.label >= 20 && p.label < 40) {
      pcl::PointXYZL q = p;
      q.label = p.label / 10; // 2: the bottom box, 3: the top one
      boxes.push_back(q);
    }
  ASSERT_GT(boxes.size(), 1000u);
  expectSameIBSOnBothEngines(boxes, 2, 3);
}

/** The two boxes' samples of the synthesis's pair IBS: 2,000 on each seen surface, and (with
 * one refinement round, on Qhull) what the round added. */
Cloud pairSamples(unsigned rounds) {
  const auto& scan = boxOnBox();
  pcl::ibs::SceneIBSParameters params;
  params.sampling.samples_per_object = 2000;
  params.sampling.seed = 1;
  params.ibs.max_refinement_rounds = rounds;
  params.ibs.engine = VoronoiEngine::Qhull;
  const auto pair = pcl::ibs::computeSceneIBS(
      pcl::ibs::isolatePair(scan.scene, scan.scene.objects[0].label, scan.scene.objects[1].label),
      params);
  return *pair.surface->getSamples();
}

TEST(EngineAgreement, TheSamplesOfTheSeenSurfacesGiveTheSameIBS) {
  const auto& objects = boxOnBox().scene.objects;
  expectSameIBSOnBothEngines(pairSamples(0), objects[0].label, objects[1].label);
}

// A round's samples: surface points at the offenders, contact samples mirrored across the
// boxes' contact (pairs of pairs of them are cospherical up to float rounding).
TEST(EngineAgreement, TheSamplesOfARefinementRoundGiveTheSameIBS) {
  const auto& objects = boxOnBox().scene.objects;
  const Cloud refined = pairSamples(1);
  ASSERT_GT(refined.size(), 4000u) << "the round added samples";
  expectSameIBSOnBothEngines(refined, objects[0].label, objects[1].label);
}

} // namespace
