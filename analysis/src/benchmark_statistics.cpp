#include <pcl/ibs/analysis/benchmark_statistics.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <random>
#include <stdexcept>
#include <string>

namespace pcl {
namespace ibs {
namespace {

const BenchmarkCell& rowOf(const BenchmarkResult& r, int row) {
  if (row == kMajorityRow)
    return r.majority;
  if (row < 0 || static_cast<std::size_t>(row) >= r.cells.size())
    throw std::runtime_error("benchmark statistics: no row " + std::to_string(row));
  return r.cells[static_cast<std::size_t>(row)];
}

const std::vector<std::size_t>& testPairs(const BenchmarkResult& r, BenchmarkTestSet set) {
  return set == BenchmarkTestSet::Plain  ? r.plain
         : set == BenchmarkTestSet::Hard ? r.hard
                                         : r.ood.test;
}

const std::vector<int>& predictions(const BenchmarkCell& c, BenchmarkTestSet set) {
  return set == BenchmarkTestSet::Plain  ? c.plain_predicted
         : set == BenchmarkTestSet::Hard ? c.hard_predicted
                                         : c.ood_predicted;
}

/** Per test group of a run (a resampling unit): for each row asked, its right answers; and the
 * group's pair count. */
struct Unit {
  std::size_t pairs = 0;
  std::vector<std::size_t> right; ///< parallel to the rows asked
};

std::vector<Unit> unitsOf(const BenchmarkRun& run, const std::vector<int>& rows,
                          BenchmarkTestSet set) {
  const auto& at = testPairs(run.result, set);
  std::map<std::string, std::size_t> unit_of;
  std::vector<Unit> units;
  for (std::size_t k = 0; k < at.size(); ++k) {
    const std::size_t i = at[k];
    const auto [it, fresh] = unit_of.emplace(run.data->groups[i], units.size());
    if (fresh)
      units.push_back({0, std::vector<std::size_t>(rows.size(), 0)});
    Unit& u = units[it->second];
    ++u.pairs;
    for (std::size_t r = 0; r < rows.size(); ++r) {
      const auto& predicted = predictions(rowOf(run.result, rows[r]), set);
      if (predicted.size() != at.size())
        throw std::runtime_error("benchmark statistics: a row lacks its test predictions");
      u.right[r] += predicted[k] == run.data->labels[i];
    }
  }
  return units;
}

double quantileOf(std::vector<double> v, double q) {
  std::sort(v.begin(), v.end());
  const double at = q * static_cast<double>(v.size() - 1);
  const auto k = static_cast<std::size_t>(at);
  const double f = at - static_cast<double>(k);
  return k + 1 < v.size() ? v[k] * (1 - f) + v[k + 1] * f : v[k];
}

/** Mean over runs of (accuracy of rows[0]) - (accuracy of rows[1], if given), and the bootstrap
 * interval of the pooled statistic. */
BenchmarkInterval bootstrap(const std::vector<BenchmarkRun>& runs, const std::vector<int>& rows,
                            BenchmarkTestSet set, const BenchmarkStatisticsParameters& params) {
  auto statistic = [&](const std::vector<std::size_t>& right, std::size_t pairs) {
    const double a = static_cast<double>(right[0]) / static_cast<double>(pairs);
    return rows.size() > 1 ? a - static_cast<double>(right[1]) / static_cast<double>(pairs) : a;
  };
  std::vector<std::vector<Unit>> units;
  BenchmarkInterval out;
  std::size_t runs_with_pairs = 0;
  for (const auto& run : runs) {
    units.push_back(unitsOf(run, rows, set));
    std::vector<std::size_t> right(rows.size(), 0);
    std::size_t pairs = 0;
    for (const auto& u : units.back()) {
      pairs += u.pairs;
      for (std::size_t r = 0; r < rows.size(); ++r)
        right[r] += u.right[r];
    }
    if (pairs) {
      out.mean += statistic(right, pairs);
      ++runs_with_pairs;
    }
    out.test_pairs += pairs;
  }
  if (!runs_with_pairs)
    return out;
  out.mean /= static_cast<double>(runs_with_pairs);
  // Raw mt19937 output (no std distributions), so a seed gives the same interval everywhere.
  std::mt19937 rng(params.seed);
  std::vector<double> replicate;
  for (std::size_t b = 0; b < params.replicates; ++b) {
    std::vector<std::size_t> right(rows.size(), 0);
    std::size_t pairs = 0;
    for (const auto& run_units : units)
      for (std::size_t k = 0; k < run_units.size(); ++k) {
        const Unit& u = run_units[rng() % run_units.size()];
        pairs += u.pairs;
        for (std::size_t r = 0; r < rows.size(); ++r)
          right[r] += u.right[r];
      }
    replicate.push_back(statistic(right, pairs));
  }
  out.low = quantileOf(replicate, 0.025);
  out.high = quantileOf(replicate, 0.975);
  return out;
}

} // namespace

std::vector<BenchmarkRun> runBenchmarkRuns(const std::vector<const LabelledDescriptors*>& data,
                                           const BenchmarkParameters& params, unsigned splits,
                                           const BenchmarkTrainer& trainer) {
  if (data.empty() || splits == 0)
    throw std::runtime_error("the benchmark needs a data set and at least one split");
  std::vector<BenchmarkRun> runs;
  for (const LabelledDescriptors* d : data)
    for (unsigned k = 0; k < splits; ++k) {
      BenchmarkParameters p = params;
      p.grid.seed = params.grid.seed + k;
      BenchmarkRun run;
      run.data = d;
      run.data_seed = d->seed;
      run.split_seed = p.grid.seed;
      run.result = runRelationBenchmark(*d, p, trainer);
      runs.push_back(std::move(run));
    }
  return runs;
}

BenchmarkInterval accuracyInterval(const std::vector<BenchmarkRun>& runs, int row,
                                   BenchmarkTestSet set,
                                   const BenchmarkStatisticsParameters& params) {
  return bootstrap(runs, {row}, set, params);
}

BenchmarkInterval differenceInterval(const std::vector<BenchmarkRun>& runs, int row_a, int row_b,
                                     BenchmarkTestSet set,
                                     const BenchmarkStatisticsParameters& params) {
  return bootstrap(runs, {row_a, row_b}, set, params);
}

double mcnemarExactP(std::size_t b, std::size_t c) {
  const std::size_t n = b + c, k = std::min(b, c);
  if (n == 0)
    return 1.0;
  // P(X <= k) for X ~ Binomial(n, 1/2), term by term in logs (n may be in the thousands).
  double tail = 0;
  for (std::size_t j = 0; j <= k; ++j)
    tail += std::exp(std::lgamma(n + 1.0) - std::lgamma(j + 1.0) - std::lgamma(n - j + 1.0) -
                     static_cast<double>(n) * std::log(2.0));
  return std::min(1.0, 2 * tail);
}

McNemarResult mcnemarTest(const std::vector<BenchmarkRun>& runs, int row_a, int row_b,
                          BenchmarkTestSet set) {
  McNemarResult out;
  for (const auto& run : runs) {
    const auto& at = testPairs(run.result, set);
    const auto& a = predictions(rowOf(run.result, row_a), set);
    const auto& b = predictions(rowOf(run.result, row_b), set);
    if (a.size() != at.size() || b.size() != at.size())
      throw std::runtime_error("benchmark statistics: a row lacks its test predictions");
    for (std::size_t k = 0; k < at.size(); ++k) {
      const int truth = run.data->labels[at[k]];
      const bool ra = a[k] == truth, rb = b[k] == truth;
      out.only_a += ra && !rb;
      out.only_b += rb && !ra;
    }
  }
  out.p = mcnemarExactP(out.only_a, out.only_b);
  return out;
}

} // namespace ibs
} // namespace pcl
