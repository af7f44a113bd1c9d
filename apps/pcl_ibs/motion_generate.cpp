// pcl_ibs motion generate: a seeded set of interaction clips (pcl::ibs::InteractionClipGenerator)
// with their classes in a manifest, for evaluating retrieval (motion report).
#include "motion_commands.h"
#include "progress_bar.h"

#include <pcl/ibs/motion/bvh_reader.h>
#include <pcl/ibs/motion/interaction_clip_generator.h>

#include <filesystem>
#include <sstream>

#ifndef PCL_IBS_DEFAULT_SKELETON
#define PCL_IBS_DEFAULT_SKELETON "../shared/data/motion/01_01.bvh"
#endif

namespace pcl_ibs_cli {

const char* kMotionGenerateUsage =
    "usage: pcl_ibs motion generate --output DIR [options]\n\n"
    "Seeded interaction clips on a CMU skeleton (motion/README.md). --set pooled (default):\n"
    "classes defined by the interaction, each pooling objects and motions (pick up / put down\n"
    "a box, ball, hoop or stick; carry one; sit on a chair, stool, box or bench; step over a\n"
    "hoop, stick or beam; step through an upright hoop; push a box; lean on / walk past a\n"
    "table, chair or tall box). --set contrast: three pairs of classes that share the body's\n"
    "motion, not the interaction (sit down / squat beside a seat, pick up / reach past an\n"
    "object on the floor, lean on a table / hands on a box on it; --classes may list others).\n"
    "--set single: the one-object classes (pick up / put down / carry a box, sit down /\n"
    "stand up on a chair, kick a ball, lean on a table, swing a stick, step over a hoop).\n"
    "Body proportions, durations, object sizes and placements drawn per clip. Writes\n"
    "DIR/clip_NNNN.json (clip files with their BVH, meshes and tracks) and DIR/manifest.json\n"
    "(each clip's class, for evaluation only).\n\n"
    "options:\n"
    "  --output DIR              the folder (required; must not hold a manifest unless\n"
    "                            --overwrite)\n"
    "  --count N                 clips (default 16; classes dealt round-robin)\n"
    "  --seed S                  seed of the set (default 1)\n"
    "  --set pooled|contrast|single  the generator (default pooled)\n"
    "  --classes A,B,...         only these classes (default the set's own)\n"
    "  --frame-rate F            frames per second (default 30)\n"
    "  --skeleton BVH            the CMU skeleton to scale (default " PCL_IBS_DEFAULT_SKELETON ")\n"
    "  --skeleton-unit U         metres per unit of its offsets (default 0.056444, CMU's)\n"
    "  --free-arms F             share of free arms (per side) held on the hip, the belly,\n"
    "                            behind the back or raised, not hanging (default 0.75\n"
    "                            pooled and contrast, 0 single)\n"
    "  --overwrite               replace an existing set\n"
    "  --quiet                   no progress on stderr\n";

int motionGenerate(const Options& opt) {
  if (!opt.positional().empty())
    throw UsageError("motion generate takes no positional argument (see --help)");
  const std::string output = opt.get("output");
  if (output.empty())
    throw UsageError("--output DIR is required (see --help)");
  std::error_code error;
  std::filesystem::create_directories(output, error);
  if (error)
    throw std::runtime_error("cannot create the folder '" + output + "': " + error.message());
  checkWritableOutput((std::filesystem::path(output) / "manifest.json").string(),
                      opt.has("overwrite"));
  pcl::ibs::InteractionClipParameters params;
  params.seed = static_cast<unsigned>(opt.getCount("seed", params.seed, 0xffffffffUL));
  params.frame_rate = opt.getNumber("frame-rate", params.frame_rate);
  const std::string set = opt.get("set", "pooled");
  if (set != "pooled" && set != "contrast" && set != "single")
    throw UsageError("--set must be pooled, contrast or single, not '" + set + "'");
  if (set == "pooled")
    params = pcl::ibs::pooledClipParameters(params);
  if (set == "contrast")
    params = pcl::ibs::contrastClipParameters(params);
  params.free_arm_share = static_cast<float>(opt.getNumber("free-arms", params.free_arm_share));
  if (!(params.free_arm_share >= 0.f && params.free_arm_share <= 1.f))
    throw UsageError("--free-arms must be a share in [0, 1]");
  if (opt.has("classes")) {
    params.classes.clear();
    std::stringstream list(opt.get("classes"));
    for (std::string name; std::getline(list, name, ',');)
      try {
        params.classes.push_back(pcl::ibs::parseInteractionClass(name));
      } catch (const std::invalid_argument& e) {
        throw UsageError(std::string("--classes: ") + e.what());
      }
  }
  const std::size_t count = opt.getCount("count", 16, 100000);
  if (count == 0)
    throw UsageError("--count must be at least 1");
  const float unit = static_cast<float>(opt.getNumber("skeleton-unit", 0.056444));
  const pcl::ibs::Motion base = pcl::ibs::readBVH(opt.get("skeleton", PCL_IBS_DEFAULT_SKELETON));
  const pcl::ibs::InteractionClipGenerator generator(base.skeleton, unit, params);
  ProgressBar bar("clips", opt.has("quiet"));
  pcl::ibs::writeGeneratedClipSet(generator, count, output,
                                  [&](std::size_t done) { bar.update(done, count); });
  bar.finish(std::to_string(count) + " clips in " + output);
  return 0;
}

} // namespace pcl_ibs_cli
