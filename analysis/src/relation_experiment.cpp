#include <pcl/ibs/analysis/relation_experiment.h>

#include <cmath>
#include <limits>
#include <set>
#include <stdexcept>

namespace pcl {
namespace ibs {

namespace {

int rowIndex(ExperimentRows rows) {
  return rows == ExperimentRows::Simple ? 0 : rows == ExperimentRows::Complex ? 1 : 2;
}

int setIndex(FeatureSet set) {
  switch (set) {
  case FeatureSet::P:
    return 0;
  case FeatureSet::PDI:
    return 1;
  case FeatureSet::PDD:
    return 2;
  case FeatureSet::PDDB:
    return 3;
  case FeatureSet::DIS:
    return 4;
  default: // the baselines of issue 8 are not in the thesis's tables
    return -1;
  }
}

struct Subset {
  std::vector<RelationDescriptor> descriptors;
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

} // namespace

ConfusionMatrix evaluateClassifier(const RelationClassifier& classifier,
                                   const std::vector<RelationDescriptor>& descriptors,
                                   const std::vector<int>& labels) {
  std::set<int> ids(classifier.classes().begin(), classifier.classes().end());
  ids.insert(labels.begin(), labels.end());
  ConfusionMatrix m(std::vector<int>(ids.begin(), ids.end()));
  for (std::size_t i = 0; i < descriptors.size(); ++i)
    m.add(labels[i], classifier.predict(descriptors[i]).class_id);
  return m;
}

const char* toString(ExperimentRows rows) {
  return rows == ExperimentRows::Simple ? "S" : rows == ExperimentRows::Complex ? "C" : "S+C";
}

double thesisTable42(ExperimentRows rows, FeatureSet set) {
  // Thesis table 4.2 (%): rows S, C, S+C; columns P, PDI, PDD, PDDB, DIS.
  static const double kAccuracy[3][5] = {{78.33, 84.07, 85.90, 82.77, 41.25},
                                         {80.00, 96.00, 92.00, 100.00, 44.00},
                                         {76.47, 81.37, 83.33, 84.31, 38.73}};
  const int column = setIndex(set);
  if (column < 0)
    return std::numeric_limits<double>::quiet_NaN();
  return kAccuracy[rowIndex(rows)][column];
}

ThesisTable43 thesisTable43(FeatureSet set) {
  if (set == FeatureSet::PDDB)
    return {83.56, 580.56, 0.22};
  if (set == FeatureSet::DIS)
    return {39.36, 106.07, 0.06};
  const double nan = std::numeric_limits<double>::quiet_NaN();
  return {nan, nan, nan};
}

std::vector<ExperimentRow> runRelationExperiment(const LabelledDescriptors& data,
                                                 const LabelledDescriptors* heldout,
                                                 const RelationExperimentParameters& params,
                                                 const ExperimentTrainer& trainer) {
  if (heldout && heldout->seed >= 0 && heldout->seed == data.seed)
    throw std::runtime_error("the held-out data set was generated with the training data set's "
                             "seed (" +
                             std::to_string(data.seed) + "); generate it with another");
  const ExperimentTrainer train =
      trainer ? trainer
              : [](ExperimentRows, RelationClassifier& c, const std::vector<RelationDescriptor>& d,
                   const std::vector<int>& l, GridSearchResult& s) { return c.train(d, l, &s); };
  std::vector<ExperimentRow> out;
  for (const ExperimentRows rows : params.rows) {
    std::vector<std::size_t> members;
    for (std::size_t i = 0; i < data.labels.size(); ++i)
      if (rows == ExperimentRows::All || data.complex[i] == (rows == ExperimentRows::Complex))
        members.push_back(i);
    std::vector<int> member_labels;
    for (std::size_t i : members)
      member_labels.push_back(data.labels[i]);
    std::vector<std::size_t> train_idx, test_idx;
    stratifiedSplit(member_labels, params.train_fraction, params.grid.seed, train_idx, test_idx);
    for (auto* idx : {&train_idx, &test_idx})
      for (auto& i : *idx)
        i = members[i];
    const Subset training = select(data, train_idx);
    const Subset test = select(data, test_idx);
    if (training.labels.empty() || test.labels.empty())
      throw std::runtime_error(std::string("row ") + toString(rows) + " has too few pairs (" +
                               std::to_string(members.size()) + ") to split");

    ExperimentRow row;
    row.rows = rows;
    for (const FeatureSet set : params.sets) {
      ExperimentCell cell;
      cell.set = set;
      cell.classifier = std::make_shared<RelationClassifier>();
      cell.classifier->setFeatureSet(set);
      cell.classifier->setGridSearchParameters(params.grid);
      cell.classifier->setClassNames(data.class_names);
      cell.train_pairs = training.labels.size();
      cell.test_pairs = test.labels.size();
      if (!train(rows, *cell.classifier, training.descriptors, training.labels, cell.search))
        throw std::runtime_error(std::string("training ") + toString(rows) + " " + toString(set) +
                                 " failed: " + cell.classifier->getLastError());
      cell.train_ms = cell.classifier->getTrainingMilliseconds();
      cell.test = evaluateClassifier(*cell.classifier, test.descriptors, test.labels);
      if (heldout && rows == ExperimentRows::All)
        cell.heldout = evaluateClassifier(*cell.classifier, heldout->descriptors, heldout->labels);
      row.cells.push_back(std::move(cell));
    }
    out.push_back(std::move(row));
  }
  return out;
}

} // namespace ibs
} // namespace pcl
