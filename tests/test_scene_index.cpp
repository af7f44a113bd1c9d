// The retrieval index (analysis/scene_index.h): what is stored comes back field by field, a
// re-added scene replaces the old one in one transaction, unchanged scenes are skipped by their
// content hash, and files that are not an index of this schema are refused untouched.
#include "index_scenes.h"
#include "scratch_dir.h"

#include <pcl/ibs/analysis/scene_index.h>
#include <pcl/ibs/scene_io.h>

#include <gtest/gtest.h>

#include <sqlite3.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iterator>
#include <limits>

namespace {

namespace fs = std::filesystem;
using pcl::ibs::IndexError;
using pcl::ibs::PreparedScene;
using pcl::ibs::SceneContexts;
using pcl::ibs::SceneIndex;
using pcl_ibs_test::sameContexts;

std::string readBytes(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

/** Runs SQL on a file with plain SQLite (to make foreign or altered databases). */
void sql(const fs::path& path, const std::string& text) {
  sqlite3* db = nullptr;
  ASSERT_EQ(sqlite3_open(path.c_str(), &db), SQLITE_OK);
  char* error = nullptr;
  EXPECT_EQ(sqlite3_exec(db, text.c_str(), nullptr, nullptr, &error), SQLITE_OK)
      << (error ? error : "");
  sqlite3_free(error);
  sqlite3_close(db);
}

std::int64_t count(const fs::path& path, const std::string& query) {
  sqlite3* db = nullptr;
  sqlite3_open(path.c_str(), &db);
  sqlite3_stmt* stmt = nullptr;
  sqlite3_prepare_v2(db, query.c_str(), -1, &stmt, nullptr);
  const std::int64_t n = sqlite3_step(stmt) == SQLITE_ROW ? sqlite3_column_int64(stmt, 0) : -1;
  sqlite3_finalize(stmt);
  sqlite3_close(db);
  return n;
}

/** A scene's contexts built by hand: every field set, NaN and empty parts, an empty profile
 * depth, a forced node. */
SceneContexts synthetic(const std::string& name, float seed) {
  SceneContexts c;
  c.name = name;
  c.undescribed = 2;
  pcl::ibs::HierarchyNode leaf;
  for (std::uint32_t label : {1u, 2u, 3u}) {
    leaf.members = {label};
    c.hierarchy.levels.resize(1);
    c.hierarchy.levels[0].push_back(leaf);
  }
  pcl::ibs::HierarchyNode pair{{1, 2}, {0, 1}, 0.4 + seed, false};
  pcl::ibs::HierarchyNode alone{{3}, {2}, 0.0, false};
  pcl::ibs::HierarchyNode root{{1, 2, 3}, {0, 1}, 0.1 / 3.0, true};
  c.hierarchy.levels.push_back({pair, alone});
  c.hierarchy.levels.push_back({root});
  for (int k = 0; k < 3; ++k) {
    pcl::ibs::CommunityRelation r;
    r.from = {static_cast<std::uint32_t>(k + 1)};
    r.to = k == 2 ? std::vector<std::uint32_t>{1, 2} : std::vector<std::uint32_t>{2};
    r.descriptor.reference = r.from.front();
    r.descriptor.other = r.to.front();
    for (int i = 0; i < 250; ++i)
      r.descriptor.shape.push_back(seed + 0.001f * static_cast<float>(i * (k + 1)));
    r.descriptor.direction.assign(10, 0.1f * seed);
    r.descriptor.distance.assign(10, std::numeric_limits<float>::quiet_NaN());
    r.descriptor.betti = {1.f, 0.f};
    r.descriptor.dis = {0.25f, -0.f};
    // box left empty: a baseline not computed
    r.descriptor.dis_signed = {-1.5f, std::numeric_limits<float>::infinity()};
    c.relations.push_back(r);
  }
  c.objects.push_back({1, "table", {{0}, {2}}});
  c.objects.push_back({2, "cup \"blue\" ü", {{1}, {}}});
  c.objects.push_back({3, "lamp", {}});
  return c;
}

TEST(SceneIndex, SyntheticContextsRoundTripFieldByField) {
  pcl_ibs_test::ScratchDir dir("scene_index");
  const fs::path db = dir.path() / "index.sqlite";
  const SceneContexts b = synthetic("b_scene", 0.5f), a = synthetic("a_scene", 0.25f);
  {
    SceneIndex index(db.string(), SceneIndex::Mode::Create);
    index.add(b, "b.json", 0xfedcba9876543210ULL);
    index.add(a, "a.json", 1);
  }
  SceneIndex index(db.string(), SceneIndex::Mode::Open);
  EXPECT_TRUE(sameContexts(index.load("b_scene"), b));
  const auto all = index.loadAll();
  ASSERT_EQ(all.size(), 2u);
  EXPECT_TRUE(sameContexts(all[0], a)) << "loadAll is ordered by name";
  EXPECT_TRUE(sameContexts(all[1], b));
  const auto listed = index.list();
  ASSERT_EQ(listed.size(), 2u);
  EXPECT_EQ(listed[1].name, "b_scene");
  EXPECT_EQ(listed[1].objects, 3u);
  EXPECT_EQ(listed[1].relations, 3u);
  EXPECT_EQ(listed[1].hash, 0xfedcba9876543210ULL);
  EXPECT_TRUE(index.contains("b_scene", 0xfedcba9876543210ULL, "{}"));
  EXPECT_FALSE(index.contains("b_scene", 1, "{}"));
  EXPECT_FALSE(index.contains("b_scene", 0xfedcba9876543210ULL, R"({"max_depth":2})"))
      << "the same content computed with other parameters is not what a run with them would add";
  EXPECT_THROW(index.load("c_scene"), IndexError);
  sqlite3* raw = nullptr;
  sqlite3_open(db.c_str(), &raw);
  sqlite3_stmt* stmt = nullptr;
  sqlite3_prepare_v2(raw, "PRAGMA journal_mode", -1, &stmt, nullptr);
  ASSERT_EQ(sqlite3_step(stmt), SQLITE_ROW);
  EXPECT_STREQ(reinterpret_cast<const char*>(sqlite3_column_text(stmt, 0)), "wal");
  sqlite3_finalize(stmt);
  sqlite3_close(raw);
  EXPECT_EQ(count(db, "PRAGMA application_id"), SceneIndex::kApplicationId);
}

TEST(SceneIndex, EncodingRoundTripsAndRefusesTruncatedBytes) {
  const SceneContexts c = synthetic("s", 0.75f);
  const std::string bytes = pcl::ibs::encodeContexts(c);
  EXPECT_TRUE(sameContexts(pcl::ibs::decodeContexts(bytes), c));
  for (const std::size_t cut : {std::size_t(0), std::size_t(5), bytes.size() / 2, bytes.size() - 1})
    EXPECT_THROW(pcl::ibs::decodeContexts(bytes.substr(0, cut)), IndexError) << cut;
  EXPECT_THROW(pcl::ibs::decodeContexts(bytes + "x"), IndexError);

  PreparedScene p;
  p.status = PreparedScene::Status::Computed;
  p.path = "/data/s.json";
  p.name = "s";
  p.hash = 42;
  p.compute_ms = 12.5;
  p.contexts = c;
  const PreparedScene q = pcl::ibs::decodePrepared(pcl::ibs::encodePrepared(p));
  EXPECT_EQ(q.status, p.status);
  EXPECT_EQ(q.path, p.path);
  EXPECT_EQ(q.hash, p.hash);
  EXPECT_EQ(q.compute_ms, p.compute_ms);
  EXPECT_TRUE(sameContexts(q.contexts, c));
}

TEST(SceneIndex, RealSceneRoundTripsFieldByField) {
  pcl_ibs_test::ScratchDir dir("scene_index");
  const std::string path = pcl_ibs_test::writeBoxScene(dir.path(), "boxes", 1);
  const pcl::ibs::Scene scene = pcl::ibs::loadScene(path);
  const SceneContexts c = pcl::ibs::describeContexts(scene, pcl_ibs_test::quickContextParameters());
  ASSERT_EQ(c.name, "boxes");
  ASSERT_EQ(c.objects.size(), 4u);
  ASSERT_FALSE(c.relations.empty());
  ASSERT_GE(c.hierarchy.levels.size(), 2u);
  const fs::path db = dir.path() / "index.sqlite";
  SceneIndex(db.string(), SceneIndex::Mode::Create).add(c, path, pcl::ibs::sceneContentHash(path));
  SceneIndex index(db.string(), SceneIndex::Mode::Open);
  EXPECT_TRUE(sameContexts(index.load("boxes"), c));
  EXPECT_TRUE(sameContexts(pcl::ibs::decodeContexts(pcl::ibs::encodeContexts(c)), c));
}

TEST(SceneIndex, ReAddingReplacesTheSceneAndAFailedAddChangesNothing) {
  pcl_ibs_test::ScratchDir dir("scene_index");
  const fs::path db = dir.path() / "index.sqlite";
  SceneIndex index(db.string(), SceneIndex::Mode::Create);
  SceneContexts first = synthetic("room", 0.1f);
  index.add(first, "room.json", 1);
  index.add(synthetic("other", 0.2f), "other.json", 2);
  SceneContexts second = synthetic("room", 0.9f);
  second.relations.pop_back();
  second.objects[0].profile = {{0}, {1}};
  index.add(second, "room.json", 3);
  EXPECT_TRUE(sameContexts(index.load("room"), second));
  EXPECT_EQ(index.list().size(), 2u);
  EXPECT_EQ(count(db, "SELECT count(*) FROM relations"), 5); // 2 + 3: the old rows are gone
  EXPECT_EQ(count(db, "SELECT count(*) FROM scenes WHERE name = 'room'"), 1);

  // A scene that fails half way (a profile entry past its relations, found after the hierarchy
  // and relations rows are written) is rolled back: the stored version stays whole.
  SceneContexts broken = synthetic("room", 0.5f);
  broken.objects[2].profile = {{7}};
  EXPECT_THROW(index.add(broken, "room.json", 4), IndexError);
  EXPECT_TRUE(sameContexts(index.load("room"), second));
  EXPECT_TRUE(index.contains("room", 3, "{}"));
  EXPECT_EQ(count(db, "SELECT count(*) FROM relations"), 5);
  EXPECT_EQ(count(db, "SELECT count(*) FROM pragma_foreign_key_check"), 0) << "dangling rows";
  EXPECT_TRUE(index.remove("room"));
  EXPECT_FALSE(index.remove("room"));
  EXPECT_EQ(count(db, "SELECT count(*) FROM relations"), 3);
  EXPECT_EQ(count(db, "SELECT count(*) FROM profiles WHERE scene NOT IN (SELECT id FROM scenes)"),
            0);
}

/** A run's stability on scenes whose gammas are given: the skipped scene and the scene whose
 * gamma is undefined (no pair of taus comparable) are left out, the others' means averaged. */
TEST(RunStability, AveragesTheComputedScenesWithADefinedGamma) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const auto outcome = [](PreparedScene::Status status, double mean, double minimum) {
    pcl::ibs::IndexOutcome o;
    o.status = status;
    o.stability.taus = {0.1, 0.2};
    o.stability.gammas = {minimum};
    o.stability.mean = mean;
    o.stability.minimum = minimum;
    return o;
  };
  pcl::ibs::IndexRun run;
  run.scenes = {outcome(PreparedScene::Status::Computed, 1.0, 1.0),
                outcome(PreparedScene::Status::Computed, 0.5, 0.25),
                outcome(PreparedScene::Status::Computed, nan, nan),
                outcome(PreparedScene::Status::Skipped, 0.0, -1.0)};
  const pcl::ibs::RunStability total = pcl::ibs::runStability(run);
  EXPECT_EQ(total.scenes, 3u);
  EXPECT_EQ(total.defined, 2u);
  EXPECT_DOUBLE_EQ(total.mean, 0.75);
  EXPECT_DOUBLE_EQ(total.minimum, 0.25);
}

/** Each scene a run computed carries the stability over tau that `pcl_ibs hierarchy` gives the
 * same scene (the same IBS and matrices, five taus), so gamma-hat needs no second IBS; the
 * run's figure is the mean of the scenes' means and the lowest pair gamma. */
void expectStabilityOfEachHierarchy(const pcl::ibs::IndexRun& run,
                                    const std::vector<std::string>& paths,
                                    const pcl::ibs::IndexParameters& params) {
  for (std::size_t k = 0; k < paths.size(); ++k) {
    const pcl::ibs::HierarchyStability& s = run.scenes[k].stability;
    ASSERT_EQ(s.taus.size(), 5u);
    ASSERT_EQ(s.gammas.size(), 10u);
    pcl::ibs::SceneHierarchy builder;
    builder.setParameters(params.contexts.hierarchy);
    const pcl::ibs::SceneHierarchyResult r = builder.compute(pcl::ibs::loadScene(paths[k]));
    const pcl::ibs::HierarchyStability alone = pcl::ibs::hierarchyStability(r.interactions);
    for (std::size_t g = 0; g < s.gammas.size(); ++g) {
      EXPECT_EQ(std::isnan(s.gammas[g]), std::isnan(alone.gammas[g])) << k << " " << g;
      if (!std::isnan(s.gammas[g])) {
        EXPECT_NEAR(s.gammas[g], alone.gammas[g], 1e-12) << k << " " << g;
        EXPECT_GE(s.gammas[g], -1.0);
        EXPECT_LE(s.gammas[g], 1.0);
      }
    }
  }
  EXPECT_EQ(pcl::ibs::runStability(run).scenes, paths.size());
  // Across ranks the stability travels with the prepared scene.
  const PreparedScene p = pcl::ibs::prepareScene(paths.back(), params, {});
  const PreparedScene q = pcl::ibs::decodePrepared(pcl::ibs::encodePrepared(p));
  ASSERT_EQ(q.stability.gammas.size(), p.stability.gammas.size());
  for (std::size_t g = 0; g < p.stability.gammas.size(); ++g)
    EXPECT_EQ(std::isnan(q.stability.gammas[g]) ? -9.0 : q.stability.gammas[g],
              std::isnan(p.stability.gammas[g]) ? -9.0 : p.stability.gammas[g]);
}

TEST(SceneIndex, IndexScenesSkipsUnchangedScenesAndRedoesChangedOnes) {
  pcl_ibs_test::ScratchDir dir("scene_index");
  const std::vector<std::string> paths = {pcl_ibs_test::writeBoxScene(dir.path(), "s0", 0),
                                          pcl_ibs_test::writeBoxScene(dir.path(), "s1", 1)};
  pcl::ibs::IndexParameters params;
  params.contexts = pcl_ibs_test::quickContextParameters();
  SceneIndex index((dir.path() / "index.sqlite").string(), SceneIndex::Mode::Create);
  const auto first = pcl::ibs::indexScenes(index, paths, params);
  EXPECT_EQ(first.added, 2u);
  EXPECT_EQ(first.failed, 0u) << first.scenes[0].error;
  expectStabilityOfEachHierarchy(first, paths, params);
  const auto again = pcl::ibs::indexScenes(index, paths, params);
  EXPECT_EQ(again.skipped, 2u);
  EXPECT_EQ(again.added, 0u);
  EXPECT_EQ(pcl::ibs::runStability(again).scenes, 0u); // nothing computed, nothing to report
  EXPECT_TRUE(std::isnan(pcl::ibs::runStability(again).mean));

  // A changed mesh (not the scene file) changes the hash: that scene alone is redone.
  const std::uint64_t before = pcl::ibs::sceneContentHash(paths[1]);
  const fs::path mesh = dir.path() / "s1_box_c.obj";
  std::string obj = readBytes(mesh);
  obj.replace(obj.find("1.1"), 3, "1.0");
  std::ofstream(mesh, std::ios::binary) << obj;
  EXPECT_NE(pcl::ibs::sceneContentHash(paths[1]), before);
  const auto changed = pcl::ibs::indexScenes(index, paths, params);
  EXPECT_EQ(changed.skipped, 1u);
  EXPECT_EQ(changed.added, 1u);
  EXPECT_EQ(changed.scenes[1].status, PreparedScene::Status::Computed);
  EXPECT_EQ(index.list().size(), 2u);

  // Other parameters (each object's depth-1 profile over its siblings, not the default's
  // neighbours): the same files are not skipped but recomputed and replaced, so the index never
  // keeps profiles computed another way.
  params.contexts.local_profile = pcl::ibs::LocalProfile::Siblings;
  const auto reprofiled = pcl::ibs::indexScenes(index, paths, params);
  EXPECT_EQ(reprofiled.skipped, 0u);
  EXPECT_EQ(reprofiled.added, 2u);
  const auto listed = index.list();
  ASSERT_EQ(listed.size(), 2u);
  for (const auto& s : listed)
    EXPECT_EQ(s.parameters, pcl::ibs::parametersJson(params)) << s.name;
  EXPECT_EQ(pcl::ibs::indexScenes(index, paths, params).skipped, 2u);
}

TEST(SceneIndex, ASceneThatFailsIsReportedAndTheOthersAreIndexed) {
  pcl_ibs_test::ScratchDir dir("scene_index");
  const std::string good = pcl_ibs_test::writeBoxScene(dir.path(), "good", 0);
  const fs::path bad = dir.path() / "bad.json";
  std::ofstream(bad) << R"({"objects": [{"name": "a", "mesh": "missing.obj"}]})";
  const fs::path dup_dir = dir.path() / "copy";
  fs::create_directory(dup_dir);
  const std::string dup = pcl_ibs_test::writeBoxScene(dup_dir, "good", 1);
  pcl::ibs::IndexParameters params;
  params.contexts = pcl_ibs_test::quickContextParameters();
  SceneIndex index((dir.path() / "index.sqlite").string(), SceneIndex::Mode::Create);
  const auto run = pcl::ibs::indexScenes(
      index, {bad.string(), good, (dir.path() / "absent.json").string(), dup}, params);
  EXPECT_EQ(run.added, 1u);
  EXPECT_EQ(run.failed, 3u);
  EXPECT_NE(run.scenes[0].error.find("missing.obj"), std::string::npos) << run.scenes[0].error;
  EXPECT_NE(run.scenes[2].error.find("absent.json"), std::string::npos) << run.scenes[2].error;
  EXPECT_NE(run.scenes[3].error.find("also that of"), std::string::npos) << run.scenes[3].error;
  for (const auto& o : run.scenes)
    EXPECT_EQ(o.error.find('\n'), std::string::npos) << "one line: " << o.error;
  const auto listed = index.list();
  ASSERT_EQ(listed.size(), 1u);
  EXPECT_EQ(listed[0].name, "good");
  EXPECT_EQ(listed[0].source, good);
}

/** Opening `path` as an index throws an IndexError of one line containing `part`, and the file
 * is byte for byte what it was, with no WAL or journal left beside it. */
void expectRefused(const fs::path& path, const std::string& part) {
  const std::string before = readBytes(path);
  for (const auto mode : {SceneIndex::Mode::Create, SceneIndex::Mode::Open}) {
    try {
      SceneIndex index(path.string(), mode);
      ADD_FAILURE() << path << " was opened";
    } catch (const IndexError& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find(part), std::string::npos) << what;
      EXPECT_EQ(what.find('\n'), std::string::npos) << what;
    }
    EXPECT_EQ(readBytes(path), before) << path << " changed";
    EXPECT_FALSE(fs::exists(path.string() + "-wal"));
    EXPECT_FALSE(fs::exists(path.string() + "-journal"));
  }
}

TEST(SceneIndex, RefusesFilesThatAreNotAnIndexOfThisSchema) {
  pcl_ibs_test::ScratchDir dir("scene_index");
  const fs::path text = dir.path() / "notes.txt";
  std::ofstream(text) << "these are not the scenes you are looking for\n"
                      << std::string(2000, 'x') << "\n";
  expectRefused(text, "not an SQLite database");

  const fs::path foreign = dir.path() / "foreign.sqlite";
  sql(foreign, "CREATE TABLE scenes(name TEXT); INSERT INTO scenes VALUES ('kitchen');");
  expectRefused(foreign, "foreign SQLite database");

  const fs::path other_app = dir.path() / "other_app.sqlite";
  sql(other_app, "PRAGMA application_id = 1234;");
  expectRefused(other_app, "foreign SQLite database");

  const fs::path old = dir.path() / "old.sqlite";
  SceneIndex(old.string(), SceneIndex::Mode::Create).add(synthetic("a", 0.f), "a.json", 1);
  sql(old, "UPDATE meta SET value = '0' WHERE key = 'schema_version'; "
           "PRAGMA journal_mode = DELETE;");
  expectRefused(old, "schema version 0");

  const fs::path missing = dir.path() / "missing.sqlite";
  EXPECT_THROW(SceneIndex(missing.string(), SceneIndex::Mode::Open), IndexError);
  EXPECT_FALSE(fs::exists(missing)) << "reading does not create an index";
}

} // namespace
