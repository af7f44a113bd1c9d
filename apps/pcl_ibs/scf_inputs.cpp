#include "scf_inputs.h"

#include <pcl/ibs/filters/open_space_sampling.h>
#include <pcl/ibs/scene_io.h>

#include <pcl/PCLPointCloud2.h>
#include <pcl/common/point_tests.h>
#include <pcl/conversions.h>
#include <pcl/io/pcd_io.h>

#include <filesystem>

namespace pcl_ibs_cli {

pcl::ibs::Scene loadObjects(const std::string& path, const SceneRun& options) {
  pcl::ibs::Scene scene;
  if (pcl::ibs::isMeshFile(path)) {
    pcl::ibs::SceneObject o;
    o.name = std::filesystem::path(path).stem().string();
    o.label = 1;
    o.mesh = pcl::ibs::loadMesh(path);
    scene.objects.push_back(std::move(o));
    scene.source = path;
    return scene;
  }
  pcl::ibs::SceneLoadOptions load;
  load.label_scheme =
      options.label_scheme == "mosd" ? pcl::ibs::LabelScheme::MOSD : pcl::ibs::LabelScheme::AsIs;
  scene = pcl::ibs::loadScene(path, load);
  if (scene.unlabelled) {
    pcl::ibs::SceneObject o;
    o.name = std::filesystem::path(path).stem().string();
    o.label = 1;
    o.cloud = scene.unlabelled;
    scene.objects.push_back(std::move(o));
    scene.unlabelled.reset();
  }
  return scene;
}

pcl::ibs::ShapeCoverage::Points loadQueryPoints(const std::string& path) {
  pcl::PCLPointCloud2 raw;
  if (!std::filesystem::is_regular_file(path) || pcl::io::loadPCDFile(path, raw) < 0)
    throw pcl::ibs::SceneError("'" + path + "': cannot read the query points (a .pcd file)");
  for (const char* axis : {"x", "y", "z"})
    if (pcl::getFieldIndex(raw, axis) < 0)
      throw pcl::ibs::SceneError("'" + path + "': the query points have no '" + axis + "' field");
  pcl::PointCloud<pcl::PointXYZ> cloud;
  pcl::fromPCLPointCloud2(raw, cloud);
  if (cloud.empty())
    throw pcl::ibs::SceneError("'" + path + "': no query point");
  pcl::ibs::ShapeCoverage::Points points;
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    if (!pcl::isFinite(cloud[i]))
      throw pcl::ibs::SceneError("'" + path + "': query point " + std::to_string(i) +
                                 " is not finite");
    points.push_back(cloud[i].getVector3fMap());
  }
  return points;
}

namespace {

/** N blue-noise points in the open space around the scene's objects (OpenSpaceSampling's
 * defaults); SceneError with its reason if it cannot. */
pcl::ibs::ShapeCoverage::Points openSpacePoints(const pcl::ibs::Scene& scene, std::size_t n,
                                                unsigned seed) {
  pcl::ibs::OpenSpaceSampling sampling;
  for (const auto& o : scene.objects)
    if (o.mesh)
      sampling.addInputMesh(o.mesh);
    else
      sampling.addInputCloud(o.cloud);
  sampling.setTargetSamples(n);
  sampling.setSeed(seed);
  pcl::PointCloud<pcl::PointXYZ> cloud;
  if (!sampling.filter(cloud))
    throw pcl::ibs::SceneError("open-space sampling: " + sampling.getLastError());
  pcl::ibs::ShapeCoverage::Points points;
  for (const auto& p : cloud)
    points.push_back(p.getVector3fMap());
  return points;
}

} // namespace

void checkQueryPointOptions(const Options& opt) {
  if (opt.has("points") == opt.has("open-space"))
    throw UsageError("give the query points: --points P.pcd or --open-space N");
  if (opt.has("open-space") &&
      opt.getCount("open-space", 0, pcl::ibs::OpenSpaceSampling::kMaxSamples) == 0)
    throw UsageError("--open-space must be at least 1");
  opt.getCount("seed", 0, 0xffffffffUL);
}

pcl::ibs::ShapeCoverage::Points queryPoints(const Options& opt, const pcl::ibs::Scene& scene) {
  if (opt.has("points"))
    return loadQueryPoints(opt.get("points"));
  return openSpacePoints(scene, opt.getCount("open-space", 0),
                         static_cast<unsigned>(opt.getCount("seed", 0, 0xffffffffUL)));
}

std::vector<pcl::ibs::RayCaster::ConstPtr> rayCasters(const pcl::ibs::Scene& scene,
                                                      std::size_t& bytes) {
  std::vector<pcl::ibs::RayCaster::ConstPtr> casters;
  bytes = 0;
  for (const auto& o : scene.objects) {
    auto caster = std::make_shared<pcl::ibs::RayCaster>();
    if (!(o.mesh ? caster->setMesh(*o.mesh) : caster->setPoints(*o.cloud)))
      throw pcl::ibs::SceneError("object '" + o.name + "': " + caster->getLastError());
    bytes += caster->getMemoryBytes();
    casters.push_back(caster);
  }
  return casters;
}

} // namespace pcl_ibs_cli
