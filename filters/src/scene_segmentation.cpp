#include <pcl/ibs/filters/scene_segmentation.h>
#include <pcl/ibs/scene_io.h>

#include <map>

namespace pcl {
namespace ibs {

Scene segmentUnlabelledScene(const Scene& scene) {
  return segmentUnlabelledScene(scene, TabletopSegmentation<pcl::PointXYZ>());
}

Scene segmentUnlabelledScene(const Scene& scene, TabletopSegmentation<pcl::PointXYZ> segmenter) {
  const std::string where = "'" + scene.source + "': ";
  if (!scene.unlabelled || scene.unlabelled->empty())
    throw SceneError(where + "scene has no unlabelled point cloud to segment");

  segmenter.setInputCloud(scene.unlabelled);
  pcl::PointCloud<pcl::PointXYZL> labelled;
  segmenter.segment(labelled);
  if (labelled.empty()) {
    if (segmenter.getPlaneInliers().indices.empty())
      throw SceneError(where + "tabletop segmentation found no supporting plane");
    throw SceneError(where + "tabletop segmentation found a plane (" +
                     std::to_string(segmenter.getPlaneInliers().indices.size()) +
                     " points) but no objects on it");
  }

  std::map<std::uint32_t, pcl::PointCloud<pcl::PointXYZ>::Ptr> groups;
  for (const auto& p : labelled) {
    auto& group = groups[p.label];
    if (!group) {
      group = std::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
      group->header = scene.unlabelled->header;
      group->sensor_origin_ = scene.unlabelled->sensor_origin_;
      group->sensor_orientation_ = scene.unlabelled->sensor_orientation_;
    }
    group->push_back(pcl::PointXYZ(p.x, p.y, p.z));
  }

  Scene result;
  result.up = scene.up;
  result.unit = scene.unit;
  result.source = scene.source;
  for (auto& [label, cloud] : groups) {
    SceneObject object;
    object.label = label;
    object.name = label == 1 ? "table" : "object_" + std::to_string(label - 1);
    object.cloud = cloud;
    result.objects.push_back(std::move(object));
  }
  return result;
}

} // namespace ibs
} // namespace pcl
