// pcl_ibs classify: the 16-class relationship classifier of thesis 4.1 (train on a pair data set,
// predict the relations of a scene's objects, report table 4.2 / 4.3 on the project's data).
#include "classify_report.h"
#include "commands.h"
#include "dataset_descriptors.h"
#include "options.h"
#include "progress_bar.h"
#include "scene_pipeline.h"

#include <pcl/ibs/parallel_for.h>
#include <pcl/ibs/analysis/relation_classifier.h>
#include <pcl/ibs/analysis/relation_extraction.h>

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <map>
#include <mutex>

namespace pcl_ibs_cli {
namespace {

const char* kUsage =
    "usage: pcl_ibs classify train DATASET --model M.yml [--features SET] [options]\n"
    "       pcl_ibs classify predict --model M.yml SCENE [--reference NAME|LABEL] [options]\n"
    "       pcl_ibs classify report DATASET --output DIR [--test DATASET2] [options]\n\n"
    "train    descriptors of every pair of DATASET (computed once, cached in the data set),\n"
    "         each feature type scaled to [0, 1], C-SVC with RBF kernel; C and gamma by 5-fold\n"
    "         cross-validation and hierarchical grid search (thesis 4.1.2); the model is saved.\n"
    "predict  the relation of every ordered object pair of SCENE that shares IBS (or of the\n"
    "         reference object with every other), as JSON: class and per-class votes and\n"
    "         decision values.\n"
    "report   thesis table 4.2 (rows S, C, S+C; feature sets P, PDI, PDD, PDDB, DIS; 70/30\n"
    "         split) and table 4.3 beside the thesis's numbers, per-class accuracy, and the\n"
    "         PDDB and DIS confusion matrices as PNG; with --test, the S+C models are also\n"
    "         scored on DATASET2 (a data set generated with another seed).\n\n"
    "options:\n"
    "  --model M             model file (.yml, .xml or .json; train writes, predict reads)\n"
    "  --features SET        P, PDI, PDD, PDDB (default) or DIS\n"
    "  --output F|DIR        predict: JSON file (default: stdout); report: folder (required)\n"
    "  --test DATASET2       report: held-out data set, generated with another seed\n"
    "  --reference NAME|LABEL  predict: only relations of this object\n"
    "  --up x,y,z            predict: the scene's up axis (default: the scene's)\n"
    "  --up-from NAME|LABEL  predict: up = normal of this object's plane (a scan's table)\n"
    "  --ibs-samples N       importance samples per IBS (default 1000; predict: the model's)\n"
    "  --threads N           parallel pairs / trainings (default: all cores)\n"
    "  --split-seed S        report: seed of the 70/30 split and the folds (default 1)\n"
    "  --max-rounds K        grid refinement rounds after the coarse grid (default 4)\n"
    "  --samples N           samples per object (default 1000; predict: the model's)\n"
    "  --seed S              sampling seed (default 1)\n"
    "  --overwrite           replace output files that exist\n"
    "  --quiet               no progress\n"
    "predict also takes the scene options of 'pcl_ibs compute' (--label-scheme, ...).\n";

pcl::ibs::FeatureSet featureSetOption(const Options& opt) {
  pcl::ibs::FeatureSet set = pcl::ibs::FeatureSet::PDDB;
  if (opt.has("features") && !pcl::ibs::parseFeatureSet(opt.get("features"), set))
    throw UsageError("--features is P, PDI, PDD, PDDB or DIS, not '" + opt.get("features") + "'");
  return set;
}

pcl::ibs::GridSearchParameters gridOptions(const Options& opt) {
  pcl::ibs::GridSearchParameters grid;
  grid.threads = static_cast<unsigned>(opt.getCount("threads", 0, 1024));
  grid.seed = static_cast<unsigned>(opt.getCount("split-seed", 1, 0xffffffffUL));
  grid.max_rounds = static_cast<unsigned>(opt.getCount("max-rounds", 4, 20));
  return grid;
}

int train(const Options& opt) {
  if (opt.positional().size() != 2)
    throw UsageError("expected 'pcl_ibs classify train DATASET --model M' (see --help)");
  const std::string model = opt.get("model");
  if (model.empty())
    throw UsageError("--model M is required");
  checkWritableOutput(model, opt.has("overwrite"));
  const pcl::ibs::FeatureSet set = featureSetOption(opt);
  const DescriptorOptions descriptor_options = parseDescriptorOptions(opt);

  const LabelledDescriptors data =
      describeDatasetWithProgress(opt.positional()[1], descriptor_options, opt.has("quiet"));
  pcl::ibs::RelationClassifier classifier;
  classifier.setFeatureSet(set);
  classifier.setGridSearchParameters(gridOptions(opt));
  classifier.setClassNames(data.class_names);
  classifier.setMetadata(descriptorMetadata(descriptor_options));
  pcl::ibs::GridSearchResult search;
  if (!trainWithProgress(classifier, data.descriptors, data.labels, opt.has("quiet"), search))
    throw std::runtime_error("training failed: " + classifier.getLastError());
  if (!classifier.save(model))
    throw std::runtime_error(classifier.getLastError());
  std::printf("trained %s on %zu pairs (%zu classes): C = 2^%g, gamma = 2^%g, %u-fold "
              "cross-validation accuracy %.2f %% (%zu grid points, %.1f s); model %s\n",
              pcl::ibs::toString(set), data.descriptors.size(), classifier.classes().size(),
              search.best.log2_c, search.best.log2_gamma,
              classifier.getGridSearchParameters().folds, 100.0 * search.best.accuracy,
              search.evaluated.size(), search.milliseconds / 1000.0, model.c_str());
  return 0;
}

int predict(const Options& opt) {
  if (opt.positional().size() != 2)
    throw UsageError("expected 'pcl_ibs classify predict --model M SCENE' (see --help)");
  const std::string model_path = opt.get("model");
  if (model_path.empty())
    throw UsageError("--model M is required");
  if (opt.has("output"))
    checkWritableOutput(opt.get("output"), opt.has("overwrite"));
  auto run = parseSceneOptions(opt, opt.positional()[1]);
  if (opt.has("up") && opt.has("up-from"))
    throw UsageError("give --up or --up-from, not both");
  if (opt.has("up"))
    parseAxis("up", opt.get("up")); // checked before the long part; --up-from after loading

  pcl::ibs::RelationClassifier classifier;
  if (!classifier.load(model_path))
    throw std::runtime_error(classifier.getLastError());
  // Describe the scene the way the training pairs were described, unless told otherwise.
  const DescriptorOptions trained = descriptorOptionsFromMetadata(classifier.getMetadata());
  pcl::ibs::PairDescriptionParameters pipeline = trained.pipeline;
  if (opt.has("samples"))
    pipeline.sampling.samples_per_object = run->sampling.samples_per_object;
  if (opt.has("seed"))
    pipeline.sampling.seed = run->sampling.seed;
  if (opt.has("refine-rounds"))
    pipeline.max_refinement_rounds = run->refine_rounds;
  if (opt.has("sphere-scale"))
    pipeline.bounding_sphere_scale = run->sphere_scale;
  pipeline.sampling.keep_all_points = run->sampling.keep_all_points;
  pipeline.relation.ibs_samples =
      opt.getCount("ibs-samples", pipeline.relation.ibs_samples, 50000000UL);
  pipeline.relation.seed = pipeline.sampling.seed;
  pipeline.relation.shape_threads = 1; // the parallelism is over pairs
  // The scene-wide IBS (which objects interact) with the same sampling.
  run->sampling.samples_per_object = pipeline.sampling.samples_per_object;
  run->sampling.seed = pipeline.sampling.seed;
  run->refine_rounds = pipeline.max_refinement_rounds;
  run->sphere_scale = pipeline.bounding_sphere_scale;
  const unsigned threads = static_cast<unsigned>(opt.getCount("threads", 0, 1024));

  // The scene's IBS says which objects interact (share a bisector); each such ordered pair is
  // then described on the IBS of the two objects alone, as the training pairs were.
  Progress progress(opt.has("quiet"));
  loadSceneObjects(*run, progress);
  pcl::ibs::Scene scene = run->scene; // names checked before the IBS is computed
  scene.up = sceneUp(opt, scene);
  const pcl::ibs::SceneObject* only =
      opt.has("reference") ? &findObject(scene, opt.get("reference")) : nullptr;
  computeLoadedSceneIBS(*run, progress);
  const pcl::ibs::IBSMesh& ibs = run->ibs.getIBS();
  // Ordered pairs that interact; each unordered one is one job (one IBS, both directions)
  // unless only the reference's relations are asked for.
  using Pair = std::pair<const pcl::ibs::SceneObject*, const pcl::ibs::SceneObject*>;
  std::vector<Pair> ordered, jobs;
  for (const auto& a : scene.objects)
    for (const auto& b : scene.objects)
      if (a.label != b.label && (!only || only->label == a.label) &&
          !ibs.polygonsOfPair(a.label, b.label).empty()) {
        ordered.emplace_back(&a, &b);
        if (only || &a < &b)
          jobs.emplace_back(&a, &b);
      }

  // Filled per ordered pair (distinct slots: no lock needed for them).
  std::map<Pair, nlohmann::json> results;
  for (const auto& p : ordered)
    results[p] = {{"reference", p.first->name},
                  {"other", p.second->name},
                  {"reference_label", p.first->label},
                  {"other_label", p.second->label}};
  auto record = [&](const Pair& p, const pcl::ibs::RelationDescriptor& d) {
    nlohmann::json& r = results.at(p);
    const pcl::ibs::RelationPrediction prediction = classifier.predict(d);
    if (prediction.class_id == 0)
      throw std::runtime_error("the model cannot classify this descriptor");
    nlohmann::json votes = nlohmann::json::object(), decision = nlohmann::json::object();
    for (std::size_t k = 0; k < classifier.classes().size(); ++k) {
      const std::string name = classifier.className(classifier.classes()[k]);
      votes[name] = prediction.votes[k];
      decision[name] = prediction.decision[k];
    }
    r["class_id"] = prediction.class_id;
    r["class"] = classifier.className(prediction.class_id);
    r["votes"] = votes;
    r["decision_values"] = decision;
  };
  // E.g. a pair whose every IBS triangle has zero importance for one side (too far apart, or
  // facing away) has no descriptor: say so for that relation and go on with the others.
  auto describeOne = [&](const Pair& p) {
    try {
      record(p, pcl::ibs::describeScenePair(scene, p.first->label, p.second->label, pipeline));
    } catch (const std::runtime_error& e) {
      results.at(p)["class"] = nullptr;
      results.at(p)["error"] = e.what();
    }
  };
  ProgressBar bar("classify", opt.has("quiet"));
  std::mutex bar_mutex;
  std::size_t done = 0;
  pcl::ibs::parallelFor(jobs.size(), threads, [&](std::size_t i) {
    const Pair& p = jobs[i];
    const Pair back(p.second, p.first);
    if (only) {
      describeOne(p);
    } else {
      try {
        const auto both =
            pcl::ibs::describeScenePairBothWays(scene, p.first->label, p.second->label, pipeline);
        record(p, both.first);
        record(back, both.second);
      } catch (const std::runtime_error&) { // one side may still have a descriptor
        describeOne(p);
        describeOne(back);
      }
    }
    std::lock_guard<std::mutex> lock(bar_mutex);
    bar.update(++done, jobs.size());
  });
  std::size_t unclassified = 0;
  nlohmann::json relations = nlohmann::json::array();
  for (const auto& p : ordered) {
    unclassified += results.at(p).contains("error");
    relations.push_back(results.at(p));
  }
  run->timings["classify"] =
      bar.finish(std::to_string(ordered.size() - unclassified) + " ordered pairs classified, " +
                 std::to_string(unclassified) + " without a descriptor");
  run->timings["total"] = progress.total();
  const Eigen::Vector3f& up = scene.up;
  const std::string text =
      nlohmann::json({{"scene", run->scene_path},
                      {"model", model_path},
                      {"feature_set", pcl::ibs::toString(classifier.getFeatureSet())},
                      {"up", {up.x(), up.y(), up.z()}},
                      {"relations", relations},
                      {"timings_ms", run->timings}})
          .dump(1);
  if (!opt.has("output")) {
    std::cout << text << "\n";
    return 0;
  }
  std::ofstream out(opt.get("output"));
  out << text << "\n";
  if (!out)
    throw std::runtime_error("cannot write '" + opt.get("output") + "'");
  // The JSON went to the file: a line per relation for the reader on the terminal.
  for (const auto& r : relations)
    std::printf("%-16s %-22s %s\n", r["reference"].get<std::string>().c_str(),
                r["class"].is_null() ? "(no descriptor)" : r["class"].get<std::string>().c_str(),
                r["other"].get<std::string>().c_str());
  return 0;
}

/** The options a data set's descriptors take (train, report). */
std::set<std::string> datasetOptions(std::initializer_list<const char*> more) {
  std::set<std::string> o = {"samples",   "ibs-samples", "seed",       "threads",
                             "overwrite", "quiet",       "split-seed", "max-rounds"};
  o.insert(more.begin(), more.end());
  return o;
}

int classify(const Options& opt) {
  const std::string what = opt.positional().empty() ? "" : opt.positional()[0];
  if (what == "train") {
    opt.requireOnly(datasetOptions({"model", "features"}), "classify train");
    return train(opt);
  }
  if (what == "report") {
    opt.requireOnly(datasetOptions({"output", "test"}), "classify report");
    return report(opt, gridOptions(opt));
  }
  if (what == "predict") {
    std::set<std::string> allowed = sceneValuedOptions();
    allowed.insert(sceneFlagOptions().begin(), sceneFlagOptions().end());
    allowed.insert(upOptions().begin(), upOptions().end());
    allowed.insert({"model", "output", "reference", "ibs-samples", "threads"});
    opt.requireOnly(allowed, "classify predict");
    return predict(opt);
  }
  throw UsageError("expected 'classify train', 'classify predict' or 'classify report' "
                   "(see --help)");
}

} // namespace

int runClassify(int argc, char** argv) {
  std::set<std::string> valued = sceneValuedOptions();
  valued.insert({"model", "features", "output", "test", "reference", "ibs-samples", "threads",
                 "split-seed", "max-rounds"});
  valued.insert(upOptions().begin(), upOptions().end());
  return runCommand("classify", kUsage, argc, argv, valued, sceneFlagOptions(), classify);
}

} // namespace pcl_ibs_cli
