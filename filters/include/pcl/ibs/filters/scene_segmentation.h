#pragma once
// Turning an unlabelled scan (Scene::unlabelled) into a labelled scene with TabletopSegmentation,
// so a raw .pcd of a table top can go straight into the IBS pipeline.
#include <pcl/ibs/filters/tabletop_segmentation.h>
#include <pcl/ibs/scene.h>

namespace pcl {
namespace ibs {

/** Segment \a scene.unlabelled with a default TabletopSegmentation: the result has the objects
 * "table" (label 1) and "object_1", "object_2", ... (labels 2, 3, ..., by decreasing size) and no
 * unlabelled cloud; unit and source are kept, and up becomes the table's normal (toward the
 * objects): a scan's own frame is the sensor's, rarely level.
 * \throws SceneError if the scene has no unlabelled cloud or the segmentation finds no plane or
 * no object on it. */
Scene segmentUnlabelledScene(const Scene& scene);

/** As above with a configured segmenter (its input is replaced by the scene's cloud); afterwards
 * it tells what was found, e.g. getSmallClusters(): the clusters merged into an object or
 * dropped as too small to be objects at the scan's scale. */
Scene segmentUnlabelledScene(const Scene& scene, TabletopSegmentation<pcl::PointXYZ>& segmenter);

/** The points of every object of \a scene as one cloud, each labelled with its object's label,
 * in the input's frame (Scene::origin added back). Written as a .pcd it is a labelled cloud that
 * loadScene (as-is labels) reads as the same objects, so the segments a command made of an
 * unlabelled scan can be looked at, labelled by hand and fed back. Objects in label order.
 * \throws SceneError if the scene has no object, or an object has no cloud (a mesh: its
 * points would be samples, not the scan's). */
pcl::PointCloud<pcl::PointXYZL> labelledSceneCloud(const Scene& scene);

/**
 * The unit normal of the plane that RANSAC (pcl::SACSegmentation, inliers within
 * distance_threshold metres) fits to the points (or area-spread samples of the mesh) of object
 * \a support_label — its largest flat part, e.g. a table top —
 * oriented toward the centroid of the other objects: the scene's up axis when that object is
 * the table or floor the others stand on (a Kinect scan's frame is the camera's, tilted).
 * \throws SceneError if there is no such object, no other object, or no plane.
 */
Eigen::Vector3f supportPlaneUp(const Scene& scene, std::uint32_t support_label,
                               float distance_threshold = 0.01f);

/**
 * Completes the support's plane where a one-sided scan leaves it empty: under each object (its
 * footprint) and behind it (its shadow from the sensor). The IBS of a table with such holes
 * passes through them and closes loops around the objects' feet (b1 > 0, read as `encircles` or
 * `interlocked`); a real table has no holes. The plane is the one supportPlaneUp fits to object
 * \a support_label; every cell of a `spacing` grid inside the convex hull (in the plane) of its
 * inliers that holds none of the object's points gets one point on the plane at its centre.
 * Returns the number of points added (0 if nothing was missing, or the support is a mesh).
 * \throws SceneError as supportPlaneUp.
 */
std::size_t completeSupportPlane(Scene& scene, std::uint32_t support_label, float spacing = 0.005f,
                                 float distance_threshold = 0.01f);

} // namespace ibs
} // namespace pcl
