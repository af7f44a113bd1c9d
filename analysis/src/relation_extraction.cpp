#include <pcl/ibs/analysis/relation_extraction.h>

#include <pcl/ibs/features/ibs_histograms.h>
#include <pcl/ibs/features/ibs_layout.h>
#include <pcl/ibs/filters/ibs_importance_sampling.h>
#include <pcl/ibs/scene_io.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <type_traits>

namespace pcl {
namespace ibs {

namespace {

std::string number(double v) {
  std::ostringstream s;
  s.precision(9);
  s << v;
  return s.str();
}

/** The sampler of IBS(reference, other) with `n` samples and the relation's seed; the weights
 * are 3.4.2's unless the caller changes them. */
IBSImportanceSampling pairSampler(const std::shared_ptr<const IBSMesh>& ibs,
                                  const pcl::PointCloud<pcl::PointXYZL>::ConstPtr& samples,
                                  std::uint32_t reference, std::uint32_t other, std::size_t n,
                                  unsigned seed) {
  IBSImportanceSampling sampler;
  sampler.setInputIBS(ibs);
  sampler.setInputSamples(samples);
  sampler.setReferenceObject(reference);
  sampler.setOtherObject(other);
  sampler.setTargetSamples(n);
  sampler.setSeed(seed);
  return sampler;
}

/** The layout part of IBS(reference, other) (RelationParameters::layout_samples), its distance
 * range the distance histogram's. */
std::vector<float> layoutPart(const std::shared_ptr<const IBSMesh>& ibs,
                              const pcl::PointCloud<pcl::PointXYZL>::ConstPtr& samples,
                              const pcl::PointCloud<pcl::PointXYZ>& reference_points,
                              std::uint32_t reference, std::uint32_t other,
                              const Eigen::Vector3f& up, const RelationParameters& params,
                              float range, const std::string& pair) {
  IBSImportanceSampling sampler =
      pairSampler(ibs, samples, reference, other, params.layout_samples, params.seed);
  sampler.setExponent(1.f); // linear: the far parts count, those beyond D (the clip) do not
  sampler.setMaxAngle(90.f);
  pcl::PointCloud<IBSSample> cloud;
  if (!sampler.filter(cloud))
    throw std::runtime_error("layout sampling of IBS" + pair + " failed");
  float low = std::numeric_limits<float>::max(), high = std::numeric_limits<float>::lowest();
  for (const auto& p : reference_points) {
    low = std::min(low, p.getVector3fMap().dot(up));
    high = std::max(high, p.getVector3fMap().dot(up));
  }
  std::vector<float> layout;
  if (!ibsLayoutHistogram(cloud, up, low, high, range, layout))
    throw std::runtime_error("the layout part of IBS" + pair + " could not be computed");
  return layout;
}

} // namespace

std::map<std::string, std::string> toKeyValues(const PairDescriptionParameters& p) {
  // The first five names are those model files have carried from the start.
  std::map<std::string, std::string> kv{
      {"samples_per_object", number(p.sampling.samples_per_object)},
      {"ibs_samples", number(p.relation.ibs_samples)},
      {"refinement_rounds", number(p.ibs.max_refinement_rounds)},
      {"sphere_scale", number(p.ibs.bounding_sphere_scale)},
      {"seed", number(p.sampling.seed)},
      {"ibs_seed", number(p.relation.seed)},
      {"reference_oversampling", number(p.sampling.reference_oversampling)},
      {"keep_all_points", number(p.sampling.keep_all_points)},
      {"sphere_samples", number(p.ibs.bounding_sphere_samples)},
      {"contact_distance", number(p.ibs.contact_distance)},
      {"relative_tolerance", number(p.ibs.relative_tolerance)},
      {"max_added_ratio", number(p.ibs.max_added_ratio)},
      {"reference_rounds", number(p.ibs.reference_rounds)}};
  // Written only when set, so the keys (and caches) of descriptors made without it stay valid.
  if (p.relation.distance_from_reference)
    kv["distance_from_reference"] = "1";
  if (p.relation.layout_samples > 0)
    kv["layout_samples"] = number(p.relation.layout_samples);
  if (p.relation.importance_from_reference)
    kv["importance_from_reference"] = "1";
  if (p.relation.betti_hole_rim_ratio > 0.f)
    kv["betti_hole_rim_ratio"] = number(p.relation.betti_hole_rim_ratio);
  if (p.ibs.contact_length > 0.f)
    kv["contact_length"] = number(p.ibs.contact_length);
  // The Voronoi engine: every key and model file written before CGAL became the default was made
  // on Qhull and names no engine, so only another engine is named. A refined IBS on another
  // engine has other samples (docs/speed.md), so its descriptors are another draw: a cache or a
  // model of one engine must not be taken for the other's.
  if (p.ibs.engine != VoronoiEngine::Qhull)
    kv["engine"] = voronoiEngineName(p.ibs.engine);
  return kv;
}

PairDescriptionParameters descriptionFromKeyValues(const std::map<std::string, std::string>& kv) {
  PairDescriptionParameters p;
  auto read = [&](const char* key, auto& field) {
    const auto it = kv.find(key);
    if (it == kv.end())
      return false;
    char* end = nullptr;
    const double v = std::strtod(it->second.c_str(), &end);
    if (it->second.empty() || *end != '\0' || !std::isfinite(v) || v < 0)
      throw std::runtime_error(std::string("descriptor parameter '") + key +
                               "' is not a non-negative number ('" + it->second + "')");
    field = static_cast<std::decay_t<decltype(field)>>(v);
    return true;
  };
  read("samples_per_object", p.sampling.samples_per_object);
  read("ibs_samples", p.relation.ibs_samples);
  read("refinement_rounds", p.ibs.max_refinement_rounds);
  read("sphere_scale", p.ibs.bounding_sphere_scale);
  read("seed", p.sampling.seed);
  // Older model files have one seed for both samplings.
  if (!read("ibs_seed", p.relation.seed))
    p.relation.seed = p.sampling.seed;
  read("reference_oversampling", p.sampling.reference_oversampling);
  read("keep_all_points", p.sampling.keep_all_points);
  read("sphere_samples", p.ibs.bounding_sphere_samples);
  read("contact_distance", p.ibs.contact_distance);
  read("relative_tolerance", p.ibs.relative_tolerance);
  read("max_added_ratio", p.ibs.max_added_ratio);
  read("reference_rounds", p.ibs.reference_rounds);
  read("distance_from_reference", p.relation.distance_from_reference);
  read("layout_samples", p.relation.layout_samples);
  read("importance_from_reference", p.relation.importance_from_reference);
  read("betti_hole_rim_ratio", p.relation.betti_hole_rim_ratio);
  read("contact_length", p.ibs.contact_length);
  // A key without an engine was made on Qhull (toKeyValues): a model trained so describes the
  // pairs it classifies on Qhull too, whatever the program's default.
  const auto engine = kv.find("engine");
  if (engine == kv.end() || engine->second == voronoiEngineName(VoronoiEngine::Qhull))
    p.ibs.engine = VoronoiEngine::Qhull;
  else if (engine->second == voronoiEngineName(VoronoiEngine::CGAL))
    p.ibs.engine = VoronoiEngine::CGAL;
  else
    throw std::runtime_error("descriptor parameter 'engine' is not 'qhull' or 'cgal' ('" +
                             engine->second + "')");
  return p;
}

std::string parametersKey(const PairDescriptionParameters& p) {
  std::string key;
  for (const auto& [name, value] : toKeyValues(p))
    key += (key.empty() ? "" : " ") + name + "=" + value;
  return key;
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
  IBSImportanceSampling sampler =
      pairSampler(ibs, samples, reference, other, params.ibs_samples, params.seed);
  const auto reference_points = pointsWithLabel(*samples, reference);
  if (params.importance_from_reference)
    sampler.setSceneDiagonal(boundingBoxDiagonal(*reference_points, *reference_points));
  auto cloud = std::make_shared<pcl::PointCloud<IBSSample>>();
  if (!sampler.filter(*cloud))
    throw std::runtime_error("importance sampling of IBS" + pair +
                             " failed (no polygon with weight)");

  RelationDescriptorEstimation estimation;
  estimation.setInputCloud(cloud);
  estimation.setIBS(ibs);
  estimation.setObjects(reference_points, pointsWithLabel(*samples, other));
  estimation.setHoleRimRatio(params.betti_hole_rim_ratio);
  if (params.distance_from_reference)
    estimation.setDiagonal(boundingBoxDiagonal(*reference_points, *reference_points));
  estimation.setLabels(reference, other);
  estimation.setUpAxis(up);
  estimation.shapeEstimator().setNumberOfThreads(params.shape_threads);
  RelationDescriptor d;
  if (!estimation.compute(d))
    throw std::runtime_error("the descriptors of IBS" + pair +
                             " could not be computed: " + estimation.getFailureReason());
  if (params.layout_samples > 0)
    d.layout = layoutPart(ibs, samples, *reference_points, reference, other, up, params,
                          estimation.distanceEstimator().getMaxDistance(), pair);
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
  const SceneIBS pair = computeSceneIBS(isolatePair(scene, a, b), params.sceneIBS());
  return {std::make_shared<const IBSMesh>(pair.surface->getIBS()), pair.surface->getSamples()};
}

} // namespace

RelationDescriptor describeScenePair(const Scene& scene, std::uint32_t reference,
                                     std::uint32_t other, const PairDescriptionParameters& params,
                                     pcl::PointCloud<IBSSample>* importance_samples) {
  const PairIBS pair = isolatedIBS(scene, reference, other, params);
  return describeRelation(pair.ibs, pair.samples, reference, other, scene.up.normalized(),
                          params.relation, importance_samples);
}

std::pair<RelationDescriptor, RelationDescriptor> describeScenePairBothWays(
    const Scene& scene, std::uint32_t a, std::uint32_t b, const PairDescriptionParameters& params,
    pcl::PointCloud<IBSSample>* samples_ab, pcl::PointCloud<IBSSample>* samples_ba) {
  const PairIBS pair = isolatedIBS(scene, a, b, params);
  const Eigen::Vector3f up = scene.up.normalized();
  return {describeRelation(pair.ibs, pair.samples, a, b, up, params.relation, samples_ab),
          describeRelation(pair.ibs, pair.samples, b, a, up, params.relation, samples_ba)};
}

} // namespace ibs
} // namespace pcl
