#include "stacked_scenes.h"

#include <pcl/conversions.h>
#include <pcl/ibs/primitives.h>

#include <Eigen/Geometry>

#include <memory>
#include <string>

namespace pcl_ibs_test {

namespace {

pcl::ibs::SceneObject box(const std::string& name, std::uint32_t label, const Eigen::Vector3f& lo,
                          const Eigen::Vector3f& hi) {
  pcl::ibs::SceneObject o;
  o.name = name;
  o.label = label;
  o.mesh.reset(new pcl::PolygonMesh(pcl::ibs::primitives::makeBox(lo, hi)));
  return o;
}

} // namespace

pcl::ibs::SceneObject seenBox(std::uint32_t label, const Eigen::Vector3f& lo,
                              const Eigen::Vector3f& hi) {
  pcl::ibs::SceneObject o;
  o.label = label;
  o.name = "object_" + std::to_string(label);
  o.cloud = std::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
  const float step = 0.002f;
  for (float x = lo.x(); x <= hi.x() + 1e-6f; x += step)
    for (float y = lo.y(); y <= hi.y() + 1e-6f; y += step)
      for (float z = lo.z(); z <= hi.z() + 1e-6f; z += step) {
        const bool side = x - lo.x() < step / 2 || hi.x() - x < step / 2 || y - lo.y() < step / 2 ||
                          hi.y() - y < step / 2;
        if (side || hi.z() - z < step / 2)
          o.cloud->push_back(pcl::PointXYZ(x, y, z));
      }
  return o;
}

pcl::ibs::Scene twoTablesWithStacks(float file_units_per_metre, float yaw_radians) {
  pcl::ibs::Scene s;
  s.unit = 1.f / file_units_per_metre;
  using V = Eigen::Vector3f;
  s.objects.push_back(box("table_a", 1, V(0, 0, 0.70f), V(1.2f, 0.8f, 0.75f)));
  s.objects.push_back(box("box_a1", 2, V(0.4f, 0.3f, 0.751f), V(0.7f, 0.5f, 0.95f)));
  s.objects.push_back(box("box_a2", 3, V(0.45f, 0.32f, 0.951f), V(0.65f, 0.48f, 1.05f)));
  s.objects.push_back(box("table_b", 4, V(4.2f, 0, 0.70f), V(5.4f, 0.8f, 0.75f)));
  s.objects.push_back(box("box_b1", 5, V(4.6f, 0.3f, 0.751f), V(4.9f, 0.5f, 0.90f)));
  // As a loader leaves a scene written in other units: the file's coordinates (metres x
  // file_units_per_metre, turned about up) times the unit, i.e. metres again, up to rounding.
  const Eigen::Affine3f turn(Eigen::AngleAxisf(yaw_radians, V::UnitZ()));
  for (auto& o : s.objects) {
    pcl::PointCloud<pcl::PointXYZ> v;
    pcl::fromPCLPointCloud2(o.mesh->cloud, v);
    for (auto& p : v)
      p.getVector3fMap() = (turn * (p.getVector3fMap() * file_units_per_metre)) * s.unit;
    pcl::toPCLPointCloud2(v, o.mesh->cloud);
  }
  s.source = "two_tables.json";
  return s;
}

std::set<std::pair<std::uint32_t, std::uint32_t>> twoTablesResting() {
  return {{1, 2}, {2, 3}, {4, 5}};
}

void turnScene(pcl::ibs::Scene& scene, const Eigen::Affine3f& turn) {
  for (auto& o : scene.objects)
    for (auto& p : *o.cloud)
      p.getVector3fMap() = turn * p.getVector3fMap();
  scene.up = turn.linear() * scene.up;
}

} // namespace pcl_ibs_test
