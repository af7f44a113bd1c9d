#pragma once
/**
 * \file scene_dataset.h
 * A seeded generator of multi-object indoor scenes (10-60 objects) with a ground-truth role for
 * every object, the evaluation data of the scene hierarchy and relationship-based retrieval of
 * thesis 4.2-4.3. A room has a floor, walls, and furniture groups: desks with monitors,
 * keyboards, lamps and books and a chair tucked under; dining tables with plates, cups and chairs
 * tucked under; shelves with books and boxes; beds with bedside tables; sofas with cushions, a
 * coffee table and a side table; free chairs, boxes and plants on the floor; pictures on walls.
 *
 * A role describes an object's relation to its context (`chair_at_desk`, `chair_at_table`,
 * `chair_free`, `book_on_shelf`, `book_stacked`, `cup_on_plate`, ...), not its type: every item
 * type appears in several roles. Roles are ground truth for evaluation only; scene files carry
 * none (objects are `object_NN` in shuffled order, procedural parts `parts/part_NNNN.obj` in
 * shuffled numbering).
 *
 * Geometry: resting objects stand `contact_gap` metres above their support's top and inside its
 * footprint, chairs tucked under a table fit its knee space (below the top, between the legs),
 * books on a shelf stand within a board's span and below the next board; no two objects
 * interpenetrate. Each scene is written in metres, centimetres or millimetres ("unit" = metres
 * per file unit) with z or y up.
 */
#include <Eigen/Geometry>

#include <pcl/PolygonMesh.h>

#include <cstddef>
#include <functional>
#include <string>
#include <vector>

namespace pcl {
namespace ibs {

/** \brief The size ranges procedural furniture and items are drawn from. */
enum class FurnitureSizes {
  /** The earlier generator's (until issue 18's ninth pass): each type from a narrow range (every
   * desk and dining-table top 0.72-0.77 m high, chair seats 0.42-0.47 m, shelf boards
   * 0.30-0.38 m apart), so a support's height in metres names its type. */
  Narrow,
  /** The spans of real rooms' furniture (low, standard and sit-stand desks 0.62-1.05 m; dining
   * tables from low to bar height 0.68-1.02 m; coffee tables 0.3-0.5 m; bedside and side tables
   * 0.4-0.8 m; mattress tops 0.26-0.7 m; sofa seats 0.36-0.5 m; shelf boards 0.24-0.45 m apart;
   * items from compact to large): the heights of different supports overlap and vary within
   * one type. */
  Varied
};

/** \brief What generateSceneDataset draws (rooms with ground-truth roles, thesis 4.3.4). */
struct SceneDatasetParameters {
  /** Scenes to generate. */
  std::size_t count = 10;
  unsigned seed = 1; ///< of the one generator everything is drawn from
  /** Objects per scene (floor and walls included), drawn uniformly in [min, max]. */
  std::size_t min_objects = 10;
  std::size_t max_objects = 60; ///< see min_objects
  /** The real-mesh folder (../shared/data/meshes, with furniture/ and household/); empty: every
   * object procedural (and no plants or laptops, which only real meshes give). */
  std::string mesh_dir;
  /** data/mesh_axes.json: each real mesh's up axis and metres per file unit. Required with
   * mesh_dir. */
  std::string mesh_axes_file;
  /** Gap between a resting object and its support (and a picture and its wall), in metres. */
  float contact_gap = 0.001f;
  /** Chance that an object with a real mesh (chair, lamp, bed, bedside table) uses it. */
  float real_mesh_share = 0.4f;
  /** Chance that a scene is written with y up (else z up). */
  float y_up_share = 0.5f;
  /** Each furniture group (a desk with what is on and at it, a shelf with its books, a bed with
   * its bedside tables, ...) scaled as a whole about its floor point by a factor drawn
   * log-uniformly in [group_scale_min, group_scale_max]; 1, 1 (the default) draws nothing, so a
   * seed gives the scenes it gave before. Why: a role is a relation to a context, and scaling
   * a group keeps every relation in it (what rests on what, what is tucked under what, each
   * contact's shape and direction) while it varies the distances in metres within every role;
   * without it a desk top is 0.72-0.77 m high in every room and a support's height alone tells
   * the roles on it apart. Gaps scale too (a 1 mm gap becomes 0.7-1.4 mm at 0.7-1.4); floor,
   * walls and the pictures on them are not scaled. */
  float group_scale_min = 1.f;
  float group_scale_max = 1.f; ///< see group_scale_min
  /** Size ranges of the procedural parts. Varied (the default since issue 18's ninth pass):
   * with Narrow the support's height alone told many roles apart (two fifths of the DIS
   * baseline's retrieval came from metres, docs/hierarchy_and_retrieval.md). Narrow gives the
   * earlier generator's scenes byte for byte. Real meshes keep their own sizes either way. */
  FurnitureSizes furniture_sizes = FurnitureSizes::Varied;
};

/** \brief One object of a generated scene, with its ground truth. */
struct GeneratedSceneObject {
  /** Neutral name in the scene file ("object_07"). */
  std::string name;
  /** Ground truth: the relation to its context ("plate_on_table"). Evaluation only. */
  std::string role;
  /** What the object is ("chair", "book", "table"): for checking that roles are not types. */
  std::string type;
  /** Name of the object it rests on or hangs on; empty for the floor. */
  std::string support;
  /** True if it stands on top of its support (false: a picture on a wall, or the floor). */
  bool resting = false;
  /** A real mesh: its path relative to mesh_dir ("furniture/lamp.obj"); empty for a part. */
  std::string real_mesh;
  /** A procedural part: its index in SceneDataset::parts; -1 for a real mesh. */
  int part = -1;
  /** Mesh file coordinates to scene file coordinates (file units, the scene's up). */
  Eigen::Matrix4d transform = Eigen::Matrix4d::Identity();
};

/** \brief One generated scene (a room). */
struct GeneratedScene {
  /** Scene file stem ("scene_0003"). */
  std::string id;
  Eigen::Vector3f up = Eigen::Vector3f::UnitZ(); ///< z or y, as the scene file says
  /** Metres per file unit: 1, 0.01 or 0.001. */
  double unit = 1.0;
  /** In the order of the scene file. */
  std::vector<GeneratedSceneObject> objects;
};

/** \brief A generated set of scenes and the procedural parts they use. */
struct SceneDataset {
  unsigned seed = 0;    ///< SceneDatasetParameters::seed it was made with
  std::string mesh_dir; ///< SceneDatasetParameters::mesh_dir
  /** SceneDatasetParameters::group_scale_min, _max (written to roles.json when not 1, 1). */
  float group_scale_min = 1.f;
  float group_scale_max = 1.f; ///< see group_scale_min
  /** SceneDatasetParameters::furniture_sizes (written to roles.json). */
  FurnitureSizes furniture_sizes = FurnitureSizes::Varied;
  std::vector<GeneratedScene> scenes; ///< the scenes, ids in order
  /** Distinct procedural parts, each written once as parts/part_NNNN.obj; vertices in the file
   * units of the scenes using them. */
  std::vector<pcl::PolygonMesh> parts;
};

/** The mesh folder a mesh axes file describes: its "root", relative to the file's folder.
 * \throws std::runtime_error if the file cannot be read or has no root. */
std::string meshFolderOf(const std::string& mesh_axes_file);

/** The parts file of part index i, relative to the data set folder ("parts/part_0007.obj"). */
std::string scenePartFile(int part);

/** Generate params.count scenes. Everything is drawn from one std::mt19937 seeded with
 * params.seed (raw output only), so a seed gives the same scenes everywhere.
 * \throws std::invalid_argument on bad parameters, std::runtime_error naming a missing or
 * unreadable real mesh or mesh_axes file. */
SceneDataset generateScenes(const SceneDatasetParameters& params);

/**
 * Write `DIR/scene_NNNN.json` (the JSON scene format of scene_io.h; real meshes referenced by
 * relative path, not copied), `DIR/parts/part_NNNN.obj`, and `DIR/roles.json`:
 * {"generator": ..., "seed": S, "scenes": {"scene_0000": {"object_00": "chair_at_desk", ...}}}.
 * The folder is created if missing. A non-empty folder is refused unless `overwrite`, and even
 * then only if it holds a roles.json written here (its scene and part files are then removed
 * first); a foreign folder is never written into.
 * \throws std::runtime_error with a one-line reason. `progress(done, total)` after each scene.
 */
void writeSceneDataset(const SceneDataset& dataset, const std::string& dir, bool overwrite,
                       const std::function<void(std::size_t, std::size_t)>& progress = {});

} // namespace ibs
} // namespace pcl
