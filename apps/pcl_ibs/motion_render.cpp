// pcl_ibs motion render: one frame of a clip as fig. 5.8 shows it, the body (its capsule
// samples), the objects and the IBS between them coloured by the body region each polygon's body
// sample belongs to. The IBS is pcl::ibs::MotionIBS::compute, the picture
// pcl::ibs::renderMotionFrame; this file parses the options and writes the PNG.
#include "motion_commands.h"

#include <pcl/ibs/motion/motion_ibs.h>
#include <pcl/ibs/visualization/motion_frame_render.h>
#include <pcl/ibs/visualization/offscreen_view.h>

#include <opencv2/imgcodecs.hpp>

namespace pcl_ibs_cli {

const char* kMotionRenderUsage =
    "usage: pcl_ibs motion render CLIP.json --frame F --output F.png [options]\n\n"
    "Frame F of an interaction clip as fig. 5.8 shows it: the character's body (its capsule\n"
    "samples), the objects, and the IBS between body and objects, each polygon in the colour\n"
    "of the body region its body sample belongs to at --level (legend: region and its share\n"
    "of V^level). Needs a display: run under xvfb-run.\n\n"
    "options:\n"
    "  --frame F                 the frame (required)\n"
    "  --output F.png            the picture (required)\n"
    "  --level L                 region level 1..5 (2, 6, 14, 28, 38 regions; default 2)\n"
    "  --body-samples N          body samples (default 3000)\n"
    "  --object-samples N        samples per object (default 1000)\n"
    "  --refinement-rounds R     IBS refinement rounds (default 0)\n"
    "  --width W, --height H     picture size (default 1000 x 800)\n"
    "  --overwrite               replace an existing output\n";

int motionRender(const Options& opt) {
  if (opt.positional().size() != 1)
    throw UsageError("expected exactly one CLIP.json (see --help)");
  const std::string output = opt.get("output");
  if (output.empty() || !opt.has("frame"))
    throw UsageError("--frame F and --output F.png are required (see --help)");
  checkWritableOutput(output, opt.has("overwrite"));
  const std::size_t frame = opt.getCount("frame", 0, 100000000UL);
  pcl::ibs::MotionFrameRenderParameters picture;
  picture.level = static_cast<int>(opt.getCount("level", picture.level, pcl::ibs::kBodyLevels));
  if (picture.level < 1)
    throw UsageError("--level takes 1 .. 5");
  picture.width = static_cast<int>(opt.getCount("width", picture.width, 8000));
  picture.height = static_cast<int>(opt.getCount("height", picture.height, 8000));
  pcl::ibs::BodyModelParameters body_params;
  pcl::ibs::MotionIBSParameters params;
  params.ibs.max_refinement_rounds = 0; // a picture of the plain Voronoi IBS unless told
  applyMotionIBSOptions(opt, body_params, params);
  params.shape_samples = 0;

  const auto clip = std::make_shared<const pcl::ibs::Clip>(pcl::ibs::loadClip(opt.positional()[0]));
  if (frame >= clip->motion.frameCount())
    throw UsageError("--frame " + std::to_string(frame) + ": the clip has " +
                     std::to_string(clip->motion.frameCount()) + " frames");
  body_params.regions = pcl::ibs::boneRegionsFor(clip->motion.skeleton);
  const auto body =
      std::make_shared<const pcl::ibs::BodyModel>(clip->motion.skeleton, clip->pose, body_params);
  const pcl::ibs::MotionIBS ibs(clip, body, params);
  const pcl::ibs::FrameIBS f = ibs.compute(frame);
  pcl::ibs::requireDisplay();
  if (!cv::imwrite(output, pcl::ibs::renderMotionFrame(*clip, *body, f, picture)))
    throw std::runtime_error("cannot write '" + output + "'");
  return 0;
}

} // namespace pcl_ibs_cli
