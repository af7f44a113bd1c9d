#include <pcl/ibs/visualization/hierarchy_picture.h>
#include <pcl/ibs/visualization/offscreen_view.h>
#include <pcl/ibs/visualization/scene_view.h>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <stdexcept>

namespace pcl {
namespace ibs {
namespace {

/** One level: each object in its node's colour; a single-object node of a level above the
 * first is drawn grey, so the eye sees the groups, not a rainbow of loners. */
cv::Mat renderLevel(const pcl::ibs::Scene& scene, const pcl::ibs::Hierarchy& h, std::size_t level,
                    const Eigen::Vector3f& toward_camera, int width, int height) {
  const Eigen::Vector3f up = scene.up.normalized();
  const Eigen::Vector3f view =
      toward_camera.isZero() ? defaultViewDirection(up) : toward_camera.normalized();
  const Lighting lighting{(view + up).normalized(), view};
  auto viewer = offscreenViewer(width, height);
  setLighting(*viewer, lighting);
  const double pixel_size = frameBox(*viewer, pcl::ibs::sceneBounds(scene), up, view, 1.05, 0);
  const auto& nodes = h.levels[level];
  std::size_t groups = 0;
  const float scene_diagonal = pcl::ibs::sceneBounds(scene).diagonal().norm();
  enableTranslucency(*viewer);
  for (std::size_t i = 0; i < scene.objects.size(); ++i) {
    const pcl::ibs::SceneObject& object = scene.objects[i];
    const std::size_t x = h.nodeOf(level, object.label);
    const bool alone = x >= nodes.size() || nodes[x].members.size() < 2;
    const Colour colour = level > 0 && alone ? Colour{0.8, 0.8, 0.8} : objectColour(x);
    const std::string id = "object" + std::to_string(i);
    // What spans most of the scene (a room's floor and walls) is seen through, so it does not
    // hide the furniture whose grouping the picture is about.
    pcl::ibs::Scene alone_scene;
    alone_scene.objects.push_back(object);
    if (object.mesh && pcl::ibs::sceneBounds(alone_scene).diagonal().norm() > 0.6f * scene_diagonal)
      addTranslucentMesh(*viewer, *object.mesh, colour, 0.18, id);
    else
      addObject(*viewer, object, colour, lighting, pixel_size, id);
  }
  for (const auto& node : nodes)
    groups += node.members.size() > 1 ? 1 : 0;
  cv::Mat image = grabImage(*viewer);
  const std::string title = "level " + std::to_string(level + 1) + ": " +
                            std::to_string(nodes.size()) + " nodes, " + std::to_string(groups) +
                            " groups";
  cv::putText(image, title, {10, 24}, cv::FONT_HERSHEY_SIMPLEX, 0.6, {40, 40, 40}, 1, cv::LINE_AA);
  return image;
}

} // namespace

void writeHierarchyPicture(const pcl::ibs::Scene& scene, const pcl::ibs::Hierarchy& hierarchy,
                           const std::string& png, const Eigen::Vector3f& view, int panel_width,
                           int panel_height) {
  requireDisplay();
  const std::size_t levels = hierarchy.levels.size();
  const int columns = static_cast<int>(std::min<std::size_t>(4, levels));
  const int rows = static_cast<int>((levels + columns - 1) / columns);
  cv::Mat sheet(rows * panel_height, columns * panel_width, CV_8UC3, cv::Scalar(255, 255, 255));
  for (std::size_t level = 0; level < levels; ++level) {
    const cv::Mat panel = renderLevel(scene, hierarchy, level, view, panel_width, panel_height);
    if (panel.empty())
      throw std::runtime_error("rendering produced no image (is there a display? try xvfb-run)");
    const int r = static_cast<int>(level) / columns, c = static_cast<int>(level) % columns;
    panel.copyTo(sheet(cv::Rect(c * panel_width, r * panel_height, panel_width, panel_height)));
  }
  if (!cv::imwrite(png, sheet))
    throw std::runtime_error("cannot write '" + png + "'");
}

} // namespace ibs
} // namespace pcl
