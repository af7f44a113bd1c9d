// The scene hierarchy of thesis 4.2 (Algorithm 1) and its stability measure (appendix C).
// The algorithm is checked on interaction matrices whose grouping is plain by hand; the whole
// pipeline on procedural scenes whose contacts are known by construction (what rests on what),
// and for invariance under the scene's unit.
#include <pcl/ibs/analysis/scene_hierarchy.h>
#include <pcl/ibs/scene_io.h>
#include <pcl/ibs/voronoi_bisector.h>

#include "stacked_scenes.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <set>

namespace {

using pcl::ibs::Hierarchy;
using pcl::ibs::SceneInteractions;
using pcl_ibs_test::twoTablesResting;
using pcl_ibs_test::twoTablesWithStacks;

/** Interactions of n objects labelled 1..n with the given symmetric weights and contacts. */
SceneInteractions matrices(const std::vector<std::vector<double>>& w,
                           const std::vector<std::pair<int, int>>& contacts) {
  SceneInteractions in;
  const std::size_t n = w.size();
  for (std::size_t i = 0; i < n; ++i)
    in.labels.push_back(static_cast<std::uint32_t>(i + 1));
  in.weight = Eigen::MatrixXd::Zero(n, n);
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = 0; j < n; ++j)
      in.weight(i, j) = w[i][j];
  in.gap = Eigen::MatrixXd::Constant(n, n, 1.0);
  in.contact = Eigen::MatrixXi::Zero(n, n);
  for (const auto& c : contacts)
    in.contact(c.first, c.second) = in.contact(c.second, c.first) = 1;
  in.spacing.assign(n, 0.01);
  return in;
}

std::set<std::vector<std::uint32_t>> groups(const Hierarchy& h, std::size_t level) {
  std::set<std::vector<std::uint32_t>> out;
  for (const auto& node : h.levels.at(level))
    out.insert(node.members);
  return out;
}

/** Every level partitions the same objects, the first is the leaves, the last the root, and
 * each level is coarser than the one below (each node the union of its children). */
void expectWellFormed(const Hierarchy& h) {
  ASSERT_FALSE(h.levels.empty());
  const std::vector<std::uint32_t> all = h.objects();
  EXPECT_EQ(h.levels.front().size(), all.size());
  EXPECT_EQ(h.levels.back().size(), 1u);
  for (std::size_t level = 0; level < h.levels.size(); ++level) {
    std::vector<std::uint32_t> seen;
    for (const auto& node : h.levels[level]) {
      seen.insert(seen.end(), node.members.begin(), node.members.end());
      if (level == 0)
        continue;
      std::vector<std::uint32_t> from_children;
      for (const auto c : node.children) {
        const auto& child = h.levels[level - 1].at(c).members;
        from_children.insert(from_children.end(), child.begin(), child.end());
      }
      std::sort(from_children.begin(), from_children.end());
      EXPECT_EQ(from_children, node.members);
    }
    std::sort(seen.begin(), seen.end());
    EXPECT_EQ(seen, all) << "level " << level + 1 << " is not a partition";
    if (level > 0) {
      EXPECT_LT(h.levels[level].size(), h.levels[level - 1].size());
    }
  }
}

TEST(BuildHierarchy, TwoTightPairsJoinFirstThenEachOther) {
  // 1-2 and 3-4 share much IBS, 2-3 little: R_c(1, 2) = 10/10 + 10/11 > 0.32,
  // R_c(2, 3) = 1/11 + 1/11 < 0.32; then the two pairs share only the 2-3 IBS, R_c = 2.
  const auto in = matrices({{0, 10, 0, 0}, {10, 0, 1, 0}, {0, 1, 0, 10}, {0, 0, 10, 0}},
                           {{0, 1}, {1, 2}, {2, 3}});
  const Hierarchy h = pcl::ibs::buildHierarchy(in, 0.32, pcl::ibs::ClosenessRule::Sum);
  expectWellFormed(h);
  ASSERT_EQ(h.levels.size(), 3u);
  EXPECT_EQ(groups(h, 1), (std::set<std::vector<std::uint32_t>>{{1, 2}, {3, 4}}));
  EXPECT_EQ(h.rank(1, 2), 2u);
  EXPECT_EQ(h.rank(1, 3), 3u);
  EXPECT_FALSE(h.levels[1][0].forced);
  EXPECT_NEAR(h.levels[1][0].closeness, 1.0 + 10.0 / 11.0, 1e-12);
}

TEST(BuildHierarchy, ContactGatesCloseness) {
  // 1 and 2 share much IBS but do not touch; 1 and 3 share a little and touch. While some pair
  // touches, only touching pairs may join (M3 = M1 .* M2).
  const auto in = matrices({{0, 10, 1}, {10, 0, 0}, {1, 0, 0}}, {{0, 2}});
  const Hierarchy h = pcl::ibs::buildHierarchy(in, 0.32);
  expectWellFormed(h);
  ASSERT_GE(h.levels.size(), 2u);
  EXPECT_EQ(h.rank(1, 3), 2u);
  EXPECT_EQ(h.rank(1, 2), 3u);
}

TEST(BuildHierarchy, CommitmentsAmongContactsKeepAMonitorWithItsDesk) {
  // A desk (1) on a floor (4), a monitor (2) on the desk 15 cm in front of a wall (3) that
  // stands on the floor. The monitor's back shares 9 of its 10 units of IBS weight with the
  // wall, which it does not touch, so the gate keeps them apart. Over all its weight (the
  // thesis's R_ratio) the monitor commits 0.1 to the desk: R_c = 1/6 + 1/10 = 0.27, under
  // 0.75 x the desk's 0.62 with the floor, so it waits, and joins only at the root (level 4,
  // after the desk has joined the floor and wall). Among the nodes it touches (the gate's
  // candidates) it commits wholly to the desk: R_c = 1/3 + 1/1, and it joins the desk at
  // level 2 under every tau, the wall the floor, and the two groups at level 3.
  const auto in =
      matrices({{0, 1, 3, 2}, {1, 0, 9, 0}, {3, 9, 0, 5}, {2, 0, 5, 0}}, {{0, 1}, {0, 3}, {2, 3}});
  using pcl::ibs::ClosenessRule;
  for (const double tau : {0.1, 0.2, 0.3, 0.4, 0.5}) {
    const Hierarchy thesis = pcl::ibs::buildHierarchy(in, tau, ClosenessRule::Sum, 0.75, false);
    expectWellFormed(thesis);
    ASSERT_EQ(thesis.levels.size(), 4u) << "tau " << tau;
    EXPECT_EQ(thesis.rank(1, 2), 4u) << "tau " << tau;
    const Hierarchy h = pcl::ibs::buildHierarchy(in, tau, ClosenessRule::Sum, 0.75, true);
    expectWellFormed(h);
    ASSERT_EQ(h.levels.size(), 3u) << "tau " << tau;
    EXPECT_EQ(groups(h, 1), (std::set<std::vector<std::uint32_t>>{{1, 2}, {3, 4}}));
    for (const auto& node : h.levels[1])
      if (node.members == std::vector<std::uint32_t>{1, 2}) {
        EXPECT_NEAR(node.closeness, 1.0 / 3.0 + 1.0, 1e-12);
      }
  }
}

TEST(BuildHierarchy, MergesMoreThanTwoNodesAtOnce) {
  // A table (1) with three cups (2, 3, 4), each cup's IBS mostly with the table.
  const auto in = matrices({{0, 5, 5, 5}, {5, 0, 0.1, 0}, {5, 0.1, 0, 0.1}, {5, 0, 0.1, 0}},
                           {{0, 1}, {0, 2}, {0, 3}});
  const Hierarchy h = pcl::ibs::buildHierarchy(in, 0.32);
  expectWellFormed(h);
  ASSERT_EQ(h.levels.size(), 2u);
  EXPECT_EQ(h.levels[1][0].children.size(), 4u);
}

TEST(BuildHierarchy, PartnerRatioKeepsAHubFromChainingCommunities) {
  // A floor (1) with a desk (2) and a free chair (3) on it, a book (4) on the desk; all in
  // contact where they rest. Sum rule: R_c(floor, desk) = 3/7 + 3/7, R_c(floor, chair) =
  // 4/7 + 1, R_c(desk, book) = 4/7 + 1. Every pair passes tau = 0.32, so without the partner
  // rule the floor chains the room into one community at once; with it the desk-floor pair
  // (0.86, below 0.75 x 1.57 for both) waits, and the desk joins its book, the floor its chair.
  const auto in =
      matrices({{0, 3, 4, 0}, {3, 0, 0, 4}, {4, 0, 0, 0}, {0, 4, 0, 0}}, {{0, 1}, {0, 2}, {1, 3}});
  const Hierarchy chained = pcl::ibs::buildHierarchy(in, 0.32, pcl::ibs::ClosenessRule::Sum, 0.0);
  expectWellFormed(chained);
  EXPECT_EQ(chained.levels.size(), 2u);
  const Hierarchy h = pcl::ibs::buildHierarchy(in, 0.32, pcl::ibs::ClosenessRule::Sum, 0.75);
  expectWellFormed(h);
  ASSERT_EQ(h.levels.size(), 3u);
  EXPECT_EQ(groups(h, 1), (std::set<std::vector<std::uint32_t>>{{1, 3}, {2, 4}}));
  EXPECT_THROW(pcl::ibs::buildHierarchy(in, 0.32, pcl::ibs::ClosenessRule::Sum, 1.5),
               std::runtime_error);
}

TEST(BuildHierarchy, TerminatesWhenNoPairPassesTau) {
  // tau = 2 cannot be passed (R_c <= 2): each level joins the closest pair alone.
  const auto in = matrices(
      {{0, 3, 1, 0, 0}, {3, 0, 1, 0, 0}, {1, 1, 0, 2, 0}, {0, 0, 2, 0, 4}, {0, 0, 0, 4, 0}}, {});
  const Hierarchy h = pcl::ibs::buildHierarchy(in, 2.0);
  expectWellFormed(h);
  ASSERT_EQ(h.levels.size(), 5u); // one node fewer a level
  for (std::size_t level = 1; level < h.levels.size(); ++level) {
    bool any_forced = false;
    for (const auto& node : h.levels[level])
      any_forced |= node.forced;
    EXPECT_TRUE(any_forced);
  }
}

TEST(BuildHierarchy, ObjectsSharingNoIBSJoinAtTheRoot) {
  const auto in = matrices({{0, 0, 0}, {0, 0, 0}, {0, 0, 0}}, {});
  const Hierarchy h = pcl::ibs::buildHierarchy(in, 0.32);
  expectWellFormed(h);
  EXPECT_EQ(h.levels.size(), 2u);
}

TEST(BuildHierarchy, RejectsTauOutOfRange) {
  const auto in = matrices({{0, 1}, {1, 0}}, {});
  EXPECT_THROW(pcl::ibs::buildHierarchy(in, -0.1), std::runtime_error);
  EXPECT_THROW(pcl::ibs::buildHierarchy(in, 2.5), std::runtime_error);
  EXPECT_THROW(pcl::ibs::buildHierarchy(in, std::nan("")), std::runtime_error);
}

/** A hierarchy given by its levels' groups (labels). */
Hierarchy fromGroups(const std::vector<std::vector<std::vector<std::uint32_t>>>& levels) {
  Hierarchy h;
  for (const auto& level : levels) {
    h.levels.emplace_back();
    for (const auto& members : level)
      h.levels.back().push_back(pcl::ibs::HierarchyNode{members, {}, 0.0, false});
  }
  return h;
}

TEST(GoodmanKruskalGamma, IdenticalOrdersGiveOneReversedGiveMinusOne) {
  // Pairs (1,2) and (3,4) join at level 2, the rest at 3; in `reversed` it is (1,3), (2,4) ...
  const Hierarchy h = fromGroups({{{1}, {2}, {3}, {4}}, {{1, 2}, {3, 4}}, {{1, 2, 3, 4}}});
  EXPECT_DOUBLE_EQ(pcl::ibs::goodmanKruskalGamma(h, h), 1.0);
  // Three levels where the first joins 1-2, then 3; and the other joins 1-3... first: ranks
  // r(12)=2, r(13)=3, r(23)=3; second: r(12)=3, r(13)=2, r(23)=3. Untied pairs of pairs:
  // (12, 13): first 2 < 3, second 3 > 2 -> discordant. (12, 23): first 2 < 3, second tie.
  // (13, 23): first tie. So gamma = (0 - 1) / 1 = -1.
  const Hierarchy a = fromGroups({{{1}, {2}, {3}}, {{1, 2}, {3}}, {{1, 2, 3}}});
  const Hierarchy b = fromGroups({{{1}, {2}, {3}}, {{1, 3}, {2}}, {{1, 2, 3}}});
  EXPECT_DOUBLE_EQ(pcl::ibs::goodmanKruskalGamma(a, b), -1.0);
}

TEST(GoodmanKruskalGamma, HandCountedValue) {
  // Four objects. h1: {1,2} at 2, {3} joins at 3, {4} at 4. h2: {1,2} and {3,4} at 2, all at 3.
  // Ranks (h1, h2): 12 (2,2), 13 (3,3), 14 (4,3), 23 (3,3), 24 (4,3), 34 (4,2).
  // Untied pairs of pairs in both: 12-13 C, 12-14 C, 12-23 C, 12-24 C, 13-34 (3<4, 3>2) D,
  // 14-34 (tie h1), 23-34 D, 12-34 (2<4, 2=2 tie), 13-14 (tie h2), ... counting all 15:
  // C = 4 (12 with 13, 14, 23, 24), D = 2 (13-34, 23-34): gamma = 2 / 6.
  const Hierarchy h1 =
      fromGroups({{{1}, {2}, {3}, {4}}, {{1, 2}, {3}, {4}}, {{1, 2, 3}, {4}}, {{1, 2, 3, 4}}});
  const Hierarchy h2 = fromGroups({{{1}, {2}, {3}, {4}}, {{1, 2}, {3, 4}}, {{1, 2, 3, 4}}});
  EXPECT_NEAR(pcl::ibs::goodmanKruskalGamma(h1, h2), 2.0 / 6.0, 1e-12);
  EXPECT_NEAR(pcl::ibs::goodmanKruskalGamma(h2, h1), 2.0 / 6.0, 1e-12);
}

TEST(GoodmanKruskalGamma, UndefinedWithoutUntiedPairsAndRefusedOnOtherObjects) {
  const Hierarchy flat = fromGroups({{{1}, {2}, {3}}, {{1, 2, 3}}});
  EXPECT_TRUE(std::isnan(pcl::ibs::goodmanKruskalGamma(flat, flat)));
  const Hierarchy other = fromGroups({{{1}, {2}, {4}}, {{1, 2, 4}}});
  EXPECT_THROW(pcl::ibs::goodmanKruskalGamma(flat, other), std::runtime_error);
}

// --- The whole pipeline on geometry --------------------------------------------------------

pcl::ibs::SceneHierarchyResult
hierarchyOf(const pcl::ibs::Scene& scene,
            pcl::ibs::VoronoiEngine engine = pcl::ibs::defaultVoronoiEngine()) {
  pcl::ibs::SceneHierarchyParameters p;
  p.description.sampling.samples_per_object = 600;
  p.description.ibs.engine = engine;
  pcl::ibs::SceneHierarchy builder;
  builder.setParameters(p);
  return builder.compute(scene);
}

TEST(SceneHierarchy, StacksGroupWithTheirTableBeforeTheTablesJoin) {
  const auto r = hierarchyOf(twoTablesWithStacks(1.f));
  const auto& in = r.interactions;
  ASSERT_EQ(in.size(), 5u);
  // Contacts as built: 1-2, 2-3, 4-5 rest on each other (1 mm); nothing else touches.
  const auto resting = twoTablesResting();
  for (std::size_t i = 0; i < in.size(); ++i)
    for (std::size_t j = i + 1; j < in.size(); ++j) {
      const bool rests = resting.count({in.labels[i], in.labels[j]}) > 0;
      EXPECT_EQ(in.contact(i, j) == 1, rests)
          << "objects " << in.labels[i] << ", " << in.labels[j] << " gap " << in.gap(i, j);
      EXPECT_NEAR(in.weight(i, j), in.weight(j, i), 1e-12);
    }
  const Hierarchy& h = r.hierarchy;
  expectWellFormed(h);
  for (const std::uint32_t on_a : {2u, 3u}) {
    EXPECT_LT(h.rank(on_a, 1), h.rank(on_a, 4)) << "box " << on_a << " joins table b first";
    EXPECT_LT(h.rank(on_a, 1), h.rank(on_a, 5));
  }
  EXPECT_LT(h.rank(5, 4), h.rank(5, 1));
  EXPECT_EQ(h.rank(1, 4), h.levels.size()); // the tables meet at the root only
}

TEST(SceneHierarchy, SameHierarchyTurnedAndWrittenInMillimetres) {
  const auto metres = hierarchyOf(twoTablesWithStacks(1.f));
  const auto millimetres = hierarchyOf(twoTablesWithStacks(1000.f, 0.7f));
  ASSERT_EQ(metres.hierarchy.levels.size(), millimetres.hierarchy.levels.size());
  for (std::size_t level = 0; level < metres.hierarchy.levels.size(); ++level)
    EXPECT_EQ(groups(metres.hierarchy, level), groups(millimetres.hierarchy, level));
  EXPECT_DOUBLE_EQ(pcl::ibs::goodmanKruskalGamma(metres.hierarchy, millimetres.hierarchy), 1.0);
}

TEST(SceneHierarchy, RestingPairsWeighTheSameTurnedInMillimetresAndOnEitherEngine) {
  // W(IBS(i, j)) (eq. 3.1 summed over the pair's IBS) belongs to the geometry: the scene turned
  // a quarter and written in millimetres, or its IBS computed by the other Voronoi engine, gives
  // each resting pair the same weight up to the sampling's rounding and the refinement's other
  // added samples (about 1 % here). Summed over fans from each polygon's first corner, which
  // the engines list in orders of their own, these weights were 5-14 % apart, enough to move
  // box_a2's closeness to its stack across the partner ratio (docs/speed.md, issue 20).
  using pcl::ibs::VoronoiEngine;
  const auto reference = hierarchyOf(twoTablesWithStacks(1.f), VoronoiEngine::Qhull);
  const auto& w0 = reference.interactions;
  for (const auto engine : {VoronoiEngine::Qhull, VoronoiEngine::CGAL})
    for (const bool turned : {false, true}) {
      if (engine == VoronoiEngine::Qhull && !turned)
        continue;
      const auto r = hierarchyOf(turned ? twoTablesWithStacks(1000.f, static_cast<float>(M_PI / 2))
                                        : twoTablesWithStacks(1.f),
                                 engine);
      const auto& in = r.interactions;
      ASSERT_EQ(in.labels, w0.labels);
      for (const auto& [a, b] : twoTablesResting()) {
        const auto i = in.indexOf(a), j = in.indexOf(b);
        EXPECT_GT(w0.weight(i, j), 0.0);
        std::printf("W(%u, %u) %s%s: %.7f (qhull, metres: %.7f)\n", a, b,
                    pcl::ibs::voronoiEngineName(engine), turned ? ", turned mm" : "",
                    in.weight(i, j), w0.weight(i, j));
        EXPECT_NEAR(in.weight(i, j), w0.weight(i, j), 0.03 * w0.weight(i, j))
            << pcl::ibs::voronoiEngineName(engine) << (turned ? ", turned" : "") << ": objects "
            << a << ", " << b;
      }
    }
}

TEST(SceneHierarchy, UnambiguousSceneIsStableOverTau) {
  // Two tables 3.5 m apart, each with what rests on it: whatever tau in 0.1 ... 0.5, what rests
  // on a table joins it before the tables meet, so every hierarchy orders the object pairs the
  // same way and each defined gamma is 1 (appendix C).
  const auto r = hierarchyOf(twoTablesWithStacks(1.f));
  const auto s = pcl::ibs::hierarchyStability(r.interactions);
  ASSERT_EQ(s.gammas.size(), 10u); // 5 thresholds, every pair
  for (const double tau : s.taus) {
    const Hierarchy h = pcl::ibs::buildHierarchy(r.interactions, tau);
    EXPECT_LT(h.rank(2, 1), h.rank(2, 4)) << "tau " << tau;
    EXPECT_LT(h.rank(5, 4), h.rank(5, 1)) << "tau " << tau;
  }
  EXPECT_LT(s.undefined, s.gammas.size());
  for (const double g : s.gammas)
    if (!std::isnan(g)) {
      EXPECT_DOUBLE_EQ(g, 1.0);
    }
}

TEST(SceneHierarchy, RefusesSceneWithoutObjects) {
  pcl::ibs::Scene empty;
  empty.source = "nothing";
  pcl::ibs::SceneHierarchy builder;
  EXPECT_THROW(builder.compute(empty), pcl::ibs::SceneError);
}

} // namespace

namespace {

TEST(BuildHierarchy, MinRuleNeedsBothSidesToCommit) {
  // A floor (1) under a table (2) and a bed (3), a cup (4) on the table; W: floor-table 6,
  // floor-bed 6, table-cup 1, all touching. Out-weights: floor 12, table 7, bed 6, cup 1.
  // Cup-table: R_ratio(cup, table) = 1, R_ratio(table, cup) = 1/7. Sum: 1 + 1/7 > 0.32, the
  // cup joins at level 2 on its own commitment; Min: 2/7 < 0.32, it does not. Floor-table
  // (6/7 and 1/2) and floor-bed (1 and 1/2) pass under both rules.
  const auto in =
      matrices({{0, 6, 6, 0}, {6, 0, 0, 1}, {6, 0, 0, 0}, {0, 1, 0, 0}}, {{0, 1}, {0, 2}, {1, 3}});
  // Partner ratio 0: the rules alone, every pair over tau joining.
  const Hierarchy sum = pcl::ibs::buildHierarchy(in, 0.32, pcl::ibs::ClosenessRule::Sum, 0.0);
  const Hierarchy min = pcl::ibs::buildHierarchy(in, 0.32, pcl::ibs::ClosenessRule::Min, 0.0);
  expectWellFormed(sum);
  expectWellFormed(min);
  EXPECT_EQ(sum.rank(4, 2), 2u);
  EXPECT_GT(min.rank(4, 2), 2u);
  EXPECT_EQ(sum.rank(2, 3), 2u);
  EXPECT_EQ(min.rank(2, 3), 2u);
  const Eigen::MatrixXd c = pcl::ibs::objectCloseness(in, pcl::ibs::ClosenessRule::Min);
  EXPECT_NEAR(c(1, 3), 2.0 / 7.0, 1e-12);
  EXPECT_NEAR(c(0, 1), 1.0, 1e-12);
}

} // namespace
