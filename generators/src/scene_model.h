#pragma once
// The scene generator's working model (scene_dataset.h): objects as meshes in one z-up metric
// frame with their type, role and support, grouped as furniture groups are built, and the
// checks that keep them apart. Only the objects' own frames are written out; the roles go to
// roles.json.
#include "mesh_placement.h"
#include "seeded_random.h"

#include <pcl/PolygonMesh.h>

#include <Eigen/Geometry>

#include <memory>
#include <string>
#include <vector>

namespace pcl {
namespace ibs {
namespace scene_generator {

using pair_generator::kPi;
using pair_generator::Rng;
using pair_generator::V3;
using Rect = Eigen::AlignedBox2f;

/** What an object's mesh is made from: a procedural part (metres, z up, base centred on the
 * origin) or a real mesh file taken to that frame by `canonical`. */
struct Model {
  std::shared_ptr<const pcl::PolygonMesh> part;
  int real = -1; ///< index into RealMeshes
  Eigen::Affine3f canonical = Eigen::Affine3f::Identity();
  /** The model's mesh in its canonical frame. */
  pcl::PolygonMesh mesh;
  /** Boxes (canonical frame) that together hold the mesh, finer than its bounding box where
   * that matters (a tucked chair: the part under the table top and the part behind its edge);
   * empty: the bounding box. */
  std::vector<Eigen::AlignedBox3f> cover;
};

struct Item {
  std::string type, role;
  int support = -1; ///< index in the same group or room; -1: none (the floor)
  int tucked = -1;  ///< a chair: the table whose knee space it is in
  bool resting = true;
  Model model;
  Eigen::Affine3f pose = Eigen::Affine3f::Identity(); ///< canonical -> current frame, rigid
  pcl::PolygonMesh mesh;                              ///< model.mesh posed
  Eigen::AlignedBox3f box;                            ///< bounds of mesh
  std::vector<Eigen::AlignedBox3f> covers;            ///< model.cover posed (boxes of boxes)
};

/** Objects in one frame: a furniture group (front +y, back -y) or the room. */
struct Group {
  std::vector<Item> items;
  bool against_wall = false;
  Eigen::AlignedBox3f bounds() const;
};

Item makeItem(const std::string& type, const std::string& role, Model model,
              const Eigen::Affine3f& pose, int support = -1);
/** The item moved by t (applied after its pose). */
void move(Item& item, const Eigen::Affine3f& t);

/** Translation then yaw about z (the poses the generator uses). */
Eigen::Affine3f poseAt(const V3& at, float yaw = 0.f);

/** True if a and b's boxes overlap (closed, expanded by margin). */
bool overlaps(const Eigen::AlignedBox3f& a, const Eigen::AlignedBox3f& b, float margin = 0.f);
/** True if a cover box of a overlaps one of b (expanded by margin). */
bool overlaps(const Item& a, const Item& b, float margin = 0.f);
/** True if `candidate` may join the group: its covers overlap no item's, except its support chain
 * and the table it is tucked under (whose non-overlap is by construction). */
bool fitsInGroup(const Group& group, const Item& candidate, float margin = 0.002f);

/** Adds the item if it fits (fitsInGroup); its index, or -1. */
int tryAdd(Group& group, Item item);

/** A flat-topped place things stand on: a rectangle of the group frame at height z. */
struct Surface {
  int support = -1;
  Rect area;
  float z = 0.f;
};

/** Puts the model on the surface at a random free place (its yawed box inside area, apart from
 * the other items by 1 cm), contact_gap above it; the item's index, or -1 after some tries. */
int placeOn(Group& group, const Surface& s, const std::string& type, const std::string& role,
            const Model& model, float yaw, float gap, Rng& r);

} // namespace scene_generator
} // namespace ibs
} // namespace pcl
