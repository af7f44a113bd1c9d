#include "ibs_fixtures.h"

#include <pcl/ibs/analysis/scene_ibs.h>

#include <memory>
#include <string>
#include <utility>

namespace pcl_ibs_test {

pcl::ibs::SceneObject meshObject(const char* name, std::uint32_t label, pcl::PolygonMesh mesh) {
  pcl::ibs::SceneObject o;
  o.name = name;
  o.label = label;
  o.mesh = std::make_shared<pcl::PolygonMesh>(std::move(mesh));
  return o;
}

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
  pcl::ibs::SceneIBSParameters params;
  params.sampling.samples_per_object = samples_per_object;
  params.sampling.seed = seed;
  params.ibs.max_refinement_rounds = refine_rounds;
  const pcl::ibs::SceneIBS computed = pcl::ibs::computeSceneIBS(scene, params);
  SceneIBS out;
  out.sampled = computed.sampled;
  out.samples = computed.surface->getSamples();
  out.ibs = computed.surface->getIBS();
  out.report = computed.surface->getRefinementReport();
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

void dyadicGridBox(LabelledCloud& cloud, float x0, int n, std::uint32_t label) {
  const auto onFace = [n](int i) { return i == 0 || i == n; };
  for (int i = 0; i <= n; ++i)
    for (int j = 0; j <= n; ++j)
      for (int k = 0; k <= n; ++k)
        if (onFace(i) || onFace(j) || onFace(k))
          addPoint(cloud, x0 + 0.125f * float(i), 0.125f * float(j), 0.125f * float(k), label);
}

} // namespace pcl_ibs_test
