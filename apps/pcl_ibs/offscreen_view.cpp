#include "offscreen_view.h"

#include <pcl/conversions.h>

#include <cstdlib>
#include <stdexcept>

#include <vtkRenderWindow.h>
#include <vtkWindowToImageFilter.h>

namespace pcl_ibs_cli {

void requireDisplay() {
  const char* display = std::getenv("DISPLAY");
  if (!display || !*display)
    throw std::runtime_error("rendering needs an X display; on a server run the command under "
                             "xvfb-run -a");
}

std::unique_ptr<pcl::visualization::PCLVisualizer> offscreenViewer(int width, int height) {
  requireDisplay();
  auto viewer = std::make_unique<pcl::visualization::PCLVisualizer>("pcl_ibs", false);
  viewer->getRenderWindow()->SetOffScreenRendering(1);
  viewer->setSize(width, height);
  viewer->setBackgroundColor(1.0, 1.0, 1.0);
  viewer->setShowFPS(false);
  return viewer;
}

void frameBox(pcl::visualization::PCLVisualizer& viewer, const Eigen::AlignedBox3f& box,
              const Eigen::Vector3f& up, const Eigen::Vector3f& view) {
  const Eigen::Vector3f centre = box.center();
  const float extent = box.diagonal().norm();
  const Eigen::Vector3f side = up.unitOrthogonal();
  const Eigen::Vector3f direction =
      view.isZero() ? Eigen::Vector3f(0.55f * up + 0.75f * side + 0.45f * up.cross(side)) : view;
  const Eigen::Vector3f eye = centre + 1.4f * extent * direction.normalized();
  viewer.setCameraPosition(eye.x(), eye.y(), eye.z(), centre.x(), centre.y(), centre.z(), up.x(),
                           up.y(), up.z());
}

vtkSmartPointer<vtkImageData> grabFrame(pcl::visualization::PCLVisualizer& viewer) {
  // The visualizer has no interactor (no event loop off screen), so the frame comes straight
  // from its render window rather than through saveScreenshot.
  viewer.getRenderWindow()->Render();
  auto grab = vtkSmartPointer<vtkWindowToImageFilter>::New();
  grab->SetInput(viewer.getRenderWindow());
  grab->ReadFrontBufferOff();
  grab->SetInputBufferTypeToRGB();
  grab->Update();
  vtkSmartPointer<vtkImageData> image = grab->GetOutput();
  return image;
}

pcl::PolygonMesh cropped(const pcl::PolygonMesh& mesh, const Eigen::AlignedBox3f& box) {
  pcl::PointCloud<pcl::PointXYZ> v;
  pcl::fromPCLPointCloud2(mesh.cloud, v);
  pcl::PolygonMesh out;
  out.cloud = mesh.cloud;
  for (const auto& poly : mesh.polygons) {
    bool inside = true;
    for (const auto i : poly.vertices)
      inside = inside && box.contains(v[i].getVector3fMap());
    if (inside)
      out.polygons.push_back(poly);
  }
  return out;
}

} // namespace pcl_ibs_cli
