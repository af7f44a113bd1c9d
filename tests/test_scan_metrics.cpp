// Precision, recall and F1 of support relations (relation_metrics.h), the baselines and the
// contact gate (support_claims.h), and the hand-label reader (scan_evaluation.h): on cases whose
// answer is counted by hand, and on a stack whose contacts are known by construction.
#include "scratch_dir.h"
#include "stacked_scenes.h"

#include <pcl/ibs/analysis/relation_metrics.h>
#include <pcl/ibs/analysis/scan_evaluation.h>
#include <pcl/ibs/analysis/scene_ibs.h>
#include <pcl/ibs/analysis/scene_interactions.h>
#include <pcl/ibs/analysis/support_claims.h>

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <memory>

namespace {

using pcl::ibs::PairLabels;
using pcl::ibs::RelationCounts;
using pcl::ibs::RelationMetric;

const std::string kOn = "on_top_of", kSupports = "supports";

TEST(RelationMetrics, CountsOfASmallCaseCountedByHand) {
  // Truth: 2 on 1, 3 on 2. Claims: 2 on 1 (right), 3 on 1 (wrong: 3 rests on 2), 3 beside 2
  // (a miss), 2 supports 3 (right).
  const PairLabels truth = {{{2, 1}, kOn}, {{1, 2}, kSupports}, {{3, 2}, kOn}, {{2, 3}, kSupports}};
  const PairLabels claims = {{{2, 1}, kOn},
                             {{1, 2}, kSupports},
                             {{3, 1}, kOn},
                             {{1, 3}, kSupports},
                             {{3, 2}, "side_by_side_higher"},
                             {{2, 3}, kSupports}};
  const auto score = pcl::ibs::scoreRelations(truth, claims, {kOn, kSupports});
  const RelationCounts& on = score.per_class.at(kOn);
  EXPECT_EQ(on.true_positives, 1u);
  EXPECT_EQ(on.false_positives, 1u);
  EXPECT_EQ(on.false_negatives, 1u);
  EXPECT_DOUBLE_EQ(on.precision(), 0.5);
  EXPECT_DOUBLE_EQ(on.recall(), 0.5);
  EXPECT_DOUBLE_EQ(on.f1(), 0.5);
  const RelationCounts& sup = score.per_class.at(kSupports);
  EXPECT_EQ(sup.true_positives, 2u);
  EXPECT_EQ(sup.false_positives, 1u);
  EXPECT_EQ(sup.false_negatives, 0u);
  EXPECT_DOUBLE_EQ(sup.precision(), 2.0 / 3.0);
  EXPECT_DOUBLE_EQ(sup.recall(), 1.0);
  EXPECT_DOUBLE_EQ(sup.f1(), 0.8);
  EXPECT_EQ(score.overall.true_positives, 3u);
  EXPECT_EQ(score.overall.false_positives, 2u);
  EXPECT_EQ(score.overall.false_negatives, 1u);
  EXPECT_DOUBLE_EQ(score.overall.precision(), 0.6);
  EXPECT_DOUBLE_EQ(score.overall.recall(), 0.75);
  EXPECT_DOUBLE_EQ(score.overall.f1(), 2.0 / 3.0);
}

TEST(RelationMetrics, UndescribedTruthIsMissedAndNoClaimHasNoPrecision) {
  const PairLabels truth = {{{2, 1}, kOn}};
  const auto score = pcl::ibs::scoreRelations(truth, {}, {kOn});
  EXPECT_EQ(score.overall.false_negatives, 1u);
  EXPECT_DOUBLE_EQ(score.overall.recall(), 0.0);
  EXPECT_TRUE(std::isnan(score.overall.precision()));
  // A claim of a class not scored is not a claim.
  const auto other = pcl::ibs::scoreRelations({}, {{{2, 1}, "encloses"}}, {kOn});
  EXPECT_EQ(other.overall.false_positives, 0u);
}

TEST(RelationMetrics, BootstrapIntervalOverUnits) {
  // Every unit the same: every resample gives the same figure.
  RelationCounts u;
  u.true_positives = 3;
  u.false_positives = 1;
  const auto same = pcl::ibs::bootstrapInterval({u, u, u}, RelationMetric::Precision);
  EXPECT_DOUBLE_EQ(same.low, 0.75);
  EXPECT_DOUBLE_EQ(same.high, 0.75);
  // One unit right, one wrong: resamples are {right, right} (1), mixed (0.5) or {wrong, wrong}
  // (0), a quarter of the draws each end, so the 95 % interval is [0, 1].
  RelationCounts right, wrong;
  right.true_positives = 1;
  wrong.false_positives = 1;
  const auto spread = pcl::ibs::bootstrapInterval({right, wrong}, RelationMetric::Precision);
  EXPECT_DOUBLE_EQ(spread.low, 0.0);
  EXPECT_DOUBLE_EQ(spread.high, 1.0);
  EXPECT_THROW(pcl::ibs::bootstrapInterval({}, RelationMetric::F1), std::runtime_error);
  EXPECT_THROW(pcl::ibs::bootstrapInterval({u}, RelationMetric::F1, 0), std::runtime_error);
}

/** Labels 1 table, 2 box on it, 3 box on box 2, 4 box on the table beside the stack. */
pcl::ibs::Scene cloudStack() {
  pcl::ibs::Scene scene;
  auto slab = [](std::uint32_t label, float x0, float x1, float z0, float z1) {
    pcl::ibs::SceneObject o;
    o.label = label;
    o.name = "object_" + std::to_string(label);
    o.cloud = std::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
    for (float x = x0; x <= x1; x += 0.01f)
      for (float y = 0.f; y <= 0.1f; y += 0.01f)
        for (float z = z0; z <= z1; z += 0.01f)
          o.cloud->push_back(pcl::PointXYZ(x, y, z));
    return o;
  };
  scene.objects = {slab(1, -0.5f, 0.5f, -0.02f, 0.f), slab(2, 0.f, 0.1f, 0.f, 0.1f),
                   slab(3, 0.f, 0.1f, 0.1f, 0.15f), slab(4, 0.3f, 0.4f, 0.f, 0.3f)};
  return scene;
}

TEST(SupportClaims, BaselinesClaimWhatTheirRuleSays) {
  const pcl::ibs::Scene scene = cloudStack();
  const std::vector<pcl::ibs::DirectedPair> candidates = {{2, 1}, {1, 2}, {3, 2}, {2, 3}, {3, 1},
                                                          {1, 3}, {4, 1}, {1, 4}, {4, 2}, {2, 4}};
  // Median heights: table -0.01, box 2 0.05, box 3 0.125, box 4 0.15: the height rule puts the
  // top box on the table (3 over 1) and the tall box 4 on box 2 beside it.
  const PairLabels height = pcl::ibs::heightRuleClaims(scene, Eigen::Vector3f::UnitZ(), candidates);
  EXPECT_EQ(height.at({3, 1}), kOn);
  EXPECT_EQ(height.at({1, 3}), kSupports);
  EXPECT_EQ(height.at({4, 2}), kOn);
  EXPECT_EQ(height.at({2, 4}), kSupports);
  EXPECT_EQ(height.at({3, 2}), kOn);
  EXPECT_EQ(height.size(), candidates.size());
  const PairLabels table = pcl::ibs::everythingOnTableClaims(1, candidates);
  EXPECT_EQ(table, (PairLabels{{{2, 1}, kOn},
                               {{1, 2}, kSupports},
                               {{3, 1}, kOn},
                               {{1, 3}, kSupports},
                               {{4, 1}, kOn},
                               {{1, 4}, kSupports}}));
}

TEST(SupportClaims, ContactGateRemovesTheTransitiveClaimOnAKnownStack) {
  // Two tables 3.5 m apart; on table 1 box 2, on it box 3; on table 4 box 5 (1 mm gaps). A
  // classifier that describes each pair alone calls box 3 on top of table 1 too (the box
  // between them unseen); the scene's IBS says 3 and 1 do not touch.
  const pcl::ibs::Scene scene = pcl_ibs_test::twoTablesWithStacks(1.f);
  const pcl::ibs::SceneIBS ibs = pcl::ibs::computeSceneIBS(scene, {});
  const pcl::ibs::SceneInteractions contacts = pcl::ibs::measureInteractions(
      std::make_shared<const pcl::ibs::IBSMesh>(ibs.surface->getIBS()), ibs.surface->getSamples());
  PairLabels truth;
  for (const auto& [low, high] : pcl_ibs_test::twoTablesResting()) {
    truth[{high, low}] = kOn;
    truth[{low, high}] = kSupports;
  }
  PairLabels claims = truth;
  claims[{3, 1}] = kOn;
  claims[{1, 3}] = kSupports;
  claims[{2, 5}] = "side_by_side_similar";
  const auto before = pcl::ibs::scoreRelations(truth, claims, {kOn, kSupports});
  EXPECT_DOUBLE_EQ(before.overall.precision(), 6.0 / 8.0);

  const auto changes = pcl::ibs::gateSupportByContact(claims, contacts);
  ASSERT_EQ(changes.size(), 2u);
  EXPECT_EQ(changes[0].pair, (pcl::ibs::DirectedPair{1, 3}));
  EXPECT_EQ(changes[0].to, "loosely_below");
  EXPECT_EQ(changes[1].pair, (pcl::ibs::DirectedPair{3, 1}));
  EXPECT_EQ(changes[1].to, "loosely_above");
  // The top box stands a box height (not a sample spacing) above the table.
  EXPECT_GT(changes[1].gap, 5.0 * changes[1].spacing);
  EXPECT_EQ(claims.at({2, 5}), "side_by_side_similar");
  const auto after = pcl::ibs::scoreRelations(truth, claims, {kOn, kSupports});
  EXPECT_DOUBLE_EQ(after.overall.precision(), 1.0);
  EXPECT_DOUBLE_EQ(after.overall.recall(), 1.0);
}

/** Interactions of objects 1-4 whose touching pairs are given (gap 1 mm at 3 mm spacings where
 * they touch, 12 mm elsewhere: a contact a scan hid). */
pcl::ibs::SceneInteractions
interactionsTouching(const std::vector<pcl::ibs::DirectedPair>& touching) {
  pcl::ibs::SceneInteractions s;
  s.labels = {1, 2, 3, 4};
  s.weight = Eigen::MatrixXd::Ones(4, 4);
  s.gap = Eigen::MatrixXd::Constant(4, 4, 0.012);
  s.contact = Eigen::MatrixXi::Zero(4, 4);
  s.spacing.assign(4, 0.003);
  for (const auto& [a, b] : touching) {
    const std::size_t i = s.indexOf(a), j = s.indexOf(b);
    s.contact(i, j) = s.contact(j, i) = 1;
    s.gap(i, j) = s.gap(j, i) = 0.001;
  }
  return s;
}

TEST(SupportClaims, UnchainedGateKeepsTheOnlySupportOfAnObjectAndDropsShortcuts) {
  // Table 1; box 2 on it, box 3 on box 2, neither contact seen (12 mm gaps); cup 4 touching
  // the table, beside box 2. The model claims every true support, the shortcut 3 on 1 and 4
  // on the box beside it.
  const pcl::ibs::SceneInteractions contacts = interactionsTouching({{4, 1}});
  const PairLabels truth = {{{2, 1}, kOn},       {{1, 2}, kSupports}, {{3, 2}, kOn},
                            {{2, 3}, kSupports}, {{4, 1}, kOn},       {{1, 4}, kSupports}};
  PairLabels claims = truth;
  claims[{3, 1}] = kOn;       // a chain's shortcut: 3 on 2, which is on 1
  claims[{1, 3}] = kSupports; // the same, from the table's side
  claims[{4, 2}] = kOn;       // 4 touches the table, not the box
  claims[{2, 4}] = "side_by_side_similar";

  PairLabels unchained = claims;
  const auto changes = pcl::ibs::gateSupportByContact(unchained, contacts, {},
                                                      pcl::ibs::SupportGate::TouchingOrUnchained);
  ASSERT_EQ(changes.size(), 3u);
  EXPECT_EQ(unchained.at({3, 1}), "loosely_above");
  EXPECT_EQ(unchained.at({1, 3}), "loosely_below");
  EXPECT_EQ(unchained.at({4, 2}), "loosely_above");
  EXPECT_EQ(unchained.at({2, 4}), "side_by_side_similar");
  const auto after = pcl::ibs::scoreRelations(truth, unchained, {kOn, kSupports});
  EXPECT_DOUBLE_EQ(after.overall.precision(), 1.0);
  EXPECT_DOUBLE_EQ(after.overall.recall(), 1.0);

  // Touching only: the true supports whose contact was not seen go too.
  PairLabels touching = claims;
  EXPECT_EQ(pcl::ibs::gateSupportByContact(touching, contacts).size(), 7u);
  const auto strict = pcl::ibs::scoreRelations(truth, touching, {kOn, kSupports});
  EXPECT_DOUBLE_EQ(strict.overall.precision(), 1.0);
  EXPECT_DOUBLE_EQ(strict.overall.recall(), 2.0 / 6.0);

  // Seen contacts decide where there are any: box 3 touching box 2 drops 3 on 1 for that alone.
  PairLabels seen = claims;
  pcl::ibs::gateSupportByContact(seen, interactionsTouching({{4, 1}, {3, 2}}), {},
                                 pcl::ibs::SupportGate::TouchingOrUnchained);
  EXPECT_EQ(seen.at({3, 1}), "loosely_above");
  EXPECT_EQ(seen.at({3, 2}), kOn);
  EXPECT_EQ(seen.at({2, 1}), kOn);
}

TEST(ScanEvaluation, HandLabelsReadWithUncertainPairsBothWays) {
  pcl_ibs_test::ScratchDir dir("scan_labels");
  const std::string path = (dir.path() / "labels.json").string();
  std::ofstream(path) << R"({"scans": {"s1": {"rests_on": [[3, 2], [2, 1]], "uncertain": [[4, 2]]},
                             "s2": {"rests_on": []}}})";
  const auto labels = pcl::ibs::readSupportLabels(path);
  ASSERT_EQ(labels.size(), 2u);
  const pcl::ibs::SupportLabels& s1 = labels.at("s1");
  EXPECT_EQ(s1.relations,
            (PairLabels{{{3, 2}, kOn}, {{2, 3}, kSupports}, {{2, 1}, kOn}, {{1, 2}, kSupports}}));
  EXPECT_EQ(s1.uncertain, (std::set<pcl::ibs::DirectedPair>{{4, 2}, {2, 4}}));
  EXPECT_TRUE(labels.at("s2").relations.empty());

  for (const char* bad : {R"({"scans": {"s": {"rests_on": [[2, 2]]}}})",
                          R"({"scans": {"s": {"rests_on": [[2, -1]]}}})", R"({"scans": {"s": {}}})",
                          R"({"scan": {}})", "not json"}) {
    std::ofstream(path) << bad;
    EXPECT_THROW(pcl::ibs::readSupportLabels(path), std::runtime_error) << bad;
  }
  EXPECT_THROW(pcl::ibs::readSupportLabels((dir.path() / "missing.json").string()),
               std::runtime_error);
}

} // namespace
