// pcl_ibs hierarchy: the hierarchy of a scene's objects by shared IBS (thesis 4.2, Algorithm 1)
// as JSON, its stability over tau (appendix C) and a picture of the groups per level (fig. 4.4).
// The pipeline is pcl::ibs::SceneHierarchy; this file parses options and writes outputs.
#include "commands.h"
#include "hierarchy_options.h"
#include "json_output.h"
#include "options.h"
#include "scene_pipeline.h"

#include <pcl/ibs/analysis/scene_hierarchy.h>
#include <pcl/ibs/analysis/scene_hierarchy_json.h>
#include <pcl/ibs/visualization/hierarchy_picture.h>

#include <cmath>
#include <filesystem>

namespace pcl_ibs_cli {
namespace {

const char* kUsageFormat =
    "usage: pcl_ibs hierarchy SCENE --output H.json [--tau T] [--picture H.png] [options]\n\n"
    "Groups the scene's objects level by level by how much IBS they share (thesis 4.2,\n"
    "Algorithm 1): communities whose closeness R_c exceeds tau join, pairs in contact first.\n"
    "Writes the tree (nodes with members, level, closeness), every pair of objects sharing\n"
    "IBS (weight, closeness R_c, contact, gap), and the stability\n"
    "of the hierarchy over tau = 0.1 ... 0.5 (Goodman-Kruskal gamma, appendix C).\n\n"
    "options:\n"
    "  --output H.json         the hierarchy (required)\n"
    "  --tau T                 grouping threshold in [0, 2] (default {tau})\n"
    "  --contact-spacings K    objects touch when their closest samples are at most K sample\n"
    "                          spacings apart (default {contact_spacings})\n"
    "  --closeness sum|min     R_ratio(x, y) + R_ratio(y, x) (eq. 4.1, default), or twice\n"
    "                          the smaller: both must commit\n"
    "  --partner-ratio R       a pair joins only if its closeness is at least R x each one's\n"
    "                          closest partner's (default {partner_ratio}; 0: the thesis)\n"
    "  --commitments contacts|all  while some nodes touch, R_ratio among the nodes each\n"
    "                          touches (default) or over all its IBS (the thesis)\n"
    "  --picture H.png         the objects coloured by group, one panel per level (needs a\n"
    "                          display: run under xvfb-run on a machine without one)\n"
    "  --view x,y,z            the picture's direction from the scene toward the camera\n"
    "%s";

int hierarchy(const Options& opt) {
  auto run = parseSceneOptions(opt);
  const std::string output = opt.get("output");
  if (output.empty())
    throw UsageError("--output is required (see --help)");
  checkWritableOutput(output, opt.has("overwrite"));
  const std::string picture = opt.get("picture");
  if (!picture.empty()) {
    if (std::filesystem::path(picture).extension() != ".png")
      throw UsageError("--picture must name a .png file, not '" + picture + "'");
    checkWritableOutput(picture, opt.has("overwrite"));
  }
  pcl::ibs::SceneHierarchyParameters params;
  applyHierarchyOptions(opt, params);
  applySceneOptions(opt, params.description.sampling, params.description.ibs);

  Progress progress(opt);
  loadSceneObjects(*run, progress, opt); // up: only the picture looks at it (closeness has none)
  const pcl::ibs::Scene& scene = run->scene;
  pcl::ibs::SceneHierarchy builder;
  builder.setParameters(params);
  const pcl::ibs::SceneHierarchyResult r = builder.compute(scene);
  run->timings["sample"] = progress.report("sample", r.ibs.sample_ms);
  run->timings["ibs"] = progress.report("ibs", r.ibs.ibs_ms);
  const pcl::ibs::HierarchyStability stability =
      pcl::ibs::hierarchyStability(r.interactions, {0.1, 0.2, 0.3, 0.4, 0.5}, params.closeness,
                                   params.partner_ratio, params.contact_commitments);
  run->timings["hierarchy"] = progress.report(
      "hierarchy", r.hierarchy_ms,
      std::to_string(r.hierarchy.levels.size()) + " levels, gamma over tau " +
          (std::isnan(stability.mean) ? std::string("undefined") : std::to_string(stability.mean)));

  run->timings["total"] = progress.total();
  // On disk before the renderer runs (VTK aborts without a display).
  writeJsonFile(
      pcl::ibs::sceneHierarchyJson(run->scene_path, scene, r, stability, params, run->timings),
      output);
  // The picture last: the hierarchy is saved even if rendering fails (no display).
  if (!picture.empty()) {
    pcl::ibs::writeHierarchyPicture(scene, r.hierarchy, picture,
                                    opt.has("view") ? parseAxis("view", opt.get("view"))
                                                    : Eigen::Vector3f::Zero());
    progress.done("picture", picture);
  }
  return 0;
}

} // namespace

int runHierarchy(int argc, char** argv) {
  const std::string usage = fillDefaults(
      sceneUsage(kUsageFormat, true, pcl::ibs::PairDescriptionParameters().sceneIBS()),
      {{"tau", std::to_string(pcl::ibs::SceneHierarchyParameters().tau)},
       {"contact_spacings", std::to_string(pcl::ibs::InteractionParameters().contact_spacings)},
       {"partner_ratio", std::to_string(pcl::ibs::SceneHierarchyParameters().partner_ratio)}});
  return runCommand("hierarchy", usage, argc, argv, hierarchy);
}

} // namespace pcl_ibs_cli
