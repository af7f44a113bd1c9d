#include <pcl/ibs/visualization/synthesis_render.h>

#include <pcl/ibs/scene_io.h>
#include <pcl/ibs/visualization/offscreen_view.h>
#include <pcl/ibs/visualization/scene_view.h>

#include <algorithm>
#include <filesystem>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <stdexcept>

namespace pcl {
namespace ibs {

cv::Mat renderSynthesizedScene(const pcl::ibs::Scene& scene, const std::string& title,
                               const Eigen::Vector3f& view_direction, int size,
                               const std::string& unframed) {
  requireDisplay();
  const Eigen::Vector3f up = scene.up.normalized();
  const Eigen::Vector3f view =
      view_direction.norm() > 0.f ? view_direction.normalized() : defaultViewDirection(up);
  const Lighting lighting{(view + 2.f * up).normalized(), view};
  auto viewer = offscreenViewer(size, size);
  setLighting(*viewer, lighting);
  std::vector<LegendEntry> legend;
  for (std::size_t i = 0; i < scene.objects.size(); ++i)
    legend.push_back({scene.objects[i].name, objectColour(i)});
  const int reserved = addLegend(*viewer, legend, size);
  pcl::ibs::Scene framed = scene;
  framed.objects.erase(std::remove_if(framed.objects.begin(), framed.objects.end(),
                                      [&](const pcl::ibs::SceneObject& o) {
                                        return !unframed.empty() && o.name == unframed;
                                      }),
                       framed.objects.end());
  const double pixel =
      frameBox(*viewer, pcl::ibs::sceneBounds(framed.objects.empty() ? scene : framed), up, view,
               1.1, reserved);
  for (std::size_t i = 0; i < scene.objects.size(); ++i)
    addObject(*viewer, scene.objects[i], objectColour(i), lighting, pixel,
              "object" + std::to_string(i));
  cv::Mat image = grabImage(*viewer);
  cv::putText(image, title, {10, size - 14}, cv::FONT_HERSHEY_SIMPLEX, 0.6, {0, 0, 0}, 1,
              cv::LINE_AA);
  return image;
}

void writeSheet(const std::vector<cv::Mat>& panels, const std::string& png) {
  if (panels.empty())
    return;
  cv::Mat sheet;
  cv::hconcat(panels, sheet);
  if (!cv::imwrite(png, sheet))
    throw std::runtime_error("cannot write '" + png + "'");
}

void writeSynthesisPictures(const std::string& example_file,
                            const std::vector<std::string>& result_files,
                            const std::vector<std::string>& titles, const Eigen::Vector3f& view,
                            const std::string& unframed, const std::string& overview_png) {
  const int panel = 480;
  const std::size_t overview_panels = 6; // the example and five results: a sheet a screen wide
  std::vector<cv::Mat> panels = {
      renderSynthesizedScene(loadScene(example_file), "example", view, panel, unframed)};
  for (std::size_t i = 0; i < result_files.size(); ++i) {
    const cv::Mat image =
        renderSynthesizedScene(loadScene(result_files[i]), titles.at(i), view, panel, unframed);
    writeSheet({image}, std::filesystem::path(result_files[i]).replace_extension(".png").string());
    if (panels.size() < overview_panels)
      panels.push_back(image);
  }
  writeSheet(panels, overview_png);
}

} // namespace ibs
} // namespace pcl
