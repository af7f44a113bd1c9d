#pragma once
// The scene generator's furniture groups (scene_dataset.h), each built in its own frame (floor
// at z = 0, back -y, front +y) with every object's type, role and support: the room
// (scene_room.cpp) turns and places them. `budget` caps a group's objects.
#include "scene_model.h"
#include "scene_real_meshes.h"

#include <pcl/ibs/generators/scene_dataset.h>

namespace pcl {
namespace ibs {
namespace scene_generator {

struct GroupContext {
  Rng& r;
  const RealMeshes& real;
  float gap;        ///< contact gap, metres
  float real_share; ///< chance a type with real meshes uses one
  /** Range of a group's scale (SceneDatasetParameters::group_scale_min); 1, 1: unscaled. */
  float scale_min = 1.f;
  float scale_max = 1.f; ///< see scale_min
  /** The size ranges of the procedural parts (SceneDatasetParameters::furniture_sizes). */
  FurnitureSizes sizes = FurnitureSizes::Varied;
};

enum class GroupKind { Desk, Dining, Shelf, Bed, Sofa, FreeChair, FloorBoxes, Plant };

Group buildGroup(GroupKind kind, GroupContext& c, int budget);

/** The group scaled by s about its frame's origin (a point on the floor): every model, cover
 * and position, so each item keeps its support, tuck and contacts, at s times the distances. */
void scaleGroup(Group& g, float s);

} // namespace scene_generator
} // namespace ibs
} // namespace pcl
