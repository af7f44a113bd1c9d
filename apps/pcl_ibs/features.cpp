// pcl_ibs features: the relation descriptors of a reference object with respect to the others
// (thesis 3.4): importance samples on IBS(a, b), PFH shape, direction, distance, Betti, DIS.
// The pairs and their descriptors are SceneRelationPipeline's, as in `classify predict`: the
// scene-wide IBS says which objects interact with the reference, each pair is described on the
// IBS of the two objects alone (relation_extraction.h, describeScenePair, says why).
#include "commands.h"
#include "json_output.h"
#include "options.h"
#include "scene_pipeline.h"

#include <pcl/ibs/analysis/relation_extraction.h>
#include <pcl/ibs/analysis/relation_json.h>
#include <pcl/ibs/analysis/scene_relation_pipeline.h>
#include <pcl/io/pcd_io.h>

#include <filesystem>

namespace pcl_ibs_cli {
namespace {

const char* kUsageFormat =
    "usage: pcl_ibs features SCENE --reference NAME|LABEL --output F.json [options]\n\n"
    "The relation of the reference object a with respect to every object b it shares IBS with\n"
    "in the scene (or only --other): importance-sampled IBS(a, b) of a and b alone (thesis\n"
    "3.4.2) and its descriptors, as 'classify predict' describes the pair.\n\n"
    "options:\n"
    "  --reference NAME|LABEL    object a (required)\n"
    "  --other NAME|LABEL        only this object b\n"
    "  --output F.json           descriptors per pair (required)\n"
    "  --ibs-samples N           importance samples per IBS(a, b) (default {ibs_samples})\n"
    "  --ibs-cloud S.pcd         the importance samples (fields: normal, label_a, label_b,\n"
    "                            weight, distance; pcl_viewer colours by any of them)\n"
    "%s";

int features(const Options& opt) {
  auto run = parseSceneOptions(opt);
  const std::string output = opt.get("output");
  if (output.empty() || !opt.has("reference"))
    throw UsageError("--reference and --output are required (see --help)");
  checkWritableOutput(output, opt.has("overwrite"));
  if (opt.has("ibs-cloud")) {
    checkWritableOutput(opt.get("ibs-cloud"), opt.has("overwrite"));
    if (std::filesystem::weakly_canonical(opt.get("ibs-cloud")) ==
        std::filesystem::weakly_canonical(output))
      throw UsageError("--ibs-cloud names the same file as --output");
  }
  // The description of `classify predict` with a model trained on the defaults: the library's
  // PairDescriptionParameters, with the options over them as predict applies them.
  pcl::ibs::PairDescriptionParameters params;
  applySceneOptions(opt, params.sampling, params.ibs);
  params.relation.ibs_samples =
      opt.getCount("ibs-samples", params.relation.ibs_samples, 50000000UL);
  if (params.relation.ibs_samples == 0)
    throw UsageError("--ibs-samples must be at least 1");
  params.relation.seed = params.sampling.seed;

  Progress progress(opt);
  loadSceneObjects(*run, progress, opt);
  const pcl::ibs::Scene& scene = run->scene;
  const auto& reference = findObject(scene, opt.get("reference"));
  pcl::ibs::SceneRelationPipeline pipeline;
  pipeline.setParameters(params);
  pipeline.setReferenceObject(reference.label);
  pipeline.setKeepImportanceSamples(true);
  const pcl::ibs::SceneObject* other = nullptr;
  if (opt.has("other")) {
    other = &findObject(scene, opt.get("other"));
    if (other->label == reference.label)
      throw UsageError("--other names the reference object itself");
    pipeline.setOtherObject(other->label);
  }
  const pcl::ibs::SceneRelations result = pipeline.compute(scene);
  run->timings["sample"] = progress.report("sample", result.ibs.sample_ms, "the whole scene");
  run->timings["ibs"] = progress.report("ibs", result.ibs.ibs_ms, "the whole scene");
  if (other && result.relations.empty())
    throw std::runtime_error("objects '" + reference.name + "' and '" + other->name +
                             "' share no IBS");

  const pcl::PointCloud<pcl::ibs::IBSSample> all_samples =
      pcl::ibs::gatherImportanceSamples(result);
  run->timings["features"] = progress.report("features", result.describe_ms,
                                             std::to_string(result.relations.size()) +
                                                 " relations of '" + reference.name + "'");
  if (opt.has("ibs-cloud") &&
      pcl::io::savePCDFileBinaryCompressed(opt.get("ibs-cloud"), all_samples) != 0)
    throw std::runtime_error("cannot write '" + opt.get("ibs-cloud") + "'");
  run->timings["total"] = progress.total();
  writeJsonFile(pcl::ibs::describedSceneJson(run->scene_path, scene, result, params, run->timings),
                output);
  return 0;
}

} // namespace

int runFeatures(int argc, char** argv) {
  return runCommand(
      "features",
      fillDefaults(sceneUsage(kUsageFormat, true, pcl::ibs::PairDescriptionParameters().sceneIBS()),
                   {{"ibs_samples", std::to_string(pcl::ibs::RelationParameters().ibs_samples)}}),
      argc, argv, features);
}

} // namespace pcl_ibs_cli
