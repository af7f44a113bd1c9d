#include <pcl/ibs/analysis/relation_extraction.h>

#include <pcl/ibs/filters/ibs_importance_sampling.h>
#include <pcl/ibs/interaction_bisector_surface.h>

#include <pcl/ibs/scene_io.h>

#include <algorithm>
#include <sstream>
#include <stdexcept>

namespace pcl {
namespace ibs {

std::string parametersKey(const PairDescriptionParameters& p) {
  std::ostringstream s;
  s.precision(9);
  s << "samples=" << p.sampling.samples_per_object
    << " oversampling=" << p.sampling.reference_oversampling
    << " keep_all=" << p.sampling.keep_all_points << " seed=" << p.sampling.seed
    << " rounds=" << p.max_refinement_rounds << " sphere=" << p.bounding_sphere_scale
    << " ibs_samples=" << p.relation.ibs_samples << " ibs_seed=" << p.relation.seed;
  return s.str();
}

pcl::PointCloud<pcl::PointXYZ>::Ptr pointsWithLabel(const pcl::PointCloud<pcl::PointXYZL>& samples,
                                                    std::uint32_t label) {
  auto out = std::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
  for (const auto& p : samples)
    if (p.label == label)
      out->push_back(pcl::PointXYZ(p.x, p.y, p.z));
  return out;
}

RelationDescriptor describeRelation(const std::shared_ptr<const IBSMesh>& ibs,
                                    const pcl::PointCloud<pcl::PointXYZL>::ConstPtr& samples,
                                    std::uint32_t reference, std::uint32_t other,
                                    const Eigen::Vector3f& up, const RelationParameters& params,
                                    pcl::PointCloud<IBSSample>* importance_samples) {
  const std::string pair = "(" + std::to_string(reference) + ", " + std::to_string(other) + ")";
  if (!ibs || !samples || ibs->polygonsOfPair(reference, other).empty())
    throw std::runtime_error("objects " + pair + " share no IBS");
  IBSImportanceSampling sampler;
  sampler.setInputIBS(ibs);
  sampler.setInputSamples(samples);
  sampler.setReferenceObject(reference);
  sampler.setOtherObject(other);
  sampler.setTargetSamples(params.ibs_samples);
  sampler.setSeed(params.seed);
  auto cloud = std::make_shared<pcl::PointCloud<IBSSample>>();
  if (!sampler.filter(*cloud))
    throw std::runtime_error("importance sampling of IBS" + pair +
                             " failed (no polygon with weight)");

  RelationDescriptorEstimation estimation;
  estimation.setInputCloud(cloud);
  estimation.setIBS(ibs);
  estimation.setObjects(pointsWithLabel(*samples, reference), pointsWithLabel(*samples, other));
  estimation.setLabels(reference, other);
  estimation.setUpAxis(up);
  estimation.shapeEstimator().setNumberOfThreads(params.shape_threads);
  RelationDescriptor d;
  if (!estimation.compute(d))
    throw std::runtime_error("the descriptors of IBS" + pair +
                             " could not be computed: " + estimation.getFailureReason());
  if (importance_samples)
    *importance_samples = *cloud;
  return d;
}

Scene isolatePair(const Scene& scene, std::uint32_t a, std::uint32_t b) {
  Scene pair;
  pair.up = scene.up;
  pair.unit = scene.unit;
  pair.source = scene.source;
  // In the scene's order, whichever is the reference: (a, b) and (b, a) get the same IBS.
  for (const auto& o : scene.objects)
    if (o.label == a || o.label == b)
      pair.objects.push_back(o);
  for (std::uint32_t label : {a, b})
    if (std::none_of(pair.objects.begin(), pair.objects.end(),
                     [&](const SceneObject& o) { return o.label == label; }))
      throw SceneError("'" + scene.source + "': no object with label " + std::to_string(label));
  if (a == b)
    throw SceneError("'" + scene.source + "': a pair needs two objects, not label " +
                     std::to_string(a) + " twice");
  return pair;
}

namespace {

struct PairIBS {
  std::shared_ptr<const IBSMesh> ibs;
  pcl::PointCloud<pcl::PointXYZL>::ConstPtr samples;
};

/** The IBS of objects a and b alone, and the samples it was computed from. */
PairIBS isolatedIBS(const Scene& scene, std::uint32_t a, std::uint32_t b,
                    const PairDescriptionParameters& params) {
  const SceneSamples sampled = sampleScene(isolatePair(scene, a, b), params.sampling);
  InteractionBisectorSurface<pcl::PointXYZL> ibs;
  ibs.setInputCloud(sampled.samples);
  ibs.setReferenceCloud(sampled.reference);
  ibs.setObjectSurfaces(sampled.surfaces);
  ibs.setMaxRefinementRounds(params.max_refinement_rounds);
  ibs.setBoundingSphereScale(params.bounding_sphere_scale);
  pcl::PointCloud<pcl::PointXYZL> vertices; // the IBSMesh is what is used; this overload skips
  std::vector<pcl::Vertices> polygons;      // the PCLPointCloud2 conversion
  ibs.reconstruct(vertices, polygons);
  if (ibs.getIBS().empty())
    throw std::runtime_error("the IBS is empty (Qhull failed, or no two objects face each other)");
  return {std::make_shared<const IBSMesh>(ibs.getIBS()), ibs.getSamples()};
}

} // namespace

RelationDescriptor describeScenePair(const Scene& scene, std::uint32_t reference,
                                     std::uint32_t other, const PairDescriptionParameters& params) {
  const PairIBS pair = isolatedIBS(scene, reference, other, params);
  return describeRelation(pair.ibs, pair.samples, reference, other, scene.up.normalized(),
                          params.relation);
}

std::pair<RelationDescriptor, RelationDescriptor>
describeScenePairBothWays(const Scene& scene, std::uint32_t a, std::uint32_t b,
                          const PairDescriptionParameters& params) {
  const PairIBS pair = isolatedIBS(scene, a, b, params);
  const Eigen::Vector3f up = scene.up.normalized();
  return {describeRelation(pair.ibs, pair.samples, a, b, up, params.relation),
          describeRelation(pair.ibs, pair.samples, b, a, up, params.relation)};
}

} // namespace ibs
} // namespace pcl
