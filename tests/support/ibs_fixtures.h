#pragma once
// Plumbing the tests share: labelled points by hand, and scene -> samples -> IBS in one call.
#include <pcl/ibs/filters/scene_sampler.h>
#include <pcl/ibs/ibs_computation.h>
#include <pcl/ibs/ibs_mesh.h>
#include <pcl/ibs/scene.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <cstdint>
#include <string>

namespace pcl_ibs_test {

using LabelledCloud = pcl::PointCloud<pcl::PointXYZL>;

/** A scene object holding `mesh`, as the scene loaders make it. */
pcl::ibs::SceneObject meshObject(const char* name, std::uint32_t label, pcl::PolygonMesh mesh);

/** Appends one labelled point. */
void addPoint(LabelledCloud& cloud, float x, float y, float z, std::uint32_t label);

/** Appends a box surface on the lattice of spacing 1/8 (exact in float), n cells a side, at
 * x0 along x: the lattice points of the cube [0, n]^3 with a coordinate at 0 or n. Every
 * lattice cube is 8 exactly cospherical points. */
void dyadicGridBox(LabelledCloud& cloud, float x0, int n, std::uint32_t label);

struct SceneIBS {
  pcl::ibs::SceneSamples sampled;  ///< the samples and reference before refinement
  LabelledCloud::ConstPtr samples; ///< the samples the IBS was computed from
  pcl::ibs::IBSMesh ibs;
  pcl::ibs::RefinementReport report;
};

/** Samples the scene (samples_per_object, seed) and computes its IBS with the reference cloud
 * set, so penetrations are always counted; refine_rounds = 0 only turns the rounds off. */
SceneIBS sceneIBS(const pcl::ibs::Scene& scene, std::size_t samples_per_object, unsigned seed,
                  unsigned refine_rounds);

/** The refinement's rounds in one line, for failure messages. */
std::string describeRefinement(const pcl::ibs::RefinementReport& report);

} // namespace pcl_ibs_test
