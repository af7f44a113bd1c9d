#pragma once
/**
 * \file scan_example.h
 * An example scene read from a labelled depth scan (a Kinect tabletop scan of mOSD), for
 * SceneSynthesis. What such an example is, and what synthesis does with it:
 *
 * - Its objects are one-sided, partial clouds. The SCF's rays, d_original (eq. 6.2, the distance
 *   of a feature point to the object), the penetration check and the renders need a surface,
 *   not points (a cloud puts the pixel spacing into every distance and lets rays slip between
 *   points). What the sensor saw is a mesh without guessing (seenSurfaceMesh: pcl::
 *   OrganizedFastMesh on the scan's grid), kept in ScanExample::seen; but it is open where the
 *   object is hidden, and the example's IBS and SCF at the contact between two objects are
 *   made by exactly the hidden parts (a box's bottom, the top of the box under it). So each
 *   object gets a completed surface (ScanCompletion; default the convex hull of its seen
 *   points, as the scan work completes the table's plane where the scan leaves it empty); the
 *   evidence test below keeps only feature points whose distance the seen part decides, so
 *   d_original measured to the completed surface is the distance to the seen one for them
 *   (for a convex object the hull is no nearer than the seen surface from seen free space).
 *   The frame is the sensor's; up is the normal of the support's plane (supportPlaneUp: the
 *   table's), as in the scan work.
 * - The support (the table the objects stand on) is not an example object to replace: it is the
 *   floor. Its plane, completed where the scan leaves it empty (under the objects and in their
 *   shadow, as completeSupportPlane does for the scan's IBS), is kept as a slab mesh: the
 *   convex hull of its plane's inliers, `support_thickness` deep. The example's objects whose
 *   lowest seen point is at its height stand on it (SynthesisParameters::stand_on_floor puts
 *   their replacements' lowest point there); results and the oracle get it as a fixed object.
 * - The example's IBS is computed between the seen surfaces (as the scan work does: the pair
 *   alone); the side away from the sensor is unknown, and the IBS there bisects nothing real. A
 *   feature point is kept where the scan is evidence for it (ScanEvidence): the ball about it of
 *   radius d_original (the distance to the object's seen surface) is seen free space
 *   (ScanFreeSpace::isBallSeenFree: every point of it between the sensor and a seen point).
 *   Then no surface the sensor missed is nearer than the seen one, so d_original is the true
 *   distance and the IBS point is where the objects would put it. Points behind an object, in
 *   the hidden contact between two boxes, or over pixels that saw nothing are dropped.
 * - The new objects are meshes (CandidateObject: closed, their whole open space is known), or
 *   objects of other scans (loadScanObject, completed the same way): their open-space samples
 *   are then kept only in the seen free space of their own scan (CandidateObject::
 *   setSeenFreeSpace: a point between the sensor and a seen point is free; behind it, the
 *   object may be), since the SCF of a sample where the object may continue describes nothing.
 */
#include <pcl/PolygonMesh.h>
#include <pcl/ibs/filters/seen_surface.h>
#include <pcl/ibs/scene.h>
#include <pcl/ibs/scene_io.h>

#include <Eigen/Core>

#include <cstdint>
#include <string>
#include <vector>

namespace pcl {
namespace ibs {

/** One object of the scan to take into the example. */
struct ScanExampleObject {
  std::string name; ///< its name in the example
  std::uint32_t label = 0; ///< after the label scheme (mOSD: 2 = the file's 20-29, ...)
};

/** The surface an example object of a scan is given (see the file comment). */
enum class ScanCompletion {
  /** What the sensor saw, as is (seenSurfaceMesh): open at the back, at the bottom, and where
   * another object hides it. */
  SeenSurface,
  /** The convex hull of the seen points (pcl::ConvexHull): closed. For convex objects (mOSD's
   * boxes and cylinders) the hull is the object but for its hidden corners. */
  ConvexHull
};

/** \brief How loadScanExample reads a scan into an example. */
struct ScanExampleParameters {
  /** How the scan's labels map to objects (mOSD for the mOSD scans) and its unit. */
  SceneLoadOptions load;
  /** The support's label (mOSD: 1, the table). */
  std::uint32_t support_label = 1;
  /** The objects to replace, in the example's order. */
  std::vector<ScanExampleObject> objects;
  SeenSurfaceParameters surface; ///< how the seen surfaces are meshed
  /** The objects' surfaces: ConvexHull by default. On mOSD test16's box on a box the SCF of the
   * example's feature points against the seen surfaces was unlike any closed box's (SCF
   * mismatch 0.25 for the top box, 0.14 for the bottom; the same boxes as meshes 0.05 and 0.01):
   * rays from the contact between the boxes pass through the unseen bottom of the top box and
   * the hole its shadow leaves in the bottom box's top, which closed boxes would stop at a few
   * millimetres, and the VDF is normalised by the nearest hit. */
  ScanCompletion completion = ScanCompletion::ConvexHull;
  /** RANSAC inlier distance of the support's plane (metres; supportPlaneUp's default). */
  float support_distance_threshold = 0.01f;
  /** Depth of the support's slab below its plane (metres): enough that an object sunk into
   * the table is inside a solid. */
  float support_thickness = 0.03f;
  /** A point counts as seen free this far behind a seen surface (metres): the Kinect's depth
   * noise and quantisation at 1 m are 2-3 mm, and a ball that touches a surface has points on
   * it. */
  float free_space_tolerance = 0.005f;
  /** An object's lowest point is this quantile of its seen vertices' heights (robust to the
   * flying pixels at its silhouette). */
  float lowest_quantile = 0.01f;
};

/** What a scan tells synthesis beyond its objects' surfaces. */
struct ScanEvidence {
  ScanFreeSpace::ConstPtr free_space;  ///< the scan's seen free space
  float free_space_tolerance = 0.005f; ///< ScanExampleParameters::free_space_tolerance
  /** Height of the support's plane along the scene's up (up . p on the plane). */
  float floor_height = 0.f;
  /** Per example object (the scene's order), its lowest seen height (lowest_quantile). */
  std::vector<float> lowest;
};

/** \brief An example scene read from a labelled Kinect scan. */
struct ScanExample {
  /** The objects' surfaces (params.completion), in the sensor's frame (metres); up = the
   * support's normal toward the objects; source = the scan's path. */
  Scene scene;
  /** Per object (scene order), what the sensor saw of it (seenSurfaceMesh). */
  std::vector<pcl::PolygonMesh::Ptr> seen;
  /** The support's completed plane as a closed slab (scene frame). */
  pcl::PolygonMesh::Ptr support;
  std::string support_name = "table"; ///< the support's name in the scene
  ScanEvidence evidence;              ///< free space, floor, lowest points
  /** Seen pixels per object (scene order) and of the support. */
  std::vector<std::size_t> pixels;
  std::size_t support_pixels = 0; ///< see pixels
};

/** One object of a scan offered as a new object (CandidateObject::fromScan): its completed
 * surface in the scan's frame, its up (the scan's support normal), the scan's free space. */
struct ScanObject {
  pcl::PolygonMesh::Ptr mesh;                    ///< completed surface
  pcl::PolygonMesh::Ptr seen;                    ///< what the sensor saw
  Eigen::Vector3f up = Eigen::Vector3f::UnitZ(); ///< the support's normal
  ScanFreeSpace::ConstPtr free_space;            ///< the scan's free space
  float free_space_tolerance = 0.005f;           ///< as in ScanEvidence
};

/** The object `label` of the scan at `path` on its support `params.support_label`
 * (params.objects is not used). \throws SceneError as loadScanExample. */
ScanObject loadScanObject(const std::string& path, std::uint32_t label,
                          const ScanExampleParameters& params);

/**
 * Reads the organized, labelled scan at `path` and makes the example of `params.objects` on
 * the support `params.support_label`.
 * \throws SceneError (one line): unreadable or unorganized scan, a label the scan does not have
 * (or the support's among the objects), fewer than two objects, an object with no triangle,
 * no support plane, a grid no pinhole camera explains.
 */
ScanExample loadScanExample(const std::string& path, const ScanExampleParameters& params);

} // namespace ibs
} // namespace pcl
