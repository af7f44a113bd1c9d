// The classifier's model selection on the full benchmark data (1,381+ pairs, PDDB): our 5-fold
// hierarchical grid search (thesis 4.1.2; goal <= 20 s on 2 cores, the thesis took 580 s) timed
// beside two baselines in the same run: OpenCV's own SVM::trainAuto (exhaustive 5-fold search
// over its default 6 x 5 grid, parallel through OpenCV's parallel_for_, with our stopping
// tolerance so the two solve the same problems) and one plain training at the chosen C and
// gamma. Not a test: it asserts nothing.
//
// The data set is generated into PCL_IBS_BENCH_PAIRS (default: ./bench_pairs) on the first run
// and its descriptors cached there (about 1.5 min on 2 cores once; then a fraction of a second).
#include <pcl/ibs/analysis/dataset_features.h>
#include <pcl/ibs/analysis/relation_classifier.h>
#include <pcl/ibs/generators/pair_dataset.h>

#include <opencv2/ml.hpp>

#include <benchmark/benchmark.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <string>

namespace {

struct Data {
  std::vector<pcl::ibs::RelationDescriptor> descriptors;
  std::vector<int> labels;
  cv::Mat scaled;   ///< PDDB, scaled as the classifier scales it
  cv::Mat response; ///< labels as CV_32S
};

const Data& data() {
  static const Data d = [] {
    const char* env = std::getenv("PCL_IBS_BENCH_PAIRS");
    const std::string dir = env ? env : "bench_pairs";
    if (!std::filesystem::exists(std::filesystem::path(dir) / "index.json")) {
      std::fprintf(stderr, "[bench] writing the pair data set to %s\n", dir.c_str());
      pcl::ibs::writePairDataset(pcl::ibs::generatePairDataset(1381, 1), dir);
    }
    const auto f = pcl::ibs::describeDataset(
        dir, pcl::ibs::PairDescriptionParameters(), 0, [](std::size_t done, std::size_t total) {
          if (done % 100 == 0 || done == total)
            std::fprintf(stderr, "[bench] descriptors %zu/%zu\n", done, total);
        });
    Data out;
    for (std::size_t i = 0; i < f.descriptors.size(); ++i)
      if (!f.descriptors[i].shape.empty()) {
        out.descriptors.push_back(f.descriptors[i]);
        out.labels.push_back(f.index.pairs[i].class_id);
      }
    pcl::ibs::FeatureScaling scaling;
    scaling.fit(out.descriptors, pcl::ibs::FeatureSet::PDDB);
    for (const auto& desc : out.descriptors)
      out.scaled.push_back(cv::Mat(scaling.apply(desc), true).t());
    out.response = cv::Mat(out.labels, true);
    return out;
  }();
  return d;
}

pcl::ibs::GridSearchResult& lastSearch() {
  static pcl::ibs::GridSearchResult r;
  return r;
}

void BM_GridSearch(benchmark::State& state) {
  const Data& d = data();
  for (auto _ : state) {
    pcl::ibs::RelationClassifier c;
    c.setFeatureSet(pcl::ibs::FeatureSet::PDDB);
    benchmark::DoNotOptimize(c.train(d.descriptors, d.labels, &lastSearch()));
  }
  state.counters["pairs"] = static_cast<double>(d.labels.size());
  state.counters["grid_points"] = static_cast<double>(lastSearch().evaluated.size());
  state.counters["cv_accuracy"] = lastSearch().best.accuracy;
}

void BM_TrainAuto(benchmark::State& state) {
  const Data& d = data();
  double accuracy = 0.0;
  for (auto _ : state) {
    auto svm = cv::ml::SVM::create();
    svm->setType(cv::ml::SVM::C_SVC);
    svm->setKernel(cv::ml::SVM::RBF);
    svm->setTermCriteria(cv::TermCriteria(cv::TermCriteria::MAX_ITER + cv::TermCriteria::EPS,
                                          1000000, 1e-3)); // as RelationClassifier's
    svm->trainAuto(cv::ml::TrainData::create(d.scaled, cv::ml::ROW_SAMPLE, d.response), 5);
    cv::Mat predicted;
    svm->predict(d.scaled, predicted);
    int hits = 0;
    for (int r = 0; r < predicted.rows; ++r)
      hits += static_cast<int>(predicted.at<float>(r)) == d.labels[r];
    accuracy = static_cast<double>(hits) / predicted.rows;
  }
  state.counters["train_accuracy"] = accuracy;
}

void BM_SingleTraining(benchmark::State& state) {
  const Data& d = data();
  if (lastSearch().evaluated.empty()) {
    pcl::ibs::RelationClassifier c;
    c.train(d.descriptors, d.labels, &lastSearch());
  }
  const double c_value = std::exp2(lastSearch().best.log2_c);
  const double gamma = std::exp2(lastSearch().best.log2_gamma);
  for (auto _ : state) {
    pcl::ibs::RelationClassifier c;
    benchmark::DoNotOptimize(c.trainWith(d.descriptors, d.labels, c_value, gamma));
  }
}

/** Prints, after the console table, the grid search's median against the baselines. */
class RatioReporter : public benchmark::ConsoleReporter {
public:
  void ReportRuns(const std::vector<Run>& runs) override {
    ConsoleReporter::ReportRuns(runs);
    for (const auto& r : runs)
      if ((r.run_type == Run::RT_Aggregate && r.aggregate_name == "median") ||
          (r.run_type == Run::RT_Iteration && !median_ms_.count(r.run_name.function_name)))
        median_ms_[r.run_name.function_name] = r.GetAdjustedRealTime();
  }
  void Finalize() override {
    ConsoleReporter::Finalize();
    const double grid = median_ms_["GridSearch"], automatic = median_ms_["TrainAuto"],
                 single = median_ms_["SingleTraining"];
    if (grid <= 0)
      return;
    std::printf("\n== model selection on %zu pairs, PDDB, 5-fold CV (medians) ==\n",
                data().labels.size());
    std::printf("hierarchical grid search %.2f s (goal <= 20 s; thesis 580.56 s), %zu grid "
                "points, best CV accuracy %.2f %%\n",
                grid / 1000.0, lastSearch().evaluated.size(), 100.0 * lastSearch().best.accuracy);
    if (automatic > 0)
      std::printf("  = %.2f x OpenCV SVM::trainAuto (%.2f s, 30 grid points, 5-fold)\n",
                  grid / automatic, automatic / 1000.0);
    if (single > 0)
      std::printf("  = %.0f x one training at the chosen C, gamma (%.3f s)\n", grid / single,
                  single / 1000.0);
  }

private:
  std::map<std::string, double> median_ms_;
};

} // namespace

BENCHMARK(BM_GridSearch)->Name("GridSearch")->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_TrainAuto)->Name("TrainAuto")->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_SingleTraining)->Name("SingleTraining")->Unit(benchmark::kMillisecond)->UseRealTime();

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  data(); // the data set and its descriptors, before any timing
  RatioReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  benchmark::Shutdown();
  return 0;
}
