// Betti numbers weighted by cycle size (features/betti_holes.h): the loops the geometry makes
// are kept, the holes no material can pass through and the loops closed through a pinch are
// not. The answers follow from the geometry of each case (stated beside it), not from the code.
#include "canonical_scenes.h"

#include <pcl/ibs/betti_numbers.h>
#include <pcl/ibs/features/betti_holes.h>
#include <pcl/ibs/filters/scene_sampler.h>
#include <pcl/ibs/interaction_bisector_surface.h>

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <set>
#include <utility>

namespace {

/** A flat sheet of h x h squares in z = 0 (columns 0..n-1, rows 0..n-1) without the squares in
 * `missing`, every polygon at `distance` from the two objects it separates. One complement
 * region, so b2 = 0. */
pcl::ibs::IBSMesh squareSheet(int n, float h, float distance,
                              const std::set<std::pair<int, int>>& missing) {
  pcl::ibs::IBSMesh m;
  std::map<std::pair<int, int>, int> index;
  auto vertex = [&](int i, int j) {
    const auto it = index.find({i, j});
    if (it != index.end())
      return it->second;
    const auto v = static_cast<int>(m.vertices.size());
    m.vertices.push_back(pcl::PointXYZ(h * static_cast<float>(i), h * static_cast<float>(j), 0.f));
    index[{i, j}] = v;
    return v;
  };
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      if (missing.count({i, j}))
        continue;
      pcl::Vertices square;
      const int corners[4][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
      for (const auto& c : corners)
        square.vertices.push_back(vertex(i + c[0], j + c[1]));
      m.polygons.push_back(square);
      pcl::ibs::IBSPolygon info;
      info.label_a = 1;
      info.label_b = 2;
      info.distance = distance;
      info.area = h * h;
      m.info.push_back(info);
    }
  m.sample_region = {0, 0};
  m.num_regions = 1;
  return m;
}

std::set<std::pair<int, int>> block(int i0, int j0, int size) {
  std::set<std::pair<int, int>> s;
  for (int i = i0; i < i0 + size; ++i)
    for (int j = j0; j < j0 + size; ++j)
      s.insert({i, j});
  return s;
}

// A 20 x 20 sheet of 1 cm squares 2 cm from both objects, with one square missing: b1 = 1 (an
// annulus). Its rim is 4 cm; a strand of material through the hole would have to stay 2 cm from
// the rim, which needs a rim of at least 2 pi x 2 cm = 12.6 cm. Nothing passes: b1 = 0.
TEST(BettiHoles, HoleNoMaterialCanPassIsCapped) {
  const auto sheet = squareSheet(20, 0.01f, 0.02f, block(9, 9, 1));
  const auto all = sheet.allPolygons();
  ASSERT_EQ(pcl::ibs::computeBettiNumbers(sheet, all), (pcl::ibs::BettiNumbers{1, 1, 0}));
  int capped = -1;
  EXPECT_EQ(pcl::ibs::bettiNumbersWithoutSmallHoles(sheet, all, pcl::ibs::kHoleRimRatio, &capped),
            (pcl::ibs::BettiNumbers{1, 0, 0}));
  EXPECT_EQ(capped, 1);
  // Off (ratio 0): the thesis's numbers.
  EXPECT_EQ(pcl::ibs::bettiNumbersWithoutSmallHoles(sheet, all, 0.0),
            (pcl::ibs::BettiNumbers{1, 1, 0}));
}

// The same missing square with the sheet 0.5 mm from the objects: 2 pi x 0.5 mm = 3.1 mm < 4 cm,
// a strand 1 mm thick fits through it with room to spare. The loop is kept.
TEST(BettiHoles, HoleMaterialCanPassIsKept) {
  const auto sheet = squareSheet(20, 0.01f, 0.0005f, block(9, 9, 1));
  EXPECT_EQ(
      pcl::ibs::bettiNumbersWithoutSmallHoles(sheet, sheet.allPolygons(), pcl::ibs::kHoleRimRatio),
      (pcl::ibs::BettiNumbers{1, 1, 0}));
}

// A 6 x 6 cm hole in the sheet 2 cm from the objects: rim 24 cm > 12.6 cm, kept; beside it a
// one-square hole, capped: b1 = 2 before, 1 after. The sheet's outer edge (80 cm) is never a
// hole.
TEST(BettiHoles, OnlyTheSmallOfTwoHolesIsCapped) {
  auto missing = block(3, 3, 6);
  missing.insert({15, 15});
  const auto sheet = squareSheet(20, 0.01f, 0.02f, missing);
  const auto all = sheet.allPolygons();
  ASSERT_EQ(pcl::ibs::computeBettiNumbers(sheet, all).b1, 2);
  const auto rims = pcl::ibs::boundaryRims(sheet, all);
  ASSERT_EQ(rims.size(), 3u);
  std::multiset<long> lengths_mm;
  for (const auto& r : rims)
    lengths_mm.insert(std::lround(r.length * 1000.0));
  EXPECT_EQ(lengths_mm, (std::multiset<long>{40, 240, 800}));
  EXPECT_EQ(pcl::ibs::bettiNumbersWithoutSmallHoles(sheet, all, pcl::ibs::kHoleRimRatio).b1, 1);
}

// Four squares around a centre, each touching the next at one corner only: V = 12, E = 16,
// F = 4, so chi = 0 and b1 = 1, a loop that closes through four pinch vertices. Moving the
// sites infinitesimally either joins or parts each pinch; parted, the four squares are a chain
// with no loop. pinchLoops = 1 and the rule leaves b1 = 0 (the squares are 2 cm from the
// objects, but a pinch's neck has no length at any distance).
TEST(BettiHoles, LoopThroughPinchesIsSplit) {
  std::set<std::pair<int, int>> missing;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      if (!((i == 1) != (j == 1))) // keep the four edge-centres of a 3 x 3 block
        missing.insert({i, j});
  const auto sheet = squareSheet(3, 0.01f, 0.0005f, missing);
  const auto all = sheet.allPolygons();
  ASSERT_EQ(all.size(), 4u);
  ASSERT_EQ(pcl::ibs::computeBettiNumbers(sheet, all), (pcl::ibs::BettiNumbers{1, 1, 0}));
  EXPECT_EQ(pcl::ibs::pinchLoops(sheet, all), 1);
  EXPECT_EQ(pcl::ibs::bettiNumbersWithoutSmallHoles(sheet, all, pcl::ibs::kHoleRimRatio),
            (pcl::ibs::BettiNumbers{1, 0, 0}));
  // A sheet without pinches has no pinch loop.
  const auto plain = squareSheet(4, 0.01f, 0.0005f, block(1, 1, 2));
  EXPECT_EQ(pcl::ibs::pinchLoops(plain, plain.allPolygons()), 0);
}

// The canonical scenes' loops are the geometry's (canonical_scenes.cpp gives the argument for
// each: a ring round a pole b1 = 1, a roll on its holder b1 = 2, a ball in a closed box b2 = 1,
// two boxes side by side none): the rule removes none of them.
TEST(BettiHoles, CanonicalScenesKeepTheirTopology) {
  for (const auto& canonical : pcl_ibs_test::allCanonicalScenes()) {
    pcl::ibs::SceneSamplingParameters params;
    params.samples_per_object = 3000;
    params.seed = 3;
    const auto sampled = pcl::ibs::sampleScene(canonical.scene, params);
    pcl::ibs::InteractionBisectorSurface<pcl::PointXYZL> ibs;
    ibs.setInputCloud(sampled.samples);
    ibs.setMaxRefinementRounds(0);
    pcl::PolygonMesh mesh;
    ibs.reconstruct(mesh);
    const auto& m = ibs.getIBS();
    const auto polys = m.polygonsOfPair(1, 2);
    ASSERT_EQ(pcl::ibs::computeBettiNumbers(m, polys), canonical.expected) << canonical.name;
    const auto b = pcl::ibs::bettiNumbersWithoutSmallHoles(m, polys, pcl::ibs::kHoleRimRatio);
    EXPECT_EQ(b, canonical.expected) << canonical.name << ": got (" << b.b0 << "," << b.b1 << ","
                                     << b.b2 << ") because: " << canonical.why;
  }
}

} // namespace
