#include <pcl/ibs/analysis/scf_inputs.h>

#include <pcl/ibs/filters/open_space_sampling.h>

#include <pcl/PCLPointCloud2.h>
#include <pcl/common/point_tests.h>
#include <pcl/conversions.h>
#include <pcl/io/pcd_io.h>

#include <filesystem>

namespace pcl {
namespace ibs {

Scene loadObjectScene(const std::string& path, const SceneLoadOptions& load) {
  Scene scene;
  if (isMeshFile(path)) {
    SceneObject o;
    o.name = std::filesystem::path(path).stem().string();
    o.label = 1;
    o.mesh = loadMesh(path);
    scene.objects.push_back(std::move(o));
    scene.source = path;
    return scene;
  }
  scene = loadScene(path, load);
  if (scene.unlabelled) {
    SceneObject o;
    o.name = std::filesystem::path(path).stem().string();
    o.label = 1;
    o.cloud = std::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
    for (const auto& p : *scene.unlabelled) // an organized scan's NaN pixels are no points
      if (pcl::isFinite(p))
        o.cloud->push_back(p);
    scene.objects.push_back(std::move(o));
    scene.unlabelled.reset();
  }
  return scene;
}

ShapeCoverage::Points loadQueryPoints(const std::string& path) {
  pcl::PCLPointCloud2 raw;
  if (!std::filesystem::is_regular_file(path) || pcl::io::loadPCDFile(path, raw) < 0)
    throw SceneError("'" + path + "': cannot read the query points (a .pcd file)");
  for (const char* axis : {"x", "y", "z"})
    if (pcl::getFieldIndex(raw, axis) < 0)
      throw SceneError("'" + path + "': the query points have no '" + axis + "' field");
  pcl::PointCloud<pcl::PointXYZ> cloud;
  pcl::fromPCLPointCloud2(raw, cloud);
  if (cloud.empty())
    throw SceneError("'" + path + "': no query point");
  ShapeCoverage::Points points;
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    if (!pcl::isFinite(cloud[i]))
      throw SceneError("'" + path + "': query point " + std::to_string(i) + " is not finite");
    points.push_back(cloud[i].getVector3fMap());
  }
  return points;
}

ShapeCoverage::Points openSpaceQueryPoints(const Scene& scene, std::size_t count, unsigned seed) {
  OpenSpaceSampling sampling;
  for (const auto& o : scene.objects)
    if (o.mesh)
      sampling.addInputMesh(o.mesh);
    else
      sampling.addInputCloud(o.cloud);
  sampling.setTargetSamples(count);
  sampling.setSeed(seed);
  pcl::PointCloud<pcl::PointXYZ> cloud;
  if (!sampling.filter(cloud))
    throw SceneError("open-space sampling: " + sampling.getLastError());
  ShapeCoverage::Points points;
  for (const auto& p : cloud)
    points.push_back(p.getVector3fMap());
  return points;
}

std::vector<RayCaster::ConstPtr> objectRayCasters(const Scene& scene, std::size_t& bytes) {
  std::vector<RayCaster::ConstPtr> casters;
  bytes = 0;
  for (const auto& o : scene.objects) {
    auto caster = std::make_shared<RayCaster>();
    if (!(o.mesh ? caster->setMesh(*o.mesh) : caster->setPoints(*o.cloud)))
      throw SceneError("object '" + o.name + "': " + caster->getLastError());
    bytes += caster->getMemoryBytes();
    casters.push_back(caster);
  }
  return casters;
}

} // namespace ibs
} // namespace pcl
