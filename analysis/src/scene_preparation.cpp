#include <pcl/ibs/analysis/scene_preparation.h>

#include <pcl/ibs/filters/scene_segmentation.h>
#include <pcl/ibs/progress.h>

#include <chrono>
#include <cstdlib>

namespace pcl {
namespace ibs {

const SceneObject& findSceneObject(const Scene& scene, const std::string& key) {
  for (const auto& o : scene.objects)
    if (o.name == key)
      return o;
  char* end = nullptr;
  const unsigned long label = std::strtoul(key.c_str(), &end, 10);
  if (!key.empty() && *end == '\0')
    for (const auto& o : scene.objects)
      if (o.label == label)
        return o;
  std::string names;
  for (const auto& o : scene.objects)
    names += (names.empty() ? "" : ", ") + o.name + " (" + std::to_string(o.label) + ")";
  throw SceneError("no object '" + key + "' in the scene; it has " + names);
}

Eigen::Vector3f preparedUp(const Scene& scene, const ScenePreparationParameters& params) {
  if (params.up && !params.up_from.empty())
    throw SceneError("give an up axis or an object to fit it to, not both");
  if (!params.up_from.empty())
    return supportPlaneUp(scene, findSceneObject(scene, params.up_from).label);
  if (!params.up)
    return scene.up.normalized();
  if (!params.up->allFinite() || params.up->norm() == 0.f)
    throw SceneError("the up axis must be a finite direction, not zero");
  return params.up->normalized();
}

PreparedScene prepareScene(const Scene& input, const ScenePreparationParameters& params) {
  PreparedScene out;
  if (input.unlabelled) {
    const auto start = std::chrono::steady_clock::now();
    TabletopSegmentation<pcl::PointXYZ> segmenter;
    out.scene = segmentUnlabelledScene(input, segmenter);
    out.small_clusters = segmenter.getSmallClusters();
    out.min_relative_extent = segmenter.getMinRelativeExtent();
    out.segment_ms = millisecondsSince(start);
  } else {
    out.scene = input;
  }
  if (params.support_label)
    out.support_points_added = completeSupportPlane(out.scene, *params.support_label);
  if (params.up || !params.up_from.empty())
    out.scene.up = preparedUp(out.scene, params);
  requireAtLeastTwoObjects(out.scene);
  return out;
}

PreparedScene loadPreparedScene(const std::string& path, const ScenePreparationParameters& params) {
  const auto start = std::chrono::steady_clock::now();
  const Scene loaded = loadScene(path, params.load);
  const double load_ms = millisecondsSince(start);
  PreparedScene out = prepareScene(loaded, params);
  out.load_ms = load_ms;
  return out;
}

} // namespace ibs
} // namespace pcl
