#pragma once
// The constructions of the honest pair generator (honest_pair_dataset.h): each draws one (a, b)
// pair with continuous parameters across class boundaries and labels it by the rules of
// kHonestBoundaries from what it built. Hard-negative groups are in hard_negatives.cpp, their
// distinctive shapes and the plain construction that puts those shapes in plain relations in
// hard_shapes.cpp.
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
  /** Which hard group's distinctive shape a and b are (PairSample::shape_a), empty if none. */
  std::string shape_a{}, shape_b{};
};

/** An object of a construction: its mesh, where it comes from and its distinctive shape. */
struct AnyObject {
  pcl::PolygonMesh mesh;
  std::string source = "primitive"; ///< "primitive" or the mesh file (RealMesh::source)
  std::string shape;                ///< HonestPair::shape_a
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

/** A real mesh of `role` (with probability `real`) of largest extent about 0.4 s, or a
 * procedural object of one of `families` at size factor s; turned about z at random. */
AnyObject anyObject(Rng& r, const RealMeshLibrary& lib, MeshRole role,
                    const std::vector<Family>& families, float s, float real = 0.5f);
/** Where an object comes from, without its mesh (what pairOf records). */
inline AnyObject origin(const std::string& source, const std::string& shape = "") {
  return {{}, source, shape};
}
/** The pair (a, b) of class cls, with the sources and shapes of from_a and from_b. */
HonestPair pairOf(const pcl::PolygonMesh& a, const pcl::PolygonMesh& b, int cls,
                  const AnyObject& from_a, const AnyObject& from_b);

// The plain relations, each placing given objects (honest_relations.cpp; the constructions draw
// the objects, hard_shapes.cpp passes the hard groups' shapes).
/** a and b on the floor beside each other, b scaled so that a's height over b's is log-uniform
 * in [1/2.5, 2.5], from touching (or slightly overlapping) to well apart: 6, 9 or 10. */
HonestPair sideBySide(Rng& r, const AnyObject& a, AnyObject b);
/** a over the flat top of `support` (its mesh is sp.mesh), from slightly sunk in through
 * touching to well above: 13 or 11. */
HonestPair overSupport(Rng& r, AnyObject a, const Support& sp, const AnyObject& support);
/** a on the floor under table t's top, from wholly under to wholly beside it along x; with
 * hole_x, hole_y > 0 the top has the hole [-hole_x, hole_x] x [-hole_y, hole_y], which covers
 * nothing: 7 if at least kTuckedShare of a's footprint is under the top, else side by side. */
HonestPair underTableOf(Rng& r, AnyObject a, const Table& t, const AnyObject& table,
                        float hole_x = 0, float hole_y = 0);
/** a (centred on the z axis) narrower than container c's opening, from just dipping below the
 * rim to wholly below it: 15. */
HonestPair partiallyIn(Rng& r, AnyObject a, const Container& c, const AnyObject& container);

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

// The hard groups' distinctive shapes (hard_shapes.cpp), with their PairSample::shape names.
inline constexpr const char* kCutTorusShape = "cut_torus";
inline constexpr const char* kHoledTableShape = "holed_table";
inline constexpr const char* kOpenBoxShape = "open_box";
inline constexpr const char* kClosedBoxShape = "closed_box";

/** The tessellation of cutTorus and of the tori it is compared with (makeTorus's segments
 * around the ring and around the tube). */
inline constexpr int kRingSegments = 40, kTubeSegments = 16;

/** The lid group's box: outer box [lo, hi] on the floor, centred on the z axis, wall w. */
struct LidBox {
  V3 lo, hi;
  float w = 0;
};
LidBox randomLidBox(Rng& r, float s);
/** The cutout group's table (table() below): half top W x D, top between under and top. */
struct TableSize {
  float W = 0, D = 0, under = 0, top = 0, leg = 0;
};
TableSize randomTableSize(Rng& r, float s);

/** An open-topped box: a bottom plate and four walls of the full height, its outer box [lo, hi]
 * as primitives::makeBoxShell's with wall w. */
pcl::PolygonMesh openBox(const V3& lo, const V3& hi, float w);
/** A table: a top [-W, W] x [-D, D] x [under, top] on four corner legs of width leg, the top
 * either a plate or (hx > 0) a frame around the hole [-hx, hx] x [-hy, hy]. */
pcl::PolygonMesh table(float W, float D, float under, float top, float leg, float hx = 0,
                       float hy = 0);
/** The plain construction that puts each distinctive shape of the hard groups (cut torus, holed
 * table, open and closed box) in plain relations (side by side, over a top, under a table, in a
 * container), so that a shape is not a stand-in for its hard group's relation. */
HonestPair hardShapesPlain(Rng& r, const RealMeshLibrary& lib);

/** A torus about z through the origin (primitives::makeTorus with 40 x 16 segments) without the
 * tube between azimuths 18 and 72 degrees (from the -y axis towards +x), its two ends capped: a
 * C-shaped ring with the closed torus's bounding box. */
pcl::PolygonMesh cutTorus(float major, float minor);
/** The unit horizontal direction of the middle of cutTorus's gap (azimuth 45 degrees). */
V3 cutTorusGapDirection();

} // namespace pair_generator
} // namespace ibs
} // namespace pcl
