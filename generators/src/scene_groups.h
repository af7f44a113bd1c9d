#pragma once
// The scene generator's furniture groups (scene_dataset.h), each built in its own frame (floor
// at z = 0, back -y, front +y) with every object's type, role and support: the room
// (scene_room.cpp) turns and places them. `budget` caps a group's objects.
#include "scene_model.h"
#include "scene_real_meshes.h"

namespace pcl {
namespace ibs {
namespace scene_generator {

struct GroupContext {
  Rng& r;
  const RealMeshes& real;
  float gap;        ///< contact gap, metres
  float real_share; ///< chance a type with real meshes uses one
};

enum class GroupKind { Desk, Dining, Shelf, Bed, Sofa, FreeChair, FloorBoxes, Plant };

Group buildGroup(GroupKind kind, GroupContext& c, int budget);

} // namespace scene_generator
} // namespace ibs
} // namespace pcl
