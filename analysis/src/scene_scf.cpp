#include <pcl/ibs/analysis/scene_scf.h>
#include <pcl/ibs/analysis/scf_inputs.h>
#include <pcl/ibs/filters/scene_inside.h>
#include <pcl/ibs/progress.h>

#include <chrono>

namespace pcl {
namespace ibs {

SceneSCF computeSceneSCF(ShapeCoverage& engine, const Scene& scene,
                         const ShapeCoverage::Points& points) {
  SceneSCF out;
  const auto start = std::chrono::steady_clock::now();
  engine.setObjects(objectRayCasters(scene, out.embree_bytes));
  out.build_ms = millisecondsSince(start);
  if (!engine.compute(points, out.signatures, &out.status))
    throw SceneError(engine.getLastError());
  // Allowed in the output, but flagged: a point inside a closed mesh sees its inside walls.
  out.inside = insideClosedMeshes(scene, points);
  return out;
}

} // namespace ibs
} // namespace pcl
