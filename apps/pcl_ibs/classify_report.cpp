#include "classify_report.h"

#include "dataset_descriptors.h"

#include <pcl/ibs/analysis/confusion_matrix.h>
#include <pcl/ibs/analysis/dataset_features.h>

#include <nlohmann/json.hpp>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

namespace pcl_ibs_cli {
namespace {

using pcl::ibs::FeatureSet;

const FeatureSet kSets[] = {FeatureSet::P, FeatureSet::PDI, FeatureSet::PDD, FeatureSet::PDDB,
                            FeatureSet::DIS};

/** Thesis table 4.2 (%, rows S, C, S+C; columns P, PDI, PDD, PDDB, DIS). */
const double kThesisAccuracy[3][5] = {{78.33, 84.07, 85.90, 82.77, 41.25},
                                      {80.00, 96.00, 92.00, 100.00, 44.00},
                                      {76.47, 81.37, 83.33, 84.31, 38.73}};
/** Thesis table 4.3 (S+C): cross-validation accuracy %, grid search s, training s. */
const double kThesisPDDB[3] = {83.56, 580.56, 0.22};
const double kThesisDIS[3] = {39.36, 106.07, 0.06};

/** Which pairs a row of table 4.2 takes. */
enum class Classes { Simple, Complex, All };
struct Row {
  const char* name;
  Classes classes;
};
const Row kRows[] = {{"S", Classes::Simple}, {"C", Classes::Complex}, {"S+C", Classes::All}};

struct Cell {
  double test_accuracy = 0.0, heldout_accuracy = -1.0;
  pcl::ibs::GridSearchResult search;
  double train_ms = 0.0;
  std::size_t train_pairs = 0, test_pairs = 0;
};

struct Subset {
  std::vector<pcl::ibs::RelationDescriptor> descriptors;
  std::vector<int> labels;
};

Subset select(const LabelledDescriptors& d, const std::vector<std::size_t>& rows) {
  Subset s;
  for (std::size_t r : rows) {
    s.descriptors.push_back(d.descriptors[r]);
    s.labels.push_back(d.labels[r]);
  }
  return s;
}

pcl::ibs::ConfusionMatrix evaluate(const pcl::ibs::RelationClassifier& classifier,
                                   const Subset& test) {
  std::set<int> ids(classifier.classes().begin(), classifier.classes().end());
  ids.insert(test.labels.begin(), test.labels.end());
  pcl::ibs::ConfusionMatrix m(std::vector<int>(ids.begin(), ids.end()));
  for (std::size_t i = 0; i < test.descriptors.size(); ++i)
    m.add(test.labels[i], classifier.predict(test.descriptors[i]).class_id);
  return m;
}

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

} // namespace

int report(const Options& opt, const pcl::ibs::GridSearchParameters& grid) {
  namespace fs = std::filesystem;
  if (opt.positional().size() != 2)
    throw UsageError("expected 'pcl_ibs classify report DATASET --output DIR' (see --help)");
  const std::string dir = opt.get("output");
  if (dir.empty())
    throw UsageError("--output DIR is required");
  if (fs::exists(dir) && !fs::is_directory(dir))
    throw UsageError("--output '" + dir + "' is not a folder");
  const DescriptorOptions descriptor_options = parseDescriptorOptions(opt);
  const bool quiet = opt.has("quiet");
  const bool has_heldout = opt.has("test");
  // Before anything is computed or written: a held-out set must come from another seed.
  const long long train_seed = pcl::ibs::readPairIndex(opt.positional()[1]).seed;
  if (has_heldout) {
    const long long test_seed = pcl::ibs::readPairIndex(opt.get("test")).seed;
    if (test_seed >= 0 && test_seed == train_seed)
      throw UsageError("--test '" + opt.get("test") +
                       "' was generated with the training data set's seed (" +
                       std::to_string(train_seed) + "); generate it with another");
  }
  const fs::path out(dir);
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
      describeDatasetWithProgress(opt.positional()[1], descriptor_options, quiet);
  LabelledDescriptors heldout;
  if (has_heldout)
    heldout = describeDatasetWithProgress(opt.get("test"), descriptor_options, quiet);

  Cell cells[3][5];
  struct Picture {
    pcl::ibs::ConfusionMatrix matrix;
    std::vector<std::string> names;
    std::string title, path;
  };
  std::vector<Picture> pictures; // written with the report, at the end
  nlohmann::json json_rows = nlohmann::json::object();
  std::string per_class;
  for (int r = 0; r < 3; ++r) {
    std::vector<std::size_t> members;
    for (std::size_t i = 0; i < data.labels.size(); ++i)
      if (kRows[r].classes == Classes::All ||
          data.complex[i] == (kRows[r].classes == Classes::Complex))
        members.push_back(i);
    std::vector<int> member_labels;
    for (std::size_t i : members)
      member_labels.push_back(data.labels[i]);
    std::vector<std::size_t> train_idx, test_idx;
    pcl::ibs::stratifiedSplit(member_labels, 0.7, grid.seed, train_idx, test_idx);
    for (auto* idx : {&train_idx, &test_idx})
      for (auto& i : *idx)
        i = members[i];
    const Subset train = select(data, train_idx);
    const Subset test = select(data, test_idx);
    for (int s = 0; s < 5; ++s) {
      Cell& cell = cells[r][s];
      pcl::ibs::RelationClassifier classifier;
      classifier.setFeatureSet(kSets[s]);
      classifier.setGridSearchParameters(grid);
      classifier.setClassNames(data.class_names);
      if (!quiet)
        std::fprintf(stderr, "[pcl_ibs] %s %s: %zu training, %zu test pairs\n", kRows[r].name,
                     pcl::ibs::toString(kSets[s]), train.labels.size(), test.labels.size());
      if (!trainWithProgress(classifier, train.descriptors, train.labels, quiet, cell.search))
        throw std::runtime_error(std::string("training ") + kRows[r].name + " " +
                                 pcl::ibs::toString(kSets[s]) + " failed");
      cell.train_ms = classifier.getTrainingMilliseconds();
      cell.train_pairs = train.labels.size();
      cell.test_pairs = test.labels.size();
      const pcl::ibs::ConfusionMatrix m = evaluate(classifier, test);
      cell.test_accuracy = m.accuracy();
      if (r == 2 && (kSets[s] == FeatureSet::PDDB || kSets[s] == FeatureSet::DIS)) {
        const std::string name = pcl::ibs::toString(kSets[s]);
        pictures.push_back({m, namesOf(m, classifier),
                            name + " on S+C, 30 % test split: " + percent(m.accuracy()) + " %",
                            (out / ("confusion_" + name + ".png")).string()});
        per_class += "\n### " + name + ", S+C, test split\n\n" + perClassTable(m, classifier);
      }
      if (r == 2 && has_heldout) {
        const pcl::ibs::ConfusionMatrix h =
            evaluate(classifier, {heldout.descriptors, heldout.labels});
        cell.heldout_accuracy = h.accuracy();
        if (kSets[s] == FeatureSet::PDDB || kSets[s] == FeatureSet::DIS)
          per_class += "\n### " + std::string(pcl::ibs::toString(kSets[s])) +
                       ", S+C, held-out data set\n\n" + perClassTable(h, classifier);
      }
      json_rows[kRows[r].name][pcl::ibs::toString(kSets[s])] = {
          {"test_accuracy", cell.test_accuracy},
          {"heldout_accuracy", cell.heldout_accuracy},
          {"thesis_accuracy", kThesisAccuracy[r][s] / 100.0},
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
  for (int r = 0; r < 3; ++r) {
    md << "| " << kRows[r].name << " (" << cells[r][0].train_pairs + cells[r][0].test_pairs
       << " pairs) |";
    for (int s = 0; s < 5; ++s) {
      char thesis[16];
      std::snprintf(thesis, sizeof thesis, "%.2f", kThesisAccuracy[r][s]);
      md << " " << percent(cells[r][s].test_accuracy) << " (" << thesis << ") |";
    }
    md << "\n";
  }
  if (has_heldout) {
    md << "| S+C model on held-out '" << opt.get("test") << "' (" << heldout.labels.size()
       << " pairs, seed " << heldout.seed << ") |";
    for (int s = 0; s < 5; ++s)
      md << " " << percent(cells[2][s].heldout_accuracy) << " |";
    md << "\n";
  }
  md << "\n## Table 4.3: S+C cross-validation and training (thesis in parentheses)\n\n"
     << "| | PDDB | DIS |\n|---|---|---|\n";
  const Cell& pddb = cells[2][3];
  const Cell& dis = cells[2][4];
  char line[256];
  std::snprintf(line, sizeof line, "| best %u-fold CV accuracy %% | %.2f (%.2f) | %.2f (%.2f) |\n",
                grid.folds, 100.0 * pddb.search.best.accuracy, kThesisPDDB[0],
                100.0 * dis.search.best.accuracy, kThesisDIS[0]);
  md << line;
  std::snprintf(line, sizeof line, "| grid search s | %.2f (%.2f) | %.2f (%.2f) |\n",
                pddb.search.milliseconds / 1000.0, kThesisPDDB[1], dis.search.milliseconds / 1000.0,
                kThesisDIS[1]);
  md << line;
  std::snprintf(line, sizeof line, "| training s | %.3f (%.2f) | %.3f (%.2f) |\n",
                pddb.train_ms / 1000.0, kThesisPDDB[2], dis.train_ms / 1000.0, kThesisDIS[2]);
  md << line;
  std::snprintf(line, sizeof line,
                "| grid points (log2 C, log2 gamma best) | %zu (%g, %g) | %zu "
                "(%g, %g) |\n",
                pddb.search.evaluated.size(), pddb.search.best.log2_c, pddb.search.best.log2_gamma,
                dis.search.evaluated.size(), dis.search.best.log2_c, dis.search.best.log2_gamma);
  md << line;
  md << "\nFeatures: " << data.descriptors.size() << " pairs of '" << opt.positional()[1]
     << "' (seed " << data.seed << "), " << data.computed << " computed, " << data.from_cache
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
                   {{"dataset", opt.positional()[1]},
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
