#include "mesh_placement.h"

#include <pcl/common/centroid.h>
#include <pcl/common/common.h>
#include <pcl/conversions.h>
#include <pcl/ibs/primitives.h>

#include <algorithm>

namespace pcl {
namespace ibs {
namespace pair_generator {

namespace prim = pcl::ibs::primitives;

pcl::PointCloud<pcl::PointXYZ> verticesOf(const pcl::PolygonMesh& mesh) {
  pcl::PointCloud<pcl::PointXYZ> cloud;
  pcl::fromPCLPointCloud2(mesh.cloud, cloud);
  return cloud;
}

Eigen::AlignedBox3f bounds(const pcl::PolygonMesh& mesh) {
  const auto cloud = verticesOf(mesh);
  if (cloud.empty())
    return {};
  Eigen::Vector4f lo, hi;
  pcl::getMinMax3D(cloud, lo, hi);
  return Eigen::AlignedBox3f(lo.head<3>(), hi.head<3>());
}

float height(const pcl::PolygonMesh& mesh) {
  return bounds(mesh).sizes().z();
}

V3 centroid(const pcl::PolygonMesh& mesh) {
  Eigen::Vector4d c = Eigen::Vector4d::Zero();
  pcl::compute3DCentroid(verticesOf(mesh), c);
  return c.head<3>().cast<float>();
}

float horizontalRadius(const pcl::PolygonMesh& mesh, const V3& c) {
  float r = 0;
  for (const auto& p : verticesOf(mesh))
    r = std::max(r, (p.getVector3fMap() - c).head<2>().norm());
  return r;
}

float radius3(const pcl::PolygonMesh& mesh, const V3& c) {
  float r = 0;
  for (const auto& p : verticesOf(mesh))
    r = std::max(r, (p.getVector3fMap() - c).norm());
  return r;
}

pcl::PolygonMesh translated(const pcl::PolygonMesh& mesh, const V3& d) {
  return prim::transform(mesh, Eigen::Affine3f(Eigen::Translation3f(d)));
}

Eigen::Affine3f yaw(float angle) {
  return Eigen::Affine3f(Eigen::AngleAxisf(angle, V3::UnitZ()));
}

pcl::PolygonMesh yawedAbout(const pcl::PolygonMesh& mesh, const V3& c, float angle) {
  return prim::transform(mesh, Eigen::Translation3f(c) * yaw(angle) * Eigen::Translation3f(-c));
}

pcl::PolygonMesh scaledAbout(const pcl::PolygonMesh& mesh, const V3& c, float s) {
  auto cloud = verticesOf(mesh);
  for (auto& p : cloud)
    p.getVector3fMap() = c + s * (p.getVector3fMap() - c);
  pcl::PolygonMesh out;
  out.header = mesh.header;
  pcl::toPCLPointCloud2(cloud, out.cloud);
  out.polygons = mesh.polygons;
  return out;
}

pcl::PolygonMesh restAt(const pcl::PolygonMesh& mesh, float z) {
  return translated(mesh, V3(0, 0, z - bounds(mesh).min().z()));
}

pcl::PolygonMesh centredOnAxis(const pcl::PolygonMesh& mesh) {
  const V3 c = bounds(mesh).center();
  return translated(mesh, V3(-c.x(), -c.y(), 0));
}

pcl::PolygonMesh withHeight(const pcl::PolygonMesh& mesh, float h) {
  const Eigen::AlignedBox3f bb = bounds(mesh);
  const V3 base(bb.center().x(), bb.center().y(), bb.min().z());
  return scaledAbout(mesh, base, h / std::max(1e-6f, bb.sizes().z()));
}

} // namespace pair_generator
} // namespace ibs
} // namespace pcl
