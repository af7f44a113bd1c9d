#include <pcl/ibs/visualization/synthesis_render.h>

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

} // namespace ibs
} // namespace pcl
