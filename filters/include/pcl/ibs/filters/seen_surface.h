#pragma once
/**
 * \file seen_surface.h
 * What a depth sensor saw of one object, and the space it saw to be empty (thesis 6.4 on scans).
 *
 * A labelled Kinect scan gives each object as the pixels that see it: one side, with holes where
 * another object hides it. Synthesis needs a surface of it, not points: the SCF casts rays
 * against it, d_original (eq. 6.2) is a distance to it, the oracle and the renders need a mesh.
 * seenSurfaceMesh joins the object's neighbouring pixels into triangles (pcl::OrganizedFastMesh
 * on the scan's grid with every other pixel NaN): the grid says which points are neighbours on
 * the surface, so no reconstruction guesses at it, and a depth jump (an edge seen against what is
 * behind it) is cut by a depth-dependent maximum edge length. Against the cloud itself, distances
 * would carry the pixel spacing as error and rays would slip between the points.
 *
 * ScanFreeSpace is the other half of the evidence: a point between the sensor and a seen surface
 * point is free space; one behind it (or on a pixel that saw nothing) is unknown, since the
 * object may continue there.
 */
#include <pcl/PolygonMesh.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <Eigen/Core>

#include <memory>
#include <string>
#include <vector>

namespace pcl {
namespace ibs {

/** \brief How seenSurfaceMesh joins the pixels of an organized scan. */
struct SeenSurfaceParameters {
  /** Longest triangle edge a + b z + c z^2 (metres, z the depth): a Kinect's depth step grows
   * with z^2 (about 3 mm at 1 m), so neighbouring pixels on one surface seen at a grazing angle
   * are a few millimetres apart; more than 1 cm + 1 cm z^2 (1.5 cm at 0.7 m) is an edge seen
   * against something behind it. */
  float max_edge_a = 0.01f; ///< a, metres
  float max_edge_b = 0.f;   ///< b, metres per metre of depth
  float max_edge_c = 0.01f; ///< c, metres per square metre of depth
  /** Triangles seen at a grazing angle closer than this (degrees) to the viewing ray are
   * discarded (pcl::OrganizedFastMesh::setAngleTolerance): they join a front edge to the
   * surface behind it. */
  float shadow_angle_degrees = 10.f;
};

/**
 * The triangles of the pixels of `organized` (a sensor's grid, NaN where nothing was seen) for
 * which `mask` is true: pcl::OrganizedFastMesh (adaptive cut, one pixel a triangle side), its
 * vertices compacted to the used pixels.
 * \return false (and a reason in `error`) for a cloud that is not organized, a mask of the wrong
 * size, or no triangle.
 */
bool seenSurfaceMesh(const pcl::PointCloud<pcl::PointXYZ>::ConstPtr& organized,
                     const std::vector<char>& mask, pcl::PolygonMesh& mesh, std::string& error,
                     const SeenSurfaceParameters& params = {});

/** Free space as a depth sensor saw it: a pinhole camera at the cloud's sensor pose
 * (sensor_origin_, sensor_orientation_; the origin for a Kinect scan), looking along +z, whose
 * intrinsics are fitted to the organized cloud itself (each pixel's column and row against its
 * point's x / z and y / z). */
class ScanFreeSpace {
public:
  using Ptr = std::shared_ptr<ScanFreeSpace>; ///< shared pointer
  using ConstPtr = std::shared_ptr<const ScanFreeSpace>; ///< shared pointer to const

  /** Fits the camera. \return false (getLastError) for an unorganized cloud, fewer than 100
   * finite pixels, or a grid that no pinhole camera explains (fit error over a pixel). */
  bool setScan(const pcl::PointCloud<pcl::PointXYZ>::ConstPtr& organized);
  /** \brief Why setScan failed. \return one line */
  const std::string& getLastError() const { return error_; }

  /** p (the cloud's frame) projects onto a pixel that saw a surface at least as far as p less
   * `tolerance` along its ray: p lies between the sensor and a seen point. Unknown (false):
   * behind the seen point, on a pixel that saw nothing, outside the image, behind the sensor. */
  bool isSeenFree(const Eigen::Vector3f& p, float tolerance) const;

  /** The ball of `radius` about p is seen free: its centre and 26 points on it (the directions
   * of a 3 x 3 x 3 grid about it). A point whose distance to the objects is `radius` has only
   * seen surface within that distance then: nothing the sensor missed can be nearer. */
  bool isBallSeenFree(const Eigen::Vector3f& p, float radius, float tolerance) const;

  /** Fitted intrinsics (pixels) and the fit's RMS error (pixels). */
  float fx() const { return fx_; }
  /** \brief Focal length in y. \return pixels */
  float fy() const { return fy_; }
  /** \brief Principal point x. \return pixels */
  float cx() const { return cx_; }
  /** \brief Principal point y. \return pixels */
  float cy() const { return cy_; }
  /** \brief RMS error of the fit. \return pixels */
  float fitError() const { return fit_error_; }

private:
  pcl::PointCloud<pcl::PointXYZ>::ConstPtr cloud_;
  Eigen::Matrix3f to_sensor_ = Eigen::Matrix3f::Identity();
  Eigen::Vector3f origin_ = Eigen::Vector3f::Zero();
  float fx_ = 0.f, fy_ = 0.f, cx_ = 0.f, cy_ = 0.f, fit_error_ = 0.f;
  std::string error_;
};

} // namespace ibs
} // namespace pcl
