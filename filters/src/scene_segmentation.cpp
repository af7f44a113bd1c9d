#include <pcl/ibs/filters/scene_segmentation.h>

#include <pcl/ibs/filters/mesh_sampling.h>
#include <pcl/ibs/scene_io.h>

#include <pcl/common/common.h>
#include <pcl/sample_consensus/method_types.h>
#include <pcl/sample_consensus/model_types.h>
#include <pcl/segmentation/extract_polygonal_prism_data.h>
#include <pcl/segmentation/sac_segmentation.h>
#include <pcl/surface/convex_hull.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <utility>
#include <vector>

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
    if (segmenter.getPlaneInliers().indices.empty()) {
      const auto& support = segmenter.getSupportParameters();
      throw SceneError(where + "tabletop segmentation found no supporting plane" +
                       (segmenter.getUpPrior()
                            ? " (none seen from above within " +
                                  std::to_string(static_cast<int>(support.max_up_angle)) +
                                  " degrees of the camera's up covers " +
                                  std::to_string(support.min_area).substr(0, 4) + " m^2)"
                            : std::string()));
    }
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

pcl::PointCloud<pcl::PointXYZL> labelledSceneCloud(const Scene& scene) {
  const std::string where = "'" + scene.source + "': ";
  if (scene.objects.empty())
    throw SceneError(where + "scene has no objects to write");
  std::vector<const SceneObject*> objects;
  for (const auto& o : scene.objects) {
    if (!o.cloud)
      throw SceneError(where + "object '" + o.name + "' is a mesh, not points of a cloud");
    objects.push_back(&o);
  }
  std::sort(objects.begin(), objects.end(),
            [](const SceneObject* a, const SceneObject* b) { return a->label < b->label; });
  pcl::PointCloud<pcl::PointXYZL> out;
  for (const SceneObject* o : objects)
    for (const auto& p : *o->cloud) {
      // Back in double, as loadScene took the origin out, so a far scan is written where it was.
      const Eigen::Vector3d q = p.getVector3fMap().cast<double>() + scene.origin;
      pcl::PointXYZL l;
      l.x = static_cast<float>(q.x());
      l.y = static_cast<float>(q.y());
      l.z = static_cast<float>(q.z());
      l.label = o->label;
      out.push_back(l);
    }
  return out;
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

namespace {

/** The support's plane (RANSAC), oriented toward the other objects' centroid, and its inliers. */
struct SupportPlane {
  Eigen::Vector4f coefficients; ///< unit normal toward the objects, offset
  pcl::PointCloud<pcl::PointXYZ>::Ptr points;
  pcl::PointIndices inliers;
};

SupportPlane fitSupportPlane(const Scene& scene, std::uint32_t support_label,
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
  SupportPlane plane;
  plane.points = objectPoints(*support);
  pcl::SACSegmentation<pcl::PointXYZ> sac;
  sac.setModelType(pcl::SACMODEL_PLANE);
  sac.setMethodType(pcl::SAC_RANSAC);
  sac.setDistanceThreshold(distance_threshold);
  sac.setMaxIterations(1000);
  sac.setInputCloud(plane.points);
  pcl::ModelCoefficients model;
  if (plane.points->size() >= 3)
    sac.segment(plane.inliers, model);
  if (plane.inliers.indices.size() < 3 || model.values.size() < 4)
    throw SceneError(where + "object '" + support->name + "' has no plane to take as the support");
  // The sign of the signed distance of the others' centroid says which side is up.
  plane.coefficients =
      Eigen::Vector4f(model.values[0], model.values[1], model.values[2], model.values[3]);
  plane.coefficients /= plane.coefficients.head<3>().norm();
  const Eigen::Vector3f centroid = (others / static_cast<double>(other_points)).cast<float>();
  if (plane.coefficients.head<3>().dot(centroid) + plane.coefficients[3] < 0.f)
    plane.coefficients = -plane.coefficients;
  return plane;
}

} // namespace

Eigen::Vector3f supportPlaneUp(const Scene& scene, std::uint32_t support_label,
                               float distance_threshold) {
  return fitSupportPlane(scene, support_label, distance_threshold).coefficients.head<3>();
}

std::size_t completeSupportPlane(Scene& scene, std::uint32_t support_label, float spacing,
                                 float distance_threshold) {
  for (const auto& o : scene.objects)
    if (o.label == support_label && !o.cloud)
      return 0; // a mesh has no holes where a sensor did not see
  const SupportPlane plane = fitSupportPlane(scene, support_label, distance_threshold);
  const Eigen::Vector3f n = plane.coefficients.head<3>();
  const Eigen::Vector3f u = n.unitOrthogonal(), v = n.cross(u);
  const Eigen::Vector3f origin = -plane.coefficients[3] * n; // the plane's point nearest 0
  // The inliers in plane coordinates (x = u, y = v), their convex hull, and the occupied cells.
  auto flat = std::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
  for (const auto i : plane.inliers.indices) {
    const Eigen::Vector3f d = (*plane.points)[i].getVector3fMap() - origin;
    flat->push_back(pcl::PointXYZ(d.dot(u), d.dot(v), 0.f));
  }
  pcl::PointCloud<pcl::PointXYZ> hull;
  pcl::ConvexHull<pcl::PointXYZ> hull_builder;
  hull_builder.setDimension(2);
  hull_builder.setInputCloud(flat);
  hull_builder.reconstruct(hull);
  if (hull.size() < 3)
    return 0;
  auto cellOf = [&](float a, float b) {
    return std::make_pair(static_cast<long>(std::floor(a / spacing)),
                          static_cast<long>(std::floor(b / spacing)));
  };
  std::set<std::pair<long, long>> occupied;
  for (const auto& p : *plane.points) {
    const Eigen::Vector3f d = p.getVector3fMap() - origin;
    occupied.insert(cellOf(d.dot(u), d.dot(v)));
  }
  Eigen::Vector4f lo, hi;
  pcl::getMinMax3D(hull, lo, hi);
  SceneObject& support =
      *std::find_if(scene.objects.begin(), scene.objects.end(),
                    [&](const SceneObject& o) { return o.label == support_label; });
  auto completed = std::make_shared<pcl::PointCloud<pcl::PointXYZ>>(*plane.points);
  std::size_t added = 0;
  for (long i = cellOf(lo.x(), 0).first; i <= cellOf(hi.x(), 0).first; ++i)
    for (long j = cellOf(0, lo.y()).second; j <= cellOf(0, hi.y()).second; ++j) {
      const pcl::PointXYZ centre((i + 0.5f) * spacing, (j + 0.5f) * spacing, 0.f);
      if (occupied.count({i, j}) || !pcl::isXYPointIn2DXYPolygon(centre, hull))
        continue;
      const Eigen::Vector3f p = origin + centre.x * u + centre.y * v;
      completed->push_back(pcl::PointXYZ(p.x(), p.y(), p.z()));
      ++added;
    }
  if (added) {
    support.cloud = completed;
    support.mesh.reset();
  }
  return added;
}

} // namespace ibs
} // namespace pcl
