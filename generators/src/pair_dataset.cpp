// The pair generator's top: the class names, the table of relations and the quota of pairs per
// class. The shapes are in pair_shapes.cpp, the relations in complex_/simple_relations.cpp and the
// data set folder's format in pair_dataset_io.cpp.
#include "mesh_placement.h"
#include "pair_relations.h"
#include "seeded_random.h"

#include <pcl/ibs/generators/pair_dataset.h>
#include <pcl/ibs/primitives.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>
#include <utility>

namespace pcl {
namespace ibs {
namespace {

using namespace pair_generator;

/** A directed relation: its odd class (or a symmetric class) and the builder of its pairs. */
struct Relation {
  int class_id;
  bool mirrored; ///< class_id + 1 is the same pair with a and b swapped
  Pair (*build)(Rng&);
};

/** In generation order: the seed's draws go to the relations in this order. */
const Relation kRelations[] = {
    {1, true, enclosedBy},         {3, true, encircledBy}, {5, false, interlocked},
    {6, false, sideBySideSimilar}, {7, true, tuckedUnder}, {9, true, sideBySideHigher},
    {11, true, looselyAbove},      {13, true, onTopOf},    {15, true, partiallyInside}};

Scene swapped(const Scene& in) {
  Scene s = in;
  std::swap(s.objects[0].mesh, s.objects[1].mesh);
  return s;
}

} // namespace

namespace pair_generator {

void require(bool ok, const char* what) {
  if (!ok)
    throw std::logic_error(std::string("[pcl::ibs::generatePairDataset] construction invariant "
                                       "violated: ") +
                           what);
}

Pair besideEachOther(Rng& r, pcl::PolygonMesh a, pcl::PolygonMesh b, float gap) {
  a = restAt(a, 0);
  b = restAt(b, 0);
  const V3 ca = centroid(a), cb = centroid(b);
  const float ra = horizontalRadius(a, ca), rb = horizontalRadius(b, cb);
  const float dir = r.angle();
  const V3 target = ca + (ra + rb + gap) * V3(std::cos(dir), std::sin(dir), 0);
  b = translated(b, V3(target.x() - cb.x(), target.y() - cb.y(), 0));
  return {a, b};
}

Scene makeScene(const pcl::PolygonMesh& a, const pcl::PolygonMesh& b) {
  Scene s;
  s.objects.resize(2);
  s.objects[0].name = "a";
  s.objects[0].label = 1;
  s.objects[0].mesh.reset(new pcl::PolygonMesh(a));
  s.objects[1].name = "b";
  s.objects[1].label = 2;
  s.objects[1].mesh.reset(new pcl::PolygonMesh(b));
  return s;
}

} // namespace pair_generator

const std::vector<std::string>& relationClassNames() {
  static const std::vector<std::string> names = {
      "enclosed_by",        "encloses",         "encircled_by",
      "encircles",          "interlocked",      "side_by_side_similar",
      "tucked_under",       "has_tucked_under", "side_by_side_higher",
      "side_by_side_lower", "loosely_above",    "loosely_below",
      "on_top_of",          "supports",         "partially_inside",
      "partially_contains"};
  return names;
}

std::vector<PairSample> generatePairDataset(std::size_t count, unsigned seed,
                                            std::size_t min_complex) {
  // Pairs per class: the complex classes share min_complex, the simple ones the rest.
  const std::size_t per_complex = std::max<std::size_t>(1, (min_complex + 4) / 5);
  const std::size_t rest = count > 5 * per_complex ? count - 5 * per_complex : 0;
  const std::size_t per_simple = std::max<std::size_t>(1, (rest + 10) / 11);

  Rng rng(seed);
  const auto& names = relationClassNames();
  std::vector<PairSample> out;
  auto push = [&](int class_id, Scene scene) {
    PairSample s;
    char id[32];
    std::snprintf(id, sizeof id, "pair_%05zu", out.size());
    s.id = id;
    s.class_id = class_id;
    s.class_name = names[class_id - 1];
    s.scene = std::move(scene);
    s.complex = class_id <= 5;
    s.seed = seed;
    out.push_back(std::move(s));
  };
  for (const auto& rel : kRelations) {
    const bool complex = rel.class_id <= 5;
    // Symmetric classes get their own quota; a mirrored pair of classes gets one each.
    const std::size_t n = complex ? per_complex : per_simple;
    for (std::size_t i = 0; i < n; ++i) {
      const Pair p = rel.build(rng);
      // The whole pair turned about the vertical axis: no relation depends on the heading.
      const Eigen::Affine3f heading = yaw(rng.angle());
      Scene scene =
          makeScene(primitives::transform(p.a, heading), primitives::transform(p.b, heading));
      if (rel.mirrored) {
        Scene mirror = swapped(scene);
        push(rel.class_id, std::move(scene));
        push(rel.class_id + 1, std::move(mirror));
      } else {
        push(rel.class_id, std::move(scene));
      }
    }
  }
  return out;
}

} // namespace ibs
} // namespace pcl
