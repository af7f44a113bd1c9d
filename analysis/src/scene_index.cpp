// SceneIndex: SceneContexts in an SQLite file (schema in scene_index.h).
#include "scene_index_bytes.h"

#include <pcl/ibs/analysis/scene_index.h>

#include <sqlite3.h>

#include <cstdlib>
#include <filesystem>
#include <map>

namespace pcl {
namespace ibs {

using index_bytes::fromBlob;
using index_bytes::toBlob;

namespace {

/** A writer waits this long for another writer (or a checkpoint) before giving up. */
constexpr int kBusyTimeoutMs = 60000;

const char* kSchema = R"sql(
CREATE TABLE meta(key TEXT PRIMARY KEY, value TEXT NOT NULL);
CREATE TABLE scenes(
  id INTEGER PRIMARY KEY,
  name TEXT NOT NULL UNIQUE,
  source TEXT NOT NULL,
  hash TEXT NOT NULL,
  undescribed INTEGER NOT NULL,
  levels INTEGER NOT NULL,
  parameters TEXT NOT NULL,
  added TEXT NOT NULL DEFAULT (datetime('now')));
CREATE TABLE objects(
  scene INTEGER NOT NULL REFERENCES scenes(id) ON DELETE CASCADE,
  position INTEGER NOT NULL,
  label INTEGER NOT NULL,
  name TEXT NOT NULL,
  depths INTEGER NOT NULL,
  PRIMARY KEY(scene, position));
CREATE TABLE hierarchy_nodes(
  scene INTEGER NOT NULL REFERENCES scenes(id) ON DELETE CASCADE,
  level INTEGER NOT NULL,
  node INTEGER NOT NULL,
  members BLOB NOT NULL,
  children BLOB NOT NULL,
  closeness REAL NOT NULL,
  forced INTEGER NOT NULL,
  PRIMARY KEY(scene, level, node));
CREATE TABLE relations(
  scene INTEGER NOT NULL REFERENCES scenes(id) ON DELETE CASCADE,
  position INTEGER NOT NULL,
  from_members BLOB NOT NULL,
  to_members BLOB NOT NULL,
  reference INTEGER NOT NULL,
  other INTEGER NOT NULL,
  shape BLOB NOT NULL, direction BLOB NOT NULL, distance BLOB NOT NULL, betti BLOB NOT NULL,
  dis BLOB NOT NULL, box BLOB NOT NULL, dis_signed BLOB NOT NULL,
  PRIMARY KEY(scene, position));
CREATE TABLE profiles(
  scene INTEGER NOT NULL REFERENCES scenes(id) ON DELETE CASCADE,
  object INTEGER NOT NULL,
  depth INTEGER NOT NULL,
  position INTEGER NOT NULL,
  relation INTEGER NOT NULL,
  PRIMARY KEY(scene, object, depth, position));
)sql";

class Statement {
public:
  Statement(sqlite3* db, const std::string& sql, const std::string& where) : where_(where) {
    if (sqlite3_prepare_v2(db, sql.c_str(), -1, &stmt_, nullptr) != SQLITE_OK)
      throw IndexError(where_ + ": " + sqlite3_errmsg(db));
  }
  ~Statement() { sqlite3_finalize(stmt_); }
  Statement(Statement&& other) noexcept : stmt_(other.stmt_), where_(std::move(other.where_)) {
    other.stmt_ = nullptr;
  }
  Statement(const Statement&) = delete;
  Statement& operator=(const Statement&) = delete;
  Statement& operator=(Statement&&) = delete;

  Statement& bind(int i, std::int64_t v) {
    check(sqlite3_bind_int64(stmt_, i, v));
    return *this;
  }
  Statement& bind(int i, double v) {
    check(sqlite3_bind_double(stmt_, i, v));
    return *this;
  }
  Statement& bind(int i, const std::string& text) {
    check(
        sqlite3_bind_text(stmt_, i, text.data(), static_cast<int>(text.size()), SQLITE_TRANSIENT));
    return *this;
  }
  Statement& blob(int i, const std::string& bytes) {
    check(bytes.empty() ? sqlite3_bind_zeroblob(stmt_, i, 0)
                        : sqlite3_bind_blob(stmt_, i, bytes.data(), static_cast<int>(bytes.size()),
                                            SQLITE_TRANSIENT));
    return *this;
  }
  /** True while there is a row. */
  bool step() {
    const int rc = sqlite3_step(stmt_);
    if (rc == SQLITE_ROW)
      return true;
    if (rc == SQLITE_DONE)
      return false;
    throw IndexError(where_ + ": " + sqlite3_errmsg(sqlite3_db_handle(stmt_)));
  }
  /** Runs an insert or update and readies the statement for the next one. */
  void run() {
    step();
    sqlite3_reset(stmt_);
    sqlite3_clear_bindings(stmt_);
  }
  std::int64_t integer(int col) const { return sqlite3_column_int64(stmt_, col); }
  double real(int col) const { return sqlite3_column_double(stmt_, col); }
  std::string text(int col) const {
    const auto* p = sqlite3_column_text(stmt_, col);
    return p ? std::string(reinterpret_cast<const char*>(p)) : std::string();
  }
  template <typename T, typename U>
  std::vector<U> array(int col, const char* what) const {
    const void* p = sqlite3_column_blob(stmt_, col);
    return fromBlob<T, U>(p, p ? static_cast<std::size_t>(sqlite3_column_bytes(stmt_, col)) : 0,
                          what);
  }

private:
  void check(int rc) {
    if (rc != SQLITE_OK)
      throw IndexError(where_ + ": " + sqlite3_errmsg(sqlite3_db_handle(stmt_)));
  }
  sqlite3_stmt* stmt_ = nullptr;
  std::string where_;
};

} // namespace

struct SceneIndex::Db {
  sqlite3* handle = nullptr;
  std::string path;
  ~Db() { sqlite3_close_v2(handle); }

  [[noreturn]] void fail(const std::string& what) const {
    throw IndexError("index '" + path + "': " + what + ": " + sqlite3_errmsg(handle));
  }
  void exec(const char* sql, const char* what) const {
    if (sqlite3_exec(handle, sql, nullptr, nullptr, nullptr) != SQLITE_OK)
      fail(what);
  }
  Statement statement(const std::string& sql) const {
    return Statement(handle, sql, "index '" + path + "'");
  }
  std::int64_t pragma(const char* name) const {
    Statement s = statement(std::string("PRAGMA ") + name);
    return s.step() ? s.integer(0) : 0;
  }
};

namespace {

/** A transaction rolled back unless committed (also when an exception leaves the scope). */
class Transaction {
public:
  Transaction(const SceneIndex::Db& db, const char* begin) : db_(db) {
    db_.exec(begin, "cannot begin a transaction");
  }
  ~Transaction() {
    if (!done_)
      sqlite3_exec(db_.handle, "ROLLBACK", nullptr, nullptr, nullptr);
  }
  void commit() {
    db_.exec("COMMIT", "cannot commit");
    done_ = true;
  }

private:
  const SceneIndex::Db& db_;
  bool done_ = false;
};

std::uint64_t parseHash(const std::string& hex) {
  return std::strtoull(hex.c_str(), nullptr, 16);
}

} // namespace

SceneIndex::SceneIndex(const std::string& path, Mode mode) : path_(path), db_(new Db) {
  db_->path = path;
  if (mode == Mode::Open && !std::filesystem::is_regular_file(path))
    throw IndexError("no index '" + path + "'");
  if (std::filesystem::is_directory(path))
    throw IndexError("index '" + path + "' is a folder");
  const int flags = SQLITE_OPEN_READWRITE | (mode == Mode::Create ? SQLITE_OPEN_CREATE : 0);
  if (sqlite3_open_v2(path.c_str(), &db_->handle, flags, nullptr) != SQLITE_OK)
    db_->fail("cannot open");
  sqlite3_extended_result_codes(db_->handle, 1);
  sqlite3_busy_timeout(db_->handle, kBusyTimeoutMs);

  // Look before writing anything: reading the header fails on a file that is not SQLite.
  std::int64_t application_id = 0, tables = 0;
  {
    sqlite3_stmt* raw = nullptr;
    int rc = sqlite3_prepare_v2(db_->handle, "PRAGMA application_id", -1, &raw, nullptr);
    if (rc == SQLITE_OK)
      rc = sqlite3_step(raw);
    if (rc == SQLITE_ROW)
      application_id = sqlite3_column_int64(raw, 0);
    sqlite3_finalize(raw);
    if ((rc & 0xff) == SQLITE_NOTADB)
      throw IndexError("'" + path + "' is not a pcl_ibs index (not an SQLite database)");
    if (rc != SQLITE_ROW)
      db_->fail("cannot read");
  }
  {
    Statement s = db_->statement("SELECT count(*) FROM sqlite_master");
    tables = s.step() ? s.integer(0) : 0;
  }
  if (application_id != kApplicationId) {
    if (application_id != 0 || tables != 0)
      throw IndexError("'" + path + "' is not a pcl_ibs index (a foreign SQLite database)");
    if (mode == Mode::Open)
      throw IndexError("'" + path + "' is not a pcl_ibs index (an empty SQLite database)");
    // A new file: make it an index, in one transaction.
    db_->exec("PRAGMA journal_mode=WAL", "cannot switch to WAL");
    Transaction t(*db_, "BEGIN IMMEDIATE");
    db_->exec(kSchema, "cannot create the schema");
    Statement meta = db_->statement("INSERT INTO meta(key, value) VALUES (?, ?)");
    meta.bind(1, std::string("schema_version")).bind(2, std::to_string(kSchemaVersion)).run();
    meta.bind(1, std::string("application")).bind(2, std::string("pcl_ibs scene index")).run();
    db_->exec(("PRAGMA application_id=" + std::to_string(kApplicationId)).c_str(),
              "cannot set the application id");
    t.commit();
  } else {
    Statement s = db_->statement("SELECT value FROM meta WHERE key = 'schema_version'");
    const std::string version = s.step() ? s.text(0) : std::string("none");
    if (version != std::to_string(kSchemaVersion))
      throw IndexError("index '" + path + "' has schema version " + version +
                       ", this pcl_ibs reads version " + std::to_string(kSchemaVersion));
  }
  db_->exec("PRAGMA foreign_keys=ON", "cannot enable foreign keys");
}

SceneIndex::~SceneIndex() = default;

bool SceneIndex::contains(const std::string& name, std::uint64_t hash,
                          const std::string& parameters) const {
  Statement s =
      db_->statement("SELECT 1 FROM scenes WHERE name = ? AND hash = ? AND parameters = ?");
  s.bind(1, name).bind(2, hashToHex(hash)).bind(3, parameters);
  return s.step();
}

void SceneIndex::add(const SceneContexts& c, const std::string& source, std::uint64_t hash,
                     const std::string& parameters) {
  if (c.name.empty())
    throw IndexError("index '" + path_ + "': a scene needs a name");
  Transaction t(*db_, "BEGIN IMMEDIATE");
  db_->statement("DELETE FROM scenes WHERE name = ?").bind(1, c.name).run();
  Statement scene = db_->statement("INSERT INTO scenes(name, source, hash, undescribed, levels, "
                                   "parameters) VALUES (?, ?, ?, ?, ?, ?)");
  scene.bind(1, c.name)
      .bind(2, source)
      .bind(3, hashToHex(hash))
      .bind(4, static_cast<std::int64_t>(c.undescribed))
      .bind(5, static_cast<std::int64_t>(c.hierarchy.levels.size()))
      .bind(6, parameters)
      .run();
  const std::int64_t id = sqlite3_last_insert_rowid(db_->handle);

  Statement node = db_->statement("INSERT INTO hierarchy_nodes VALUES (?, ?, ?, ?, ?, ?, ?)");
  for (std::size_t level = 0; level < c.hierarchy.levels.size(); ++level)
    for (std::size_t k = 0; k < c.hierarchy.levels[level].size(); ++k) {
      const HierarchyNode& n = c.hierarchy.levels[level][k];
      node.bind(1, id)
          .bind(2, static_cast<std::int64_t>(level))
          .bind(3, static_cast<std::int64_t>(k))
          .blob(4, toBlob<std::uint32_t>(n.members))
          .blob(5, toBlob<std::uint32_t>(n.children))
          .bind(6, n.closeness)
          .bind(7, std::int64_t(n.forced ? 1 : 0))
          .run();
    }
  Statement relation =
      db_->statement("INSERT INTO relations VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?)");
  for (std::size_t k = 0; k < c.relations.size(); ++k) {
    const CommunityRelation& r = c.relations[k];
    relation.bind(1, id)
        .bind(2, static_cast<std::int64_t>(k))
        .blob(3, toBlob<std::uint32_t>(r.from))
        .blob(4, toBlob<std::uint32_t>(r.to))
        .bind(5, static_cast<std::int64_t>(r.descriptor.reference))
        .bind(6, static_cast<std::int64_t>(r.descriptor.other));
    int column = 7;
    for (const auto& part : index_bytes::descriptorParts())
      relation.blob(column++, toBlob<float>(r.descriptor.*part.member));
    relation.run();
  }
  Statement object = db_->statement("INSERT INTO objects VALUES (?, ?, ?, ?, ?)");
  Statement profile = db_->statement("INSERT INTO profiles VALUES (?, ?, ?, ?, ?)");
  for (std::size_t k = 0; k < c.objects.size(); ++k) {
    const ObjectContext& o = c.objects[k];
    object.bind(1, id)
        .bind(2, static_cast<std::int64_t>(k))
        .bind(3, static_cast<std::int64_t>(o.label))
        .bind(4, o.name)
        .bind(5, static_cast<std::int64_t>(o.profile.size()))
        .run();
    for (std::size_t d = 0; d < o.profile.size(); ++d)
      for (std::size_t p = 0; p < o.profile[d].size(); ++p) {
        if (o.profile[d][p] >= c.relations.size())
          throw IndexError("index '" + path_ + "': scene '" + c.name + "' object '" + o.name +
                           "' has a profile entry past its relations");
        profile.bind(1, id)
            .bind(2, static_cast<std::int64_t>(k))
            .bind(3, static_cast<std::int64_t>(d))
            .bind(4, static_cast<std::int64_t>(p))
            .bind(5, static_cast<std::int64_t>(o.profile[d][p]))
            .run();
      }
  }
  t.commit();
}

bool SceneIndex::remove(const std::string& name) {
  Transaction t(*db_, "BEGIN IMMEDIATE");
  db_->statement("DELETE FROM scenes WHERE name = ?").bind(1, name).run();
  const bool removed = sqlite3_changes(db_->handle) > 0;
  t.commit();
  return removed;
}

std::vector<IndexedScene> SceneIndex::list() const {
  Statement s = db_->statement("SELECT name, source, hash, parameters, "
                               "(SELECT count(*) FROM objects WHERE objects.scene = scenes.id), "
                               "(SELECT count(*) FROM relations WHERE relations.scene = scenes.id) "
                               "FROM scenes ORDER BY name");
  std::vector<IndexedScene> out;
  while (s.step()) {
    IndexedScene e;
    e.name = s.text(0);
    e.source = s.text(1);
    e.hash = parseHash(s.text(2));
    e.parameters = s.text(3);
    e.objects = static_cast<std::size_t>(s.integer(4));
    e.relations = static_cast<std::size_t>(s.integer(5));
    out.push_back(std::move(e));
  }
  return out;
}

namespace {

/** Reads every scene whose name matches `where` (all when empty), by name. */
std::vector<SceneContexts> loadScenes(const SceneIndex::Db& db, const std::string* name) {
  // One read transaction: a snapshot, whatever a writer commits meanwhile.
  Transaction t(db, "BEGIN");
  const std::string filter = name ? " WHERE name = ?" : "";
  Statement scenes =
      db.statement("SELECT id, name, undescribed, levels FROM scenes" + filter + " ORDER BY name");
  if (name)
    scenes.bind(1, *name);
  std::vector<SceneContexts> out;
  std::map<std::int64_t, std::size_t> of_id;
  while (scenes.step()) {
    SceneContexts c;
    c.name = scenes.text(1);
    c.undescribed = static_cast<std::size_t>(scenes.integer(2));
    c.hierarchy.levels.resize(static_cast<std::size_t>(scenes.integer(3)));
    of_id[scenes.integer(0)] = out.size();
    out.push_back(std::move(c));
  }
  const std::string scene_filter =
      name ? " WHERE scene = (SELECT id FROM scenes WHERE name = ?)" : "";
  auto query = [&](const std::string& sql) {
    Statement s = db.statement(sql + scene_filter + " ORDER BY 1, 2, 3");
    if (name)
      s.bind(1, *name);
    return s;
  };
  auto sceneOf = [&](std::int64_t id) -> SceneContexts& {
    const auto it = of_id.find(id);
    if (it == of_id.end())
      throw IndexError("index '" + db.path + "' has rows of a scene it does not list");
    return out[it->second];
  };
  {
    Statement s = query("SELECT scene, level, node, members, children, closeness, forced "
                        "FROM hierarchy_nodes");
    while (s.step()) {
      SceneContexts& c = sceneOf(s.integer(0));
      const auto level = static_cast<std::size_t>(s.integer(1));
      if (level >= c.hierarchy.levels.size() ||
          static_cast<std::size_t>(s.integer(2)) != c.hierarchy.levels[level].size())
        throw IndexError("index '" + db.path + "': scene '" + c.name + "' has a broken hierarchy");
      HierarchyNode n;
      n.members = s.array<std::uint32_t, std::uint32_t>(3, "hierarchy members");
      n.children = s.array<std::uint32_t, std::size_t>(4, "hierarchy children");
      n.closeness = s.real(5);
      n.forced = s.integer(6) != 0;
      c.hierarchy.levels[level].push_back(std::move(n));
    }
  }
  {
    Statement s = query("SELECT scene, position, from_members, to_members, reference, other, "
                        "shape, direction, distance, betti, dis, box, dis_signed FROM relations");
    while (s.step()) {
      SceneContexts& c = sceneOf(s.integer(0));
      CommunityRelation r;
      r.from = s.array<std::uint32_t, std::uint32_t>(2, "relation from");
      r.to = s.array<std::uint32_t, std::uint32_t>(3, "relation to");
      r.descriptor.reference = static_cast<std::uint32_t>(s.integer(4));
      r.descriptor.other = static_cast<std::uint32_t>(s.integer(5));
      int column = 6;
      for (const auto& part : index_bytes::descriptorParts())
        r.descriptor.*part.member = s.array<float, float>(column++, part.column);
      c.relations.push_back(std::move(r));
    }
  }
  {
    Statement s = query("SELECT scene, position, label, name, depths FROM objects");
    while (s.step()) {
      SceneContexts& c = sceneOf(s.integer(0));
      ObjectContext o;
      o.label = static_cast<std::uint32_t>(s.integer(2));
      o.name = s.text(3);
      o.profile.resize(static_cast<std::size_t>(s.integer(4)));
      c.objects.push_back(std::move(o));
    }
  }
  {
    Statement s = query("SELECT scene, object, depth, position, relation FROM profiles");
    while (s.step()) {
      SceneContexts& c = sceneOf(s.integer(0));
      const auto object = static_cast<std::size_t>(s.integer(1));
      const auto depth = static_cast<std::size_t>(s.integer(2));
      const auto relation = static_cast<std::size_t>(s.integer(4));
      if (object >= c.objects.size() || depth >= c.objects[object].profile.size() ||
          relation >= c.relations.size())
        throw IndexError("index '" + db.path + "': scene '" + c.name + "' has a broken profile");
      c.objects[object].profile[depth].push_back(relation);
    }
  }
  t.commit();
  return out;
}

} // namespace

SceneContexts SceneIndex::load(const std::string& name) const {
  std::vector<SceneContexts> found = loadScenes(*db_, &name);
  if (found.empty())
    throw IndexError("index '" + path_ + "' has no scene '" + name + "'");
  return std::move(found.front());
}

std::vector<SceneContexts> SceneIndex::loadAll() const {
  return loadScenes(*db_, nullptr);
}

} // namespace ibs
} // namespace pcl
