// pcl_ibs render: a scene and the IBS `pcl_ibs compute` wrote for it in one PNG a person can
// read, through PCL's own visualizer rendered off screen (run under xvfb-run where there is no
// display).
#include "commands.h"
#include "options.h"
#include "scene_pipeline.h"

#include <pcl/ibs/analysis/paired_ibs.h>
#include <pcl/ibs/visualization/ibs_render.h>
#include <pcl/ibs/visualization/ibs_view_io.h>
#include <pcl/ibs/visualization/offscreen_view.h>

#include <filesystem>

namespace pcl_ibs_cli {
namespace {

const char* kUsage =
    "usage: pcl_ibs render SCENE --ibs IBS.ply|.vtk --output VIEW.png [options]\n\n"
    "Draws SCENE (what `pcl_ibs compute` read: a JSON scene, a labelled cloud or a scan) with\n"
    "the IBS compute wrote for it: each object in a colour of its own, as a shaded mesh or as\n"
    "all its scan points; the IBS translucent, coloured by the pair of objects it separates and\n"
    "shown only where it matters; a legend of both; the camera on where the objects interact.\n\n"
    "options:\n"
    "  --width W, --height H   image size (default 1024 x 768)\n"
    "  --up x,y,z              the scene's up axis for the camera (default: the scene's; a\n"
    "                          segmented scan's is its table's normal)\n"
    "  --up-from NAME|LABEL    up = normal of the plane fitted to this object (a scan's table)\n"
    "  --view x,y,z            direction from the scene toward the camera\n"
    "                          (default: a raised three-quarter view)\n"
    "  --min-weight W          show the IBS where the distance term of its importance weight,\n"
    "                          (1 - d/D)^20 (thesis eq. 3.3: d to the two objects, D half the\n"
    "                          scene's diagonal), is at least W times its largest on this IBS\n"
    "                          (default 0.2; 0 shows all); the camera frames what is shown\n"
    "  --crop F                and only inside the objects' bounding box grown by F times its\n"
    "                          size on each side (default 0.05; -1: no box)\n"
    "  --opacity A             of the IBS, in (0, 1] (default 0.5)\n"
    "  --label-scheme as-is|mosd, --unit m|cm|mm   read SCENE as compute did\n"
    "  --overwrite             replace the PNG if it exists\n";

int render(const Options& opt) {
  if (opt.has("scene-cloud"))
    throw UsageError("--scene-cloud is gone: give the scene compute read, 'pcl_ibs render SCENE "
                     "--ibs IBS.ply --output VIEW.png'");
  auto run = parseSceneOptions(opt);
  const std::string ibs_path = opt.get("ibs"), output = opt.get("output");
  if (ibs_path.empty() || output.empty())
    throw UsageError("--ibs and --output are required (see --help)");
  if (std::filesystem::path(output).extension() != ".png")
    throw UsageError("--output must name a .png file, not '" + output + "'");
  checkWritableOutput(output, opt.has("overwrite"));
  pcl::ibs::IBSRenderParameters params;
  params.width = static_cast<int>(opt.getCount("width", params.width, 8192));
  params.height = static_cast<int>(opt.getCount("height", params.height, 8192));
  if (params.width < 64 || params.height < 64)
    throw UsageError("--width and --height must be at least 64 pixels");
  opt.readNumber("min-weight", params.min_weight, 0, 1);
  params.crop = opt.getNumber("crop", params.crop);
  params.opacity = opt.getNumber("opacity", params.opacity);
  if (!(params.opacity > 0.0) || params.opacity > 1.0)
    throw UsageError("--opacity must be in (0, 1]");
  if (!std::filesystem::is_regular_file(ibs_path))
    throw std::runtime_error("cannot read '" + ibs_path + "': no such file");

  // Every input is read and checked before the display is needed.
  Progress quiet(true);
  loadSceneObjects(*run, quiet);
  const pcl::ibs::Scene& scene = run->scene;
  pcl::PolygonMesh mesh;
  if (const std::string problem = pcl::ibs::loadColouredIBS(ibs_path, scene.origin, mesh);
      !problem.empty())
    throw std::runtime_error(problem);
  const pcl::ibs::PairedIBS ibs = pcl::ibs::pairPolygons(mesh, scene);
  const pcl::ibs::ShownIBS shown = pcl::ibs::selectShownIBS(ibs, scene, params);
  if (shown.pairs.empty())
    throw std::runtime_error("no polygon of '" + ibs_path + "' is near two objects of '" +
                             run->scene_path +
                             "'; is it this scene's IBS? (or lower --min-weight)");
  const Eigen::Vector3f up = sceneUp(opt, scene);
  if (opt.has("view"))
    params.view = parseAxis("view", opt.get("view"));
  pcl::ibs::requireDisplay();
  pcl::ibs::renderSceneIBS(scene, ibs, shown, up, params, output);
  return 0;
}

} // namespace

int runRender(int argc, char** argv) {
  // --scene-cloud is gone; it is still read, to say what replaced it.
  return runCommand("render", kUsage, argc, argv, render, {{"scene-cloud"}, {}});
}

} // namespace pcl_ibs_cli
