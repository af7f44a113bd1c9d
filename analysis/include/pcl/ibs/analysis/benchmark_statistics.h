#pragma once
/**
 * \file benchmark_statistics.h
 * Statistics over several runs of the relation benchmark (relation_benchmark.h): one run per
 * data seed and split seed. Per row and test set, the mean accuracy over the runs and a
 * group-bootstrap 95 % interval; for two rows, McNemar's exact test on their paired test
 * predictions and a bootstrap interval of their difference.
 *
 * The bootstrap resamples each run's test groups (a mirrored twin or a hard-negative group is
 * one unit, as the splits keep it), with replacement, as many as the run has, and pools the
 * runs of a replicate (correct / total over all runs). Runs of one data seed share pairs, so the
 * pooled McNemar counts are not independent across split seeds; the intervals are the figure to
 * read, the p-value a paired check of the same predictions.
 */
#include <pcl/ibs/analysis/dataset_features.h>
#include <pcl/ibs/analysis/relation_benchmark.h>

#include <cstddef>
#include <vector>

namespace pcl {
namespace ibs {

/** One benchmark run: its data set (must outlive the run) and result. */
struct BenchmarkRun {
  const LabelledDescriptors* data = nullptr;
  BenchmarkResult result;
  long long data_seed = -1;
  unsigned split_seed = 0;
};

/**
 * The benchmark on every data set with `splits` split seeds each: params.grid.seed, +1, ...
 * (each seeds both splits and the folds). Runs are in data set order, then split seed order.
 * \throws std::runtime_error as runRelationBenchmark, or if splits is 0 or there is no data set.
 */
std::vector<BenchmarkRun> runBenchmarkRuns(const std::vector<const LabelledDescriptors*>& data,
                                           const BenchmarkParameters& params, unsigned splits,
                                           const BenchmarkTrainer& trainer = {});

/** The test sets of a run. */
enum class BenchmarkTestSet { Plain, Hard, OutOfDistribution };

/** A row of the table: a cell of BenchmarkResult::cells, or the majority-class baseline. */
constexpr int kMajorityRow = -1;

struct BenchmarkInterval {
  double mean = 0;            ///< mean of the runs' accuracies
  double low = 0, high = 0;   ///< 2.5 % and 97.5 % quantiles of the bootstrap replicates
  std::size_t test_pairs = 0; ///< over all runs
};

struct BenchmarkStatisticsParameters {
  std::size_t replicates = 2000;
  unsigned seed = 1;
};

/** Mean and group-bootstrap interval of a row's accuracy on a test set. */
BenchmarkInterval accuracyInterval(const std::vector<BenchmarkRun>& runs, int row,
                                   BenchmarkTestSet set,
                                   const BenchmarkStatisticsParameters& params = {});

/** The same for the difference of two rows' accuracies (row_a - row_b), paired: both rows are
 * scored on the same resampled groups. */
BenchmarkInterval differenceInterval(const std::vector<BenchmarkRun>& runs, int row_a, int row_b,
                                     BenchmarkTestSet set,
                                     const BenchmarkStatisticsParameters& params = {});

struct McNemarResult {
  std::size_t only_a = 0; ///< test pairs row a labels right and row b wrong
  std::size_t only_b = 0; ///< the other way round
  double p = 1.0;         ///< two-sided exact p-value
};

/** Two-sided exact McNemar p-value for discordant counts b and c: min(1, 2 P(X <= min(b, c)))
 * with X ~ Binomial(b + c, 1/2); 1 when there is no discordant pair. */
double mcnemarExactP(std::size_t b, std::size_t c);

/** McNemar's exact test of two rows on the test predictions of every run, pooled. */
McNemarResult mcnemarTest(const std::vector<BenchmarkRun>& runs, int row_a, int row_b,
                          BenchmarkTestSet set);

} // namespace ibs
} // namespace pcl
