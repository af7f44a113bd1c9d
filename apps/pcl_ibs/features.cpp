// pcl_ibs features: the relation descriptors of a reference object with respect to the others
// (thesis 3.4): importance samples on IBS(a, b), PFH shape, direction, distance, Betti, DIS.
#include "commands.h"
#include "options.h"
#include "scene_pipeline.h"

#include <pcl/ibs/analysis/relation_extraction.h>
#include <pcl/io/pcd_io.h>

#include <filesystem>
#include <fstream>

namespace pcl_ibs_cli {
namespace {

const char* kUsageFormat =
    "usage: pcl_ibs features SCENE --reference NAME|LABEL --output F.json [options]\n\n"
    "The relation of the reference object a with respect to every object b it shares IBS with\n"
    "(or only --other): importance-sampled IBS(a, b) (thesis 3.4.2) and its descriptors.\n\n"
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
  const std::size_t ibs_samples =
      opt.getCount("ibs-samples", pcl::ibs::RelationParameters().ibs_samples, 50000000UL);
  if (ibs_samples == 0)
    throw UsageError("--ibs-samples must be at least 1");

  Progress progress(opt.has("quiet"));
  computeSceneIBS(*run, progress);
  const pcl::ibs::Scene& scene = run->scene;
  const auto& reference = findObject(scene, opt.get("reference"));
  std::vector<const pcl::ibs::SceneObject*> others;
  if (opt.has("other")) {
    const auto& other = findObject(scene, opt.get("other"));
    if (other.label == reference.label)
      throw UsageError("--other names the reference object itself");
    others.push_back(&other);
  } else {
    for (const auto& o : scene.objects)
      if (o.label != reference.label &&
          !run->ibs().getIBS().polygonsOfPair(reference.label, o.label).empty())
        others.push_back(&o);
  }
  const Eigen::Vector3f up = sceneUp(opt, scene);

  const auto ibs = std::make_shared<const pcl::ibs::IBSMesh>(run->ibs().getIBS());
  pcl::PointCloud<pcl::ibs::IBSSample> all_samples;
  nlohmann::json relations = nlohmann::json::array();
  for (const auto* other : others) {
    if (ibs->polygonsOfPair(reference.label, other->label).empty())
      throw std::runtime_error("objects '" + reference.name + "' and '" + other->name +
                               "' share no IBS");
    pcl::ibs::RelationParameters relation;
    relation.ibs_samples = ibs_samples;
    relation.seed = run->params.sampling.seed;
    pcl::PointCloud<pcl::ibs::IBSSample> ibs_cloud;
    const pcl::ibs::RelationDescriptor d = pcl::ibs::describeRelation(
        ibs, run->ibs().getSamples(), reference.label, other->label, up, relation, &ibs_cloud);
    all_samples += ibs_cloud;
    relations.push_back({{"reference", reference.name},
                         {"other", other->name},
                         {"reference_label", reference.label},
                         {"other_label", other->label},
                         {"ibs_samples", ibs_cloud.size()},
                         {"shape", d.shape},
                         {"direction", d.direction},
                         {"distance", d.distance},
                         {"betti", d.betti},
                         {"dis", d.dis}});
  }
  run->timings["features"] = progress.done(
      "features", std::to_string(relations.size()) + " relations of '" + reference.name + "'");
  if (opt.has("ibs-cloud") &&
      pcl::io::savePCDFileBinaryCompressed(opt.get("ibs-cloud"), all_samples) != 0)
    throw std::runtime_error("cannot write '" + opt.get("ibs-cloud") + "'");
  run->timings["total"] = progress.total();
  std::ofstream out(output);
  out << nlohmann::json({{"scene", run->scene_path},
                         {"up", {up.x(), up.y(), up.z()}},
                         {"relations", relations},
                         {"timings_ms", run->timings}})
             .dump(1)
      << "\n";
  if (!out)
    throw std::runtime_error("cannot write '" + output + "'");
  return 0;
}

} // namespace

int runFeatures(int argc, char** argv) {
  static const std::string usage =
      fillDefaults(sceneUsage(kUsageFormat, true),
                   {{"ibs_samples", std::to_string(pcl::ibs::RelationParameters().ibs_samples)}});
  std::set<std::string> valued = sceneValuedOptions();
  valued.insert({"reference", "other", "output", "ibs-samples", "ibs-cloud"});
  valued.insert(upOptions().begin(), upOptions().end());
  return runCommand("features", usage.c_str(), argc, argv, valued, sceneFlagOptions(), features);
}

} // namespace pcl_ibs_cli
