#include <pcl/ibs/analysis/benchmark_report.h>

#include <pcl/ibs/analysis/relation_benchmark.h>

#include <cstdio>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>

namespace pcl {
namespace ibs {
namespace {

const char* rowDescription(FeatureSet set) {
  switch (set) {
  case FeatureSet::DIS:
    return "DIS (thesis: absolute, metres)";
  case FeatureSet::DISN:
    return "DIS signed, normalised";
  case FeatureSet::BOX:
    return "bounding boxes (16 numbers, scaled per dimension)";
  case FeatureSet::PDDBN:
    return "PDDB + DIS signed";
  case FeatureSet::PDIL:
    return "PDI + IBS layout (up-axis frame, whole IBS)";
  case FeatureSet::PDDBL:
    return "PDDB + IBS layout";
  case FeatureSet::PDDBBOX:
    return "PDDB + BOX (fused)";
  case FeatureSet::PDDBLBOX:
    return "PDDB + IBS layout + BOX (fused)";
  default:
    return "IBS (thesis 3.4)";
  }
}

constexpr BenchmarkTestSet kSets[] = {BenchmarkTestSet::Plain, BenchmarkTestSet::Hard,
                                      BenchmarkTestSet::OutOfDistribution};
const char* setName(BenchmarkTestSet s) {
  return s == BenchmarkTestSet::Plain ? "plain" : s == BenchmarkTestSet::Hard ? "hard" : "ood";
}

/** "87.75 [84.10, 90.92]" in percent (points for a difference, signed). */
std::string cellText(const BenchmarkInterval& v, bool signed_points = false) {
  char s[64];
  std::snprintf(s, sizeof s, signed_points ? "%+.2f [%+.2f, %+.2f]" : "%.2f [%.2f, %.2f]",
                100 * v.mean, 100 * v.low, 100 * v.high);
  return s;
}

nlohmann::json intervalJson(const BenchmarkInterval& v) {
  return {{"mean", v.mean}, {"low", v.low}, {"high", v.high}, {"test_pairs", v.test_pairs}};
}

int rowIndex(const std::vector<BenchmarkRun>& runs, FeatureSet set) {
  const auto& cells = runs.front().result.cells;
  for (std::size_t k = 0; k < cells.size(); ++k)
    if (cells[k].set == set)
      return static_cast<int>(k);
  return -2;
}

} // namespace

BenchmarkReport benchmarkReport(const std::vector<BenchmarkRun>& runs,
                                const std::vector<const LabelledDescriptors*>& data,
                                const BenchmarkManifest& manifest) {
  // A library entry point now (it was the command's own code, which never called it so).
  if (runs.empty())
    throw std::invalid_argument("benchmarkReport: no runs");
  if (data.size() != manifest.datasets.size())
    throw std::invalid_argument("benchmarkReport: " + std::to_string(data.size()) +
                                " data sets for " + std::to_string(manifest.datasets.size()) +
                                " manifest entries");
  const auto& first = runs.front().result;
  std::vector<int> rows;
  for (std::size_t k = 0; k < first.cells.size(); ++k)
    rows.push_back(static_cast<int>(k));
  rows.push_back(kMajorityRow);
  auto rowName = [&](int row) {
    return row == kMajorityRow ? std::string("majority")
                               : std::string(toString(first.cells[row].set));
  };

  std::ostringstream md;
  std::set<long long> data_seeds;
  for (const auto* d : data)
    data_seeds.insert(d->seed);
  md << "## Benchmark: accuracy % on test pairs, mean of " << runs.size() << " runs ("
     << data.size() << " data sets x " << manifest.splits
     << " split seeds) [group-bootstrap 95 % interval]\n\n"
     << "| features | what | plain | hard negatives | hard groups all right | out of "
        "distribution |\n|---|---|---|---|---|---|\n";
  nlohmann::json json_rows = nlohmann::json::object();
  for (int row : rows) {
    std::size_t groups_right = 0, groups = 0;
    for (const auto& run : runs) {
      const auto& c = row == kMajorityRow ? run.result.majority : run.result.cells[row];
      groups_right += c.hard_groups_right;
      groups += c.hard_groups;
    }
    md << "| " << rowName(row) << " | "
       << (row == kMajorityRow ? "most frequent training class"
                               : rowDescription(first.cells[row].set));
    nlohmann::json j;
    for (const auto set : kSets) {
      const auto v = accuracyInterval(runs, row, set);
      md << " | " << cellText(v);
      if (set == BenchmarkTestSet::Hard)
        md << " | " << groups_right << " / " << groups;
      j[setName(set)] = intervalJson(v);
    }
    j["hard_groups_right"] = groups_right;
    j["hard_groups"] = groups;
    json_rows[rowName(row)] = j;
    md << " |\n";
  }

  // Each IBS row that is in the table (PDDB, the thesis's, first) against BOX on the same pairs.
  nlohmann::json json_paired = nlohmann::json::object(), json_vs_box = nlohmann::json::object();
  const int box = rowIndex(runs, FeatureSet::BOX);
  for (const FeatureSet paired : {FeatureSet::PDDB, FeatureSet::PDIL, FeatureSet::PDDBL,
                                  FeatureSet::PDDBBOX, FeatureSet::PDDBLBOX}) {
    const int row = rowIndex(runs, paired);
    if (row < 0 || box < 0)
      continue;
    const std::string name = toString(paired);
    md << "\n### " << name << " vs BOX, paired on the same test pairs\n\n"
       << "| test set | " << name << " - BOX, points [95 % interval] | " << name
       << " right, BOX wrong | BOX right, " << name
       << " wrong | McNemar exact p |\n|---|---|---|---|---|\n";
    nlohmann::json j = nlohmann::json::object();
    for (const auto set : kSets) {
      const auto d = differenceInterval(runs, row, box, set);
      const auto m = mcnemarTest(runs, row, box, set);
      char p[32];
      std::snprintf(p, sizeof p, "%.3g", m.p);
      md << "| " << setName(set) << " | " << cellText(d, true) << " | " << m.only_a << " | "
         << m.only_b << " | " << p << " |\n";
      j[setName(set)] = {{"difference", intervalJson(d)},
                         {name == "PDDB" ? "pddb_only_right" : "row_only_right", m.only_a},
                         {"box_only_right", m.only_b},
                         {"mcnemar_p", m.p}};
    }
    (paired == FeatureSet::PDDB ? json_paired : json_vs_box[name]) = j;
    if (paired == FeatureSet::PDDB)
      md << "\nMcNemar counts pool every run's test pairs; runs of one data seed share pairs, so "
            "they are not independent: the intervals are the figure to read.\n";
  }

  // Hard negatives by kind, pooled over the runs.
  std::map<std::string, std::size_t> kind_pairs;
  for (const auto& run : runs)
    for (const auto& [k, n] : run.result.cells.front().hard_by_kind)
      kind_pairs[k] += n.second;
  md << "\n### Hard negatives by kind, pooled over the runs: test pairs right / in all\n\n"
        "| features |";
  for (const auto& [k, n] : kind_pairs)
    md << " " << k << " |";
  md << "\n|---|";
  for (std::size_t k = 0; k < kind_pairs.size(); ++k)
    md << "---|";
  md << "\n";
  for (int row : rows) {
    md << "| " << rowName(row) << " |";
    for (const auto& [k, n] : kind_pairs) {
      std::size_t right = 0;
      for (const auto& run : runs) {
        const auto& c = row == kMajorityRow ? run.result.majority : run.result.cells[row];
        const auto it = c.hard_by_kind.find(k);
        right += it == c.hard_by_kind.end() ? 0 : it->second.first;
      }
      md << " " << right << "/" << n << " |";
    }
    md << "\n";
  }

  // The runs and the manifest.
  md << "\n### Runs\n\n| data seed | split seed | training pairs | plain / hard test | left out "
        "(mesh files on both sides) | mesh files train / test | OOD training / test | OOD left "
        "out (mesh files) |\n|---|---|---|---|---|---|---|---|\n";
  nlohmann::json json_runs = nlohmann::json::array();
  for (const auto& run : runs) {
    const auto& r = run.result;
    md << "| " << run.data_seed << " | " << run.split_seed << " | " << r.split.train.size() << " | "
       << r.plain_test << " / " << r.hard_test << " | " << r.split.mixed_left_out << " | "
       << r.split.train_meshes << " / " << r.split.test_meshes << " | " << r.ood.train.size()
       << " / " << r.ood.test.size() << " | " << r.ood.mixed_left_out << " |\n";
    nlohmann::json chosen = nlohmann::json::object();
    for (const auto& c : r.cells)
      chosen[toString(c.set)] = {{"split",
                                  {{"log2_c", c.search.best.log2_c},
                                   {"log2_gamma", c.search.best.log2_gamma},
                                   {"cv_accuracy", c.search.best.accuracy}}},
                                 {"ood",
                                  {{"log2_c", c.ood_search.best.log2_c},
                                   {"log2_gamma", c.ood_search.best.log2_gamma},
                                   {"cv_accuracy", c.ood_search.best.accuracy}}}};
    json_runs.push_back({{"data_seed", run.data_seed},
                         {"split_seed", run.split_seed},
                         {"train_pairs", r.split.train.size()},
                         {"plain_test_pairs", r.plain_test},
                         {"hard_test_pairs", r.hard_test},
                         {"split_mixed_left_out", r.split.mixed_left_out},
                         {"split_train_meshes", r.split.train_meshes},
                         {"split_test_meshes", r.split.test_meshes},
                         {"ood_train_pairs", r.ood.train.size()},
                         {"ood_test_pairs", r.ood.test.size()},
                         {"ood_mixed_left_out", r.ood.mixed_left_out},
                         {"ood_size_train_max", r.ood_size_train_max},
                         {"ood_size_test_min", r.ood_size_test_min},
                         {"chosen", chosen}});
  }
  const auto& g = manifest.grid;
  const std::string commit = manifest.commit.empty() ? "unknown" : manifest.commit;
  nlohmann::json manifest_json = {
      {"commit", commit},
      {"datasets", manifest.datasets},
      {"data_seeds", std::vector<long long>(data_seeds.begin(), data_seeds.end())},
      {"split_seeds", {g.seed, g.seed + manifest.splits - 1}},
      {"grid",
       {{"log2_c", {g.log2_c_min, g.log2_c_max}},
        {"log2_gamma", {g.log2_gamma_min, g.log2_gamma_max}},
        {"coarse_step", g.coarse_step},
        {"folds", g.folds},
        {"max_rounds", g.max_rounds},
        {"min_gain", g.min_gain}}},
      {"descriptor_parameters", manifest.descriptor_key},
      {"bootstrap_replicates", BenchmarkStatisticsParameters().replicates}};
  md << "\nManifest: commit " << commit << "; data sets";
  for (std::size_t k = 0; k < data.size(); ++k)
    md << " '" << manifest.datasets[k] << "' (seed " << data[k]->seed << ", "
       << data[k]->descriptors.size() << " pairs)";
  md << "; split seeds " << g.seed << "-" << g.seed + manifest.splits - 1 << "; grid log2 C "
     << g.log2_c_min << ".." << g.log2_c_max << ", log2 gamma " << g.log2_gamma_min << ".."
     << g.log2_gamma_max << ", coarse step " << g.coarse_step << ", " << g.folds << " group folds, "
     << g.max_rounds
     << " refinement rounds; chosen C and gamma per cell and run: benchmark.json (runs[].chosen)."
     << "\n";

  BenchmarkReport report;
  report.markdown = md.str();
  report.json = {{"manifest", manifest_json},
                 {"rows", json_rows},
                 {"pddb_vs_box", json_paired},
                 {"vs_box", json_vs_box},
                 {"runs", json_runs}};
  return report;
}

} // namespace ibs
} // namespace pcl
