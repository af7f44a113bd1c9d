#include "classify_report.h"

#include "classify_benchmark.h"
#include "dataset_descriptors.h"

#include <pcl/ibs/analysis/confusion_matrix.h>
#include <pcl/ibs/analysis/dataset_features.h>
#include <pcl/ibs/analysis/relation_benchmark.h>
#include <pcl/ibs/analysis/relation_experiment.h>

#include <nlohmann/json.hpp>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace pcl_ibs_cli {
namespace {

using pcl::ibs::ExperimentCell;
using pcl::ibs::FeatureSet;

std::vector<std::string> namesOf(const pcl::ibs::ConfusionMatrix& m,
                                 const pcl::ibs::RelationClassifier& c) {
  std::vector<std::string> names;
  for (int id : m.classes())
    names.push_back(c.className(id));
  return names;
}

std::string percent(double share) {
  char s[16];
  std::snprintf(s, sizeof s, "%.2f", 100.0 * share);
  return s;
}

std::string perClassTable(const pcl::ibs::ConfusionMatrix& m,
                          const pcl::ibs::RelationClassifier& c) {
  std::ostringstream s;
  s << "| class | test pairs | accuracy % |\n|---|---|---|\n";
  for (std::size_t t = 0; t < m.classes().size(); ++t) {
    std::size_t n = 0;
    for (std::size_t p = 0; p < m.classes().size(); ++p)
      n += m.count(t, p);
    s << "| " << m.classes()[t] << " " << c.className(m.classes()[t]) << " | " << n << " | "
      << (n ? percent(m.classAccuracy(t)) : "-") << " |\n";
  }
  return s.str();
}

/** The benchmark's rows: --sets A,B,... or the library's, with the layout rows when the
 * descriptors have the layout part. */
std::vector<FeatureSet> benchmarkSets(const Options& opt, bool layout) {
  std::vector<FeatureSet> sets;
  if (opt.has("sets")) {
    std::stringstream list(opt.get("sets"));
    std::string name;
    while (std::getline(list, name, ',')) {
      FeatureSet set;
      if (!pcl::ibs::parseFeatureSet(name, set))
        throw UsageError("--sets: '" + name + "' is not a feature set");
      sets.push_back(set);
    }
    if (sets.empty())
      throw UsageError("--sets needs at least one feature set");
  } else {
    sets = pcl::ibs::BenchmarkParameters().sets;
    if (layout)
      sets.insert(sets.end(),
                  {FeatureSet::PDIL, FeatureSet::PDDBL, FeatureSet::PDDBBOX, FeatureSet::PDDBLBOX});
  }
  for (const FeatureSet set : sets)
    if (!layout && needsLayout(set))
      throw UsageError(std::string("--sets: ") + pcl::ibs::toString(set) +
                       " needs the layout part (--layout-samples N)");
  return sets;
}

} // namespace

int report(const Options& opt, const pcl::ibs::GridSearchParameters& grid) {
  namespace fs = std::filesystem;
  if (opt.positional().size() < 2)
    throw UsageError("expected 'pcl_ibs classify report DATASET... --output DIR' (see --help)");
  const std::vector<std::string> datasets(opt.positional().begin() + 1, opt.positional().end());
  const std::string dir = opt.get("output");
  if (dir.empty())
    throw UsageError("--output DIR is required");
  if (fs::exists(dir) && !fs::is_directory(dir))
    throw UsageError("--output '" + dir + "' is not a folder");
  const DescriptorOptions descriptor_options = parseDescriptorOptions(opt);
  const bool quiet = opt.has("quiet");
  const bool has_heldout = opt.has("test");
  // Before anything is computed or written: a held-out set must come from another seed.
  const long long train_seed = pcl::ibs::readPairIndex(datasets.front()).seed;
  if (has_heldout) {
    const long long test_seed = pcl::ibs::readPairIndex(opt.get("test")).seed;
    if (test_seed >= 0 && test_seed == train_seed)
      throw UsageError("--test '" + opt.get("test") +
                       "' was generated with the training data set's seed (" +
                       std::to_string(train_seed) + "); generate it with another");
  }
  const fs::path out(dir);
  // Data sets that record groups (the honest generator's) get the benchmark of issue 8, over
  // every data set and --splits split seeds.
  const bool benchmark = recordsGroups(datasets.front());
  for (const auto& d : datasets)
    if (recordsGroups(d) != benchmark)
      throw UsageError("'" + d + "' and '" + datasets.front() +
                       "' are not both benchmark data sets (honest generator)");
  if (!benchmark && (datasets.size() > 1 || opt.has("splits")))
    throw UsageError("several data sets and --splits need benchmark data sets (generated with "
                     "'--generator honest')");
  if (opt.has("commit") && !benchmark)
    throw UsageError("--commit applies to the benchmark's manifest only");
  if (opt.has("sets") && !benchmark)
    throw UsageError("--sets applies to benchmark data sets only (thesis table 4.2 has its own)");
  if (benchmark) {
    if (has_heldout)
      throw UsageError("--test does not apply to a benchmark data set (its splits are inside it)");
    for (const char* f : {"benchmark.md", "benchmark.json"})
      if (fs::is_directory(out))
        checkWritableOutput((out / f).string(), opt.has("overwrite"));
    if (!fs::is_directory(out))
      checkWritableOutput(out.string(), false);
    BenchmarkReportOptions options;
    options.datasets = datasets;
    options.dir = dir;
    options.grid = grid;
    options.splits = static_cast<unsigned>(opt.getCount("splits", 1, 1000));
    if (options.splits == 0)
      throw UsageError("--splits must be at least 1");
    options.commit = opt.get("commit");
    options.descriptor_key = pcl::ibs::parametersKey(descriptor_options.pipeline);
    options.sets = benchmarkSets(opt, descriptor_options.pipeline.relation.layout_samples > 0);
    options.quiet = quiet;
    std::vector<LabelledDescriptors> data;
    for (const auto& d : datasets)
      data.push_back(describeDatasetWithProgress(d, descriptor_options, quiet));
    return benchmarkReport(data, options);
  }
  const std::vector<std::string> files = {"report.md", "report.json", "confusion_PDDB.png",
                                          "confusion_DIS.png"};
  // An existing folder is checked now; a new one is made only when the report is written, so
  // a run that fails leaves nothing behind. Its parent must exist.
  if (fs::is_directory(out))
    for (const auto& f : files)
      checkWritableOutput((out / f).string(), opt.has("overwrite"));
  else
    checkWritableOutput(out.string(), false);

  const LabelledDescriptors data =
      describeDatasetWithProgress(datasets.front(), descriptor_options, quiet);
  LabelledDescriptors heldout;
  if (has_heldout)
    heldout = describeDatasetWithProgress(opt.get("test"), descriptor_options, quiet);

  pcl::ibs::RelationExperimentParameters experiment;
  experiment.grid = grid;
  const auto rows = pcl::ibs::runRelationExperiment(
      data, has_heldout ? &heldout : nullptr, experiment,
      [&](pcl::ibs::ExperimentRows row, pcl::ibs::RelationClassifier& classifier,
          const std::vector<pcl::ibs::RelationDescriptor>& descriptors,
          const std::vector<int>& labels, pcl::ibs::GridSearchResult& search) {
        if (!quiet)
          std::fprintf(stderr, "[pcl_ibs] %s %s: %zu training pairs\n", pcl::ibs::toString(row),
                       pcl::ibs::toString(classifier.getFeatureSet()), labels.size());
        return trainWithProgress(classifier, descriptors, labels, quiet, search);
      });

  struct Picture {
    pcl::ibs::ConfusionMatrix matrix;
    std::vector<std::string> names;
    std::string title, path;
  };
  std::vector<Picture> pictures; // written with the report, at the end
  nlohmann::json json_rows = nlohmann::json::object();
  std::string per_class;
  const ExperimentCell *pddb = nullptr, *dis = nullptr;
  for (const auto& row : rows) {
    const bool all = row.rows == pcl::ibs::ExperimentRows::All;
    for (const ExperimentCell& cell : row.cells) {
      const std::string name = pcl::ibs::toString(cell.set);
      const bool pictured = all && (cell.set == FeatureSet::PDDB || cell.set == FeatureSet::DIS);
      if (pictured) {
        (cell.set == FeatureSet::PDDB ? pddb : dis) = &cell;
        pictures.push_back(
            {cell.test, namesOf(cell.test, *cell.classifier),
             name + " on S+C, 30 % test split: " + percent(cell.test.accuracy()) + " %",
             (out / ("confusion_" + name + ".png")).string()});
        per_class +=
            "\n### " + name + ", S+C, test split\n\n" + perClassTable(cell.test, *cell.classifier);
        if (cell.heldout)
          per_class += "\n### " + name + ", S+C, held-out data set\n\n" +
                       perClassTable(*cell.heldout, *cell.classifier);
      }
      json_rows[pcl::ibs::toString(row.rows)][name] = {
          {"test_accuracy", cell.test.accuracy()},
          {"heldout_accuracy", cell.heldout ? cell.heldout->accuracy() : -1.0},
          {"thesis_accuracy", pcl::ibs::thesisTable42(row.rows, cell.set) / 100.0},
          {"cv_accuracy", cell.search.best.accuracy},
          {"log2_c", cell.search.best.log2_c},
          {"log2_gamma", cell.search.best.log2_gamma},
          {"grid_points", cell.search.evaluated.size()},
          {"grid_search_ms", cell.search.milliseconds},
          {"train_ms", cell.train_ms},
          {"train_pairs", cell.train_pairs},
          {"test_pairs", cell.test_pairs}};
    }
  }

  std::ostringstream md;
  md << "## Table 4.2: prediction accuracy %, 30 % test split (thesis in parentheses)\n\n"
     << "| data | P | PDI | PDD | PDDB | DIS |\n|---|---|---|---|---|---|\n";
  for (const auto& row : rows) {
    md << "| " << pcl::ibs::toString(row.rows) << " ("
       << row.cells[0].train_pairs + row.cells[0].test_pairs << " pairs) |";
    for (const ExperimentCell& cell : row.cells) {
      char thesis[16];
      std::snprintf(thesis, sizeof thesis, "%.2f", pcl::ibs::thesisTable42(row.rows, cell.set));
      md << " " << percent(cell.test.accuracy()) << " (" << thesis << ") |";
    }
    md << "\n";
  }
  if (has_heldout) {
    md << "| S+C model on held-out '" << opt.get("test") << "' (" << heldout.labels.size()
       << " pairs, seed " << heldout.seed << ") |";
    for (const ExperimentCell& cell : rows.back().cells)
      md << " " << percent(cell.heldout->accuracy()) << " |";
    md << "\n";
  }
  md << "\n## Table 4.3: S+C cross-validation and training (thesis in parentheses)\n\n"
     << "| | PDDB | DIS |\n|---|---|---|\n";
  const pcl::ibs::ThesisTable43 thesis_pddb = pcl::ibs::thesisTable43(FeatureSet::PDDB);
  const pcl::ibs::ThesisTable43 thesis_dis = pcl::ibs::thesisTable43(FeatureSet::DIS);
  char line[256];
  std::snprintf(line, sizeof line, "| best %u-fold CV accuracy %% | %.2f (%.2f) | %.2f (%.2f) |\n",
                grid.folds, 100.0 * pddb->search.best.accuracy, thesis_pddb.cv_accuracy,
                100.0 * dis->search.best.accuracy, thesis_dis.cv_accuracy);
  md << line;
  std::snprintf(line, sizeof line, "| grid search s | %.2f (%.2f) | %.2f (%.2f) |\n",
                pddb->search.milliseconds / 1000.0, thesis_pddb.grid_search_s,
                dis->search.milliseconds / 1000.0, thesis_dis.grid_search_s);
  md << line;
  std::snprintf(line, sizeof line, "| training s | %.3f (%.2f) | %.3f (%.2f) |\n",
                pddb->train_ms / 1000.0, thesis_pddb.training_s, dis->train_ms / 1000.0,
                thesis_dis.training_s);
  md << line;
  std::snprintf(line, sizeof line,
                "| grid points (log2 C, log2 gamma best) | %zu (%g, %g) | %zu "
                "(%g, %g) |\n",
                pddb->search.evaluated.size(), pddb->search.best.log2_c,
                pddb->search.best.log2_gamma, dis->search.evaluated.size(), dis->search.best.log2_c,
                dis->search.best.log2_gamma);
  md << line;
  md << "\nFeatures: " << data.descriptors.size() << " pairs of '" << datasets.front() << "' (seed "
     << data.seed << "), " << data.computed << " computed, " << data.from_cache
     << " from the cache, " << data.milliseconds / 1000.0 << " s.\n";
  md << "\n## Per-class accuracy\n" << per_class;
  md << "\nConfusion matrices (S+C, test split): confusion_PDDB.png, confusion_DIS.png.\n";

  std::error_code ec;
  fs::create_directories(out, ec);
  for (const auto& p : pictures)
    if (!pcl::ibs::writeConfusionMatrixPNG(p.matrix, p.names, p.title, p.path))
      throw std::runtime_error("cannot write '" + p.path + "'");
  std::ofstream md_file(out / "report.md");
  md_file << md.str();
  std::ofstream json_file(out / "report.json");
  json_file << nlohmann::json(
                   {{"dataset", datasets.front()},
                    {"dataset_seed", data.seed},
                    {"heldout", has_heldout ? opt.get("test") : ""},
                    {"heldout_seed", heldout.seed},
                    {"descriptor_parameters", pcl::ibs::parametersKey(descriptor_options.pipeline)},
                    {"split_seed", grid.seed},
                    {"rows", json_rows}})
                   .dump(1)
            << "\n";
  if (!md_file || !json_file)
    throw std::runtime_error("cannot write the report into '" + dir + "'");
  std::printf("%s", md.str().c_str());
  return 0;
}

} // namespace pcl_ibs_cli
