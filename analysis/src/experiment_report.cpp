#include <pcl/ibs/analysis/experiment_report.h>

#include <cstdio>
#include <sstream>
#include <stdexcept>

namespace pcl {
namespace ibs {
namespace {

std::vector<std::string> namesOf(const ConfusionMatrix& m, const RelationClassifier& c) {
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

std::string perClassTable(const ConfusionMatrix& m, const RelationClassifier& c) {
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

ExperimentReport experimentReport(const std::vector<ExperimentRow>& rows,
                                  const LabelledDescriptors& data,
                                  const LabelledDescriptors* heldout,
                                  const ExperimentReportInputs& inputs) {
  ExperimentReport report;
  const GridSearchParameters& grid = inputs.grid;
  nlohmann::json json_rows = nlohmann::json::object();
  std::string per_class;
  const ExperimentCell *pddb = nullptr, *dis = nullptr;
  for (const auto& row : rows) {
    const bool all = row.rows == ExperimentRows::All;
    for (const ExperimentCell& cell : row.cells) {
      const std::string name = toString(cell.set);
      const bool pictured = all && (cell.set == FeatureSet::PDDB || cell.set == FeatureSet::DIS);
      if (pictured) {
        (cell.set == FeatureSet::PDDB ? pddb : dis) = &cell;
        report.pictures.push_back(
            {cell.test, namesOf(cell.test, *cell.classifier),
             name + " on S+C, 30 % test split: " + percent(cell.test.accuracy()) + " %",
             "confusion_" + name + ".png"});
        per_class +=
            "\n### " + name + ", S+C, test split\n\n" + perClassTable(cell.test, *cell.classifier);
        if (cell.heldout)
          per_class += "\n### " + name + ", S+C, held-out data set\n\n" +
                       perClassTable(*cell.heldout, *cell.classifier);
      }
      json_rows[toString(row.rows)][name] = {
          {"test_accuracy", cell.test.accuracy()},
          {"heldout_accuracy", cell.heldout ? cell.heldout->accuracy() : -1.0},
          {"thesis_accuracy", thesisTable42(row.rows, cell.set) / 100.0},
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

  if (!pddb || !dis)
    throw std::runtime_error("the experiment's S+C row has no PDDB or no DIS cell");
  std::ostringstream md;
  md << "## Table 4.2: prediction accuracy %, 30 % test split (thesis in parentheses)\n\n"
     << "| data | P | PDI | PDD | PDDB | DIS |\n|---|---|---|---|---|---|\n";
  for (const auto& row : rows) {
    md << "| " << toString(row.rows) << " (" << row.cells[0].train_pairs + row.cells[0].test_pairs
       << " pairs) |";
    for (const ExperimentCell& cell : row.cells) {
      char thesis[16];
      std::snprintf(thesis, sizeof thesis, "%.2f", thesisTable42(row.rows, cell.set));
      md << " " << percent(cell.test.accuracy()) << " (" << thesis << ") |";
    }
    md << "\n";
  }
  if (heldout) {
    md << "| S+C model on held-out '" << inputs.heldout << "' (" << heldout->labels.size()
       << " pairs, seed " << heldout->seed << ") |";
    for (const ExperimentCell& cell : rows.back().cells)
      md << " " << percent(cell.heldout->accuracy()) << " |";
    md << "\n";
  }
  md << "\n## Table 4.3: S+C cross-validation and training (thesis in parentheses)\n\n"
     << "| | PDDB | DIS |\n|---|---|---|\n";
  const ThesisTable43 thesis_pddb = thesisTable43(FeatureSet::PDDB);
  const ThesisTable43 thesis_dis = thesisTable43(FeatureSet::DIS);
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
  md << "\nFeatures: " << data.descriptors.size() << " pairs of '" << inputs.dataset << "' (seed "
     << data.seed << "), " << inputs.computed << " computed, " << inputs.from_cache
     << " from the cache, " << inputs.milliseconds / 1000.0 << " s.\n";
  md << "\n## Per-class accuracy\n" << per_class;
  md << "\nConfusion matrices (S+C, test split): confusion_PDDB.png, confusion_DIS.png.\n";

  report.markdown = md.str();
  report.json = {{"dataset", inputs.dataset},
                 {"dataset_seed", data.seed},
                 {"heldout", inputs.heldout},
                 {"heldout_seed", heldout ? heldout->seed : LabelledDescriptors().seed},
                 {"descriptor_parameters", inputs.descriptor_key},
                 {"split_seed", grid.seed},
                 {"rows", json_rows}};
  return report;
}

} // namespace ibs
} // namespace pcl
