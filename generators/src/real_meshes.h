#pragma once
// The honest pair generator's real meshes (honest_pair_dataset.h): the shared mesh folder's files
// loaded once, turned z up, centred on the z axis with their base at z = 0 and scaled to a largest
// extent of 1, grouped by the role they can play in a relation.
#include "seeded_random.h"

#include <pcl/PolygonMesh.h>

#include <string>
#include <vector>

namespace pcl {
namespace ibs {
namespace pair_generator {

struct RealMesh {
  std::string name;     ///< file stem ("teapot")
  std::string category; ///< its folder ("classic", "household", "furniture", "hanging")
  pcl::PolygonMesh mesh;
  /** What a pair records as the object's source: "category/name", unique per mesh file. */
  std::string source() const { return category + "/" + name; }
};

/** What a real mesh can be in a relation. */
enum class MeshRole {
  Item,    ///< anything placed on, in, beside, above or under something
  Support, ///< a flat top at the top of its box (tables, stools, cabinets)
  Seat,    ///< chairs and stools, to tuck under a table
  Pole     ///< tall and thin at mid height (a coat rack), to put through a ring
};

class RealMeshLibrary {
public:
  /** Loads the meshes of every role from `dir`.
   * \throws std::runtime_error naming the file if one is missing or unreadable. */
  explicit RealMeshLibrary(const std::string& dir);
  /** A random mesh of the role, turned about z by a random angle, scaled to largest extent s. */
  const RealMesh& pick(Rng& r, MeshRole role) const;
  const std::vector<RealMesh>& all(MeshRole role) const;

private:
  std::vector<RealMesh> items_, supports_, seats_, poles_;
};

/** One mesh file of `dir` (relative_path, "classic/teapot.obj"), turned z up (unless it is
 * already), centred on the z axis with its base at z = 0, scaled to a largest extent of 1.
 * \throws std::runtime_error naming the file if it is missing or unreadable. */
RealMesh loadRealMesh(const std::string& dir, const std::string& relative_path, bool z_up);

/** The mesh uniformly scaled by s about the origin and turned about z by angle. */
pcl::PolygonMesh placedReal(const RealMesh& m, float s, float angle);

} // namespace pair_generator
} // namespace ibs
} // namespace pcl
