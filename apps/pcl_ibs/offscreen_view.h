#pragma once
// What the picture-making subcommands share: PCL's visualizer rendered off screen (no
// interactor, so it runs under xvfb-run on a machine without a display), a camera that frames
// the objects, and the IBS cropped to them.
#include <pcl/PolygonMesh.h>
#include <pcl/visualization/pcl_visualizer.h>

#include <vtkImageData.h>
#include <vtkSmartPointer.h>

#include <Eigen/Geometry>

#include <memory>
#include <string>

namespace pcl_ibs_cli {

/** Throws (one line) unless there is an X display: VTK aborts the process without one. */
void requireDisplay();

/** A white-background visualizer of width x height that renders off screen. */
std::unique_ptr<pcl::visualization::PCLVisualizer> offscreenViewer(int width, int height);

/** Look at the box's centre from a distance that fits it, along `view` (toward the camera;
 * zero: a raised three-quarter view), with `up` up. */
void frameBox(pcl::visualization::PCLVisualizer& viewer, const Eigen::AlignedBox3f& box,
              const Eigen::Vector3f& up, const Eigen::Vector3f& view = Eigen::Vector3f::Zero());

/** Render and grab the frame (RGB, 8 bit). */
vtkSmartPointer<vtkImageData> grabFrame(pcl::visualization::PCLVisualizer& viewer);

/** The polygons whose corners all lie in the box: the IBS reaches out to the trimming sphere,
 * far beyond the objects, and its far rim hides what matters in a picture. */
pcl::PolygonMesh cropped(const pcl::PolygonMesh& mesh, const Eigen::AlignedBox3f& box);

} // namespace pcl_ibs_cli
