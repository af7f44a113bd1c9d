#include "ibs_fixtures.h"

#include <pcl/ibs/interaction_bisector_surface.h>

namespace pcl_ibs_test {

void addPoint(LabelledCloud& cloud, float x, float y, float z, std::uint32_t label) {
  pcl::PointXYZL p;
  p.x = x;
  p.y = y;
  p.z = z;
  p.label = label;
  cloud.push_back(p);
}

SceneIBS sceneIBS(const pcl::ibs::Scene& scene, std::size_t samples_per_object, unsigned seed,
                  unsigned refine_rounds) {
  SceneIBS out;
  pcl::ibs::SceneSamplingParameters params;
  params.samples_per_object = samples_per_object;
  params.seed = seed;
  out.sampled = pcl::ibs::sampleScene(scene, params);
  pcl::ibs::InteractionBisectorSurface<pcl::PointXYZL> ibs;
  ibs.setInputCloud(out.sampled.samples);
  ibs.setReferenceCloud(out.sampled.reference);
  ibs.setMaxRefinementRounds(refine_rounds);
  pcl::PolygonMesh mesh;
  ibs.reconstruct(mesh);
  out.samples = ibs.getSamples();
  out.ibs = ibs.getIBS();
  out.report = ibs.getRefinementReport();
  return out;
}

} // namespace pcl_ibs_test
