// pcl_ibs index add|list and query, run as a user runs them: the real binary on procedural box
// scenes in a scratch folder. Bad input gives one error line and leaves the index as it was; a
// run killed with SIGKILL leaves every committed scene whole and a rerun finishes the rest;
// readers work while a writer adds; 2 MPI ranks give the index one process gives.
#include "index_scenes.h"
#include "scratch_dir.h"
#include "test_paths.h"
#include "text_lines.h"

#include <pcl/ibs/analysis/scene_index.h>
#include <pcl/ibs/scene_io.h>

#include <nlohmann/json.hpp>

#include <gtest/gtest.h>

#include <algorithm>

#include <sqlite3.h>

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <fstream>
#include <iterator>
#include <sstream>
#include <thread>

namespace {

namespace fs = std::filesystem;
using pcl::ibs::SceneIndex;

std::string readBytes(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

using pcl_ibs_test::lines;

struct Result {
  int exit_code = -1;
  std::string out, err;
};

/** A process started with fork/exec, stdout and stderr to files. */
class Child {
public:
  Child(const std::vector<std::string>& argv, const fs::path& log) : log_(log) {
    pid_ = fork();
    if (pid_ == 0) {
      const int out = open((log.string() + ".out").c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
      const int err = open((log.string() + ".err").c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
      dup2(out, 1);
      dup2(err, 2);
      std::vector<char*> args;
      for (const auto& a : argv)
        args.push_back(const_cast<char*>(a.c_str()));
      args.push_back(nullptr);
      execvp(args[0], args.data());
      _exit(127);
    }
  }
  ~Child() {
    if (pid_ > 0 && !waited_) {
      kill(pid_, SIGKILL);
      wait();
    }
  }
  bool running() {
    if (waited_)
      return false;
    int status = 0;
    if (waitpid(pid_, &status, WNOHANG) == pid_) {
      waited_ = true;
      status_ = status;
      return false;
    }
    return true;
  }
  void killHard() { kill(pid_, SIGKILL); }
  Result wait() {
    if (!waited_) {
      waitpid(pid_, &status_, 0);
      waited_ = true;
    }
    Result r;
    r.exit_code = WIFEXITED(status_) ? WEXITSTATUS(status_) : -1;
    r.out = readBytes(log_.string() + ".out");
    r.err = readBytes(log_.string() + ".err");
    return r;
  }

private:
  pid_t pid_ = -1;
  fs::path log_;
  bool waited_ = false;
  int status_ = 0;
};

class IndexCliTest : public ::testing::Test {
protected:
  pcl_ibs_test::ScratchDir dir_{"pcl_ibs_index_cli"};
  fs::path db_ = dir_.path() / "index.sqlite";

  /** n box scenes s0 .. s<n-1> in the scratch folder. */
  std::vector<std::string> scenes(int n, int first = 0) const {
    std::vector<std::string> paths;
    for (int k = first; k < first + n; ++k)
      paths.push_back(pcl_ibs_test::writeBoxScene(dir_.path(), "s" + std::to_string(k), k));
    return paths;
  }
  std::vector<std::string> addArgs(const std::vector<std::string>& paths,
                                   const fs::path& db) const {
    std::vector<std::string> args = {pcl_ibs_test::cliPath(), "index", "add", db.string()};
    args.insert(args.end(), paths.begin(), paths.end());
    for (const char* a : {"--samples", "300", "--refine-rounds", "1", "--threads", "1"})
      args.push_back(a);
    return args;
  }
  Result run(std::vector<std::string> args) const {
    args.insert(args.begin(), pcl_ibs_test::cliPath());
    static int runs = 0;
    return Child(args, dir_.path().string() + ".run" + std::to_string(runs++)).wait();
  }
  Result add(const std::vector<std::string>& paths, const fs::path& db = {}) const {
    static int runs = 0;
    return Child(addArgs(paths, db.empty() ? db_ : db),
                 dir_.path().string() + ".add" + std::to_string(runs++))
        .wait();
  }
  /** Exit non-zero, one stderr line "pcl_ibs <command>: error: ..." containing `part`. */
  static void expectError(const Result& r, const std::string& command, const std::string& part) {
    EXPECT_NE(r.exit_code, 0) << r.err;
    const auto err = lines(r.err);
    ASSERT_EQ(err.size(), 1u) << r.err;
    EXPECT_EQ(err[0].rfind("pcl_ibs " + command + ": error: ", 0), 0u) << err[0];
    EXPECT_NE(err[0].find(part), std::string::npos) << err[0];
    EXPECT_TRUE(r.out.empty()) << r.out;
  }
};

/** Every object of the scene file has its context, each profile entry names a stored relation,
 * and each hierarchy level holds every object once. */
void expectComplete(const pcl::ibs::SceneContexts& c, const fs::path& scene_file) {
  const pcl::ibs::Scene scene = pcl::ibs::loadScene(scene_file.string());
  ASSERT_EQ(c.objects.size(), scene.objects.size()) << c.name;
  for (std::size_t k = 0; k < c.objects.size(); ++k) {
    EXPECT_EQ(c.objects[k].name, scene.objects[k].name);
    for (const auto& depth : c.objects[k].profile)
      for (const auto r : depth)
        EXPECT_LT(r, c.relations.size());
  }
  ASSERT_FALSE(c.hierarchy.levels.empty());
  for (const auto& level : c.hierarchy.levels) {
    std::size_t members = 0;
    for (const auto& node : level)
      members += node.members.size();
    EXPECT_EQ(members, scene.objects.size()) << c.name;
  }
  EXPECT_EQ(c.hierarchy.levels.back().size(), 1u);
}

TEST_F(IndexCliTest, AddListQuery) {
  const auto paths = scenes(3);
  const Result first = add(paths);
  ASSERT_EQ(first.exit_code, 0) << first.err;
  const Result listed = run({"index", "list", db_.string()});
  ASSERT_EQ(listed.exit_code, 0) << listed.err;
  EXPECT_EQ(listed.out, "s0 3\ns1 4\ns2 3\n");

  const Result again = add(paths);
  ASSERT_EQ(again.exit_code, 0) << again.err;
  EXPECT_NE(again.err.find("0 added, 3 skipped"), std::string::npos) << again.err;

  const Result q = run({"query", db_.string(), "--scene", "s1", "--object", "box_b", "--quiet"});
  ASSERT_EQ(q.exit_code, 0) << q.err;
  EXPECT_TRUE(q.err.empty()) << q.err;
  const auto answer = nlohmann::json::parse(q.out);
  EXPECT_EQ(answer["query"]["scene"], "s1");
  EXPECT_EQ(answer["query"]["object"], "box_b");
  EXPECT_EQ(answer["measure"], "ibs");
  const auto& results = answer["results"];
  ASSERT_EQ(results.size(), 3u + 4u + 3u - 1u) << "every object but the query";
  for (std::size_t k = 0; k < results.size(); ++k) {
    EXPECT_FALSE(results[k]["scene"] == "s1" && results[k]["object"] == "box_b");
    if (k > 0) {
      EXPECT_GE(results[k - 1]["score"].get<double>(), results[k]["score"].get<double>());
    }
  }
  // The boxes on a box of the other scenes (s3 is not indexed; s0 and s2 have box_b too) rank
  // above every table: what they rest on faces up, what a table holds faces down.
  double worst_box_b = 1e9, best_table = -1e9;
  for (const auto& r : results) {
    if (r["object"] == "box_b")
      worst_box_b = std::min(worst_box_b, r["score"].get<double>());
    if (r["object"] == "table")
      best_table = std::max(best_table, r["score"].get<double>());
  }
  EXPECT_GT(worst_box_b, best_table) << q.out;

  const fs::path out = dir_.path() / "r.json";
  const Result top = run({"query", db_.string(), "--scene", "s0", "--object", "table", "--top", "2",
                          "--measure", "dis", "--output", out.string(), "--quiet"});
  ASSERT_EQ(top.exit_code, 0) << top.err;
  EXPECT_TRUE(top.out.empty());
  const auto written = nlohmann::json::parse(readBytes(out));
  EXPECT_EQ(written["measure"], "dis");
  EXPECT_EQ(written["results"].size(), 2u);
}

TEST_F(IndexCliTest, BadInputGivesOneErrorLineAndChangesNothingIndexed) {
  const auto paths = scenes(2);
  ASSERT_EQ(add(paths).exit_code, 0);
  const auto before = SceneIndex(db_.string(), SceneIndex::Mode::Open).loadAll();
  auto unchanged = [&]() {
    const auto after = SceneIndex(db_.string(), SceneIndex::Mode::Open).loadAll();
    ASSERT_EQ(after.size(), before.size());
    for (std::size_t k = 0; k < after.size(); ++k)
      EXPECT_TRUE(pcl_ibs_test::sameContexts(after[k], before[k]));
  };
  const std::string db = db_.string();
  expectError(run({"query", db, "--scene", "kitchen", "--object", "table"}), "query",
              "no scene 'kitchen'");
  expectError(run({"query", db, "--scene", "s0", "--object", "sofa"}), "query", "no object 'sofa'");
  expectError(run({"query", db, "--scene", "s0", "--object", "table", "--measure", "pfh"}), "query",
              "--measure");
  expectError(run({"query", db, "--scene", "s0"}), "query", "--object");
  expectError(run({"index", "add", db, paths[0], "--local-profile", "members"}), "index add",
              "--local-profile");
  // Scenes are indexed as they are, never segmented: a segmentation option is refused, not ignored.
  expectError(run({"index", "add", db, paths[0], "--split-touching", "on"}), "index add",
              "--split-touching");
  unchanged();

  // A scene that fails to load among good ones: the good one is added, the bad one named.
  const fs::path bad = dir_.path() / "broken.json";
  std::ofstream(bad) << "{\"objects\": [";
  const auto more = scenes(1, 2);
  const Result mixed = add({bad.string(), more[0]});
  EXPECT_EQ(mixed.exit_code, 1);
  const auto err = lines(mixed.err);
  ASSERT_FALSE(err.empty());
  EXPECT_EQ(err.back().rfind("pcl_ibs index add: error: 1 of 2 scenes failed", 0), 0u)
      << err.back();
  EXPECT_NE(err.back().find("broken.json"), std::string::npos) << err.back();
  for (std::size_t k = 0; k + 1 < err.size(); ++k)
    EXPECT_EQ(err[k].find("error:"), std::string::npos) << "one error line: " << mixed.err;
  const auto listed = SceneIndex(db_.string(), SceneIndex::Mode::Open).list();
  EXPECT_EQ(listed.size(), 3u);
  for (std::size_t k = 0; k < before.size(); ++k)
    EXPECT_TRUE(pcl_ibs_test::sameContexts(
        SceneIndex(db_.string(), SceneIndex::Mode::Open).load(before[k].name), before[k]));

  // Files that are not an index of this schema, for every command; none of them is changed.
  const fs::path text = dir_.path() / "notes.db";
  std::ofstream(text) << "not a database, only some text that is long enough\n"
                      << std::string(600, '-') << "\n";
  const fs::path foreign = dir_.path() / "foreign.db";
  {
    sqlite3* h = nullptr;
    sqlite3_open(foreign.c_str(), &h);
    sqlite3_exec(h, "CREATE TABLE t(x); INSERT INTO t VALUES (1);", nullptr, nullptr, nullptr);
    sqlite3_close(h);
  }
  const fs::path other = dir_.path() / "v99.db";
  fs::copy_file(db_, other);
  {
    sqlite3* h = nullptr;
    sqlite3_open(other.c_str(), &h);
    sqlite3_exec(h, "UPDATE meta SET value = '99' WHERE key = 'schema_version'", nullptr, nullptr,
                 nullptr);
    sqlite3_close(h);
  }
  for (const auto& [file, part] :
       std::vector<std::pair<fs::path, std::string>>{{text, "not an SQLite database"},
                                                     {foreign, "foreign SQLite database"},
                                                     {other, "schema version 99"}}) {
    const std::string bytes = readBytes(file);
    expectError(run({"index", "list", file.string()}), "index list", part);
    expectError(run({"query", file.string(), "--scene", "s0", "--object", "table"}), "query", part);
    expectError(add({paths[0]}, file), "index add", part);
    EXPECT_EQ(readBytes(file), bytes) << file;
  }
}

/** Waits until the index lists at least `n` scenes (or `seconds` pass); returns how many. */
std::size_t waitForScenes(const fs::path& db, std::size_t n, double seconds) {
  const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  std::size_t listed = 0;
  while (std::chrono::steady_clock::now() < until) {
    try {
      if (fs::exists(db))
        listed = SceneIndex(db.string(), SceneIndex::Mode::Open).list().size();
    } catch (const pcl::ibs::IndexError&) {
      // the file exists but its schema is not committed yet
    }
    if (listed >= n)
      break;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return listed;
}

std::string integrityCheck(const fs::path& db) {
  sqlite3* h = nullptr;
  sqlite3_open(db.c_str(), &h);
  sqlite3_stmt* stmt = nullptr;
  sqlite3_prepare_v2(h, "PRAGMA integrity_check", -1, &stmt, nullptr);
  std::string result;
  while (sqlite3_step(stmt) == SQLITE_ROW)
    result += reinterpret_cast<const char*>(sqlite3_column_text(stmt, 0));
  sqlite3_finalize(stmt);
  sqlite3_close(h);
  return result;
}

TEST_F(IndexCliTest, KilledRunLeavesCommittedScenesWholeAndARerunFinishes) {
  const auto paths = scenes(6);
  Child writer(addArgs(paths, db_), dir_.path().string() + ".killed");
  const std::size_t seen = waitForScenes(db_, 1, 120.0);
  ASSERT_GE(seen, 1u) << "no scene was committed";
  ASSERT_TRUE(writer.running()) << "the run ended before it could be killed";
  writer.killHard();
  writer.wait();

  EXPECT_EQ(integrityCheck(db_), "ok");
  SceneIndex index(db_.string(), SceneIndex::Mode::Open);
  const auto listed = index.list();
  ASSERT_GE(listed.size(), 1u);
  ASSERT_LT(listed.size(), paths.size()) << "the kill came too late to test anything";
  for (const auto& s : listed)
    expectComplete(index.load(s.name), dir_.path() / (s.name + ".json"));

  const Result rerun = add(paths);
  ASSERT_EQ(rerun.exit_code, 0) << rerun.err;
  EXPECT_NE(rerun.err.find(std::to_string(paths.size() - listed.size()) + " added, " +
                           std::to_string(listed.size()) + " skipped"),
            std::string::npos)
      << rerun.err;
  EXPECT_EQ(integrityCheck(db_), "ok");
  const auto all = index.loadAll();
  ASSERT_EQ(all.size(), paths.size());
  for (const auto& c : all)
    expectComplete(c, dir_.path() / (c.name + ".json"));
}

TEST_F(IndexCliTest, ListAndQueryWorkWhileAnAddRuns) {
  const auto paths = scenes(6);
  Child writer(addArgs(paths, db_), dir_.path().string() + ".writer");
  ASSERT_GE(waitForScenes(db_, 1, 120.0), 1u);
  int reads_during_the_run = 0;
  while (writer.running()) {
    const Result listed = run({"index", "list", db_.string()});
    const Result q = run({"query", db_.string(), "--scene", "s0", "--object", "box_a", "--quiet"});
    const bool still_running = writer.running();
    ASSERT_EQ(listed.exit_code, 0) << listed.err;
    ASSERT_EQ(q.exit_code, 0) << q.err;
    EXPECT_EQ(lines(listed.out).front(), "s0 3");
    EXPECT_NO_THROW(nlohmann::json::parse(q.out));
    reads_during_the_run += still_running;
  }
  const Result done = writer.wait();
  EXPECT_EQ(done.exit_code, 0) << done.err;
  EXPECT_GE(reads_during_the_run, 1) << "the writer ended before a read overlapped it";
  EXPECT_EQ(lines(run({"index", "list", db_.string()}).out).size(), paths.size());
}

TEST_F(IndexCliTest, TwoMpiRanksGiveTheOneProcessIndex) {
  if (std::system("command -v mpirun >/dev/null 2>&1") != 0)
    GTEST_SKIP() << "mpirun is not installed";
  const auto paths = scenes(5);
  const Result one = add(paths);
  ASSERT_EQ(one.exit_code, 0) << one.err;
  const fs::path db2 = dir_.path() / "mpi.sqlite";
  std::vector<std::string> args = {"mpirun", "--oversubscribe", "-np", "2"};
  if (geteuid() == 0)
    args.push_back("--allow-run-as-root");
  const auto add_args = addArgs(paths, db2);
  args.insert(args.end(), add_args.begin(), add_args.end());
  const Result two = Child(args, dir_.path().string() + ".mpi").wait();
  ASSERT_EQ(two.exit_code, 0) << two.err << two.out;
  EXPECT_NE(two.err.find("rank 1"), std::string::npos) << "rank 1 computed some: " << two.err;
  const auto a = SceneIndex(db_.string(), SceneIndex::Mode::Open).loadAll();
  const auto b = SceneIndex(db2.string(), SceneIndex::Mode::Open).loadAll();
  ASSERT_EQ(a.size(), paths.size());
  ASSERT_EQ(b.size(), a.size());
  for (std::size_t k = 0; k < a.size(); ++k)
    EXPECT_TRUE(pcl_ibs_test::sameContexts(b[k], a[k]));

  // A second distributed run skips them all (rank 0 tells the others what is indexed).
  const Result again = Child(args, dir_.path().string() + ".mpi2").wait();
  EXPECT_EQ(again.exit_code, 0) << again.err;
  EXPECT_NE(again.err.find("0 added, 5 skipped"), std::string::npos) << again.err;
}

} // namespace
