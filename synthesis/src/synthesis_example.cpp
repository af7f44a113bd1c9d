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
#include <pcl/ibs/synthesis/support_contact.h>
#include <pcl/ibs/synthesis/synthesis_example.h>

#include <algorithm>
#include <chrono>
#include <cmath>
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

/** d_original and the SCF of the feature points; points without a usable SCF are dropped, and
 * with `evidence` (a scan) those whose ball of radius d_original is not all seen free space. */
void describeFeaturePoints(ExampleObject& side, const Eigen::Vector3f& up,
                           const SynthesisParameters& params, const ScanEvidence* evidence,
                           double& scf_ms) {
  std::vector<float> distances(side.feature_points->size());
  std::vector<char> seen(distances.size(), 1);
  parallelFor(distances.size(), params.threads, [&](std::size_t i) {
    const Eigen::Vector3f p = (*side.feature_points)[i].getVector3fMap();
    distances[i] = side.surface->nearest(p).distance;
    if (evidence)
      seen[i] =
          evidence->free_space->isBallSeenFree(p, distances[i], evidence->free_space_tolerance);
  });
  auto kept = std::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
  std::vector<std::uint32_t> kept_partners;
  std::vector<float> kept_distances;
  for (std::size_t i = 0; i < distances.size(); ++i) {
    if (!seen[i]) {
      ++side.unseen_feature_points;
      continue;
    }
    kept->push_back((*side.feature_points)[i]);
    kept_partners.push_back(side.partners[i]);
    kept_distances.push_back(distances[i]);
  }
  auto caster = std::make_shared<RayCaster>();
  if (!caster->setMesh(*side.mesh))
    throw std::runtime_error("object '" + side.name + "': " + caster->getLastError());
  const PointSignatures scf = signaturesAround(caster, *kept, up, params.scf);
  scf_ms += scf.ms;
  auto points = std::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
  std::vector<std::uint32_t> partners;
  for (std::size_t i = 0; i < kept_distances.size(); ++i) {
    if (!scf.valid[i] || !(kept_distances[i] > 0.f))
      continue;
    points->push_back((*kept)[i]);
    side.signatures->push_back((*scf.signatures)[i]);
    side.distances.push_back(kept_distances[i]);
    partners.push_back(kept_partners[i]);
  }
  side.feature_points = points;
  side.partners = std::move(partners);
  if (side.feature_points->size() < 3)
    throw std::runtime_error("object '" + side.name + "': fewer than 3 IBS feature points see it" +
                             (evidence ? " where the scan saw free space (" +
                                             std::to_string(side.unseen_feature_points) + " unseen)"
                                       : std::string(" (all on its surface?)")));
}

/** The floor of a mesh example: the lowest point of every object (the examples have no floor
 * object; with one, only it is on "the floor" and the objects on it are not level with its
 * underside). */
void meshFloor(SynthesisExample& example, const SynthesisParameters& params) {
  std::vector<float> lowest;
  for (const auto& o : example.objects)
    lowest.push_back(lowestHeight(*o.mesh, example.scene.up.normalized()));
  const float floor = *std::min_element(lowest.begin(), lowest.end());
  for (std::size_t i = 0; i < example.objects.size(); ++i) {
    example.objects[i].on_floor = lowest[i] - floor <= params.floor_tolerance;
    example.objects[i].floor_height = floor;
  }
}

/** The floor of a scan: its support's plane. */
void scanFloor(SynthesisExample& example, const ScanEvidence& evidence,
               const SynthesisParameters& params) {
  for (std::size_t i = 0; i < example.objects.size(); ++i) {
    example.objects[i].on_floor =
        std::abs(evidence.lowest.at(i) - evidence.floor_height) <= params.floor_tolerance;
    example.objects[i].floor_height = evidence.floor_height;
  }
}

/** Which object rests on which: an object not on the floor whose lowest sample is within
 * params.rest_tolerance of another's surface under it (the highest such surface). */
void findRests(SynthesisExample& example, const SynthesisParameters& params) {
  const Eigen::Vector3f up = example.scene.up.normalized();
  const Eigen::Matrix4f identity = Eigen::Matrix4f::Identity();
  for (auto& o : example.objects) {
    if (o.on_floor)
      continue;
    const float low = lowestSample(o.samples, identity, up);
    float best = -std::numeric_limits<float>::infinity();
    for (std::size_t j = 0; j < example.objects.size(); ++j) {
      const auto& support = example.objects[j];
      if (&support == &o)
        continue;
      const float h = supportHeightUnder(o.samples, identity, support.samples, identity, up,
                                         params.footprint_cell);
      if (std::isfinite(h) && std::abs(low - h) <= params.rest_tolerance && h > best) {
        best = h;
        o.rests_on = static_cast<int>(j);
        o.rest_gap = low - h;
        o.rest_height = low;
      }
    }
  }
}

/** Which object hangs on which: one standing on nothing (not on the floor, resting on nothing)
 * with a partner of its IBSs that stands (on the floor or resting) and has surface samples over
 * its footprint above its lowest point (the rack's peg through the bag's handle); of several
 * such partners, the one with the most samples there. The interactions must be known. */
void findHangs(SynthesisExample& example, const SynthesisParameters& params) {
  const Eigen::Vector3f up = example.scene.up.normalized();
  const Eigen::Matrix4f identity = Eigen::Matrix4f::Identity();
  const auto standing = [](const ExampleObject& o) { return o.on_floor || o.rests_on >= 0; };
  for (ExampleObject& o : example.objects) {
    if (standing(o))
      continue;
    const float low = lowestSample(o.samples, identity, up);
    std::size_t most = 0;
    for (const auto& x : example.interactions) {
      if (x.a != o.label && x.b != o.label)
        continue;
      const std::uint32_t partner = x.a == o.label ? x.b : x.a;
      for (std::size_t j = 0; j < example.objects.size(); ++j) {
        const ExampleObject& holder = example.objects[j];
        if (holder.label != partner || !standing(holder))
          continue;
        const std::size_t over = samplesOverFootprint(o.samples, identity, holder.samples, identity,
                                                      up, params.footprint_cell, low);
        if (over > most) {
          most = over;
          o.hangs_on = static_cast<int>(j);
        }
      }
    }
    if (o.hangs_on >= 0)
      example.objects[o.hangs_on].holds = true;
  }
}

/** Whether `self`'s side of its IBS with `other` is left out of self's fit
 * (SynthesisParameters::support_ignores_resting): `other` rests on `self`, and `self` shares an
 * IBS with an object that does not rest on it, which then places it. */
bool sideLeftOut(const SynthesisExample& example, std::uint32_t self, std::uint32_t other,
                 const SynthesisParameters& params) {
  const auto restsOnSelf = [&](std::uint32_t label) {
    for (const auto& o : example.objects)
      if (o.label == label)
        return o.rests_on >= 0 && example.objects[o.rests_on].label == self;
    return false;
  };
  if (!params.support_ignores_resting || !restsOnSelf(other))
    return false;
  return std::any_of(example.interactions.begin(), example.interactions.end(),
                     [&](const ExampleInteraction& x) {
                       const std::uint32_t partner = x.a == self ? x.b : (x.b == self ? x.a : self);
                       return partner != self && partner != other && !restsOnSelf(partner);
                     });
}

SynthesisExample prepare(const Scene& scene, const SynthesisParameters& params,
                         const ScanEvidence* evidence) {
  const auto start = std::chrono::steady_clock::now();
  requireAtLeastTwoObjects(scene);
  SynthesisExample example;
  example.scene = scene;
  example.diagonal = sceneBounds(scene).diagonal().norm();
  for (const auto& o : scene.objects) {
    if (!o.mesh)
      throw SceneError(
          "'" + scene.source + "': object '" + o.name +
          "' is a point cloud; synthesis needs meshes (the penetration check and "
          "the distance field need surfaces; a labelled scan is read by loadScanExample)");
    ExampleObject object;
    object.name = o.name;
    object.label = o.label;
    object.mesh = o.mesh;
    object.surface = ObjectSurface::fromMesh(*o.mesh);
    if (!object.surface)
      throw SceneError("'" + scene.source + "': object '" + o.name + "' has no usable triangle");
    object.diagonal = diagonalOf(*o.mesh);
    object.height = heightAlong(*o.mesh, scene.up.normalized());
    MeshSampling sampling;
    sampling.setInputMesh(o.mesh);
    sampling.setTargetSamples(params.penetration_samples);
    sampling.setSeed(params.seed);
    if (!sampling.filter(object.samples))
      throw SceneError("'" + scene.source + "': object '" + o.name + "' cannot be sampled");
    example.objects.push_back(std::move(object));
  }

  if (evidence)
    scanFloor(example, *evidence, params);
  else
    meshFloor(example, params);
  findRests(example, params);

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
  findHangs(example, params);

  SceneIBSParameters ibs_params;
  ibs_params.sampling.samples_per_object = params.ibs_samples_per_object;
  ibs_params.sampling.seed = params.seed;
  if (!evidence) // see SynthesisParameters::example_contact_fraction
    ibs_params.ibs.contact_distance = params.example_contact_fraction;
  const auto ibs_start = std::chrono::steady_clock::now();
  auto byLabel = [&](std::uint32_t label) -> ExampleObject& {
    return *std::find_if(example.objects.begin(), example.objects.end(),
                         [&](const ExampleObject& o) { return o.label == label; });
  };
  for (auto& interaction : example.interactions) {
    const SceneIBS pair =
        computeSceneIBS(isolatePair(scene, interaction.a, interaction.b), ibs_params);
    interaction.ibs_polygons = pair.surface->getIBS().polygons.size();
    if (!sideLeftOut(example, interaction.a, interaction.b, params))
      addFeaturePoints(*pair.surface, byLabel(interaction.a), interaction.b, params);
    if (!sideLeftOut(example, interaction.b, interaction.a, params))
      addFeaturePoints(*pair.surface, byLabel(interaction.b), interaction.a, params);
  }
  example.ibs_ms = millisecondsSince(ibs_start);
  for (auto& o : example.objects)
    describeFeaturePoints(o, scene.up, params, evidence, example.scf_ms);
  example.total_ms = millisecondsSince(start);
  return example;
}

} // namespace

int SynthesisExample::find(const std::string& name) const {
  for (std::size_t i = 0; i < objects.size(); ++i)
    if (objects[i].name == name)
      return static_cast<int>(i);
  return -1;
}

SynthesisExample prepareSynthesisExample(const Scene& scene, const SynthesisParameters& params) {
  return prepare(scene, params, nullptr);
}

SynthesisExample prepareSynthesisExample(const ScanExample& scan,
                                         const SynthesisParameters& params) {
  if (!scan.evidence.free_space || scan.evidence.lowest.size() != scan.scene.objects.size())
    throw std::runtime_error("the scan example has no evidence (loadScanExample makes it)");
  return prepare(scan.scene, params, &scan.evidence);
}

} // namespace ibs
} // namespace pcl
