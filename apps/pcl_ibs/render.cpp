// pcl_ibs render: the scene samples and the IBS in one PNG, through PCL's own visualizer rendered
// off screen (run under xvfb-run where there is no display).
#include "commands.h"
#include "options.h"

#include <pcl/common/common.h>
#include <pcl/conversions.h>
#include <pcl/io/pcd_io.h>
#include <pcl/io/vtk_lib_io.h>
#include <pcl/visualization/pcl_visualizer.h>

#include <vtkPNGWriter.h>
#include <vtkRenderWindow.h>
#include <vtkSmartPointer.h>
#include <vtkWindowToImageFilter.h>

#include <cstdio>
#include <filesystem>

namespace pcl_ibs_cli {
namespace {

const char* kUsage =
    "usage: pcl_ibs render --scene-cloud SCENE.pcd --ibs IBS.ply|.vtk --output VIEW.png "
    "[options]\n\n"
    "Renders what `pcl_ibs compute` wrote, as pcl_viewer shows it, to a PNG.\n\n"
    "options:\n"
    "  --width W, --height H   image size (default 1024 x 768)\n"
    "  --up x,y,z              the scene's up axis for the camera (default 0,0,1)\n"
    "  --view x,y,z            direction from the scene centre to the camera\n"
    "                          (default: a raised three-quarter view)\n"
    "  --crop F                show only IBS polygons inside the samples' bounding box grown by\n"
    "                          F times its size on each side (default 0.15; -1 shows all)\n"
    "  --overwrite             replace the PNG if it exists\n";

Eigen::Vector3f parseAxis(const char* option, const std::string& s) {
  Eigen::Vector3f v;
  char tail = 0;
  if (std::sscanf(s.c_str(), "%f,%f,%f%c", &v.x(), &v.y(), &v.z(), &tail) != 3 || !v.allFinite() ||
      v.norm() == 0.f)
    throw UsageError(std::string("--") + option + " takes three numbers x,y,z, not '" + s + "'");
  return v.normalized();
}

/** The polygons whose corners all lie in the box: the IBS reaches out to the trimming sphere,
 * far beyond the objects, and its far rim hides what matters in a picture. */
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

int render(const Options& opt) {
  const std::string cloud_path = opt.get("scene-cloud"), ibs_path = opt.get("ibs"),
                    output = opt.get("output");
  if (cloud_path.empty() || ibs_path.empty() || output.empty())
    throw UsageError("--scene-cloud, --ibs and --output are required (see --help)");
  checkWritableOutput(output, opt.has("overwrite"));
  for (const auto& p : {cloud_path, ibs_path})
    if (!std::filesystem::is_regular_file(p))
      throw std::runtime_error("cannot read '" + p + "': no such file");

  auto cloud = std::make_shared<pcl::PointCloud<pcl::PointXYZRGB>>();
  if (pcl::io::loadPCDFile(cloud_path, *cloud) != 0 || cloud->empty())
    throw std::runtime_error("cannot read '" + cloud_path + "' as a point cloud");
  pcl::PolygonMesh mesh;
  if (pcl::io::loadPolygonFile(ibs_path, mesh) == 0 || mesh.polygons.empty())
    throw std::runtime_error("cannot read '" + ibs_path + "' as a mesh");
  const Eigen::Vector3f up = parseAxis("up", opt.get("up", "0,0,1"));
  pcl::PointXYZRGB lo, hi;
  pcl::getMinMax3D(*cloud, lo, hi);
  const Eigen::AlignedBox3f bounds(lo.getVector3fMap(), hi.getVector3fMap());
  const double crop = opt.getNumber("crop", 0.15);
  if (crop >= 0.0) {
    const Eigen::Vector3f grow = static_cast<float>(crop) * bounds.sizes();
    mesh = cropped(mesh, Eigen::AlignedBox3f(bounds.min() - grow, bounds.max() + grow));
    if (mesh.polygons.empty())
      throw std::runtime_error("no IBS polygon lies within the crop box; try a larger --crop");
  }

  pcl::visualization::PCLVisualizer viewer("pcl_ibs render", false);
  viewer.getRenderWindow()->SetOffScreenRendering(1);
  viewer.setSize(opt.getInt("width", 1024), opt.getInt("height", 768));
  viewer.setBackgroundColor(1.0, 1.0, 1.0);
  viewer.addPointCloud<pcl::PointXYZRGB>(cloud, "scene");
  viewer.setPointCloudRenderingProperties(pcl::visualization::PCL_VISUALIZER_POINT_SIZE, 3,
                                          "scene");
  viewer.addPolygonMesh(mesh, "ibs");
  viewer.setPointCloudRenderingProperties(pcl::visualization::PCL_VISUALIZER_OPACITY, 0.75, "ibs");

  // Frame the objects: look at their centre from a distance that fits their extent.
  const Eigen::Vector3f centre = bounds.center();
  const float extent = bounds.diagonal().norm();
  const Eigen::Vector3f side = up.unitOrthogonal();
  const Eigen::Vector3f view =
      opt.has("view") ? parseAxis("view", opt.get("view"))
                      : Eigen::Vector3f(0.55f * up + 0.75f * side + 0.45f * up.cross(side));
  const Eigen::Vector3f eye = centre + 1.4f * extent * view.normalized();
  viewer.setCameraPosition(eye.x(), eye.y(), eye.z(), centre.x(), centre.y(), centre.z(), up.x(),
                           up.y(), up.z());
  // The visualizer was made without an interactor (no event loop off screen), so grab the
  // frame straight from its render window rather than through saveScreenshot.
  viewer.getRenderWindow()->Render();
  auto grab = vtkSmartPointer<vtkWindowToImageFilter>::New();
  grab->SetInput(viewer.getRenderWindow());
  grab->ReadFrontBufferOff();
  grab->Update();
  auto png = vtkSmartPointer<vtkPNGWriter>::New();
  png->SetFileName(output.c_str());
  png->SetInputConnection(grab->GetOutputPort());
  png->Write();
  if (!std::filesystem::is_regular_file(output))
    throw std::runtime_error("rendering produced no image (is there a display? try xvfb-run)");
  return 0;
}

} // namespace

int runRender(int argc, char** argv) {
  return runCommand("render", kUsage, argc, argv,
                    {"scene-cloud", "ibs", "output", "width", "height", "up", "view", "crop"},
                    {"overwrite"}, render);
}

} // namespace pcl_ibs_cli
