#include <pcl/ibs/visualization/ibs_render.h>
#include <pcl/ibs/visualization/offscreen_view.h>
#include <pcl/ibs/visualization/scene_view.h>

#include <vtkPNGWriter.h>
#include <vtkSmartPointer.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <stdexcept>

namespace pcl {
namespace ibs {

ShownIBS selectShownIBS(const PairedIBS& ibs, const pcl::ibs::Scene& scene,
                        const IBSRenderParameters& params) {
  const double min_weight = params.min_weight, crop = params.crop;
  const Eigen::AlignedBox3f scene_box = pcl::ibs::sceneBounds(scene);
  const Eigen::Vector3f grow = static_cast<float>(std::max(crop, 0.0)) * scene_box.sizes();
  const Eigen::AlignedBox3f box(scene_box.min() - grow, scene_box.max() + grow);
  const double half_diagonal = 0.5 * scene_box.diagonal().norm();
  ShownIBS shown;
  if (ibs.distance.empty())
    return shown;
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

void renderSceneIBS(const pcl::ibs::Scene& scene, const PairedIBS& ibs, const ShownIBS& shown,
                    const Eigen::Vector3f& up, const IBSRenderParameters& params,
                    const std::string& png) {
  requireDisplay();
  const Eigen::Vector3f view = params.view.isZero() ? defaultViewDirection(up) : params.view;
  // The key light from above the camera, so tops (a table's, a seat's) read brighter than sides.
  const Lighting lighting{(view.normalized() + up).normalized(), view.normalized()};
  auto viewer = offscreenViewer(params.width, params.height);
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
  const int legend_width = addLegend(*viewer, legend, params.height);
  const double pixel_size = frameBox(*viewer, shown.bounds, up, view, 1.1, legend_width);
  for (std::size_t i = 0; i < scene.objects.size(); ++i)
    addObject(*viewer, scene.objects[i], objectColour(i), lighting, pixel_size,
              "object" + std::to_string(i));
  for (std::size_t p = 0; p < shown.pairs.size(); ++p)
    addTranslucentMesh(*viewer, ibs.meshOf(shown.pairs[p].second),
                       pairColour(std::min(p, named_pairs)), params.opacity,
                       "ibs" + std::to_string(p));
  auto writer = vtkSmartPointer<vtkPNGWriter>::New();
  writer->SetFileName(png.c_str());
  writer->SetInputData(grabFrame(*viewer));
  writer->Write();
  if (!std::filesystem::is_regular_file(png))
    throw std::runtime_error("rendering produced no image (is there a display? try xvfb-run)");
}

} // namespace ibs
} // namespace pcl
