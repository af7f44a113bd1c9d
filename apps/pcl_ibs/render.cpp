// pcl_ibs render: the scene samples and the IBS in one PNG, through PCL's own visualizer rendered
// off screen (run under xvfb-run where there is no display).
#include "commands.h"
#include "offscreen_view.h"
#include "options.h"

#include <pcl/common/common.h>
#include <pcl/conversions.h>
#include <pcl/io/pcd_io.h>
#include <pcl/io/vtk_lib_io.h>
#include <pcl/visualization/pcl_visualizer.h>

#include <vtkPNGWriter.h>
#include <vtkSmartPointer.h>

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

int render(const Options& opt) {
  const std::string cloud_path = opt.get("scene-cloud"), ibs_path = opt.get("ibs"),
                    output = opt.get("output");
  if (cloud_path.empty() || ibs_path.empty() || output.empty())
    throw UsageError("--scene-cloud, --ibs and --output are required (see --help)");
  checkWritableOutput(output, opt.has("overwrite"));
  for (const auto& p : {cloud_path, ibs_path})
    if (!std::filesystem::is_regular_file(p))
      throw std::runtime_error("cannot read '" + p + "': no such file");
  requireDisplay();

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

  auto viewer = offscreenViewer(opt.getInt("width", 1024), opt.getInt("height", 768));
  viewer->addPointCloud<pcl::PointXYZRGB>(cloud, "scene");
  viewer->setPointCloudRenderingProperties(pcl::visualization::PCL_VISUALIZER_POINT_SIZE, 3,
                                           "scene");
  viewer->addPolygonMesh(mesh, "ibs");
  viewer->setPointCloudRenderingProperties(pcl::visualization::PCL_VISUALIZER_OPACITY, 0.75, "ibs");
  frameBox(*viewer, bounds, up,
           opt.has("view") ? parseAxis("view", opt.get("view")) : Eigen::Vector3f::Zero());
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
                    {"scene-cloud", "ibs", "output", "width", "height", "up", "view", "crop"},
                    {"overwrite"}, render);
}

} // namespace pcl_ibs_cli
