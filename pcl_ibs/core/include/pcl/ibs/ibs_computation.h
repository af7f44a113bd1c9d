#pragma once
/**
 * \file ibs_computation.h
 * The non-template engine behind InteractionBisectorSurface: bounding sphere (thesis 3.2),
 * penetration refinement, and the Voronoi bisector, on labelled xyz points.
 */
#include <pcl/ibs/ibs_mesh.h>
#include <pcl/ibs/voronoi_bisector.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <string>
#include <vector>

namespace pcl {
namespace ibs {

struct IBSParameters {
  /// Bounding sphere diameter as a multiple of the samples' AABB diagonal (thesis: 1.5).
  float bounding_sphere_scale = 1.5f;
  /// Samples on the bounding sphere; 0 picks max(256, object samples / 8).
  std::size_t bounding_sphere_samples = 0;
  /// Refinement rounds at most; 0 turns refinement off (thesis: "a threshold"; its example
  /// needed 4).
  unsigned max_refinement_rounds = 4;
};

/** What penetration refinement did. */
struct RefinementReport {
  unsigned rounds = 0;                  ///< rounds that added samples
  std::size_t samples_added = 0;        ///< reference points promoted to samples
  std::size_t penetrations_initial = 0; ///< reference points on the wrong side at the start
  std::size_t penetrations_left = 0;    ///< ... when refinement stopped
  std::vector<std::size_t> per_round;   ///< penetrations found at the start of each round
  bool checked = false;                 ///< false when no reference cloud was given
  double milliseconds = 0.0;            ///< time spent refining
};

/**
 * Where the IBS passes through an object: the reference points of an object whose nearest
 * sample belongs to another object. Such a point lies in that other object's Voronoi region, so
 * the bisector separates it from its own object -- which is exactly a penetration of the
 * surface through the object at that point. Returns indices into reference.
 */
std::vector<std::size_t> findPenetrations(const pcl::PointCloud<pcl::PointXYZL>& samples,
                                          const pcl::PointCloud<pcl::PointXYZL>& reference);

/** Fibonacci-lattice samples of the trimming sphere around the samples' bounding box. */
std::vector<Eigen::Vector3d> boundingSphereSamples(const pcl::PointCloud<pcl::PointXYZL>& samples,
                                                   float diameter_scale, std::size_t count);

/** What computeIBS hands Qhull for these samples: their xyz, then the bounding sphere's. */
std::vector<double> voronoiSites(const pcl::PointCloud<pcl::PointXYZL>& samples,
                                 const IBSParameters& params);

/**
 * Runs refinement (when reference is non-empty and rounds > 0) and then the bisector.
 * samples grows by the reference points added; added lists their indices in reference.
 */
bool computeIBS(pcl::PointCloud<pcl::PointXYZL>& samples,
                const pcl::PointCloud<pcl::PointXYZL>* reference, const IBSParameters& params,
                IBSMesh& out, RefinementReport& report, std::vector<std::size_t>& added,
                BisectorStats* stats, std::string* error);

} // namespace ibs
} // namespace pcl
