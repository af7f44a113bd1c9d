// pcl_ibs render: a scene and the IBS `pcl_ibs compute` wrote for it in one PNG a person can
// read, through PCL's own visualizer rendered off screen (run under xvfb-run where there is no
// display).
#include "commands.h"
#include "offscreen_view.h"
#include "options.h"
#include "scene_pipeline.h"
#include "scene_view.h"

#include <pcl/ibs/analysis/paired_ibs.h>
#include <pcl/io/vtk_lib_io.h>

#include <vtkPNGWriter.h>
#include <vtkSmartPointer.h>

#include <algorithm>
#include <filesystem>
#include <map>

namespace pcl_ibs_cli {
namespace {

using pcl::ibs::distanceWeight;
using pcl::ibs::ObjectPair;
using pcl::ibs::PairedIBS;
using pcl::ibs::pairPolygons;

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

/** The IBS polygons to draw, by pair, largest area first. */
struct ShownIBS {
  std::vector<std::pair<ObjectPair, std::vector<std::size_t>>> pairs;
  Eigen::AlignedBox3f bounds;
};

ShownIBS selectPolygons(const PairedIBS& ibs, const pcl::ibs::Scene& scene, double min_weight,
                        double crop) {
  const Eigen::AlignedBox3f scene_box = pcl::ibs::sceneBounds(scene);
  const Eigen::Vector3f grow = static_cast<float>(std::max(crop, 0.0)) * scene_box.sizes();
  const Eigen::AlignedBox3f box(scene_box.min() - grow, scene_box.max() + grow);
  const double half_diagonal = 0.5 * scene_box.diagonal().norm();
  // The weight relative to the IBS's largest, as importance sampling normalises it: a scene
  // whose objects touch keeps its contacts, one whose objects stand apart its nearest parts.
  const float nearest = *std::min_element(ibs.distance.begin(), ibs.distance.end());
  const double top_weight = distanceWeight(nearest, half_diagonal);
  std::map<ObjectPair, std::vector<std::size_t>> by_pair;
  std::map<ObjectPair, double> area;
  for (std::size_t k = 0; k < ibs.polygons.size(); ++k) {
    if (!std::isfinite(ibs.distance[k]) ||
        distanceWeight(ibs.distance[k], half_diagonal) < min_weight * top_weight)
      continue;
    if (crop >= 0.0 && !std::all_of(ibs.polygons[k].vertices.begin(),
                                    ibs.polygons[k].vertices.end(), [&](std::uint32_t v) {
                                      return box.contains(ibs.vertices[v].getVector3fMap());
                                    }))
      continue;
    by_pair[ibs.pair[k]].push_back(k);
    area[ibs.pair[k]] += ibs.area(k);
  }
  ShownIBS shown;
  // The ball of radius d about a polygon touches both its objects: the bounds of the balls hold
  // the shown IBS and the near sides of the objects it lies between.
  for (auto& [pair, polygons] : by_pair) {
    for (const auto k : polygons) {
      const Eigen::Vector3f c = ibs.bounds({k}).center();
      shown.bounds.extend(c - Eigen::Vector3f::Constant(ibs.distance[k]));
      shown.bounds.extend(c + Eigen::Vector3f::Constant(ibs.distance[k]));
    }
    shown.bounds.extend(ibs.bounds(polygons));
    shown.pairs.emplace_back(pair, std::move(polygons));
  }
  std::stable_sort(shown.pairs.begin(), shown.pairs.end(),
                   [&](const auto& a, const auto& b) { return area[a.first] > area[b.first]; });
  return shown;
}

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
  const int width = static_cast<int>(opt.getCount("width", 1024, 8192)),
            height = static_cast<int>(opt.getCount("height", 768, 8192));
  if (width < 64 || height < 64)
    throw UsageError("--width and --height must be at least 64 pixels");
  const double min_weight = opt.getNumber("min-weight", 0.2), crop = opt.getNumber("crop", 0.05),
               opacity = opt.getNumber("opacity", 0.5);
  if (min_weight < 0.0 || min_weight > 1.0)
    throw UsageError("--min-weight must be in [0, 1]");
  if (!(opacity > 0.0) || opacity > 1.0)
    throw UsageError("--opacity must be in (0, 1]");
  if (!std::filesystem::is_regular_file(ibs_path))
    throw std::runtime_error("cannot read '" + ibs_path + "': no such file");

  // Every input is read and checked before the display is needed.
  Progress quiet(true);
  loadSceneObjects(*run, quiet);
  const pcl::ibs::Scene& scene = run->scene;
  pcl::PolygonMesh mesh;
  if (pcl::io::loadPolygonFile(ibs_path, mesh) == 0 || mesh.polygons.empty())
    throw std::runtime_error("cannot read '" + ibs_path + "' as a mesh");
  const PairedIBS ibs = pairPolygons(mesh, scene);
  const ShownIBS shown = selectPolygons(ibs, scene, min_weight, crop);
  if (shown.pairs.empty())
    throw std::runtime_error("no polygon of '" + ibs_path + "' is near two objects of '" +
                             run->scene_path +
                             "'; is it this scene's IBS? (or lower --min-weight)");
  const Eigen::Vector3f up = sceneUp(opt, scene);
  const Eigen::Vector3f view =
      opt.has("view") ? parseAxis("view", opt.get("view")) : defaultViewDirection(up);
  requireDisplay();

  // The key light from above the camera, so tops (a table's, a seat's) read brighter than sides.
  const Lighting lighting{(view.normalized() + up).normalized(), view.normalized()};
  auto viewer = offscreenViewer(width, height);
  enableTranslucency(*viewer);
  setLighting(*viewer, lighting);
  // The legend first: the camera frames the interaction in the part of the image it leaves.
  std::vector<LegendEntry> legend;
  std::map<std::uint32_t, std::string> names;
  for (std::size_t i = 0; i < scene.objects.size(); ++i) {
    legend.push_back({scene.objects[i].name, objectColour(i)});
    names[scene.objects[i].label] = scene.objects[i].name;
  }
  // The pairs beyond the palette share its last colour (grey), named once.
  const std::size_t named_pairs = 9;
  for (std::size_t p = 0; p < shown.pairs.size() && p <= named_pairs; ++p) {
    const ObjectPair& pair = shown.pairs[p].first;
    legend.push_back({p < named_pairs
                          ? "IBS " + names[pair.first] + " \u2013 " + names[pair.second]
                          : "IBS of " + std::to_string(shown.pairs.size() - p) + " more pairs",
                      pairColour(p)});
  }
  const int legend_width = addLegend(*viewer, legend, height);
  const double pixel_size = frameBox(*viewer, shown.bounds, up, view, 1.1, legend_width);
  for (std::size_t i = 0; i < scene.objects.size(); ++i)
    addObject(*viewer, scene.objects[i], objectColour(i), lighting, pixel_size,
              "object" + std::to_string(i));
  for (std::size_t p = 0; p < shown.pairs.size(); ++p)
    addTranslucentMesh(*viewer, ibs.meshOf(shown.pairs[p].second),
                       pairColour(std::min(p, named_pairs)), opacity, "ibs" + std::to_string(p));
  auto png = vtkSmartPointer<vtkPNGWriter>::New();
  png->SetFileName(output.c_str());
  png->SetInputData(grabFrame(*viewer));
  png->Write();
  if (!std::filesystem::is_regular_file(output))
    throw std::runtime_error("rendering produced no image (is there a display? try xvfb-run)");
  return 0;
}

} // namespace

int runRender(int argc, char** argv) {
  return runCommand("render", kUsage, argc, argv,
                    {"scene-cloud", "ibs", "output", "width", "height", "up", "up-from", "view",
                     "min-weight", "crop", "opacity", "label-scheme", "unit"},
                    {"overwrite"}, render);
}

} // namespace pcl_ibs_cli
