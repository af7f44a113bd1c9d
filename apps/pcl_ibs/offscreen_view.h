#pragma once
// What the picture-making subcommands share: PCL's visualizer rendered off screen (no
// interactor, so it runs under xvfb-run on a machine without a display), a camera that frames
// the objects, and the IBS cropped to them.
#include <pcl/PolygonMesh.h>
#include <pcl/visualization/pcl_visualizer.h>

#include <opencv2/core.hpp>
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

/** A raised three-quarter view: the direction from the scene toward the camera. */
Eigen::Vector3f defaultViewDirection(const Eigen::Vector3f& up);

/** Look at the box's centre along `view` (toward the camera; zero: defaultViewDirection), with
 * `up` up, from the nearest distance at which the whole box is in the picture with `margin`
 * (1: touching the edges; 1.1: a tenth of the view to spare), right of the first `left_reserved`
 * pixels (a legend's). Returns the size of a pixel at the box's centre, in scene units. */
double frameBox(pcl::visualization::PCLVisualizer& viewer, const Eigen::AlignedBox3f& box,
                const Eigen::Vector3f& up, const Eigen::Vector3f& view = Eigen::Vector3f::Zero(),
                double margin = 1.1, int left_reserved = 0);

/** Render and grab the frame (RGB, 8 bit). */
vtkSmartPointer<vtkImageData> grabFrame(pcl::visualization::PCLVisualizer& viewer);
/** The same as an OpenCV BGR image, top row first (VTK's rows run bottom-up). */
cv::Mat grabImage(pcl::visualization::PCLVisualizer& viewer);

/** The polygons whose corners all lie in the box: the IBS reaches out to the trimming sphere,
 * far beyond the objects, and its far rim hides what matters in a picture. */
pcl::PolygonMesh cropped(const pcl::PolygonMesh& mesh, const Eigen::AlignedBox3f& box);

} // namespace pcl_ibs_cli
