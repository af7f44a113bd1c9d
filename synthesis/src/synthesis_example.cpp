#include <pcl/common/common.h>
#include <pcl/ibs/analysis/relation_extraction.h>
#include <pcl/ibs/analysis/scene_ibs.h>
#include <pcl/ibs/filters/ibs_importance_sampling.h>
#include <pcl/ibs/filters/mesh_sampling.h>
#include <pcl/ibs/parallel_for.h>
#include <pcl/ibs/progress.h>
#include <pcl/ibs/scene_io.h>
#include <pcl/ibs/synthesis/mesh_heights.h>
#include <pcl/ibs/synthesis/point_signatures.h>
#include <pcl/ibs/synthesis/synthesis_example.h>

#include <algorithm>
#include <chrono>
#include <limits>
#include <stdexcept>

namespace pcl {
namespace ibs {
namespace {

float diagonalOf(const pcl::PolygonMesh& mesh) {
  pcl::PointCloud<pcl::PointXYZ> vertices;
  pcl::fromPCLPointCloud2(mesh.cloud, vertices);
  pcl::PointXYZ lo, hi;
  pcl::getMinMax3D(vertices, lo, hi);
  return (hi.getVector3fMap() - lo.getVector3fMap()).norm();
}

/** Closest distance between two objects: samples of each against the other's surface. */
float gapBetween(const ExampleObject& a, const ExampleObject& b, unsigned seed) {
  float gap = std::numeric_limits<float>::infinity();
  for (const auto* pair : {&a, &b}) {
    const ExampleObject& from = *pair;
    const ExampleObject& to = pair == &a ? b : a;
    MeshSampling sampling;
    sampling.setInputMesh(from.mesh);
    sampling.setTargetSamples(2000);
    sampling.setSeed(seed);
    pcl::PointCloud<pcl::PointXYZ> samples;
    if (!sampling.filter(samples))
      continue;
    for (const auto& p : samples) {
      const SurfacePoint nearest = to.surface->nearest(p.getVector3fMap(), gap);
      if (nearest.found)
        gap = std::min(gap, nearest.distance);
    }
  }
  return gap;
}

/** The object `objects[i]` rests on: the one whose surface is within floor_tolerance of the
 * most of its bottom vertices (within floor_tolerance of its lowest), if that is most of them;
 * else -1. */
int supportOf(const SynthesisExample& example, std::size_t i, const Eigen::Vector3f& up,
              const SynthesisParameters& params) {
  const ExampleObject& top = example.objects[i];
  pcl::PointCloud<pcl::PointXYZ> vertices;
  pcl::fromPCLPointCloud2(top.mesh->cloud, vertices);
  std::vector<Eigen::Vector3f> bottom;
  for (const auto& v : vertices)
    if (up.dot(v.getVector3fMap()) <= top.lowest + params.floor_tolerance)
      bottom.push_back(v.getVector3fMap());
  int best = -1;
  std::size_t best_count = bottom.size() / 2; // more than half
  for (std::size_t j = 0; j < example.objects.size(); ++j) {
    if (j == i)
      continue;
    std::size_t count = 0;
    for (const auto& b : bottom)
      count += example.objects[j].surface->nearest(b, params.floor_tolerance).found;
    if (count > best_count) {
      best_count = count;
      best = static_cast<int>(j);
    }
  }
  return best;
}

/** Appends the importance samples of `side`'s side of IBS(side, other). */
void addFeaturePoints(const InteractionBisectorSurface<pcl::PointXYZL>& surface,
                      ExampleObject& side, std::uint32_t other, const SynthesisParameters& params) {
  IBSImportanceSampling sampler;
  sampler.setInputIBS(surface.getIBS());
  sampler.setInputSamples(surface.getSamples());
  sampler.setReferenceObject(side.label);
  sampler.setOtherObject(other);
  sampler.setTargetSamples(params.feature_points);
  sampler.setSeed(params.seed);
  pcl::PointCloud<IBSSample> samples;
  if (!sampler.filter(samples) || samples.empty())
    throw std::runtime_error("importance sampling of " + side.name +
                             "'s side of its IBS with label " + std::to_string(other) +
                             " failed (no polygon with weight)");
  for (const auto& s : samples) {
    side.feature_points->push_back(pcl::PointXYZ(s.x, s.y, s.z));
    side.partners.push_back(other);
  }
}

/** d_original and the SCF of the feature points; points without a usable SCF are dropped. */
void describeFeaturePoints(ExampleObject& side, const Eigen::Vector3f& up,
                           const SynthesisParameters& params, double& scf_ms) {
  auto caster = std::make_shared<RayCaster>();
  if (!caster->setMesh(*side.mesh))
    throw std::runtime_error("object '" + side.name + "': " + caster->getLastError());
  const PointSignatures scf = signaturesAround(caster, *side.feature_points, up, params.scf);
  scf_ms += scf.ms;
  std::vector<float> distances(side.feature_points->size());
  parallelFor(distances.size(), params.threads, [&](std::size_t i) {
    distances[i] = side.surface->nearest((*side.feature_points)[i].getVector3fMap()).distance;
  });
  auto points = std::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
  std::vector<std::uint32_t> partners;
  for (std::size_t i = 0; i < distances.size(); ++i) {
    if (!scf.valid[i] || !(distances[i] > 0.f))
      continue;
    points->push_back((*side.feature_points)[i]);
    side.signatures->push_back((*scf.signatures)[i]);
    side.distances.push_back(distances[i]);
    partners.push_back(side.partners[i]);
  }
  side.feature_points = points;
  side.partners = std::move(partners);
  if (side.feature_points->size() < 3)
    throw std::runtime_error("object '" + side.name +
                             "': fewer than 3 IBS feature points see it (all on its surface?)");
}

} // namespace

int SynthesisExample::find(const std::string& name) const {
  for (std::size_t i = 0; i < objects.size(); ++i)
    if (objects[i].name == name)
      return static_cast<int>(i);
  return -1;
}

SynthesisExample prepareSynthesisExample(const Scene& scene, const SynthesisParameters& params) {
  const auto start = std::chrono::steady_clock::now();
  requireAtLeastTwoObjects(scene);
  SynthesisExample example;
  example.scene = scene;
  example.diagonal = sceneBounds(scene).diagonal().norm();
  for (const auto& o : scene.objects) {
    if (!o.mesh)
      throw SceneError("'" + scene.source + "': object '" + o.name +
                       "' is a point cloud; synthesis needs meshes (the penetration check and "
                       "the distance field need surfaces)");
    ExampleObject object;
    object.name = o.name;
    object.label = o.label;
    object.mesh = o.mesh;
    object.surface = ObjectSurface::fromMesh(*o.mesh);
    if (!object.surface)
      throw SceneError("'" + scene.source + "': object '" + o.name + "' has no usable triangle");
    object.diagonal = diagonalOf(*o.mesh);
    example.objects.push_back(std::move(object));
  }

  // The floor: the lowest point of every object (the examples have no floor object; with one,
  // only it is on "the floor" and the objects on it are not level with its underside).
  std::vector<float> lowest;
  for (const auto& o : example.objects)
    lowest.push_back(lowestHeight(*o.mesh, scene.up.normalized()));
  const float floor = *std::min_element(lowest.begin(), lowest.end());
  for (std::size_t i = 0; i < example.objects.size(); ++i) {
    example.objects[i].on_floor = lowest[i] - floor <= params.floor_tolerance;
    example.objects[i].floor_height = floor;
    example.objects[i].lowest = lowest[i];
    if (!example.objects[i].on_floor)
      example.objects[i].resting_on = supportOf(example, i, scene.up.normalized(), params);
  }

  // Which pairs constrain each other: all of two objects, the close ones of more.
  const float max_gap = params.interaction_gap * example.diagonal;
  for (std::size_t i = 0; i < example.objects.size(); ++i)
    for (std::size_t j = i + 1; j < example.objects.size(); ++j) {
      const float gap = gapBetween(example.objects[i], example.objects[j], params.seed);
      if (example.objects.size() == 2 || gap <= max_gap)
        example.interactions.push_back(
            {example.objects[i].label, example.objects[j].label, gap, 0});
    }
  for (const auto& o : example.objects)
    if (std::none_of(example.interactions.begin(), example.interactions.end(),
                     [&](const ExampleInteraction& x) { return x.a == o.label || x.b == o.label; }))
      throw SceneError("'" + scene.source + "': object '" + o.name +
                       "' is farther than the interaction gap (" + std::to_string(max_gap) +
                       ") from every other object, so nothing constrains its replacement");

  SceneIBSParameters ibs_params;
  ibs_params.sampling.samples_per_object = params.ibs_samples_per_object;
  ibs_params.sampling.seed = params.seed;
  const auto ibs_start = std::chrono::steady_clock::now();
  auto byLabel = [&](std::uint32_t label) -> ExampleObject& {
    return *std::find_if(example.objects.begin(), example.objects.end(),
                         [&](const ExampleObject& o) { return o.label == label; });
  };
  for (auto& interaction : example.interactions) {
    const SceneIBS pair =
        computeSceneIBS(isolatePair(scene, interaction.a, interaction.b), ibs_params);
    interaction.ibs_polygons = pair.surface->getIBS().polygons.size();
    addFeaturePoints(*pair.surface, byLabel(interaction.a), interaction.b, params);
    addFeaturePoints(*pair.surface, byLabel(interaction.b), interaction.a, params);
  }
  example.ibs_ms = millisecondsSince(ibs_start);
  for (auto& o : example.objects)
    describeFeaturePoints(o, scene.up, params, example.scf_ms);
  example.total_ms = millisecondsSince(start);
  return example;
}

} // namespace ibs
} // namespace pcl
