#pragma once
// Registration problems built the way a user has them: a partial, noisy scan of an object with
// outliers, in an unknown pose (and, optionally, an unknown unit), against a sampling of the
// object's mesh; both voxel-filtered and described by FPFH computed on each cloud itself
// (pcl::NormalEstimationOMP, pcl::FPFHEstimationOMP), not by an oracle. The answer is known.
#include <pcl/PolygonMesh.h>
#include <pcl/ibs/registration/geometric_hashing.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <Eigen/Core>

#include <cmath>
#include <string>

namespace pcl_ibs_test {

/** A mesh of ../shared/data/meshes (e.g. "classic/teapot.obj"), loaded once per path. */
const pcl::PolygonMesh& sharedMesh(const std::string& relative_path);

/** How a ViewTrial is made. The defaults are issue 22's problem. */
struct ViewTrialOptions {
  float min_scale = 1.f, max_scale = 1.f; ///< true source -> target scale, log-uniform
  float seen_fraction = 0.6f;             ///< of the surface samples, those nearest the sensor
  float noise = 0.01f;                    ///< Gaussian, per axis, times the model's diagonal
  float outlier_fraction = 0.05f;         ///< of the seen points, uniform in their bounding box
  float voxels_per_diagonal = 40.f;       ///< voxel leaf = the cloud's own diagonal / this
  std::size_t surface_samples = 6000;     ///< per sampling of the whole mesh, before the voxel grid
};

/** A cloud as the user prepares it: voxel-filtered, with estimated normals and its FPFH. */
struct DescribedCloud {
  pcl::PointCloud<pcl::PointNormal>::Ptr points;
  pcl::PointCloud<pcl::FPFHSignature33>::Ptr features;
  float leaf = 0.f; ///< the voxel leaf the cloud was filtered with (its own units)
};

/**
 * Voxel grid at `leaf`, normals from a radius of 2 leaves (oriented toward `viewpoint`, or away
 * from it when `outward`), FPFH from a radius of 5 leaves: the ratios of PCL's alignment
 * tutorial ("Robust pose estimation of rigid objects"), which a user without the object's unit
 * can still apply, as they are multiples of the cloud's own sampling.
 */
DescribedCloud describe(const pcl::PointCloud<pcl::PointXYZ>& raw, float leaf,
                        const Eigen::Vector3f& viewpoint, bool outward);

/** Bounding-box diagonal of a cloud. */
float diagonalOf(const pcl::PointCloud<pcl::PointXYZ>& cloud);

struct ViewTrial {
  DescribedCloud source; ///< the scan: partial, noisy, outliers, moved (and scaled)
  DescribedCloud target; ///< the model: the whole mesh sampled, in its own frame
  Eigen::Matrix4f truth = Eigen::Matrix4f::Identity();     ///< source -> target, a similarity
  Eigen::Vector3f seen_centroid = Eigen::Vector3f::Zero(); ///< of the seen surface, target frame
  float diagonal = 0.f;                                    ///< of the target
  bool known_unit = true; ///< made at scale 1: the user may tell a registration so
};

/**
 * Seeded problem on `mesh`. Target: an independent surface sampling of the whole mesh, voxel
 * leaf = its diagonal / 40, normals oriented away from its centroid (a closed model).
 * Source: another sampling; the `seen_fraction` of samples nearest a sensor looking along a
 * random direction (the side a scan sees), Gaussian noise, uniform outliers, then a random
 * rotation, translation and scale; normals oriented toward the sensor (which a scan knows). Its
 * leaf: at scale 1 the target's (the user knows both clouds are in the same unit); with a scale
 * range its own diagonal / 40 (the user knows nothing of the unit, so the only length they have is
 * the cloud's own extent; a partial view's diagonal is 0.8-1 of the whole object's, so the
 * features of the two clouds see a similar share of the object).
 */
ViewTrial makeViewTrial(const pcl::PolygonMesh& mesh, unsigned seed,
                        const ViewTrialOptions& options = ViewTrialOptions());

/** How far a found source -> target similarity is from the truth. */
struct PoseError {
  double rotation_deg = 0., scale_ratio = 1., translation = 0.; ///< translation in target leaves
  /** Issue 22's success: rotation within 10 degrees, scale within 5 %, and the seen part's
   * centroid placed within 2 target voxel leaves. */
  bool success() const {
    return rotation_deg <= 10. && std::abs(scale_ratio - 1.) <= 0.05 && translation <= 2.;
  }
};
PoseError poseError(const ViewTrial& trial, const Eigen::Matrix4f& found);

/**
 * Geometric hashing set up for FPFH computed on each cloud (what bench_registration_real
 * measured best within its budget): seeded recognition from each source vertex's 5 nearest
 * target features, source bases of a point and two of its 200 nearest, 2000 of them, shape
 * tolerance 0.1, geometric verification of the 12 best-voted pairs ranked by target coverage.
 */
void setUpForFeaturesOfEachCloud(
    pcl::ibs::GeometricHashingRegistration<pcl::PointNormal, pcl::PointNormal>& reg);

} // namespace pcl_ibs_test
