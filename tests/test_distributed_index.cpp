// indexScenesDistributed on an in-process world of threads (no MPI): the scenes shared out over
// the ranks give the database and the outcomes one process gives, each written by rank 0 and
// credited to the rank that prepared it; a database rank 0 cannot open fails on every rank.
#include "index_scenes.h"
#include "scratch_dir.h"

#include <pcl/ibs/analysis/distributed_index.h>
#include <pcl/ibs/analysis/scene_index.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <condition_variable>
#include <deque>
#include <mutex>
#include <thread>

namespace {

using pcl::ibs::IndexOutcome;
using pcl::ibs::PreparedScene;
using pcl::ibs::SceneIndex;

/** The mailboxes of `size` ranks in one process: a message to rank r waits in r's queue. */
struct Post {
  explicit Post(int size) : boxes(static_cast<std::size_t>(size)) {}
  std::mutex mutex;
  std::condition_variable changed;
  std::vector<std::deque<std::pair<int, std::string>>> boxes; // per rank: (from, bytes)
  bool broadcast_done = false;
  std::string broadcast;
};

/** One rank of the Post: what MpiWorld is to the command. */
class ThreadRank : public pcl::ibs::IndexMessaging {
public:
  ThreadRank(Post& post, int rank) : post_(post), rank_(rank) {}
  int rank() const override { return rank_; }
  int size() const override { return static_cast<int>(post_.boxes.size()); }
  void broadcast(std::string& bytes) const override {
    std::unique_lock<std::mutex> lock(post_.mutex);
    if (rank_ == 0) {
      post_.broadcast = bytes;
      post_.broadcast_done = true;
      post_.changed.notify_all();
      return;
    }
    post_.changed.wait(lock, [&] { return post_.broadcast_done; });
    bytes = post_.broadcast;
  }
  void send(int to, const std::string& bytes) const override {
    std::lock_guard<std::mutex> lock(post_.mutex);
    post_.boxes[static_cast<std::size_t>(to)].push_back({rank_, bytes});
    post_.changed.notify_all();
  }
  bool receive(std::string& bytes, int& from, bool wait) const override {
    std::unique_lock<std::mutex> lock(post_.mutex);
    auto& box = post_.boxes[static_cast<std::size_t>(rank_)];
    if (wait)
      post_.changed.wait(lock, [&] { return !box.empty(); });
    if (box.empty())
      return false;
    from = box.front().first;
    bytes = box.front().second;
    box.pop_front();
    return true;
  }

private:
  Post& post_;
  int rank_;
};

/** Every rank of a `size`-rank world runs the index; returns rank 0's run and fills `ranks`
 * with the rank each of its outcomes was credited to. Worker runs must be empty. */
pcl::ibs::IndexRun runWorld(int size, const std::string& db, const std::vector<std::string>& paths,
                            const pcl::ibs::IndexParameters& params, std::vector<int>& ranks) {
  Post post(size);
  pcl::ibs::IndexRun root;
  std::vector<std::thread> workers;
  std::vector<std::size_t> worker_scenes(static_cast<std::size_t>(size), 0);
  for (int r = 1; r < size; ++r)
    workers.emplace_back([&, r] {
      const ThreadRank rank(post, r);
      worker_scenes[static_cast<std::size_t>(r)] =
          pcl::ibs::indexScenesDistributed(rank, db, paths, params).scenes.size();
    });
  const ThreadRank rank0(post, 0);
  root = pcl::ibs::indexScenesDistributed(rank0, db, paths, params,
                                          [&](const IndexOutcome& o, int by) {
                                            (void)o;
                                            ranks.push_back(by);
                                          });
  for (auto& w : workers)
    w.join();
  for (int r = 1; r < size; ++r)
    EXPECT_EQ(worker_scenes[static_cast<std::size_t>(r)], 0u) << "rank " << r << " keeps no run";
  return root;
}

TEST(DistributedIndex, TwoRanksIndexWhatOneProcessIndexes) {
  pcl_ibs_test::ScratchDir dir("distributed_index");
  std::vector<std::string> paths;
  for (int i = 0; i < 3; ++i)
    paths.push_back(pcl_ibs_test::writeBoxScene(dir.path(), "s" + std::to_string(i), i));
  pcl::ibs::IndexParameters params;
  params.contexts = pcl_ibs_test::quickContextParameters();

  std::vector<int> ranks;
  const std::string db = (dir.path() / "two.sqlite").string();
  const pcl::ibs::IndexRun run = runWorld(2, db, paths, params, ranks);
  ASSERT_EQ(run.scenes.size(), 3u);
  EXPECT_EQ(run.added, 3u) << run.scenes[0].error;
  EXPECT_EQ(run.failed, 0u);
  // Scene i is prepared by rank i % 2, and the outcomes are in the order the scenes were given.
  std::vector<int> sorted = ranks;
  std::sort(sorted.begin(), sorted.end());
  EXPECT_EQ(sorted, (std::vector<int>{0, 0, 1}));
  for (std::size_t i = 0; i < paths.size(); ++i)
    EXPECT_EQ(run.scenes[i].name, "s" + std::to_string(i));

  SceneIndex one_index((dir.path() / "one.sqlite").string(), SceneIndex::Mode::Create);
  const pcl::ibs::IndexRun one = pcl::ibs::indexScenes(one_index, paths, params);
  ASSERT_EQ(one.added, 3u);
  const auto expected = one_index.loadAll();
  const auto got = SceneIndex(db, SceneIndex::Mode::Open).loadAll();
  ASSERT_EQ(got.size(), expected.size());
  for (std::size_t i = 0; i < got.size(); ++i)
    EXPECT_TRUE(pcl_ibs_test::sameContexts(got[i], expected[i]));

  // Again: rank 0 tells the workers what is indexed, so every scene is skipped.
  ranks.clear();
  const pcl::ibs::IndexRun again = runWorld(2, db, paths, params, ranks);
  EXPECT_EQ(again.skipped, 3u);
  EXPECT_EQ(again.added, 0u);
}

TEST(DistributedIndex, ADatabaseRankZeroCannotOpenFailsOnEveryRank) {
  pcl_ibs_test::ScratchDir dir("distributed_index");
  const std::vector<std::string> paths = {pcl_ibs_test::writeBoxScene(dir.path(), "s0", 0)};
  pcl::ibs::IndexParameters params;
  params.contexts = pcl_ibs_test::quickContextParameters();
  const std::string db = (dir.path() / "missing" / "db.sqlite").string(); // no such folder
  Post post(2);
  bool worker_threw = false;
  std::thread worker([&] {
    try {
      pcl::ibs::indexScenesDistributed(ThreadRank(post, 1), db, paths, params);
    } catch (const std::runtime_error&) {
      worker_threw = true;
    }
  });
  EXPECT_THROW(pcl::ibs::indexScenesDistributed(ThreadRank(post, 0), db, paths, params),
               std::runtime_error);
  worker.join();
  EXPECT_TRUE(worker_threw);
}

} // namespace
