// The honest pair generator's top (honest_pair_dataset.h): draws per construction, mirrored
// twins, hard-negative groups, and what each pair records (group, family, size).
#include "honest_relations.h"
#include "mesh_placement.h"
#include "pair_relations.h"
#include "real_meshes.h"

#include <pcl/ibs/generators/honest_pair_dataset.h>
#include <pcl/ibs/primitives.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace pcl {
namespace ibs {
namespace {

using namespace pair_generator;

class Collector {
public:
  explicit Collector(unsigned seed) : seed_(seed) {}

  /** The pair and its mirrored twin (b w.r.t. a), both in `group`. */
  void addWithTwin(const HonestPair& p, const Eigen::Affine3f& heading, const std::string& group,
                   const std::string& hard) {
    const pcl::PolygonMesh a = primitives::transform(p.pair.a, heading);
    const pcl::PolygonMesh b = primitives::transform(p.pair.b, heading);
    const float size = std::max(bounds(a).sizes().norm(), bounds(b).sizes().norm());
    const std::string family = pairFamily(p);
    push(makeScene(a, b), p.class_id, group, family, {p.source_a, p.source_b},
         {p.shape_a, p.shape_b}, size, hard);
    push(makeScene(b, a), mirroredClass(p.class_id), group, family, {p.source_b, p.source_a},
         {p.shape_b, p.shape_a}, size, hard);
  }

  std::vector<PairSample> take() { return std::move(out_); }

private:
  void push(Scene scene, int class_id, const std::string& group, const std::string& family,
            std::array<std::string, 2> sources, std::array<std::string, 2> shapes, float size,
            const std::string& hard) {
    PairSample s;
    char id[32];
    std::snprintf(id, sizeof id, "pair_%05zu", out_.size());
    s.id = id;
    s.class_id = class_id;
    s.class_name = relationClassNames()[class_id - 1];
    s.scene = std::move(scene);
    s.complex = class_id <= 5;
    s.seed = seed_;
    s.group = group;
    s.family = family;
    s.source_a = std::move(sources[0]);
    s.source_b = std::move(sources[1]);
    s.shape_a = std::move(shapes[0]);
    s.shape_b = std::move(shapes[1]);
    s.scale = size;
    s.hard = hard;
    out_.push_back(std::move(s));
  }

  unsigned seed_;
  std::vector<PairSample> out_;
};

} // namespace

int mirroredClass(int class_id) {
  if (class_id == 5 || class_id == 6)
    return class_id;
  return class_id % 2 ? class_id + 1 : class_id - 1;
}

std::vector<PairSample> generateHonestPairDataset(const HonestDatasetParameters& params) {
  const RealMeshLibrary meshes(params.mesh_dir);
  Rng rng(params.seed);
  Collector out(params.seed);
  const auto& constructions = honestConstructions();
  float total = 0;
  for (const auto& c : constructions)
    total += c.weight;
  const std::size_t draws = (params.count + 1) / 2;
  std::size_t group = 0;
  char name[32];
  for (const auto& c : constructions) {
    const auto n = static_cast<std::size_t>(std::ceil(draws * c.weight / total));
    for (std::size_t i = 0; i < n; ++i) {
      const HonestPair p = c.build(rng, meshes);
      std::snprintf(name, sizeof name, "g%05zu", group++);
      out.addWithTwin(p, yaw(rng.angle()), name, "");
    }
  }
  // Hard negatives: turned by a multiple of 90 degrees, which keeps their boxes equal.
  HardGroup (*const kinds[])(Rng&, const RealMeshLibrary&) = {lidGroup, ringGroup, linkGroup,
                                                              cutoutGroup};
  const std::size_t per_kind = (params.hard_groups + 3) / 4;
  for (auto kind : kinds)
    for (std::size_t i = 0; i < per_kind; ++i) {
      const HardGroup g = kind(rng, meshes);
      const Eigen::Affine3f heading = yaw(static_cast<float>(rng.pick(4)) * kPi / 2);
      std::snprintf(name, sizeof name, "h%05zu", group++);
      for (const auto& p : g.pairs)
        out.addWithTwin(p, heading, name, g.kind);
    }
  return out.take();
}

} // namespace ibs
} // namespace pcl
