#pragma once
/**
 * \file scene_sampler.h
 * Turns a scene (meshes and clouds) into what InteractionBisectorSurface takes: labelled samples,
 * and labelled reference points against which penetrations are checked (thesis 3.2).
 */
#include <pcl/ibs/object_surface.h>
#include <pcl/ibs/scene.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <string>
#include <vector>

namespace pcl {
namespace ibs {

/** \brief How sampleScene samples a scene's objects (thesis fig. 3.2). */
struct SceneSamplingParameters {
  /// Samples per object: meshes by area-uniform subdivision, clouds thinned to uniform spacing.
  std::size_t samples_per_object = 2000;
  /// Reference density for mesh objects, as a multiple of the sample count. The IBS is refined
  /// against SceneSamples::surfaces (the meshes themselves); the reference serves callers that
  /// give no surfaces (its points then stand in for them) and the optional reference pre-pass
  /// (IBSParameters::reference_rounds). 0 skips it.
  float reference_oversampling = 16.0f;
  /// Use cloud objects' points as they are (no thinning); their reference is then the samples.
  bool keep_all_points = false;
  unsigned seed = 1; ///< of the samplers: same seed, same samples
};

/** \brief The samples of a scene, what the IBS is computed from. */
struct SceneSamples {
  /** Every object's samples, labelled by object. */
  pcl::PointCloud<pcl::PointXYZL>::Ptr samples{new pcl::PointCloud<pcl::PointXYZL>};
  /** Denser points of the same objects (SceneSamplingParameters::reference_oversampling). */
  pcl::PointCloud<pcl::PointXYZL>::Ptr reference{new pcl::PointCloud<pcl::PointXYZL>};
  std::vector<std::size_t> samples_per_label; ///< parallel to scene.objects
  /// Each object's true surface for the IBS's surface test: its mesh, or its raw points.
  ObjectSurfaces surfaces;
};

/** Appends the points to out with the given label. */
void appendLabelled(const pcl::PointCloud<pcl::PointXYZ>& points, std::uint32_t label,
                    pcl::PointCloud<pcl::PointXYZL>& out);

/** Samples every object of the scene. Throws SceneError when an object yields no sample. */
SceneSamples sampleScene(const Scene& scene, const SceneSamplingParameters& params);

} // namespace ibs
} // namespace pcl
