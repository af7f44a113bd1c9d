#pragma once
/**
 * \file furniture_set.h
 * Seeded sets of new shapes for the synthesis experiments (thesis 6.5): desks, chairs, lamps,
 * racks and bags the synthesis has never seen, each closed, in its own unit (metres,
 * centimetres or millimetres), with its own yaw, offset and up axis (z or y), as a user's
 * meshes come. A seed gives other shapes, so results on seeds kept aside are on shapes never
 * looked at while the synthesis was tuned (issue 22's "new shapes in their own units").
 *
 * Every shape is built in a canonical frame (metres, z up, base centred on the origin, front
 * +y) from closed boxes, cylinders and tori, then written in its file frame; the manifest gives
 * each file's unit and up, so what the shape is (a desk's knee space, a bag's handle loop) is
 * known by construction.
 */
#include <pcl/PolygonMesh.h>

#include <Eigen/Core>

#include <cstddef>
#include <string>
#include <vector>

namespace pcl {
namespace ibs {

/** \brief What generateFurnitureSet makes. */
struct FurnitureSetParameters {
  unsigned seed = 1;      ///< seed of every random choice
  std::size_t desks = 6;  ///< desks in the set
  std::size_t chairs = 6; ///< chairs in the set
  std::size_t lamps = 3;  ///< lamps in the set
  std::size_t racks = 5;  ///< racks in the set
  std::size_t bags = 5;   ///< bags in the set
  /** Each shape in a unit drawn from metres, centimetres and millimetres; off, all metres. */
  bool vary_units = true;
  /** Each shape turned by a random yaw about its up, moved by up to its own size, and written
   * z up or y up; off, canonical (z up, base centred on the origin). */
  bool vary_pose = true;
};

/** \brief One generated shape, as its file holds it. */
struct FurnitureShape {
  std::string name;             ///< kind and number: "desk_03"
  std::string kind;             ///< "desk", "chair", "lamp", "rack", "bag"
  std::string variant;          ///< how it is built: "four_legs", "pedestal", "office", ...
  pcl::PolygonMesh mesh;        ///< in its file frame and unit
  double metres_per_unit = 1.0; ///< its file's unit
  Eigen::Vector3f up = Eigen::Vector3f::UnitZ(); ///< its up axis in its file frame
};

/** \brief A generated set of shapes. */
struct FurnitureSet {
  unsigned seed = 1;                  ///< FurnitureSetParameters::seed it was made with
  std::vector<FurnitureShape> shapes; ///< desks, chairs, lamps, racks, bags, in that order
};

/**
 * \brief The set of `params`: the same parameters give the same shapes, byte for byte.
 *
 * Kinds and variants (canonical sizes in metres):
 * - desk (top 0.70-0.78 high; under it, somewhere along its width, a knee space of 0.5 x 0.4 x
 *   0.6 m): four_legs, panels (two side panels and a modesty panel at the back), pedestal (a
 *   drawer block on one side, two legs on the other);
 * - chair (seat 0.42-0.48 high, at most 0.50 wide, at most 1.05 tall): four_legs, stool (no
 *   back), office (five feet, a column, seat and back), sled (two side runners);
 * - lamp (0.2-0.6 tall, base under 0.2 across): pole (disc base, pole, shade), arm (a bent arm
 *   and a round shade), block (a box base and a box shade on a pole);
 * - rack (a mug tree: base, post 0.25-0.45 high, 1-3 pegs rising at 30-60 degrees);
 * - bag (a box body 0.08-0.16 wide with a handle loop, a torus half buried in its top; the
 *   loop's hole is wider than the thickest peg of the racks).
 */
FurnitureSet generateFurnitureSet(const FurnitureSetParameters& params);

/**
 * \brief Writes DIR/NAME.obj for every shape and DIR/manifest.json ({"generator", "seed",
 * "shapes":
 * [{"name", "file", "kind", "variant", "metres_per_unit", "up"}]}). DIR must be missing or
 * empty, or hold a set written here before and `overwrite` be set.
 * \throws std::runtime_error (one line) when the folder cannot be used or a file not written.
 */
void writeFurnitureSet(const FurnitureSet& set, const std::string& dir, bool overwrite);

} // namespace ibs
} // namespace pcl
