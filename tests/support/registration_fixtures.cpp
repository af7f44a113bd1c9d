#include "registration_fixtures.h"

#include <pcl/ibs/filters/mesh_sampling.h>
#include <pcl/io/vtk_lib_io.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace pcl_ibs_test {

const pcl::PolygonMesh& bunnyMesh() {
  static const pcl::PolygonMesh mesh = [] {
    pcl::PolygonMesh m;
    // (test_paths.h needs the test executables' definitions; the data root is the support's too)
    const std::string path = std::string(PCL_IBS_DATA_DIR) + "/meshes/classic/stanford-bunny.obj";
    if (pcl::io::loadPolygonFile(path, m) == 0 || m.polygons.empty())
      throw std::runtime_error("cannot load " + path);
    return m;
  }();
  return mesh;
}

pcl::PointCloud<pcl::PointNormal> sampleWithNormals(const pcl::PolygonMesh& mesh, std::size_t n,
                                                    unsigned seed) {
  pcl::ibs::MeshSampling sampling;
  sampling.setInputMesh(pcl::make_shared<pcl::PolygonMesh>(mesh));
  sampling.setTargetSamples(n);
  sampling.setSeed(seed);
  pcl::PointCloud<pcl::PointXYZ> points;
  std::vector<std::uint32_t> polygon;
  if (!sampling.filter(points, polygon))
    throw std::runtime_error("mesh sampling failed");
  pcl::PointCloud<pcl::PointXYZ> vertices;
  pcl::fromPCLPointCloud2(mesh.cloud, vertices);
  pcl::PointCloud<pcl::PointNormal> out;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const auto& v = mesh.polygons[polygon[i]].vertices;
    const Eigen::Vector3f a = vertices[v[0]].getVector3fMap(), b = vertices[v[1]].getVector3fMap(),
                          c = vertices[v[2]].getVector3fMap();
    pcl::PointNormal p;
    p.getVector3fMap() = points[i].getVector3fMap();
    p.getNormalVector3fMap() = (b - a).cross(c - a).normalized();
    out.push_back(p);
  }
  return out;
}

float diameterOf(const pcl::PointCloud<pcl::PointNormal>& cloud) {
  Eigen::AlignedBox3f box;
  for (const auto& p : cloud)
    box.extend(p.getVector3fMap());
  return box.diagonal().norm();
}

Eigen::Matrix4f randomSimilarity(std::mt19937& rng, float min_scale, float max_scale,
                                 float max_translation) {
  std::normal_distribution<float> gauss;
  const Eigen::Quaternionf q =
      Eigen::Quaternionf(gauss(rng), gauss(rng), gauss(rng), gauss(rng)).normalized();
  std::uniform_real_distribution<float> log_scale(std::log(min_scale), std::log(max_scale));
  std::uniform_real_distribution<float> shift(-max_translation, max_translation);
  Eigen::Matrix4f t = Eigen::Matrix4f::Identity();
  t.topLeftCorner<3, 3>() = std::exp(log_scale(rng)) * q.toRotationMatrix();
  t.topRightCorner<3, 1>() = Eigen::Vector3f(shift(rng), shift(rng), shift(rng));
  return t;
}

std::vector<bool> belowRandomPlane(const pcl::PointCloud<pcl::PointNormal>& cloud, float fraction,
                                   std::mt19937& rng) {
  std::normal_distribution<float> gauss;
  const Eigen::Vector3f normal = Eigen::Vector3f(gauss(rng), gauss(rng), gauss(rng)).normalized();
  std::vector<float> heights;
  for (const auto& p : cloud)
    heights.push_back(normal.dot(p.getVector3fMap()));
  std::vector<float> sorted = heights;
  const auto at = static_cast<std::size_t>(fraction * (sorted.size() - 1));
  std::nth_element(sorted.begin(), sorted.begin() + at, sorted.end());
  std::vector<bool> below(cloud.size());
  for (std::size_t i = 0; i < cloud.size(); ++i)
    below[i] = heights[i] <= sorted[at];
  return below;
}

double placementRms(const pcl::PointCloud<pcl::PointXYZ>& cloud, std::size_t n,
                    const Eigen::Matrix4f& found, const Eigen::Matrix4f& truth) {
  double sum = 0.;
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector4f p = cloud[i].getVector4fMap();
    sum += (found * p - truth * p).head<3>().squaredNorm();
  }
  return n ? std::sqrt(sum / n) : 0.;
}

double scaleOf(const Eigen::Matrix4f& t) {
  return std::cbrt(std::abs(t.topLeftCorner<3, 3>().determinant()));
}

double rotationErrorDeg(const Eigen::Matrix4f& a, const Eigen::Matrix4f& b) {
  const Eigen::Matrix3d ra = a.topLeftCorner<3, 3>().cast<double>() / scaleOf(a);
  const Eigen::Matrix3d rb = b.topLeftCorner<3, 3>().cast<double>() / scaleOf(b);
  return Eigen::AngleAxisd(ra.transpose() * rb).angle() * 180.0 / M_PI;
}

} // namespace pcl_ibs_test
