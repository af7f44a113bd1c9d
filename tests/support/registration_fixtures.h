#pragma once
// Inputs whose registration is known: points sampled from a real mesh (the Stanford bunny),
// moved by a seeded random similarity, cut to a part, with outliers.
#include <pcl/PolygonMesh.h>
#include <pcl/ibs/object_surface.h>
#include <pcl/ibs/registration/geometric_hashing.h>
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

/** A partial matching problem on the bunny with per-point FPFH, answer known (the problem of
 * test_geometric_hashing and bench_registration). */
struct BunnyTrial {
  pcl::PointCloud<pcl::PointXYZ>::Ptr source, target;
  pcl::PointCloud<pcl::FPFHSignature33> source_features, target_features;
  Eigen::Matrix4f truth = Eigen::Matrix4f::Identity(); ///< source -> target
  std::size_t true_points = 0; ///< source points from the surface (the rest are outliers)
  float diameter = 0.f;        ///< of the target
};

/// FPFH distances measured on these clouds: corresponding points median 12, 90 % under 28;
/// random pairs median 40. The feature distance threshold of matchers on BunnyTrial.
constexpr float kBunnyFeatureDistance = 25.f;

/**
 * Target: ~200 points on the bunny. Source: an independent ~source_samples-point sampling cut to
 * the 70 % of points below a random plane through the bunny, with 0.3 %-of-diameter noise and
 * 20 % outliers (uniform in the bounding box, carrying the features of random surface points),
 * then moved by a random similarity (scale 0.5-2). Features: the FPFH of the nearest point of a
 * dense sampling of the surface, the same function of the position on the shape for both clouds,
 * as the SCF of a point is a function of its position relative to the object.
 */
BunnyTrial makeBunnyTrial(unsigned seed, std::size_t source_samples = 220);

/** RMS distance (target units) between where `found` and the truth put the source's surface
 * points. */
double placementError(const BunnyTrial& trial, const Eigen::Matrix4f& found);

/** Geometric hashing set up for the trial: its clouds and features, kBunnyFeatureDistance,
 * seed 7. */
pcl::ibs::GeometricHashingRegistration<pcl::PointXYZ, pcl::PointXYZ>::Ptr
bunnyHashing(const BunnyTrial& trial);

/** The bunny mesh's exact surface (ObjectSurface), built once. */
const pcl::ibs::ObjectSurface& bunnySurface();

/** A distance-field ICP problem on the bunny, answer known (test_distance_field_icp,
 * test_registration_contract). */
struct DistanceTrial {
  pcl::PointCloud<pcl::PointXYZ>::Ptr source; ///< feature points, in the source frame
  std::vector<float> original;                ///< their distances from the object, source units
  Eigen::Matrix4f truth;                      ///< source -> object, a similarity
  Eigen::Matrix4f guess;                      ///< the truth, perturbed
  std::size_t true_points = 0;                ///< the first ones; the rest have wrong distances
  float diameter = 0.f;                       ///< of the object
};

/**
 * 240 points off the bunny's surface (along the normal, 2-12 % of its diameter out, as IBS
 * points lie between objects), only those below a random plane (60 %: the side facing another
 * object), d_original their exact distance from the mesh; then `outlier_fraction` more points
 * with random distances. All moved by the inverse of a random similarity (scale 0.5-2); the
 * guess is the similarity perturbed by a rotation of up to max_deg about the object's centre and
 * a shift of up to max_shift diameters.
 */
DistanceTrial makeDistanceTrial(unsigned seed, float max_deg, float max_shift,
                                float outlier_fraction);

/** Placement error of a DistanceTrial over the points with true distances, in object
 * diameters. */
double placementError(const DistanceTrial& trial, const Eigen::Matrix4f& found);

} // namespace pcl_ibs_test
