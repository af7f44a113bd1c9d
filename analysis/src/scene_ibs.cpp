#include <pcl/ibs/analysis/scene_ibs.h>
#include <pcl/ibs/progress.h>

#include <chrono>
#include <stdexcept>

namespace pcl {
namespace ibs {

SceneIBS computeSceneIBS(const Scene& scene, const SceneIBSParameters& params) {
  using Clock = std::chrono::steady_clock;
  SceneIBS out;
  auto t = Clock::now();
  out.sampled = sampleScene(scene, params.sampling);
  out.sample_ms = millisecondsSince(t);

  t = Clock::now();
  out.surface = std::make_shared<InteractionBisectorSurface<pcl::PointXYZL>>();
  out.surface->setParameters(params.ibs);
  out.surface->setInputCloud(out.sampled.samples);
  out.surface->setReferenceCloud(out.sampled.reference);
  out.surface->setObjectSurfaces(out.sampled.surfaces);
  // The IBSMesh is what callers use; this overload skips the PCLPointCloud2 conversion.
  pcl::PointCloud<pcl::PointXYZL> vertices;
  std::vector<pcl::Vertices> polygons;
  out.surface->reconstruct(vertices, polygons);
  out.ibs_ms = millisecondsSince(t);
  if (out.surface->getIBS().empty())
    throw std::runtime_error("no IBS for '" + scene.source + "': " + out.surface->getLastError());
  return out;
}

} // namespace ibs
} // namespace pcl
