#pragma once
// Inputs whose registration is known: points sampled from a real mesh (the Stanford bunny),
// moved by a seeded random similarity, cut to a part, with outliers.
#include <pcl/PolygonMesh.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <Eigen/Core>

#include <random>
#include <vector>

namespace pcl_ibs_test {

/** The Stanford bunny (../shared/data/meshes/classic), loaded once. */
const pcl::PolygonMesh& bunnyMesh();

/** About n points on the mesh (MeshSampling, seeded) with the normals of their triangles. */
pcl::PointCloud<pcl::PointNormal> sampleWithNormals(const pcl::PolygonMesh& mesh, std::size_t n,
                                                    unsigned seed);

/** Diameter of the cloud's bounding box. */
float diameterOf(const pcl::PointCloud<pcl::PointNormal>& cloud);

/** A random similarity: uniform rotation, scale in [min_scale, max_scale] (log-uniform),
 * translation up to `max_translation` per axis. */
Eigen::Matrix4f randomSimilarity(std::mt19937& rng, float min_scale, float max_scale,
                                 float max_translation);

/** Which points lie below a random plane (normal drawn from rng) that leaves `fraction` of them
 * below it: a part of a cloud, as one side of an object is seen or faces another. */
std::vector<bool> belowRandomPlane(const pcl::PointCloud<pcl::PointNormal>& cloud, float fraction,
                                   std::mt19937& rng);

/** RMS distance between where `found` and `truth` put the first n points of `cloud`. */
double placementRms(const pcl::PointCloud<pcl::PointXYZ>& cloud, std::size_t n,
                    const Eigen::Matrix4f& found, const Eigen::Matrix4f& truth);

/** Rotation angle (degrees) between the rotation parts of two similarities. */
double rotationErrorDeg(const Eigen::Matrix4f& a, const Eigen::Matrix4f& b);
/** Uniform scale of a similarity. */
double scaleOf(const Eigen::Matrix4f& t);

} // namespace pcl_ibs_test
