#pragma once
// Measuring and placing the pair generator's meshes (pcl::PolygonMesh with a PointXYZ cloud, as
// made by pcl/ibs/primitives.h): bounds, centre, radii, and the moves that put an object where
// its relation wants it. Rigid moves go through primitives::transform; the non-rigid ones here
// keep the arithmetic the data set was generated with (see scaledAbout).
#include <pcl/PolygonMesh.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <Eigen/Geometry>

namespace pcl {
namespace ibs {
namespace pair_generator {

using V3 = Eigen::Vector3f;

pcl::PointCloud<pcl::PointXYZ> verticesOf(const pcl::PolygonMesh& mesh);

Eigen::AlignedBox3f bounds(const pcl::PolygonMesh& mesh);
/** Height of the bounding box. */
float height(const pcl::PolygonMesh& mesh);
/** Mean of the vertices (accumulated in double). */
V3 centroid(const pcl::PolygonMesh& mesh);
/** Largest horizontal (xy) distance of a vertex from c: rotation about z does not change it. */
float horizontalRadius(const pcl::PolygonMesh& mesh, const V3& c);
/** Largest distance of a vertex from c. */
float radius3(const pcl::PolygonMesh& mesh, const V3& c);

pcl::PolygonMesh translated(const pcl::PolygonMesh& mesh, const V3& d);
/** Rotation about the z axis through the origin. */
Eigen::Affine3f yaw(float angle);
/** Rotation about the vertical line through c (keeps the mesh's heights). */
pcl::PolygonMesh yawedAbout(const pcl::PolygonMesh& mesh, const V3& c, float angle);
/** Uniform scaling about c, as c + s (p - c) per vertex (an affine matrix would round c - s c
 * first and move every vertex by an ulp: the data set's vertices are made this way). */
pcl::PolygonMesh scaledAbout(const pcl::PolygonMesh& mesh, const V3& c, float s);
/** The mesh moved up or down so that its lowest point is at height z. */
pcl::PolygonMesh restAt(const pcl::PolygonMesh& mesh, float z);
/** The mesh moved horizontally so that its bounding box is centred on the z axis. */
pcl::PolygonMesh centredOnAxis(const pcl::PolygonMesh& mesh);
/** Uniformly rescaled (about its base centre) to the given height. */
pcl::PolygonMesh withHeight(const pcl::PolygonMesh& mesh, float h);

} // namespace pair_generator
} // namespace ibs
} // namespace pcl
