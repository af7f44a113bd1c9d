#include "ibs_fixtures.h"

#include <pcl/ibs/interaction_bisector_surface.h>

#include <string>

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
  ibs.setObjectSurfaces(out.sampled.surfaces);
  ibs.setMaxRefinementRounds(refine_rounds);
  pcl::PolygonMesh mesh;
  ibs.reconstruct(mesh);
  out.samples = ibs.getSamples();
  out.ibs = ibs.getIBS();
  out.report = ibs.getRefinementReport();
  return out;
}

/** The refinement's rounds, for failure messages. */
std::string describeRefinement(const pcl::ibs::RefinementReport& r) {
  std::string out = "contact " + std::to_string(r.contact_distance * 1000) + " mm, paired " +
                    std::to_string(r.contact_paired) + ", reference " +
                    std::to_string(r.reference_promoted) + "; rounds:";
  for (const auto& k : r.per_round)
    out += " [" + std::to_string(k.offending_vertices) + " offending, excess " +
           std::to_string(k.max_excess * 1000) + " mm, " + std::to_string(k.inside) +
           " inside, depth " + std::to_string(k.max_depth * 1000) + " mm, +" +
           std::to_string(k.samples_added) + "]";
  return out;
}

} // namespace pcl_ibs_test
