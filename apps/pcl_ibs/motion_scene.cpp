// pcl_ibs motion scene: the props around a captured clip (a ladder and a bar for a climb, a
// punching bag for boxing), placed by pcl::ibs::ladderAndBarScene / punchingBagScene from the
// clip's own contacts, written as a clip file (pcl::ibs::writeContactScene) that names the BVH
// where it is, with what its contacts measure (contactSceneReport). This file parses the options.
#include "motion_commands.h"

#include <pcl/ibs/motion/bvh_reader.h>
#include <pcl/ibs/motion/contact_scene.h>
#include <pcl/ibs/motion/contact_scene_report.h>

#include <cmath>
#include <cstdio>
#include <filesystem>

namespace pcl_ibs_cli {

const char* kMotionSceneUsage =
    "usage: pcl_ibs motion scene BVH --kind climb-hang|punch --unit U --output CLIP.json\n"
    "       [options]\n\n"
    "Places props where a captured motion meets them, from its hands' and feet's rests and\n"
    "reaches (motion/README.md, \"Scenes around the CMU clips\"): --kind climb-hang (CMU 01_03)\n"
    "a ladder with rungs under the resting feet and rails in the resting hands, and a bar in\n"
    "the hands resting above the shoulders off the ladder; --kind punch (Boxing_Toes) a\n"
    "hanging bag tracked from punch to punch (it meets each one). Writes CLIP.json naming BVH by "
    "its relative path and\n"
    "CLIP_OBJECT.ply per prop; prints each contact's least clearance and the frames at which the\n"
    "body is deeper than the tolerance inside a prop.\n\n"
    "options:\n"
    "  --kind K                  climb-hang or punch (required)\n"
    "  --unit U                  metres per BVH unit (required: CMU 01_03 0.056444,\n"
    "                            Boxing_Toes 0.01)\n"
    "  --up X,Y,Z                the BVH's up axis (default 0,1,0)\n"
    "  --output CLIP.json        the clip file (required)\n"
    "  --overwrite               replace existing outputs\n"
    "  --quiet                   no summary on stdout\n";

int motionScene(const Options& opt) {
  if (opt.positional().size() != 1)
    throw UsageError("expected exactly one BVH (see --help)");
  const std::string output = opt.get("output"), kind = opt.get("kind");
  if (output.empty() || kind.empty() || !opt.has("unit"))
    throw UsageError("--kind, --unit and --output are required (see --help)");
  if (kind != "climb-hang" && kind != "punch")
    throw UsageError("--kind must be climb-hang or punch, not '" + kind + "'");
  pcl::ibs::PoseParameters pose;
  pose.unit = static_cast<float>(opt.getNumber("unit", 1.0));
  if (!(pose.unit > 0.f) || !std::isfinite(pose.unit))
    throw UsageError("--unit must be a number > 0");
  if (opt.has("up"))
    pose.up = parseAxis("up", opt.get("up"));
  const std::filesystem::path out(output);
  if (out.extension() != ".json")
    throw UsageError("--output must name a .json clip file, not '" + output + "'");
  checkWritableOutput(output, opt.has("overwrite"));

  const std::string bvh = opt.positional()[0];
  const pcl::ibs::Motion motion = pcl::ibs::readBVH(bvh);
  pcl::ibs::BodyModelParameters body_params;
  body_params.regions = pcl::ibs::boneRegionsFor(motion.skeleton);
  const pcl::ibs::BodyModel body(motion.skeleton, pose, body_params);
  const pcl::ibs::ContactScene scene = kind == "punch"
                                           ? pcl::ibs::punchingBagScene(motion, pose, body)
                                           : pcl::ibs::ladderAndBarScene(motion, pose, body);
  const std::string folder = out.has_parent_path() ? out.parent_path().string() : ".";
  const std::string name = out.stem().string();
  for (const auto& o : scene.objects)
    checkWritableOutput((std::filesystem::path(folder) / (name + "_" + o.name + ".ply")).string(),
                        opt.has("overwrite"));
  pcl::ibs::writeContactScene(scene, pose, bvh, folder, name);
  if (opt.has("quiet"))
    return 0;
  std::fputs(pcl::ibs::contactSceneReport(scene, motion.frameCount()).c_str(), stdout);
  return 0;
}

} // namespace pcl_ibs_cli
