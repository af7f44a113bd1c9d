#include <pcl/ibs/visualization/offscreen_view.h>

#include <pcl/conversions.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <stdexcept>

#include <opencv2/imgproc.hpp>
#include <vtkCamera.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkRendererCollection.h>
#include <vtkWindowToImageFilter.h>

namespace pcl {
namespace ibs {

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

Eigen::Vector3f defaultViewDirection(const Eigen::Vector3f& up) {
  const Eigen::Vector3f side = up.unitOrthogonal();
  return Eigen::Vector3f(0.55f * up + 0.75f * side + 0.45f * up.cross(side)).normalized();
}

double frameBox(pcl::visualization::PCLVisualizer& viewer, const Eigen::AlignedBox3f& box,
                const Eigen::Vector3f& up, const Eigen::Vector3f& view, double margin,
                int left_reserved) {
  const Eigen::Vector3f centre = box.center();
  const Eigen::Vector3f direction = (view.isZero() ? defaultViewDirection(up) : view).normalized();
  // The camera's own axes, then the nearest distance at which every corner of the box lies
  // inside the (perspective) view, both across and up the image.
  Eigen::Vector3f screen_up = up - up.dot(direction) * direction;
  if (screen_up.squaredNorm() < 1e-8f)
    screen_up = direction.unitOrthogonal();
  screen_up.normalize();
  const Eigen::Vector3f screen_right = screen_up.cross(direction);
  const int* size = viewer.getRenderWindow()->GetSize();
  const int free_width = std::max(1, size[0] - std::max(0, left_reserved));
  const double aspect = size[1] > 0 ? static_cast<double>(free_width) / size[1] : 1.0;
  const double view_angle = 30.0 * M_PI / 180.0; // vtkCamera's default, vertical
  const double tan_v = std::tan(view_angle / 2) / margin, tan_h = tan_v * aspect;
  double distance = 1e-3 + box.diagonal().norm() * 0.5;
  for (int i = 0; i < 8; ++i) {
    const Eigen::Vector3f o = box.corner(static_cast<Eigen::AlignedBox3f::CornerType>(i)) - centre;
    distance = std::max({distance, o.dot(direction) + std::abs(o.dot(screen_right)) / tan_h,
                         o.dot(direction) + std::abs(o.dot(screen_up)) / tan_v});
  }
  const Eigen::Vector3f eye = centre + static_cast<float>(distance) * direction;
  viewer.setCameraPosition(eye.x(), eye.y(), eye.z(), centre.x(), centre.y(), centre.z(),
                           screen_up.x(), screen_up.y(), screen_up.z());
  // Shift the picture so the box's centre falls in the middle of the free part.
  viewer.getRendererCollection()->GetFirstRenderer()->GetActiveCamera()->SetWindowCenter(
      size[0] > 0 ? -static_cast<double>(size[0] - free_width) / size[0] : 0.0, 0.0);
  return 2.0 * distance * std::tan(view_angle / 2) / std::max(1, size[1]);
}

vtkSmartPointer<vtkImageData> grabFrame(pcl::visualization::PCLVisualizer& viewer) {
  // The visualizer has no interactor (no event loop off screen), so the frame comes straight
  // from its render window rather than through saveScreenshot.
  // Near and far planes around what is drawn, set after every actor is in.
  viewer.getRendererCollection()->GetFirstRenderer()->ResetCameraClippingRange();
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

cv::Mat grabImage(pcl::visualization::PCLVisualizer& viewer) {
  const auto image = grabFrame(viewer);
  int dims[3];
  image->GetDimensions(dims);
  const cv::Mat rgb(dims[1], dims[0], CV_8UC3, image->GetScalarPointer());
  cv::Mat bgr;
  cv::cvtColor(rgb, bgr, cv::COLOR_RGB2BGR);
  cv::flip(bgr, bgr, 0);
  return bgr;
}

} // namespace ibs
} // namespace pcl
