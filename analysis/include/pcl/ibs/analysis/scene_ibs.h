#pragma once
/**
 * \file scene_ibs.h
 * Scene -> samples -> IBS in one call: what every command, test and pipeline that starts from a
 * scene does first. Sampling (filters' sampleScene) and the IBS (core's
 * InteractionBisectorSurface, with the objects' true surfaces for the refinement) are separate
 * components; this is their one composition, so the IBS of a scene means the same everywhere.
 */
#include <pcl/ibs/filters/scene_sampler.h>
#include <pcl/ibs/ibs_computation.h>
#include <pcl/ibs/interaction_bisector_surface.h>
#include <pcl/ibs/scene.h>

#include <pcl/point_types.h>

#include <memory>

namespace pcl {
namespace ibs {

/** Object sampling and the IBS's own parameters; the defaults are those of
 * SceneSamplingParameters (scene_sampler.h) and IBSParameters (ibs_computation.h). */
struct SceneIBSParameters {
  SceneSamplingParameters sampling;
  IBSParameters ibs;
};

/** A scene's IBS and what it was computed from. */
struct SceneIBS {
  /** The objects' samples and reference points, before refinement. */
  SceneSamples sampled;
  /** The reconstructed surface: getIBS(), getSamples() (after refinement; polygon sample indices
   * refer to these), getRefinementReport(), getBisectorStats(). */
  std::shared_ptr<InteractionBisectorSurface<pcl::PointXYZL>> surface;
  double sample_ms = 0.0; ///< sampling
  double ibs_ms = 0.0;    ///< the IBS with its refinement
};

/**
 * Samples the labelled scene and computes its IBS.
 * \throws SceneError if an object yields no sample; std::runtime_error carrying the IBS's own
 * reason (InteractionBisectorSurface::getLastError) if it could not be computed.
 */
SceneIBS computeSceneIBS(const Scene& scene, const SceneIBSParameters& params);

} // namespace ibs
} // namespace pcl
