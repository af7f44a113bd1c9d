#include <pcl/ibs/visualization/offscreen_view.h>
#include <pcl/ibs/visualization/retrieval_strip.h>
#include <pcl/ibs/visualization/scene_view.h>
#include <pcl/ibs/visualization/synthesis_render.h>

#include <opencv2/imgproc.hpp>

#include <stdexcept>

namespace pcl {
namespace ibs {
namespace {

Eigen::AlignedBox3f boundsOf(const pcl::ibs::SceneObject& object) {
  pcl::ibs::Scene alone;
  alone.objects.push_back(object);
  return pcl::ibs::sceneBounds(alone);
}

cv::Mat renderPanel(pcl::visualization::PCLVisualizer& viewer, const StripPanel& p, int size) {
  const pcl::ibs::SceneObject* target = nullptr;
  for (const auto& o : p.scene.objects)
    if (o.name == p.object)
      target = &o;
  if (!target)
    throw std::runtime_error("scene '" + p.scene.source + "' has no object '" + p.object + "'");
  const Eigen::Vector3f up = p.scene.up.normalized();
  const Eigen::Vector3f view = defaultViewDirection(up);
  const Lighting lighting{(view + up).normalized(), view};
  viewer.removeAllPointClouds(); // the meshes and clouds of the panel before
  viewer.removeAllShapes();
  setLighting(viewer, lighting);
  // The object and as much context again on every side: a plate shows its table, a desk its
  // chair, not the whole room.
  Eigen::AlignedBox3f frame = boundsOf(*target);
  const Eigen::Vector3f grow = Eigen::Vector3f::Constant(frame.diagonal().norm() * 0.75f);
  frame.extend(frame.min() - grow);
  frame.extend(frame.max() + grow);
  const double pixel_size = frameBox(viewer, frame, up, view, 1.0, 0);
  const float scene_diagonal = pcl::ibs::sceneBounds(p.scene).diagonal().norm();
  for (std::size_t i = 0; i < p.scene.objects.size(); ++i) {
    const auto& o = p.scene.objects[i];
    const std::string id = "object" + std::to_string(i);
    if (&o == target) {
      addObject(viewer, o, Colour{0.95, 0.55, 0.15}, lighting, pixel_size, id);
      continue;
    }
    // Context in grey; what spans the room (floor, walls) seen through.
    const bool large = boundsOf(o).diagonal().norm() > 0.6f * scene_diagonal;
    if (o.mesh && large)
      addTranslucentMesh(viewer, *o.mesh, Colour{0.85, 0.85, 0.85}, 0.15, id);
    else
      addObject(viewer, o, Colour{0.78, 0.78, 0.8}, lighting, pixel_size, id);
  }
  cv::Mat image = grabImage(viewer);
  if (image.empty())
    throw std::runtime_error("rendering produced no image (is there a display? try xvfb-run)");
  const cv::Scalar border = p.kind == StripPanel::Kind::Query      ? cv::Scalar(60, 60, 60)
                            : p.kind == StripPanel::Kind::Relevant ? cv::Scalar(60, 170, 60)
                                                                   : cv::Scalar(50, 50, 210);
  cv::rectangle(image, {0, 0}, {size - 1, size - 1}, border, 6);
  cv::putText(image, p.caption, {12, size - 14}, cv::FONT_HERSHEY_SIMPLEX, 0.45, {30, 30, 30}, 1,
              cv::LINE_AA);
  return image;
}

} // namespace

void writeRetrievalStrip(const std::vector<StripPanel>& panels, const std::string& png, int panel) {
  requireDisplay();
  // One render window for every panel: under xvfb-run a new window after the first strip's
  // six died with "bad X server connection" (seeds 131 and 173), one strip alone rendered.
  auto viewer = offscreenViewer(panel, panel);
  enableTranslucency(*viewer);
  std::vector<cv::Mat> images;
  for (const auto& p : panels)
    images.push_back(renderPanel(*viewer, p, panel));
  writeSheet(images, png);
}

} // namespace ibs
} // namespace pcl
