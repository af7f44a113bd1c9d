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

ScenePreparationResult prepareScene(const Scene& input, const ScenePreparationParameters& params) {
  // Every step that can throw works on locals and the result is assembled at the end. (This
  // type was first called PreparedScene, the name of scene_index.h's unrelated struct in the
  // same namespace: two definitions of one class (undefined behaviour), the likely cause of the
  // crash in its destructor that an exception unwinding through here gave on a one-object scene.)
  Scene scene;
  std::vector<SmallCluster> small_clusters;
  double min_relative_extent = 0.0, segment_ms = 0.0;
  if (input.unlabelled) {
    const auto start = std::chrono::steady_clock::now();
    TabletopSegmentation<pcl::PointXYZ> segmenter;
    segmenter.setSplitTouching(params.split_touching);
    scene = segmentUnlabelledScene(input, segmenter);
    small_clusters = segmenter.getSmallClusters();
    min_relative_extent = segmenter.getMinRelativeExtent();
    segment_ms = millisecondsSince(start);
  } else {
    scene = input;
  }
  std::size_t support_points_added = 0;
  if (params.support_label)
    support_points_added = completeSupportPlane(scene, *params.support_label);
  if (params.up || !params.up_from.empty())
    scene.up = preparedUp(scene, params);
  requireAtLeastTwoObjects(scene);
  ScenePreparationResult out;
  out.scene = std::move(scene);
  out.small_clusters = std::move(small_clusters);
  out.min_relative_extent = min_relative_extent;
  out.support_points_added = support_points_added;
  out.segment_ms = segment_ms;
  return out;
}

ScenePreparationResult loadPreparedScene(const std::string& path,
                                         const ScenePreparationParameters& params) {
  const auto start = std::chrono::steady_clock::now();
  const Scene loaded = loadScene(path, params.load);
  const double load_ms = millisecondsSince(start);
  ScenePreparationResult out = prepareScene(loaded, params);
  out.load_ms = load_ms;
  return out;
}

} // namespace ibs
} // namespace pcl
