// The scene generator's rooms (scene_dataset.h): a floor, walls, furniture groups turned and
// placed apart, pictures on the walls; then each room as a scene in its unit and up axis, its
// objects shuffled and named neutrally, its parts shared across the data set.
#include <pcl/ibs/generators/scene_dataset.h>

#include "scene_groups.h"
#include "scene_parts.h"

#include <pcl/conversions.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <map>
#include <stdexcept>

namespace pcl {
namespace ibs {
namespace scene_generator {
namespace {

struct RoomShape {
  float width = 0, depth = 0, wall = 0, height = 0;
  /** Walls present: +y, -y, +x, -x. */
  bool walls[4] = {false, false, false, false};
};

/** Floor and walls, every wall standing on the floor with the gap, the walls apart by it. */
Group shell(const RoomShape& s, float gap) {
  Group room;
  const float w = s.width / 2, d = s.depth / 2, t = s.wall;
  room.items.push_back(makeItem("floor", "floor", boxModel(s.width + 2 * t, s.depth + 2 * t, 0.05f),
                                poseAt(V3(0, 0, -0.05f))));
  room.items.back().resting = false;
  const V3 lo[4] = {V3(-w, d, gap), V3(-w, -d - t, gap), V3(w, -d + gap, gap),
                    V3(-w - t, -d + gap, gap)};
  const V3 hi[4] = {V3(w, d + t, s.height), V3(w, -d, s.height), V3(w + t, d - gap, s.height),
                    V3(-w, d - gap, s.height)};
  for (int k = 0; k < 4; ++k)
    if (s.walls[k]) {
      const V3 size = hi[k] - lo[k];
      const V3 base((lo[k].x() + hi[k].x()) / 2, (lo[k].y() + hi[k].y()) / 2, lo[k].z());
      room.items.push_back(
          makeItem("wall", "wall", boxModel(size.x(), size.y(), size.z()), poseAt(base), 0));
    }
  return room;
}

/** The yaw that puts a group's back (-y) to wall k, and the wall's inward normal. */
float wallYaw(int k) {
  const float yaws[4] = {kPi, 0, kPi / 2, -kPi / 2};
  return yaws[k];
}

/** Moves the group into the room: turned by yaw, then shifted by (x, y); false if it does not
 * fit (inside the walls' line, 15 cm from every other group). */
bool placeGroup(Group& room, Group group, float yaw, const Eigen::Vector2f& at, const RoomShape& s,
                const std::vector<Eigen::AlignedBox3f>& taken,
                std::vector<Eigen::AlignedBox3f>& taken_out) {
  const Eigen::Affine3f t = poseAt(V3(at.x(), at.y(), 0), yaw);
  for (auto& it : group.items)
    move(it, t);
  const Eigen::AlignedBox3f b = group.bounds();
  if (b.min().x() < -s.width / 2 || b.max().x() > s.width / 2 || b.min().y() < -s.depth / 2 ||
      b.max().y() > s.depth / 2 || b.max().z() > s.height)
    return false;
  for (const auto& o : taken)
    if (overlaps(o, b, 0.15f))
      return false;
  const int offset = static_cast<int>(room.items.size());
  for (auto& it : group.items) {
    it.support = it.support < 0 ? 0 : it.support + offset;
    if (it.tucked >= 0)
      it.tucked += offset;
    room.items.push_back(std::move(it));
  }
  taken_out.push_back(b);
  return true;
}

/** A group's position: against a wall (its back at the wall, a few cm off) or anywhere. */
bool tryPlace(Group& room, const Group& group, const RoomShape& s, GroupContext& c,
              std::vector<Eigen::AlignedBox3f>& taken) {
  std::vector<int> walls;
  for (int k = 0; k < 4; ++k)
    if (s.walls[k])
      walls.push_back(k);
  for (int attempt = 0; attempt < 30; ++attempt) {
    const bool at_wall = group.against_wall && !walls.empty();
    const int k = at_wall ? walls[c.r.pick(static_cast<int>(walls.size()))] : -1;
    const float yaw = at_wall ? wallYaw(k) : c.r.angle();
    // Bounds of the group turned about its origin: where it may go.
    Group turned = group;
    for (auto& it : turned.items)
      move(it, poseAt(V3::Zero(), yaw));
    const Eigen::AlignedBox3f b = turned.bounds();
    const float off = c.r.uni(0.01f, 0.06f);
    Eigen::Vector2f at(c.r.uni(-s.width / 2 - b.min().x(), s.width / 2 - b.max().x()),
                       c.r.uni(-s.depth / 2 - b.min().y(), s.depth / 2 - b.max().y()));
    if (k == 0)
      at.y() = s.depth / 2 - off - b.max().y();
    else if (k == 1)
      at.y() = -s.depth / 2 + off - b.min().y();
    else if (k == 2)
      at.x() = s.width / 2 - off - b.max().x();
    else if (k == 3)
      at.x() = -s.width / 2 + off - b.min().x();
    if (placeGroup(room, group, yaw, at, s, taken, taken))
      return true;
  }
  return false;
}

/** Pictures on the walls, clear of everything. */
void hangPictures(Group& room, const RoomShape& s, int budget, GroupContext& c) {
  for (std::size_t w = 1; w < room.items.size(); ++w) {
    if (room.items[w].type != "wall")
      continue;
    const Eigen::AlignedBox3f wall = room.items[w].box;
    const bool along_x = wall.sizes().x() > wall.sizes().y();
    for (int k = c.r.pick(3); k > 0 && static_cast<int>(room.items.size()) < budget; --k) {
      const Model pic = randomWallPicture(c.r, c.sizes);
      const Eigen::AlignedBox3f pb = pair_generator::bounds(pic.mesh);
      const float half_t = pb.sizes().y() / 2, z = c.r.uni(1.1f, 1.7f) - pb.sizes().z() / 2;
      const float along = along_x ? c.r.uni(-s.width / 2 + 0.5f, s.width / 2 - 0.5f)
                                  : c.r.uni(-s.depth / 2 + 0.5f, s.depth / 2 - 0.5f);
      // The face of the wall towards the room.
      const float face = along_x ? (wall.center().y() > 0 ? wall.min().y() : wall.max().y())
                                 : (wall.center().x() > 0 ? wall.min().x() : wall.max().x());
      const float sign = (along_x ? wall.center().y() : wall.center().x()) > 0 ? -1.f : 1.f;
      const float across = face + sign * (c.gap + half_t);
      const V3 at = along_x ? V3(along, across, z) : V3(across, along, z);
      Item it = makeItem("picture", "picture_on_wall", pic, poseAt(at, along_x ? 0 : kPi / 2),
                         static_cast<int>(w));
      it.resting = false;
      bool clear = it.box.max().z() < s.height;
      for (const auto& o : room.items)
        clear = clear && (o.type == "floor" || !overlaps(o, it, o.type == "wall" ? 0.f : 0.02f));
      if (clear)
        room.items.push_back(std::move(it));
    }
  }
}

GroupKind pickKind(Rng& r, int remaining) {
  if (remaining <= 2) {
    const GroupKind small[] = {GroupKind::FreeChair, GroupKind::FloorBoxes, GroupKind::Plant};
    return small[r.pick(3)];
  }
  // Weights: desk 3, dining 3, shelf 3, bed 2, sofa 2, free chair 1, floor boxes 1, plant 1.
  const GroupKind kinds[] = {
      GroupKind::Desk,   GroupKind::Desk,      GroupKind::Desk,       GroupKind::Dining,
      GroupKind::Dining, GroupKind::Dining,    GroupKind::Shelf,      GroupKind::Shelf,
      GroupKind::Shelf,  GroupKind::Bed,       GroupKind::Bed,        GroupKind::Sofa,
      GroupKind::Sofa,   GroupKind::FreeChair, GroupKind::FloorBoxes, GroupKind::Plant};
  return kinds[r.pick(16)];
}

/** One room of `target` objects (at least min). */
Group room(GroupContext& c, int target, int min_objects) {
  RoomShape s;
  const float area = 8.f + 0.7f * target;
  s.width = std::sqrt(area) * c.r.uni(0.8f, 1.25f);
  s.depth = area / s.width;
  s.wall = c.r.uni(0.08f, 0.15f);
  s.height = c.r.uni(2.4f, 2.8f);
  const int wall_count[] = {0, 1, 2, 2, 2, 3, 3, 4, 4, 4};
  for (int n = wall_count[c.r.pick(10)], placed = 0; placed < n;) {
    const int k = c.r.pick(4);
    if (!s.walls[k]) {
      s.walls[k] = true;
      ++placed;
    }
  }
  Group g = shell(s, c.gap);
  std::vector<Eigen::AlignedBox3f> taken;
  for (int attempt = 0; attempt < 60 && static_cast<int>(g.items.size()) < target; ++attempt) {
    const int remaining = target - static_cast<int>(g.items.size());
    // Leave room for pictures once there is furniture.
    Group group = buildGroup(pickKind(c.r, remaining), c, std::min(remaining, 25));
    if (c.scale_min != 1.f || c.scale_max != 1.f) // no draw at 1, 1: a seed's rooms are kept
      scaleGroup(group, std::exp(c.r.uni(std::log(c.scale_min), std::log(c.scale_max))));
    if (!group.items.empty())
      tryPlace(g, group, s, c, taken);
    if (attempt % 4 == 3)
      hangPictures(g, s, std::min(target, static_cast<int>(g.items.size()) + 1), c);
  }
  if (static_cast<int>(g.items.size()) < min_objects)
    throw std::runtime_error("room of " + std::to_string(g.items.size()) + " objects, want " +
                             std::to_string(min_objects));
  return g;
}

// --- rooms to scenes -------------------------------------------------------------------------

/** World (z up, metres) -> file (the scene's up, its unit). */
Eigen::Affine3d worldToFile(bool y_up, double unit) {
  Eigen::Affine3d t(Eigen::Scaling(1.0 / unit));
  if (y_up) // z up -> y up: (x, y, z) -> (x, z, -y)
    t = t * Eigen::AngleAxisd(-M_PI / 2, Eigen::Vector3d::UnitX());
  return t;
}

/** Bytes of a part's vertices and faces: equal parts share a file. */
std::string partKey(const pcl::PolygonMesh& m) {
  std::string key(m.cloud.data.begin(), m.cloud.data.end());
  for (const auto& p : m.polygons)
    for (auto i : p.vertices)
      key.append(reinterpret_cast<const char*>(&i), sizeof(i));
  return key;
}

class PartStore {
public:
  int add(const pcl::PolygonMesh& part) {
    const auto [it, added] = index_.emplace(partKey(part), static_cast<int>(parts_.size()));
    if (added)
      parts_.push_back(part);
    return it->second;
  }
  std::vector<pcl::PolygonMesh>& parts() { return parts_; }

private:
  std::map<std::string, int> index_;
  std::vector<pcl::PolygonMesh> parts_;
};

GeneratedScene toScene(const Group& room, const RealMeshes& real, std::size_t index, bool y_up,
                       double unit, PartStore& parts, Rng& r) {
  GeneratedScene scene;
  char id[32];
  std::snprintf(id, sizeof(id), "scene_%04zu", index);
  scene.id = id;
  scene.up = y_up ? Eigen::Vector3f::UnitY() : Eigen::Vector3f::UnitZ();
  scene.unit = unit;
  // Shuffled order, then neutral names in that order.
  std::vector<int> order(room.items.size());
  for (std::size_t i = 0; i < order.size(); ++i)
    order[i] = static_cast<int>(i);
  for (std::size_t i = order.size(); i > 1; --i)
    std::swap(order[i - 1], order[r.pick(static_cast<int>(i))]);
  std::vector<std::string> names(order.size());
  for (std::size_t k = 0; k < order.size(); ++k) {
    char name[32];
    std::snprintf(name, sizeof(name), "object_%02zu", k);
    names[order[k]] = name;
  }
  const Eigen::Affine3d to_file = worldToFile(y_up, unit);
  for (const int i : order) {
    const Item& it = room.items[i];
    GeneratedSceneObject o;
    o.name = names[i];
    o.role = it.role;
    o.type = it.type;
    o.support = it.support >= 0 ? names[it.support] : "";
    o.resting = it.resting && it.support >= 0;
    const Eigen::Affine3d pose = it.pose.cast<double>();
    if (it.model.real >= 0) {
      o.real_mesh = real[it.model.real].path;
      o.transform = (to_file * pose * it.model.canonical.cast<double>()).matrix();
    } else {
      // The part file holds the part in the scene's unit; the transform is rigid.
      o.part = parts.add(
          pair_generator::scaledAbout(*it.model.part, V3::Zero(), static_cast<float>(1.0 / unit)));
      o.transform = (to_file * pose * Eigen::Scaling(unit)).matrix();
    }
    scene.objects.push_back(std::move(o));
  }
  return scene;
}

} // namespace
} // namespace scene_generator

std::string scenePartFile(int part) {
  char name[40];
  std::snprintf(name, sizeof(name), "parts/part_%04d.obj", part);
  return name;
}

SceneDataset generateScenes(const SceneDatasetParameters& p) {
  using namespace scene_generator;
  if (p.min_objects < 4 || p.min_objects > p.max_objects || p.max_objects > 200)
    throw std::invalid_argument("objects per scene must satisfy 4 <= min <= max <= 200");
  if (!(p.contact_gap > 0.f) || p.contact_gap > 0.01f)
    throw std::invalid_argument("the contact gap must be in (0, 0.01] metres");
  if (!p.mesh_dir.empty() && p.mesh_axes_file.empty())
    throw std::invalid_argument("real meshes need the mesh axes file (data/mesh_axes.json)");
  const RealMeshes real(p.mesh_dir, p.mesh_axes_file);
  Rng r(p.seed);
  if (!(p.group_scale_min > 0.f) || !(p.group_scale_min <= p.group_scale_max) ||
      p.group_scale_max > 4.f)
    throw std::invalid_argument("the group scale range must satisfy 0 < min <= max <= 4");
  GroupContext c{r,
                 real,
                 p.contact_gap,
                 p.real_mesh_share,
                 p.group_scale_min,
                 p.group_scale_max,
                 p.furniture_sizes};
  SceneDataset out;
  out.seed = p.seed;
  out.mesh_dir = p.mesh_dir;
  out.group_scale_min = p.group_scale_min;
  out.group_scale_max = p.group_scale_max;
  out.furniture_sizes = p.furniture_sizes;
  PartStore parts;
  const double units[] = {1.0, 0.01, 0.001};
  for (std::size_t i = 0; i < p.count; ++i) {
    const int span = static_cast<int>(p.max_objects - p.min_objects) + 1;
    const int target = static_cast<int>(p.min_objects) + r.pick(span);
    Group g;
    for (int attempt = 0;; ++attempt) {
      try {
        g = room(c, target, static_cast<int>(p.min_objects));
        break;
      } catch (const std::runtime_error&) {
        if (attempt == 9)
          throw std::runtime_error("[pcl::ibs::generateScenes] cannot fit " +
                                   std::to_string(p.min_objects) + " objects in a room");
      }
    }
    const bool y_up = r.coin(p.y_up_share);
    const double unit = units[r.pick(3)];
    out.scenes.push_back(toScene(g, real, i, y_up, unit, parts, r));
  }
  // Part numbers shuffled too, so a number says nothing of when or what a part was made for.
  std::vector<int> perm(parts.parts().size());
  for (std::size_t i = 0; i < perm.size(); ++i)
    perm[i] = static_cast<int>(i);
  for (std::size_t i = perm.size(); i > 1; --i)
    std::swap(perm[i - 1], perm[r.pick(static_cast<int>(i))]);
  out.parts.resize(perm.size());
  for (std::size_t i = 0; i < perm.size(); ++i)
    out.parts[perm[i]] = std::move(parts.parts()[i]);
  for (auto& scene : out.scenes)
    for (auto& o : scene.objects)
      if (o.part >= 0)
        o.part = perm[o.part];
  return out;
}

} // namespace ibs
} // namespace pcl
