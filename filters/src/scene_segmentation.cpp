#include <pcl/ibs/filters/scene_segmentation.h>

#include <pcl/ibs/filters/mesh_sampling.h>
#include <pcl/ibs/scene_io.h>

#include <pcl/sample_consensus/method_types.h>
#include <pcl/sample_consensus/model_types.h>
#include <pcl/segmentation/sac_segmentation.h>

#include <map>

namespace pcl {
namespace ibs {

Scene segmentUnlabelledScene(const Scene& scene) {
  TabletopSegmentation<pcl::PointXYZ> segmenter;
  return segmentUnlabelledScene(scene, segmenter);
}

Scene segmentUnlabelledScene(const Scene& scene, TabletopSegmentation<pcl::PointXYZ>& segmenter) {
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
  const auto& plane = segmenter.getPlaneCoefficients().values; // oriented toward the objects
  result.up =
      plane.size() >= 3 ? Eigen::Vector3f(plane[0], plane[1], plane[2]).normalized() : scene.up;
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

namespace {

/** An object's points: its cloud, or samples spread over its mesh by area (a mesh's vertices
 * alone would not do: a box's 8 corners lie on its diagonal planes as often as on its faces). */
pcl::PointCloud<pcl::PointXYZ>::Ptr objectPoints(const SceneObject& o) {
  if (o.cloud)
    return o.cloud;
  auto points = std::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
  if (o.mesh) {
    MeshSampling sampling;
    sampling.setInputMesh(o.mesh);
    sampling.setTargetSamples(4000);
    sampling.filter(*points);
  }
  return points;
}

} // namespace

Eigen::Vector3f supportPlaneUp(const Scene& scene, std::uint32_t support_label,
                               float distance_threshold) {
  const std::string where = "'" + scene.source + "': ";
  const SceneObject* support = nullptr;
  Eigen::Vector3d others = Eigen::Vector3d::Zero();
  std::size_t other_points = 0;
  for (const auto& o : scene.objects) {
    if (o.label == support_label) {
      support = &o;
      continue;
    }
    const auto points = objectPoints(o); // held: the loop must not outlive a temporary
    for (const auto& p : *points) {
      others += p.getVector3fMap().cast<double>();
      ++other_points;
    }
  }
  if (!support)
    throw SceneError(where + "no object with label " + std::to_string(support_label));
  if (other_points == 0)
    throw SceneError(where + "no other object to orient the support plane toward");
  const auto points = objectPoints(*support);
  pcl::SACSegmentation<pcl::PointXYZ> sac;
  sac.setModelType(pcl::SACMODEL_PLANE);
  sac.setMethodType(pcl::SAC_RANSAC);
  sac.setDistanceThreshold(distance_threshold);
  sac.setMaxIterations(1000);
  sac.setInputCloud(points);
  pcl::PointIndices inliers;
  pcl::ModelCoefficients plane;
  if (points->size() >= 3)
    sac.segment(inliers, plane);
  if (inliers.indices.size() < 3 || plane.values.size() < 4)
    throw SceneError(where + "object '" + support->name + "' has no plane to take as the support");
  // The sign of the signed distance of the others' centroid says which side is up.
  const Eigen::Vector4f coefficients(plane.values[0], plane.values[1], plane.values[2],
                                     plane.values[3]);
  const Eigen::Vector3f normal = coefficients.head<3>().normalized();
  const Eigen::Vector3f centroid = (others / static_cast<double>(other_points)).cast<float>();
  const float side = coefficients.head<3>().dot(centroid) + coefficients[3];
  return side >= 0.f ? normal : Eigen::Vector3f(-normal);
}

} // namespace ibs
} // namespace pcl
