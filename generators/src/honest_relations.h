#pragma once
// The constructions of the honest pair generator (honest_pair_dataset.h): each draws one (a, b)
// pair with continuous parameters across class boundaries and labels it by the rules of
// kHonestBoundaries from what it built. Hard-negative groups are in hard_negatives.cpp.
#include "pair_relations.h"
#include "pair_shapes.h"
#include "real_meshes.h"
#include "seeded_random.h"

#include <string>
#include <vector>

namespace pcl {
namespace ibs {
namespace pair_generator {

/** One labelled pair of a construction. */
struct HonestPair {
  Pair pair;
  int class_id = 0; ///< of a w.r.t. b
  /** Where a and b come from: "primitive", or the real mesh file as "category/name"
   * (RealMesh::source). */
  std::string source_a = "primitive", source_b = "primitive";
};

/** A draw of a construction. */
using HonestConstruction = HonestPair (*)(Rng&, const RealMeshLibrary&);

/** A plain construction and its share of the draws (chosen so the classes come out roughly
 * balanced; the labels themselves follow the rules). */
struct ConstructionEntry {
  const char* name;
  HonestConstruction build;
  float weight;
};
const std::vector<ConstructionEntry>& honestConstructions();

/** Side-by-side class of a w.r.t. b from their bounding-box heights (kHonestBoundaries). */
int sideBySideClass(float height_a, float height_b);

/** The folder of a source ("household" of "household/mug"; "primitive" stays). */
std::string sourceFamily(const std::string& source);
/** "primitive" unless one of the objects is a real mesh (a's folder first). */
std::string pairFamily(const HonestPair& p);

/** A hard-negative group: pairs that share their objects' bounding boxes, with their classes. */
struct HardGroup {
  std::string kind;
  std::vector<HonestPair> pairs; ///< each is a w.r.t. b; their mirrored twins are added later
};
HardGroup lidGroup(Rng& r, const RealMeshLibrary& lib);
HardGroup ringGroup(Rng& r, const RealMeshLibrary& lib);
HardGroup linkGroup(Rng& r, const RealMeshLibrary& lib);
HardGroup cutoutGroup(Rng& r, const RealMeshLibrary& lib);

/** A torus about z through the origin (primitives::makeTorus with 40 x 16 segments) without the
 * tube between azimuths 18 and 72 degrees (from the -y axis towards +x), its two ends capped: a
 * C-shaped ring with the closed torus's bounding box. */
pcl::PolygonMesh cutTorus(float major, float minor);
/** The unit horizontal direction of the middle of cutTorus's gap (azimuth 45 degrees). */
V3 cutTorusGapDirection();

} // namespace pair_generator
} // namespace ibs
} // namespace pcl
