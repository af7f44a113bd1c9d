// pcl_ibs section: a planar cut through a scene and its IBS, drawn to a PNG. Where a 3-D render
// hides whether the IBS dips into an object, the cut shows it: the objects' outlines (meshes cut
// exactly, clouds as the points near the plane) and the IBS's trace in one flat picture.
#include "commands.h"
#include "options.h"
#include "scene_pipeline.h"

#include <pcl/ibs/visualization/section_picture.h>

#include <opencv2/imgcodecs.hpp>

#include <array>
#include <sstream>

namespace pcl_ibs_cli {
namespace {

const char* kUsageFormat =
    "usage: pcl_ibs section SCENE --output CUT.png [options]\n\n"
    "Computes the IBS of SCENE and draws its cut by a plane: objects in colour (mesh outlines,\n"
    "or the cloud points within half a contact distance of the plane), the IBS in green.\n\n"
    "options:\n"
    "  --normal x|y|z            the plane's normal axis (default y)\n"
    "  --at V                    the plane's offset along it (default: the scene's centre)\n"
    "  --window x0,y0,x1,y1      the part of the plane to draw, in its two other axes (default:\n"
    "                            the scene's extent)\n"
    "  --size PX                 image width in pixels (default 1200)\n"
    "  --title TEXT              a caption in the image\n"
    "%s";

int section(const Options& opt) {
  auto run = parseSceneOptions(opt);
  const std::string output = opt.get("output");
  if (output.empty())
    throw UsageError("--output CUT.png is required");
  if (output.size() < 4 || output.substr(output.size() - 4) != ".png")
    throw UsageError("--output '" + output + "' must end in .png");
  checkWritableOutput(output, opt.has("overwrite"));
  const std::string normal = opt.get("normal", "y");
  if (normal != "x" && normal != "y" && normal != "z")
    throw UsageError("--normal is x, y or z, not '" + normal + "'");
  pcl::ibs::SectionParameters params;
  params.axis = normal[0] - 'x';
  params.width = static_cast<int>(opt.getCount("size", params.width, 10000));
  // Every option is checked before the (long) IBS computation.
  if (opt.has("window")) {
    std::array<double, 4> window{};
    std::istringstream in(opt.get("window"));
    char comma = 0;
    if (!(in >> window[0] >> comma >> window[1] >> comma >> window[2] >> comma >> window[3]) ||
        !(window[2] > window[0]) || !(window[3] > window[1]))
      throw UsageError("--window is x0,y0,x1,y1 with x1 > x0 and y1 > y0");
    params.window = window;
  }
  if (opt.has("at"))
    params.at = static_cast<float>(opt.getNumber("at", 0.0));
  if (opt.has("title"))
    params.title = opt.get("title");

  Progress progress(opt);
  computeSceneIBS(*run, progress);
  const cv::Mat image = pcl::ibs::drawSection(run->scene, run->result, params);
  if (!cv::imwrite(output, image))
    throw std::runtime_error("cannot write '" + output + "'");
  progress.done("section", output);
  return 0;
}

} // namespace

int runSection(int argc, char** argv) {
  return runCommand("section", sceneUsage(kUsageFormat), argc, argv, section);
}

} // namespace pcl_ibs_cli
