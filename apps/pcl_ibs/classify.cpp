// pcl_ibs classify: the 16-class relationship classifier of thesis 4.1 (train on a pair data set,
// predict the relations of a scene's objects, report table 4.2 / 4.3 on the project's data).
#include "classify_commands.h"
#include "commands.h"
#include "json_output.h"
#include "options.h"
#include "progress_bar.h"
#include "scene_pipeline.h"

#include <pcl/ibs/analysis/relation_classifier.h>
#include <pcl/ibs/analysis/relation_json.h>
#include <pcl/ibs/analysis/scene_relation_pipeline.h>
#include <pcl/ibs/features/ibs_layout.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstdio>

namespace pcl_ibs_cli {
namespace {

const char* kUsage =
    "usage: pcl_ibs classify train DATASET --model M.yml [--features SET] [options]\n"
    "       pcl_ibs classify predict --model M.yml SCENE [--reference NAME|LABEL] [options]\n"
    "       pcl_ibs classify report DATASET... --output DIR [--test DATASET2] [--splits K] "
    "[options]\n"
    "       pcl_ibs classify scans --model M.yml SCAN... [--table LABEL] [--labels F.json]\n"
    "                              [--contact-spacings K] [--support-gate G] [options]\n\n"
    "train    descriptors of every pair of DATASET (computed once, cached in the data set),\n"
    "         each feature type scaled to [0, 1], C-SVC with RBF kernel; C and gamma by 5-fold\n"
    "         cross-validation and hierarchical grid search (thesis 4.1.2); the model is saved.\n"
    "predict  the relation of every ordered object pair of SCENE that shares IBS (or of the\n"
    "         reference object with every other), as JSON: class, per-class votes and\n"
    "         decision values, and the descriptor (that of 'pcl_ibs features': the IBS of\n"
    "         the two objects alone).\n"
    "report   thesis table 4.2 (rows S, C, S+C; feature sets P, PDI, PDD, PDDB, DIS; 70/30\n"
    "         split) and table 4.3 beside the thesis's numbers, per-class accuracy, and the\n"
    "         PDDB and DIS confusion matrices as PNG; with --test, the S+C models are also\n"
    "         scored on DATASET2 (a data set generated with another seed). On a data set of\n"
    "         'dataset pairs --generator honest' it writes the benchmark of issue 8 instead\n"
    "         (DIR/benchmark.md, .json): P, PDI, PDD, PDDB beside the baselines DIS, DISN\n"
    "         (DIS signed, normalised) and BOX (16 bounding-box numbers), on the plain and\n"
    "         the hard-negative test pairs of a 70/30 split by group and on an\n"
    "         out-of-distribution split.\n"
    "scans    predict on each labelled tabletop SCAN (up: the normal of the table's plane),\n"
    "         support claims of pairs that do not touch in the scan's IBS made loosely_above /\n"
    "         loosely_below, touching ones whose objects' feet are level side_by_side, and score "
    "the support relations (X on_top_of Y, Y supports X)\n"
    "         against those its ground-truth segmentation implies (or --labels): precision,\n"
    "         recall and F1 per class and overall, with 95 % bootstrap intervals over the\n"
    "         scans, beside the model's claims of the pairs alone, the height rule and\n"
    "         'every object on the table' (docs/scan_metrics.md).\n\n"
    "options:\n"
    "  --model M             model file (.yml, .xml or .json; train writes, predict reads)\n"
    "  --features SET        P, PDI, PDD, PDDB (default), DIS, DISN, BOX or PDDBN\n"
    "  --output F|DIR        predict, scans: JSON file (predict's default: stdout); report:\n"
    "                        folder (required)\n"
    "  --test DATASET2       report: held-out data set, generated with another seed\n"
    "  --table LABEL         scans: the table's label (default 1, as --label-scheme mosd gives)\n"
    "  --labels F.json       scans: score against these support labels (made by hand;\n"
    "                        repeatable: the files' scans merged, none in two files)\n"
    "  --contact-spacings K  scans: contact when the closest samples are within K sample\n"
    "                        spacings (default 2, as the scene hierarchy)\n"
    "  --support-gate G      scans: touching (default: only touching supports are kept)\n"
    "                        or unchained (an object none of whose claimed supports\n"
    "                        touches it keeps those that are no chain's shortcut)\n"
    "  --table-contact R     scans: plane (default: contact with the table also when an\n"
    "                        object's lowest sample is at the table plane's height, its\n"
    "                        foot's surroundings hidden from the camera) or samples (the\n"
    "                        closest samples alone, as the scene hierarchy)\n"
    "  --level-rule on|off   scans: on (default: a touching support claim whose objects'\n"
    "                        lowest samples are level within the contact tolerance becomes\n"
    "                        side_by_side; the table exempt) or off\n"
    "  --hidden-contact on|off  scans: contact with the table also where the camera cannot\n"
    "                        see the gap under an object with nothing else under it\n"
    "                        (default off)\n"
    "  --hidden-guard on|off  scans: no hidden contact for an object with another object's\n"
    "                        seen points in the gap under it (default on)\n"
    "  --table-rest on|off   scans: an object whose lowest sample is on the table's plane,\n"
    "                        nothing else under it, is on_top_of the table whatever the\n"
    "                        model's class (default on)\n"
    "  --reference NAME|LABEL  predict: only relations of this object\n"
    "  --complete-support LABEL  predict, scans: complete this object's plane (a scan's\n"
    "                        table) under and behind the objects, where the sensor did not\n"
    "                        see it, before the IBS\n"
    "  --up x,y,z            predict: the scene's up axis (default: the scene's)\n"
    "  --up-from NAME|LABEL  predict: up = normal of this object's plane (a scan's table)\n"
    "  --ibs-samples N       importance samples per IBS (default {ibs_samples}; predict: the "
    "model's)\n"
    "  --threads N           parallel pairs / trainings (default: all cores)\n"
    "  --split-seed S        report: seed of the 70/30 split and the folds (default {split_seed})\n"
    "  --max-rounds K        grid refinement rounds after the coarse grid (default {max_rounds})\n"
    "  --splits K            report on benchmark data sets: K split seeds per data set (from\n"
    "                        --split-seed on; default 1); several DATASETs pool their runs\n"
    "  --commit SHA          report on benchmark data sets: the commit, for the manifest\n"
    "  --samples N           samples per object (default {samples}; predict: the model's)\n"
    "  --layout-samples N    train, report: add the layout part (features/ibs_layout.h) from N\n"
    "                        samples over the whole IBS (default 0: none; train with a set\n"
    "                        that needs it: {layout_samples}); the model keeps it\n"
    "  --betti-hole-ratio R  holes of IBS(a, b) whose rim is shorter than R times their\n"
    "                        distance from the objects, and loops closed through a pinch, are\n"
    "                        not counted in b1 (features/betti_holes.h; default 0: every loop;\n"
    "                        the rule: 6.2832 = 2 pi, no material can pass). train, report: the\n"
    "                        model keeps it; predict, scans: over the model's value\n"
    "  --sets A,B,...        report on benchmark data sets: the rows (default: P, PDI, PDD,\n"
    "                        PDDB, DIS, DISN, BOX, PDDBN, and with --layout-samples also PDIL,\n"
    "                        PDDBL, PDDBBOX, PDDBLBOX)\n"
    "  --seed S              sampling seed (default {seed})\n"
    "  --overwrite           replace output files that exist\n"
    "  --quiet               no progress\n"
    "predict and scans also take the scene options of 'pcl_ibs compute' (--label-scheme, ...).\n";

pcl::ibs::FeatureSet featureSetOption(const Options& opt) {
  pcl::ibs::FeatureSet set = pcl::ibs::FeatureSet::PDDB;
  if (opt.has("features") && !pcl::ibs::parseFeatureSet(opt.get("features"), set))
    throw UsageError("--features is a feature set (P, PDI, PDD, PDDB, DIS, BOX, DISN, PDDBN, "
                     "PDIL, PDDBL, PDDBBOX, PDDBLBOX), not '" +
                     opt.get("features") + "'");
  return set;
}

pcl::ibs::GridSearchParameters gridOptions(const Options& opt) {
  pcl::ibs::GridSearchParameters grid; // the library's defaults, unless the options say otherwise
  grid.threads = static_cast<unsigned>(opt.getCount("threads", grid.threads, 1024));
  grid.seed = static_cast<unsigned>(opt.getCount("split-seed", grid.seed, 0xffffffffUL));
  grid.max_rounds = static_cast<unsigned>(opt.getCount("max-rounds", grid.max_rounds, 20));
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
  const DescriptorOptions descriptor_options = parseDescriptorOptions(opt, needsLayout(set));

  const pcl::ibs::DescribedDataset data =
      describeDatasetWithProgress(opt.positional()[1], descriptor_options, opt.has("quiet"));
  pcl::ibs::RelationClassifier classifier;
  classifier.setFeatureSet(set);
  classifier.setGridSearchParameters(gridOptions(opt));
  classifier.setClassNames(data.class_names);
  classifier.setDescriptionParameters(descriptor_options.pipeline);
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
  auto run = parseSceneOptions(opt, opt.positional()[1]); // checks the values before loading
  if (opt.has("up") && opt.has("up-from"))
    throw UsageError("give --up or --up-from, not both");
  if (opt.has("up"))
    parseAxis("up", opt.get("up")); // checked before the long part; --up-from after loading

  const pcl::ibs::RelationClassifier::Ptr classifier = loadModel(opt);
  // Describe the scene the way the training pairs were described (the model's parameters),
  // unless the options say otherwise.
  pcl::ibs::SceneRelationPipeline pipeline = scenePipeline(opt, classifier);
  const pcl::ibs::PairDescriptionParameters& params = pipeline.getParameters();

  Progress progress(opt);
  loadSceneObjects(*run, progress, opt);
  const pcl::ibs::Scene& scene = run->scene;
  if (opt.has("reference"))
    pipeline.setReferenceObject(findObject(scene, opt.get("reference")).label);
  ProgressBar bar("classify", opt.has("quiet"));
  pipeline.setProgressCallback(
      [&](std::size_t done, std::size_t total) { bar.update(done, total); });
  const pcl::ibs::SceneRelations result = pipeline.compute(scene);

  const std::size_t unclassified =
      std::count_if(result.relations.begin(), result.relations.end(),
                    [](const pcl::ibs::SceneRelation& r) { return !r.described(); });
  run->timings["scene_ibs"] = result.ibs.sample_ms + result.ibs.ibs_ms;
  run->timings["classify"] = bar.finish(std::to_string(result.relations.size() - unclassified) +
                                        " ordered pairs classified, " +
                                        std::to_string(unclassified) + " without a descriptor");
  run->timings["total"] = progress.total();
  const nlohmann::json doc =
      pcl::ibs::classifiedSceneJson(run->scene_path, model_path, scene, result, *classifier, params,
                                    run->small_clusters, run->timings);
  writeJsonOutput(doc, opt.get("output"), !opt.has("output"));
  if (!opt.has("output"))
    return 0;
  // The JSON went to the file: a line per relation for the reader on the terminal.
  for (const auto& r : doc["relations"])
    std::printf("%-16s %-22s %s\n", r["reference"].get<std::string>().c_str(),
                r["class"].is_null() ? "(no descriptor)" : r["class"].get<std::string>().c_str(),
                r["other"].get<std::string>().c_str());
  return 0;
}

/** The options a data set's descriptors take (train, report). */
std::set<std::string> datasetOptions(std::initializer_list<const char*> more) {
  std::set<std::string> o = {"samples",        "ibs-samples",     "seed",       "threads",
                             "overwrite",      "quiet",           "split-seed", "max-rounds",
                             "layout-samples", "betti-hole-ratio"};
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
    opt.requireOnly(datasetOptions({"output", "test", "splits", "commit", "sets"}),
                    "classify report");
    return report(opt, gridOptions(opt));
  }
  const OptionNames& scene = sceneOptions();
  if (what == "predict") {
    opt.requireOnly(unite({&scene.valued, &scene.flags, &upOptions(), &pipelineOptions()},
                          {"output", "reference"}),
                    "classify predict");
    return predict(opt);
  }
  if (what == "scans") {
    opt.requireOnly(unite({&scene.valued, &scene.flags, &scansOptions(), &pipelineOptions()}),
                    "classify scans");
    return scans(opt);
  }
  throw UsageError("expected 'classify train', 'classify predict', 'classify report' or "
                   "'classify scans' (see --help)");
}

} // namespace

int runClassify(int argc, char** argv) {
  const pcl::ibs::PairDescriptionParameters description;
  const pcl::ibs::GridSearchParameters grid;
  static const std::string usage =
      fillDefaults(kUsage, {{"ibs_samples", std::to_string(description.relation.ibs_samples)},
                            {"samples", std::to_string(description.sampling.samples_per_object)},
                            {"seed", std::to_string(description.sampling.seed)},
                            {"split_seed", std::to_string(grid.seed)},
                            {"max_rounds", std::to_string(grid.max_rounds)},
                            {"layout_samples", std::to_string(pcl::ibs::kDefaultLayoutSamples)}});
  // predict and scans take the scene options, which the usage names without listing them.
  return runCommand("classify", usage, argc, argv, classify, sceneOptions());
}

} // namespace pcl_ibs_cli
