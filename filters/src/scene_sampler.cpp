#include <pcl/ibs/filters/cloud_thinning.h>
#include <pcl/ibs/filters/mesh_sampling.h>
#include <pcl/ibs/filters/scene_sampler.h>
#include <pcl/ibs/scene_io.h>

namespace pcl {
namespace ibs {
namespace {

pcl::PointCloud<pcl::PointXYZ> sampleMesh(const SceneObject& object, std::size_t n, unsigned seed) {
  MeshSampling sampler;
  sampler.setInputMesh(object.mesh);
  sampler.setTargetSamples(n);
  sampler.setSeed(seed);
  pcl::PointCloud<pcl::PointXYZ> out;
  if (!sampler.filter(out) || out.empty())
    throw SceneError("object '" + object.name + "': its mesh gives no samples (empty mesh?)");
  return out;
}

} // namespace

void appendLabelled(const pcl::PointCloud<pcl::PointXYZ>& points, std::uint32_t label,
                    pcl::PointCloud<pcl::PointXYZL>& out) {
  out.reserve(out.size() + points.size());
  for (const auto& p : points) {
    pcl::PointXYZL q;
    q.x = p.x;
    q.y = p.y;
    q.z = p.z;
    q.label = label;
    out.push_back(q);
  }
}

SceneSamples sampleScene(const Scene& scene, const SceneSamplingParameters& params) {
  if (params.samples_per_object == 0)
    throw SceneError("samples per object must be at least 1");
  SceneSamples out;
  for (std::size_t k = 0; k < scene.objects.size(); ++k) {
    const SceneObject& object = scene.objects[k];
    // Each object draws from its own seed so adding an object does not reshuffle the others.
    const unsigned seed = params.seed * 7919u + static_cast<unsigned>(k);
    pcl::PointCloud<pcl::PointXYZ> samples, reference;
    if (object.mesh) {
      samples = sampleMesh(object, params.samples_per_object, seed);
      const auto dense = static_cast<std::size_t>(static_cast<float>(params.samples_per_object) *
                                                  params.reference_oversampling);
      if (dense > samples.size())
        reference = sampleMesh(object, dense, seed + 1000003u);
    } else if (object.cloud && !object.cloud->empty()) {
      if (params.keep_all_points) {
        samples = *object.cloud;
      } else {
        CloudThinning<pcl::PointXYZ> thinning;
        thinning.setInputCloud(object.cloud);
        thinning.setTargetSamples(params.samples_per_object);
        thinning.filter(samples);
        if (samples.empty())
          throw SceneError("object '" + object.name + "': its cloud has no finite point");
        if (samples.size() < object.cloud->size())
          reference = *object.cloud;
      }
    } else {
      throw SceneError("object '" + object.name + "' has neither a mesh nor points");
    }
    out.surfaces[object.label] = object.mesh ? ObjectSurface::fromMesh(*object.mesh)
                                             : ObjectSurface::fromPoints(*object.cloud);
    appendLabelled(samples, object.label, *out.samples);
    appendLabelled(reference, object.label, *out.reference);
    out.samples_per_label.push_back(samples.size());
  }
  return out;
}

} // namespace ibs
} // namespace pcl
