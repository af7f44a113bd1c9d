// The benchmark's statistics (benchmark_statistics.h) on runs whose answers are known: McNemar's
// exact p-values worked out by hand, bootstrap intervals that must be degenerate or must match
// the binomial standard error, and resampling by group, not by pair.
#include <pcl/ibs/analysis/benchmark_statistics.h>

#include <gtest/gtest.h>

#include <cmath>
#include <string>

namespace {

using pcl::ibs::BenchmarkRun;
using pcl::ibs::BenchmarkTestSet;

/** A data set of `groups` groups of `per_group` pairs, all of class 1, every pair a plain test
 * pair of the run; row 0 is right on the groups where right_a(g), row 1 where right_b(g). */
template <typename A, typename B>
BenchmarkRun makeRun(pcl::ibs::LabelledDescriptors& d, int groups, int per_group, A right_a,
                     B right_b) {
  BenchmarkRun run;
  run.data = &d;
  run.result.cells.resize(2);
  for (int g = 0; g < groups; ++g)
    for (int k = 0; k < per_group; ++k) {
      run.result.plain.push_back(d.labels.size());
      d.labels.push_back(1);
      d.groups.push_back("g" + std::to_string(g));
      run.result.cells[0].plain_predicted.push_back(right_a(g) ? 1 : 2);
      run.result.cells[1].plain_predicted.push_back(right_b(g) ? 1 : 2);
      run.result.majority.plain_predicted.push_back(1);
    }
  return run;
}

TEST(BenchmarkStatistics, McNemarExactPValuesByHand) {
  EXPECT_DOUBLE_EQ(pcl::ibs::mcnemarExactP(0, 0), 1.0);
  EXPECT_NEAR(pcl::ibs::mcnemarExactP(0, 6), 2.0 / 64, 1e-12);        // 2 * 0.5^6
  EXPECT_NEAR(pcl::ibs::mcnemarExactP(9, 1), 2.0 * 11 / 1024, 1e-12); // 2 * (1 + 10) / 2^10
  EXPECT_NEAR(pcl::ibs::mcnemarExactP(3, 5), 2.0 * 93 / 256, 1e-12);  // 2 * (1+8+28+56)/2^8
  EXPECT_DOUBLE_EQ(pcl::ibs::mcnemarExactP(5, 5), 1.0);
  // Large counts stay finite: 500 vs 600 discordant pairs, p about 0.0028 (normal approx.).
  const double p = pcl::ibs::mcnemarExactP(500, 600);
  EXPECT_GT(p, 0.001);
  EXPECT_LT(p, 0.005);
}

TEST(BenchmarkStatistics, McNemarCountsDiscordantPairs) {
  pcl::ibs::LabelledDescriptors d;
  // Row 0 right on groups 0..5, row 1 right on groups 4..9: 4 groups x 2 pairs each way.
  std::vector<BenchmarkRun> runs = {makeRun(
      d, 10, 2, [](int g) { return g < 6; }, [](int g) { return g >= 4; })};
  const auto m = pcl::ibs::mcnemarTest(runs, 0, 1, BenchmarkTestSet::Plain);
  EXPECT_EQ(m.only_a, 8u);
  EXPECT_EQ(m.only_b, 8u);
  EXPECT_DOUBLE_EQ(m.p, 1.0);
}

TEST(BenchmarkStatistics, IntervalsAreDegenerateWhenEveryReplicateAgrees) {
  pcl::ibs::LabelledDescriptors d;
  std::vector<BenchmarkRun> runs = {makeRun(
      d, 30, 2, [](int) { return true; }, [](int) { return false; })};
  const auto all = pcl::ibs::accuracyInterval(runs, 0, BenchmarkTestSet::Plain);
  EXPECT_DOUBLE_EQ(all.mean, 1.0);
  EXPECT_DOUBLE_EQ(all.low, 1.0);
  EXPECT_DOUBLE_EQ(all.high, 1.0);
  EXPECT_EQ(all.test_pairs, 60u);
  const auto none = pcl::ibs::accuracyInterval(runs, 1, BenchmarkTestSet::Plain);
  EXPECT_DOUBLE_EQ(none.high, 0.0);
  const auto diff = pcl::ibs::differenceInterval(runs, 0, 1, BenchmarkTestSet::Plain);
  EXPECT_DOUBLE_EQ(diff.low, 1.0);
  const auto majority =
      pcl::ibs::accuracyInterval(runs, pcl::ibs::kMajorityRow, BenchmarkTestSet::Plain);
  EXPECT_DOUBLE_EQ(majority.mean, 1.0);
}

TEST(BenchmarkStatistics, IntervalMatchesTheBinomialErrorOfTheGroups) {
  // 100 groups, half right: the 95 % interval of a share of 100 independent units is about
  // 0.5 +- 1.96 * sqrt(0.25 / 100) = [0.40, 0.60], however many pairs a group holds.
  for (int per_group : {1, 4}) {
    pcl::ibs::LabelledDescriptors d;
    std::vector<BenchmarkRun> runs = {makeRun(
        d, 100, per_group, [](int g) { return g % 2 == 0; }, [](int) { return true; })};
    const auto v = pcl::ibs::accuracyInterval(runs, 0, BenchmarkTestSet::Plain);
    EXPECT_DOUBLE_EQ(v.mean, 0.5);
    EXPECT_NEAR(v.low, 0.40, 0.025) << per_group << " pairs a group";
    EXPECT_NEAR(v.high, 0.60, 0.025) << per_group << " pairs a group";
  }
}

TEST(BenchmarkStatistics, PoolsTheRunsOfAReplicate) {
  // Two runs of 50 groups, one all right, one all wrong: the mean is 0.5, and the pooled
  // replicate always holds 50 groups of each, so the interval is degenerate at 0.5.
  pcl::ibs::LabelledDescriptors d1, d2;
  std::vector<BenchmarkRun> runs = {
      makeRun(
          d1, 50, 2, [](int) { return true; }, [](int) { return true; }),
      makeRun(
          d2, 50, 2, [](int) { return false; }, [](int) { return true; })};
  const auto v = pcl::ibs::accuracyInterval(runs, 0, BenchmarkTestSet::Plain);
  EXPECT_DOUBLE_EQ(v.mean, 0.5);
  EXPECT_DOUBLE_EQ(v.low, 0.5);
  EXPECT_DOUBLE_EQ(v.high, 0.5);
}

} // namespace
