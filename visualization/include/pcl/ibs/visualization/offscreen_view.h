#pragma once
/**
 * \file offscreen_view.h
 * What every picture of the visualization module shares: PCL's visualizer rendered off screen
 * (no interactor, so it runs under xvfb-run on a machine without a display), a camera that
 * frames a box, the frame grabbed as an image, and a mesh cropped to a box.
 */
#include <pcl/PolygonMesh.h>
#include <pcl/visualization/pcl_visualizer.h>

#include <opencv2/core.hpp>
#include <vtkImageData.h>
#include <vtkSmartPointer.h>

#include <Eigen/Geometry>

#include <memory>
#include <string>

namespace pcl {
namespace ibs {

/** \brief Throws (one line) unless there is an X display: VTK aborts the process without one.
 * \throws std::runtime_error when DISPLAY is unset or empty. */
void requireDisplay();

/** \brief A white-background visualizer that renders off screen.
 * \param[in] width the image width in pixels
 * \param[in] height the image height in pixels
 * \return the visualizer (requireDisplay is checked first). */
std::unique_ptr<pcl::visualization::PCLVisualizer> offscreenViewer(int width, int height);

/** \brief A raised three-quarter view.
 * \param[in] up the scene's up axis (unit)
 * \return the unit direction from the scene toward the camera. */
Eigen::Vector3f defaultViewDirection(const Eigen::Vector3f& up);

/** \brief Points the camera at a box from the nearest distance at which all of it is in view.
 * \param[in,out] viewer the visualizer whose camera is set
 * \param[in] box what must be in the picture
 * \param[in] up the scene's up axis, up in the picture
 * \param[in] view the direction toward the camera (zero: defaultViewDirection(up))
 * \param[in] margin 1: the box touches the edges; 1.1: a tenth of the view to spare
 * \param[in] left_reserved pixels on the left kept free (a legend's)
 * \return the size of a pixel at the box's centre, in scene units. */
double frameBox(pcl::visualization::PCLVisualizer& viewer, const Eigen::AlignedBox3f& box,
                const Eigen::Vector3f& up, const Eigen::Vector3f& view = Eigen::Vector3f::Zero(),
                double margin = 1.1, int left_reserved = 0);

/** \brief Renders and grabs the frame.
 * \param[in,out] viewer the visualizer (its clipping range is reset to what is drawn)
 * \return the frame, RGB 8 bit, bottom row first (VTK's order). */
vtkSmartPointer<vtkImageData> grabFrame(pcl::visualization::PCLVisualizer& viewer);

/** \brief Renders and grabs the frame as an OpenCV image.
 * \param[in,out] viewer the visualizer
 * \return the frame, BGR 8 bit, top row first. */
cv::Mat grabImage(pcl::visualization::PCLVisualizer& viewer);

/** \brief The polygons whose corners all lie in a box: the IBS reaches out to the trimming
 * sphere, far beyond the objects, and its far rim hides what matters in a picture.
 * \param[in] mesh the mesh (its vertex cloud is kept whole)
 * \param[in] box the box
 * \return the mesh with only those polygons. */
pcl::PolygonMesh cropped(const pcl::PolygonMesh& mesh, const Eigen::AlignedBox3f& box);

} // namespace ibs
} // namespace pcl
