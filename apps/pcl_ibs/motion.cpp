// pcl_ibs motion describe: per frame of a clip, the IBS between body and objects, its Betti
// numbers and the correspondence vectors V^r (thesis 5.3.2), and the clip's keyframes (5.4.1).
// The pipeline is pcl::ibs::describeClipFile (describeClip, selectKeyframes); this file parses
// options into their parameters and writes the JSON.
#include "commands.h"
#include "json_output.h"
#include "motion_commands.h"
#include "options.h"
#include "progress_bar.h"

#include <pcl/ibs/motion/clip_description_json.h>
#include <pcl/ibs/motion/clip_file_description.h>

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>

namespace pcl_ibs_cli {
namespace {

const char* kUsage =
    "usage: pcl_ibs motion describe CLIP.json --output D.json [options]\n\n"
    "Per frame of an interaction clip (a BVH and objects fixed, tracked or attached to a joint;\n"
    "see motion/README.md): the IBS between the character's capsule body and the objects, the\n"
    "Betti numbers of the body's IBS, the correspondence vectors V^1..V^5 (eq. 5.1: the\n"
    "normalised eq. 3.1 weight of the IBS each body region generates, over 2, 6, 14, 28 and 38\n"
    "regions, each summing to 1), the IBS shape descriptor (\"pfh\": 125 means, 125 stds;\n"
    "the PFH of eq. 5.3) and POS+OBJ (joint positions, then object centres, in the root's\n"
    "frame), with the frame's time; and the keyframes of the described frames (thesis 5.4.1:\n"
    "farthest-point selection on d_multi, eq. 5.2), in time order, with the distance each was\n"
    "chosen at.\n\n"
    "options:\n"
    "  --output D.json           the description (required)\n"
    "  --frames A:B              frames A .. B-1 (B may be left out: to the end; default all)\n"
    "  --step K                  every K-th frame of the range (default 1)\n"
    "  --body-samples N          samples on the body's capsules (default {body_samples})\n"
    "  --object-samples N        samples per object (default {object_samples})\n"
    "  --refinement-rounds R     IBS refinement rounds, 0 for none (default {rounds})\n"
    "  --shape-samples N         IBS samples for the shape descriptor, 0 for none (default\n"
    "                            {shape_samples})\n"
    "  --keyframe-threshold T    a frame farther than T (d_multi) from every keyframe becomes\n"
    "                            one (default {keyframe_threshold}, the thesis's)\n"
    "  --keep-pair               keep the farthest pair of frames as keyframes whatever their\n"
    "                            distance (the thesis's wording; default off)\n"
    "  --threads T               frames computed at once (default: every core)\n"
    "  --overwrite               replace an existing output\n"
    "  --quiet                   no progress on stderr\n";

void parseFrames(const std::string& text, pcl::ibs::ClipDescriptionParameters& range) {
  const auto colon = text.find(':');
  const auto whole = [&](const std::string& s) {
    if (s.empty() || s.find_first_not_of("0123456789") != std::string::npos || s.size() > 12)
      throw UsageError("--frames takes A:B (whole numbers, B optional), not '" + text + "'");
    return static_cast<std::size_t>(std::stoull(s));
  };
  if (colon == std::string::npos)
    throw UsageError("--frames takes A:B (whole numbers, B optional), not '" + text + "'");
  range.first = whole(text.substr(0, colon));
  if (colon + 1 < text.size())
    range.last = whole(text.substr(colon + 1));
  if (range.last <= range.first)
    throw UsageError("--frames " + text + " holds no frame");
}

int describe(const Options& opt) {
  if (opt.positional().size() != 1)
    throw UsageError("expected exactly one CLIP.json (see --help)");
  const std::string output = opt.get("output");
  if (output.empty())
    throw UsageError("--output is required (see --help)");
  checkWritableOutput(output, opt.has("overwrite"));
  pcl::ibs::BodyModelParameters body_params;
  pcl::ibs::MotionIBSParameters ibs_params;
  applyMotionIBSOptions(opt, body_params, ibs_params);
  ibs_params.shape_samples = opt.getCount("shape-samples", ibs_params.shape_samples, 1000000UL);
  pcl::ibs::ClipDescriptionParameters range;
  if (opt.has("frames"))
    parseFrames(opt.get("frames"), range);
  range.step = opt.getCount("step", range.step, 1000000000UL);
  if (range.step == 0)
    throw UsageError("--step must be at least 1");
  range.threads = static_cast<unsigned>(opt.getCount("threads", 0, 1024));
  pcl::ibs::KeyframeParameters key_params;
  key_params.threshold = opt.getNumber("keyframe-threshold", key_params.threshold);
  if (!(key_params.threshold >= 0.0) || !std::isfinite(key_params.threshold))
    throw UsageError("--keyframe-threshold must be a number >= 0");
  key_params.keep_pair = opt.has("keep-pair");

  ProgressBar bar("frames", opt.has("quiet"));
  const pcl::ibs::ClipFileDescription d = pcl::ibs::describeClipFile(
      opt.positional()[0], body_params, ibs_params, range, key_params,
      [&](std::size_t done, std::size_t total) { bar.update(done, total); });
  const double wall_ms = bar.finish(std::to_string(d.frames.size()) + " frames, " +
                                    std::to_string(d.keyframes.indices.size()) + " keyframes");
  writeJsonFile(pcl::ibs::clipDescriptionJson(opt.positional()[0], *d.clip, *d.body, *d.ibs,
                                              d.frames, d.keyframes, key_params, d.frames_ms,
                                              wall_ms),
                output);
  return 0;
}

} // namespace

void applyMotionIBSOptions(const Options& opt, pcl::ibs::BodyModelParameters& body,
                           pcl::ibs::MotionIBSParameters& ibs) {
  body.samples = opt.getCount("body-samples", body.samples, 10000000UL);
  ibs.object_samples = opt.getCount("object-samples", ibs.object_samples, 10000000UL);
  ibs.ibs.max_refinement_rounds =
      static_cast<unsigned>(opt.getCount("refinement-rounds", ibs.ibs.max_refinement_rounds, 100));
}

int runMotion(int argc, char** argv) {
  static const std::string usage = fillDefaults(
      kUsage,
      {{"body_samples", std::to_string(pcl::ibs::BodyModelParameters().samples)},
       {"object_samples", std::to_string(pcl::ibs::MotionIBSParameters().object_samples)},
       {"rounds", std::to_string(pcl::ibs::IBSParameters().max_refinement_rounds)},
       {"shape_samples", std::to_string(pcl::ibs::MotionIBSParameters().shape_samples)},
       {"keyframe_threshold", nlohmann::json(pcl::ibs::KeyframeParameters().threshold).dump()}});
  const std::string sub = argc > 1 ? argv[1] : "";
  if (sub == "describe")
    return runCommand("motion describe", usage, argc - 1, argv + 1, describe);
  if (sub == "generate")
    return runCommand("motion generate", kMotionGenerateUsage, argc - 1, argv + 1, motionGenerate);
  if (sub == "scene")
    return runCommand("motion scene", kMotionSceneUsage, argc - 1, argv + 1, motionScene);
  if (sub == "render")
    return runCommand("motion render", kMotionRenderUsage, argc - 1, argv + 1, motionRender);
  if (sub == "retrieve" || sub == "report")
    return runMotionRetrieval(sub, argc - 1, argv + 1);
  if (sub == "--help" || sub == "-h") {
    std::fputs(usage.c_str(), stdout);
    return 0;
  }
  std::fprintf(
      stderr,
      "pcl_ibs motion: error: expected describe, generate, scene, render, retrieve or report%s "
      "(see --help)\n",
      sub.empty() ? "" : (", not '" + sub + "'").c_str());
  return 2;
}

} // namespace pcl_ibs_cli
