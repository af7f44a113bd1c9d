#include <pcl/ibs/analysis/relation_report.h>

#include <pcl/ibs/analysis/benchmark_statistics.h>
#include <pcl/ibs/analysis/confusion_matrix.h>
#include <pcl/ibs/analysis/relation_benchmark.h>
#include <pcl/ibs/analysis/relation_experiment.h>
#include <pcl/ibs/generators/pair_dataset.h>

#include <filesystem>
#include <fstream>
#include <stdexcept>

namespace pcl {
namespace ibs {
namespace {

bool train(const RelationReportTrainer& trainer, const std::string& what,
           RelationClassifier& classifier, const std::vector<RelationDescriptor>& descriptors,
           const std::vector<int>& labels, GridSearchResult& search) {
  return trainer ? trainer(what, classifier, descriptors, labels, search)
                 : classifier.train(descriptors, labels, &search);
}

RelationReport benchmark(const std::vector<DescribedDataset>& data,
                         const RelationReportParameters& params,
                         const RelationReportTrainer& trainer) {
  BenchmarkParameters benchmark;
  benchmark.grid = params.grid;
  if (!params.sets.empty())
    benchmark.sets = params.sets;
  std::vector<const LabelledDescriptors*> sets;
  for (const auto& d : data)
    sets.push_back(&d);
  const std::vector<BenchmarkRun> runs = runBenchmarkRuns(
      sets, benchmark, params.splits,
      [&](const char* what, RelationClassifier& classifier,
          const std::vector<RelationDescriptor>& descriptors, const std::vector<int>& labels,
          GridSearchResult& search) {
        return train(trainer, std::string(toString(classifier.getFeatureSet())) + ", " + what,
                     classifier, descriptors, labels, search);
      });
  BenchmarkManifest manifest;
  manifest.datasets = params.datasets;
  manifest.grid = params.grid;
  manifest.splits = params.splits;
  manifest.commit = params.commit;
  manifest.descriptor_key = params.descriptor_key;
  BenchmarkReport report = benchmarkReport(runs, sets, manifest);
  RelationReport out;
  out.benchmark = true;
  out.markdown = std::move(report.markdown);
  out.json = std::move(report.json);
  return out;
}

RelationReport thesisTables(const DescribedDataset& data, const DescribedDataset* heldout,
                            const RelationReportParameters& params,
                            const RelationReportTrainer& trainer) {
  RelationExperimentParameters experiment;
  experiment.grid = params.grid;
  const auto rows = runRelationExperiment(
      data, heldout, experiment,
      [&](ExperimentRows row, RelationClassifier& classifier,
          const std::vector<RelationDescriptor>& descriptors, const std::vector<int>& labels,
          GridSearchResult& search) {
        return train(trainer,
                     std::string(toString(row)) + " " + toString(classifier.getFeatureSet()),
                     classifier, descriptors, labels, search);
      });
  ExperimentReportInputs inputs;
  inputs.dataset = params.datasets.front();
  inputs.heldout = heldout ? params.heldout : "";
  inputs.descriptor_key = params.descriptor_key;
  inputs.grid = params.grid;
  inputs.computed = data.computed;
  inputs.from_cache = data.from_cache;
  inputs.milliseconds = data.milliseconds;
  ExperimentReport report = experimentReport(rows, data, heldout, inputs);
  RelationReport out;
  out.markdown = std::move(report.markdown);
  out.json = std::move(report.json);
  out.pictures = std::move(report.pictures);
  return out;
}

} // namespace

bool recordsGroups(const std::string& dataset) {
  for (const auto& e : readPairIndex(dataset).pairs)
    if (!e.group.empty())
      return true;
  return false;
}

std::vector<FeatureSet> defaultBenchmarkSets(bool layout) {
  std::vector<FeatureSet> sets = BenchmarkParameters().sets;
  if (layout)
    sets.insert(sets.end(),
                {FeatureSet::PDIL, FeatureSet::PDDBL, FeatureSet::PDDBBOX, FeatureSet::PDDBLBOX});
  return sets;
}

std::vector<std::string> relationReportFiles(bool benchmark) {
  if (benchmark)
    return {"benchmark.md", "benchmark.json"};
  return {"report.md", "report.json", "confusion_PDDB.png", "confusion_DIS.png"};
}

RelationReport relationReport(const std::vector<DescribedDataset>& data,
                              const DescribedDataset* heldout,
                              const RelationReportParameters& params,
                              const RelationReportTrainer& trainer) {
  if (data.empty() || data.size() != params.datasets.size())
    throw std::invalid_argument("relationReport: one described data set per folder");
  if (recordsGroups(params.datasets.front()))
    return benchmark(data, params, trainer);
  return thesisTables(data.front(), heldout, params, trainer);
}

void writeRelationReport(const RelationReport& report, const std::string& dir) {
  namespace fs = std::filesystem;
  std::error_code ec;
  fs::create_directories(dir, ec);
  for (const auto& p : report.pictures) {
    const std::string path = (fs::path(dir) / p.file).string();
    if (!writeConfusionMatrixPNG(p.matrix, p.names, p.title, path))
      throw std::runtime_error("cannot write '" + path + "'");
  }
  const std::vector<std::string> files = relationReportFiles(report.benchmark);
  const std::pair<std::string, std::string> texts[] = {{files[0], report.markdown},
                                                       {files[1], report.json.dump(1) + "\n"}};
  for (const auto& [file, text] : texts) {
    std::ofstream out(fs::path(dir) / file);
    out << text;
    out.close();
    if (!out)
      throw std::runtime_error(std::string("cannot write the ") +
                               (report.benchmark ? "benchmark" : "report") + " into '" + dir + "'");
  }
}

} // namespace ibs
} // namespace pcl
