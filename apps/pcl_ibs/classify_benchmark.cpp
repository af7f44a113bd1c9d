#include "classify_benchmark.h"

#include <pcl/ibs/analysis/relation_benchmark.h>
#include <pcl/ibs/generators/pair_dataset.h>

#include <nlohmann/json.hpp>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

namespace pcl_ibs_cli {
namespace {

std::string percent(double share) {
  char s[16];
  std::snprintf(s, sizeof s, "%.2f", 100.0 * share);
  return s;
}

const char* describe(pcl::ibs::FeatureSet set) {
  using pcl::ibs::FeatureSet;
  switch (set) {
  case FeatureSet::DIS:
    return "DIS (thesis: absolute, metres)";
  case FeatureSet::DISN:
    return "DIS signed, normalised";
  case FeatureSet::BOX:
    return "bounding boxes (16 numbers)";
  case FeatureSet::PDDBN:
    return "PDDB + DIS signed";
  default:
    return "IBS (thesis 3.4)";
  }
}

} // namespace

bool recordsGroups(const std::string& dataset) {
  for (const auto& e : pcl::ibs::readPairIndex(dataset).pairs)
    if (!e.group.empty())
      return true;
  return false;
}

int benchmarkReport(const std::string& dataset, const LabelledDescriptors& data,
                    const std::string& dir, const pcl::ibs::GridSearchParameters& grid,
                    bool quiet) {
  namespace fs = std::filesystem;
  pcl::ibs::BenchmarkParameters params;
  params.grid = grid;
  const auto result = pcl::ibs::runRelationBenchmark(
      data, params,
      [&](const char* what, pcl::ibs::RelationClassifier& classifier,
          const std::vector<pcl::ibs::RelationDescriptor>& descriptors,
          const std::vector<int>& labels, pcl::ibs::GridSearchResult& search) {
        if (!quiet)
          std::fprintf(stderr, "[pcl_ibs] %s, %s: %zu training pairs\n",
                       pcl::ibs::toString(classifier.getFeatureSet()), what, labels.size());
        return trainWithProgress(classifier, descriptors, labels, quiet, search);
      });

  std::map<std::string, std::size_t> hard_kinds;
  for (std::size_t i : result.split.test)
    if (!data.hard[i].empty())
      ++hard_kinds[data.hard[i]];
  std::string kinds;
  for (const auto& [k, n] : hard_kinds)
    kinds += (kinds.empty() ? "" : ", ") + k + " " + std::to_string(n);

  const pcl::ibs::BenchmarkCell* pddb = nullptr;
  const pcl::ibs::BenchmarkCell* box = nullptr;
  for (const auto& c : result.cells) {
    if (c.set == pcl::ibs::FeatureSet::PDDB)
      pddb = &c;
    if (c.set == pcl::ibs::FeatureSet::BOX)
      box = &c;
  }

  std::ostringstream md;
  md << "## Benchmark (issue 8): accuracy %, test pairs\n\n"
     << "| features | what | plain | hard negatives | hard groups all right | out of "
        "distribution |\n|---|---|---|---|---|---|\n";
  nlohmann::json json_cells = nlohmann::json::object();
  for (const auto& c : result.cells) {
    md << "| " << pcl::ibs::toString(c.set) << " | " << describe(c.set) << " | "
       << percent(c.plain.accuracy()) << " | " << percent(c.hard.accuracy()) << " | "
       << c.hard_groups_right << "/" << c.hard_groups << " | " << percent(c.ood.accuracy())
       << " |\n";
    json_cells[pcl::ibs::toString(c.set)] = {{"plain_accuracy", c.plain.accuracy()},
                                             {"hard_accuracy", c.hard.accuracy()},
                                             {"hard_groups_right", c.hard_groups_right},
                                             {"hard_groups", c.hard_groups},
                                             {"ood_accuracy", c.ood.accuracy()},
                                             {"cv_accuracy", c.search.best.accuracy},
                                             {"ood_cv_accuracy", c.ood_search.best.accuracy},
                                             {"log2_c", c.search.best.log2_c},
                                             {"log2_gamma", c.search.best.log2_gamma}};
  }
  md << "\n### Hard negatives by kind: test pairs right / in all\n\n| features |";
  for (const auto& [k, n] : hard_kinds)
    md << " " << k << " |";
  md << "\n|---|";
  for (std::size_t k = 0; k < hard_kinds.size(); ++k)
    md << "---|";
  md << "\n";
  for (const auto& c : result.cells) {
    md << "| " << pcl::ibs::toString(c.set) << " |";
    for (const auto& [k, n] : hard_kinds) {
      const auto it = c.hard_by_kind.find(k);
      md << " " << (it == c.hard_by_kind.end() ? 0 : it->second.first) << "/" << n << " |";
    }
    md << "\n";
  }
  md << "\nGroup split (70/30 by group: mirrored twins and hard-negative groups on one side, also "
        "in the cross-validation folds): "
     << result.split.train.size() << " training pairs; " << result.plain_test << " plain and "
     << result.hard_test << " hard-negative test pairs (" << kinds << ").\n";
  char line[512];
  std::snprintf(line, sizeof line,
                "Out-of-distribution split: %zu training pairs (families other than furniture "
                "and household, size <= %.3f m), %zu test pairs (furniture or household "
                "meshes, or size > %.3f m); size = the larger bounding-box diagonal of the "
                "pair.\n",
                result.ood.train.size(), result.ood_size_train_max, result.ood.test.size(),
                result.ood_size_test_min);
  md << line;
  if (pddb && box) {
    const double overall =
        (pddb->plain.accuracy() * result.plain_test + pddb->hard.accuracy() * result.hard_test) /
        static_cast<double>(result.plain_test + result.hard_test);
    std::snprintf(line, sizeof line,
                  "\nIssue 8's goals: PDDB overall (plain + hard test pairs) %.2f %% (goal >= "
                  "85); PDDB - BOX on the hard negatives %+.2f points (goal >= +25).\n",
                  100.0 * overall, 100.0 * (pddb->hard.accuracy() - box->hard.accuracy()));
    md << line;
  }
  md << "\nFeatures: " << data.descriptors.size() << " pairs of '" << dataset << "' (seed "
     << data.seed << "), " << data.computed << " computed, " << data.from_cache
     << " from the cache.\n";

  std::error_code ec;
  fs::create_directories(dir, ec);
  std::ofstream md_file(fs::path(dir) / "benchmark.md");
  md_file << md.str();
  std::ofstream json_file(fs::path(dir) / "benchmark.json");
  json_file << nlohmann::json({{"dataset", dataset},
                               {"dataset_seed", data.seed},
                               {"split_seed", grid.seed},
                               {"train_pairs", result.split.train.size()},
                               {"plain_test_pairs", result.plain_test},
                               {"hard_test_pairs", result.hard_test},
                               {"ood_train_pairs", result.ood.train.size()},
                               {"ood_test_pairs", result.ood.test.size()},
                               {"sets", json_cells}})
                   .dump(1)
            << "\n";
  if (!md_file || !json_file)
    throw std::runtime_error("cannot write the benchmark into '" + dir + "'");
  std::printf("%s", md.str().c_str());
  return 0;
}

} // namespace pcl_ibs_cli
