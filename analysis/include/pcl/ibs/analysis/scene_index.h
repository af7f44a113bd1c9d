#pragma once
/**
 * \file scene_index.h
 * The retrieval index (thesis 4.3): scenes as retrieval sees them (SceneContexts: hierarchy,
 * community relations, profiles) kept in one SQLite file, so a query never recomputes an IBS.
 *
 * \code
 * pcl::ibs::SceneIndex index("rooms.sqlite", pcl::ibs::SceneIndex::Mode::Create);
 * const pcl::ibs::IndexRun run = pcl::ibs::indexScenes(index, {"a.json", "b.json"}, {});
 * const std::vector<pcl::ibs::SceneContexts> database = index.loadAll();
 * \endcode
 *
 * The file. PRAGMA application_id = kApplicationId marks it as ours, table `meta` holds
 * schema_version = kSchemaVersion; any other SQLite file, a file that is not SQLite, or an index
 * of another schema version is refused with a one-line IndexError before anything is written.
 * Journal mode WAL (readers see the last committed state while a writer adds) and a busy timeout,
 * so several processes can share the file. Schema (version 1):
 *
 *   meta(key TEXT PRIMARY KEY, value TEXT)                     schema_version, application
 *   scenes(id INTEGER PRIMARY KEY, name TEXT UNIQUE, source TEXT, hash TEXT (16 hex digits),
 *          undescribed INTEGER, levels INTEGER, parameters TEXT (JSON), added TEXT)
 *   objects(scene, position, label, name, depths)               position = order in the scene
 *   hierarchy_nodes(scene, level, node, members BLOB, children BLOB, closeness REAL,
 *                   forced INTEGER)                             level, node 0-based
 *   relations(scene, position, from_members BLOB, to_members BLOB, reference, other,
 *             shape, direction, distance, betti, dis, box, dis_signed BLOB)
 *   profiles(scene, object, depth, position, relation)          depth 0-based, relation = position
 *
 * Every child row references scenes(id) ON DELETE CASCADE. BLOBs are little-endian arrays:
 * uint32 for labels and node indices, float32 for descriptor parts (NaN kept bit for bit).
 *
 * Atomicity: add() writes a scene in one transaction that first deletes an earlier version of
 * the same name, so a reader, or a run killed at any moment, sees the old scene or the new one,
 * never a part. A scene's content hash (sceneContentHash) covers the scene file and every mesh
 * or cloud it references, so indexScenes() skips a scene whose files did not change.
 */
#include <pcl/ibs/analysis/scene_contexts.h>
#include <pcl/ibs/progress.h>
#include <pcl/ibs/scene_io.h>

#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace pcl {
namespace ibs {

/** The index file cannot be used (not an index, other schema, SQLite failure). what() is one
 * line naming the file. */
class IndexError : public std::runtime_error {
public:
  using std::runtime_error::runtime_error;
};

/** One indexed scene as list() gives it. */
struct IndexedScene {
  std::string name;
  std::string source;      ///< the scene file as it was given to add()
  std::uint64_t hash = 0;  ///< sceneContentHash at add()
  std::size_t objects = 0; ///< number of objects
  std::size_t relations = 0;
  std::string parameters; ///< JSON text of the parameters it was computed with
};

class SceneIndex {
public:
  /** 2 since the IBS importance weights became independent of a polygon's first corner (triangles
   * from its centre): a version-1 index holds descriptors of the old weights, so it is refused
   * rather than mixed with new ones. */
  static constexpr int kSchemaVersion = 2;
  /** PRAGMA application_id of an index: "PIBS". */
  static constexpr std::int32_t kApplicationId = 0x50494253;

  enum class Mode {
    Create, ///< create the file if it is missing (to add scenes)
    Open    ///< the file must exist and be an index (to read)
  };

  /** \throws IndexError (one line naming the file) if it cannot be opened or is not an index of
   * this schema version; the file is then left as it was. */
  SceneIndex(const std::string& path, Mode mode);
  ~SceneIndex();
  SceneIndex(const SceneIndex&) = delete;
  SceneIndex& operator=(const SceneIndex&) = delete;

  const std::string& path() const { return path_; }

  /** True if a scene of this name is indexed with this content hash and was computed with these
   * parameters (parametersJson's text): a scene indexed with other parameters is not "contained",
   * so a run with new parameters recomputes and replaces it instead of keeping descriptors its
   * queries would compare with ones computed another way. */
  bool contains(const std::string& name, std::uint64_t hash, const std::string& parameters) const;
  /** Adds (or replaces, by contexts.name) a scene in one transaction. `parameters`: JSON text
   * recorded with it. \throws IndexError; nothing is changed then. */
  void add(const SceneContexts& contexts, const std::string& source, std::uint64_t hash,
           const std::string& parameters = "{}");
  /** Removes a scene; false if it was not indexed. */
  bool remove(const std::string& name);

  /** Every indexed scene, by name. */
  std::vector<IndexedScene> list() const;
  /** A scene as stored. \throws IndexError if it is not indexed. */
  SceneContexts load(const std::string& name) const;
  /** Every scene as stored, by name, read in one snapshot. */
  std::vector<SceneContexts> loadAll() const;

  struct Db; ///< the SQLite connection (scene_index.cpp)

private:
  std::string path_;
  std::unique_ptr<Db> db_;
};

/** FNV-1a 64 over the scene file's bytes and, for a JSON scene, the name and bytes of every
 * mesh or cloud file it references (so a changed mesh changes the hash). A referenced file that
 * cannot be read adds its name only (loading the scene then reports it).
 * \throws IndexError if the scene file itself cannot be read. */
std::uint64_t sceneContentHash(const std::string& scene_path);
/** 16 lowercase hex digits. */
std::string hashToHex(std::uint64_t hash);

/** The one byte encoding of SceneContexts (the index's MPI messages use it too): versioned,
 * little-endian, lengths checked on decode. \throws IndexError on malformed bytes. */
std::string encodeContexts(const SceneContexts& contexts);
SceneContexts decodeContexts(const std::string& bytes);

struct IndexParameters {
  SceneContextParameters contexts;
  SceneLoadOptions load;
  /** Recompute and replace a scene even when its content hash is indexed. */
  bool force = false;
};
/** The parameters as the JSON text stored with each scene. */
std::string parametersJson(const IndexParameters& params);

/** One scene of an index run, computed but not yet written: what a worker hands the writer. */
struct PreparedScene {
  enum class Status { Computed, Skipped, Failed };
  Status status = Status::Failed;
  std::string path;
  std::string name; ///< the file's stem
  std::uint64_t hash = 0;
  std::string error;      ///< one line, when Failed
  SceneContexts contexts; ///< when Computed
  /** When Computed: the hierarchy's stability over tau = 0.1 ... 0.5 (appendix C), read off the
   * same interaction matrices as the indexed hierarchy. Computing it costs a few Algorithm 1
   * runs on those matrices (milliseconds), whereas `pcl_ibs hierarchy` would compute the scene's
   * IBS again (minutes a room); it is reported, not stored in the index. */
  HierarchyStability stability;
  double compute_ms = 0.0;
};
/** A scene refused before any work (e.g. its name taken by an earlier path): Failed. */
PreparedScene rejectedScene(const std::string& path, const std::string& error);
/** Encoding of a PreparedScene (MPI); the contexts part is encodeContexts. */
std::string encodePrepared(const PreparedScene& prepared);
PreparedScene decodePrepared(const std::string& bytes);

/** (name, hash) of indexed scenes, as a worker without the database sees them. */
using IndexedPredicate = std::function<bool(const std::string& name, std::uint64_t hash)>;

/** Hash, skip if `indexed` says so (unless params.force), load, describeContexts. Never throws
 * for a bad scene: the failure is the result's error. */
PreparedScene prepareScene(const std::string& path, const IndexParameters& params,
                           const IndexedPredicate& indexed);

/** What an index run did, per scene in the order given. */
struct IndexOutcome {
  PreparedScene::Status status = PreparedScene::Status::Failed;
  std::string path;
  std::string name;
  std::string error;
  std::size_t objects = 0;
  std::size_t relations = 0;
  HierarchyStability stability; ///< the prepared scene's, when Computed
  double compute_ms = 0.0;
  double write_ms = 0.0;
};
struct IndexRun {
  std::vector<IndexOutcome> scenes;
  std::size_t added = 0, skipped = 0, failed = 0;
};

/** Gamma over tau of the scenes a run computed, over the scenes whose gamma is defined: the
 * mean of the scenes' means and the lowest gamma of any pair of taus in any scene (as
 * scripts/retrieval.sh summarises `pcl_ibs hierarchy`'s outputs, beside the thesis's 0.989 /
 * 0.779). */
struct RunStability {
  std::size_t scenes = 0;  ///< scenes computed
  std::size_t defined = 0; ///< of those, scenes whose gamma is defined
  double mean = 0.0;       ///< NaN when none is defined
  double minimum = 0.0;    ///< lowest pair gamma; NaN when none is defined
};
RunStability runStability(const IndexRun& run);

/** Writes a prepared scene (Computed: add; else nothing) and says what became of it; a write
 * failure becomes a Failed outcome. */
IndexOutcome commitPrepared(SceneIndex& index, const PreparedScene& prepared,
                            const std::string& parameters);
/** Collects an outcome into a run's counts. */
void record(IndexRun& run, IndexOutcome outcome);

/** Scene file names sharing a stem (the scene's name) with an earlier one in `paths`: the error
 * for each such path (empty for the others). */
std::vector<std::string> duplicateNames(const std::vector<std::string>& paths);

/** The whole run in one process: each scene prepared and added in its own transaction, a
 * failing scene recorded and the rest carried on; `on_scene` is called after each. */
using OutcomeCallback = std::function<void(const IndexOutcome&)>;
IndexRun indexScenes(SceneIndex& index, const std::vector<std::string>& paths,
                     const IndexParameters& params, const OutcomeCallback& on_scene = {});

} // namespace ibs
} // namespace pcl
