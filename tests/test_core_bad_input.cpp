// The core under bad and extreme input (issue 23, item 5): each case gives one clear error or a
// right answer, never an exit, a hang, a crash or a huge allocation. Cases that could eat the
// machine run in a child process with a memory and time limit, so a regression fails the test
// instead of the machine.
#include <pcl/ibs/analysis/scene_ibs.h>
#include <pcl/ibs/ibs_computation.h>
#include <pcl/ibs/primitives.h>

#include "../pcl_ibs/src/qhull_guard.h"

#include <gtest/gtest.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <csignal>
#include <functional>
#include <limits>
#include <string>

namespace {
namespace prim = pcl::ibs::primitives;
using V = Eigen::Vector3f;
using Cloud = pcl::PointCloud<pcl::PointXYZL>;

/** Runs body in a child with at most 2 GiB of address space and 120 s: "ok", "exit N" (an
 * exception or a non-zero return), "signal N" (a crash; SIGALRM: a hang). */
std::string inChild(const std::function<bool()>& body) {
  const pid_t pid = fork();
  if (pid == 0) {
    const rlim_t limit = rlim_t(2) << 30;
    const rlimit as{limit, limit};
    setrlimit(RLIMIT_AS, &as);
    alarm(120);
    bool ok = false;
    try {
      ok = body();
    } catch (...) {
      _exit(3);
    }
    _exit(ok ? 0 : 4);
  }
  int status = 0;
  waitpid(pid, &status, 0);
  if (WIFSIGNALED(status))
    return "signal " + std::to_string(WTERMSIG(status));
  return WEXITSTATUS(status) == 0 ? "ok" : "exit " + std::to_string(WEXITSTATUS(status));
}

pcl::ibs::SceneIBSParameters defaults() {
  return {};
}

pcl::ibs::Scene boxOnTable() {
  pcl::ibs::Scene scene;
  auto add = [&](const char* name, std::uint32_t label, const pcl::PolygonMesh& m) {
    pcl::ibs::SceneObject o;
    o.name = name;
    o.label = label;
    o.mesh.reset(new pcl::PolygonMesh(m));
    scene.objects.push_back(o);
  };
  add("table", 1, prim::makeBox(V(-0.5f, -0.5f, -0.03f), V(0.5f, 0.5f, 0.f)));
  add("box", 2, prim::makeBox(V(-0.1f, -0.1f, 0.f), V(0.1f, 0.1f, 0.2f)));
  return scene;
}

// A contact distance of 0 (an absolute length of 0 with a spacing ratio of 0) must still refine
// without a contact rule: the spacing floor used to divide by it and cast infinity to int.
TEST(CoreBadInput, ZeroContactDistanceRefinesWithoutContacts) {
  auto p = defaults();
  p.sampling.samples_per_object = 500;
  p.ibs.contact_spacing_ratio = 0.f;
  const auto r = pcl::ibs::computeSceneIBS(boxOnTable(), p);
  const auto& report = r.surface->getRefinementReport();
  EXPECT_EQ(report.contact_distance, 0.f);
  EXPECT_EQ(report.contact_paired, 0u);
  EXPECT_FALSE(r.surface->getIBS().empty());
  EXPECT_GT(report.rounds, 0u) << "refinement must still run";
}

// An infinite max_added_ratio means "no limit" and must refine as a huge finite one does; the
// cast of infinity to size_t was undefined (on x86-64 it gave a budget of 0: no refinement).
TEST(CoreBadInput, InfiniteAddedRatioIsNoLimit) {
  auto p = defaults();
  p.sampling.samples_per_object = 500;
  p.ibs.max_added_ratio = std::numeric_limits<float>::infinity();
  const auto inf = pcl::ibs::computeSceneIBS(boxOnTable(), p);
  p.ibs.max_added_ratio = 1e6f;
  const auto big = pcl::ibs::computeSceneIBS(boxOnTable(), p);
  const auto& a = inf.surface->getRefinementReport();
  const auto& b = big.surface->getRefinementReport();
  EXPECT_GT(a.samples_added, 0u);
  EXPECT_EQ(a.samples_added, b.samples_added);
  EXPECT_EQ(a.penetrations_left, b.penetrations_left);
}

// NaN or infinite lengths are one clear error.
TEST(CoreBadInput, NonFiniteParametersAreAnError) {
  Cloud samples;
  for (int i = 0; i < 20; ++i) {
    pcl::PointXYZL q;
    q.x = float(i % 5);
    q.y = float(i / 5);
    q.z = 0.f;
    q.label = i < 10 ? 1 : 2;
    samples.push_back(q);
  }
  for (const float bad : {std::numeric_limits<float>::infinity(), std::nanf(""), -1.f}) {
    pcl::ibs::IBSParameters p;
    p.contact_length = bad;
    const auto r = pcl::ibs::computeIBS(samples, nullptr, nullptr, p);
    EXPECT_FALSE(r.ok());
    EXPECT_NE(r.error.find("contact length"), std::string::npos) << r.error;
  }
}

// Every sample at one point (a zero diagonal): one clear error, no division by zero.
TEST(CoreBadInput, ZeroDiagonalIsAnError) {
  Cloud samples;
  for (int i = 0; i < 50; ++i) {
    pcl::PointXYZL q;
    q.x = q.y = q.z = 1.f;
    q.label = 1 + i % 2;
    samples.push_back(q);
  }
  const auto r = pcl::ibs::computeIBS(samples, &samples, nullptr, pcl::ibs::IBSParameters());
  EXPECT_FALSE(r.ok());
  EXPECT_FALSE(r.error.empty());
}

// An organized cloud marks invalid points as (0, 0, 0): tens of thousands of identical points of
// two objects. The coincidence rule ran a radius search that returned k^2 pairs (30,000 copies:
// 9e8 neighbours, over 7 GB); it must resolve them to one sample in linear memory.
TEST(CoreBadInput, ManyIdenticalPointsResolveInLinearMemory) {
  const std::string verdict = inChild([] {
    auto p = defaults();
    p.sampling.samples_per_object = 500;
    const auto scene = pcl::ibs::sampleScene(boxOnTable(), p.sampling);
    Cloud samples = *scene.samples;
    const std::size_t before = samples.size();
    for (int i = 0; i < 30000; ++i) {
      pcl::PointXYZL q;
      q.x = q.y = 0.f;
      q.z = 0.5f; // above both objects, inside the bounding sphere
      q.label = 1 + i % 2;
      samples.push_back(q);
    }
    const auto r = pcl::ibs::computeIBS(samples, nullptr, nullptr, p.ibs);
    // All but one copy removed; the rest of the IBS intact.
    return r.ok() && r.refinement.coincident_removed >= 29999 && r.samples.size() <= before + 1;
  });
  EXPECT_EQ(verdict, "ok");
}

// After qh_new_qhull returns, Qhull's error exit is disarmed: an error in a later call ends the
// process. The guard arms it again for each call and returns false instead.
TEST(CoreBadInput, QhullErrorAfterTheFirstCallIsReturnedNotExited) {
  std::vector<double> xyz;
  for (int i = 0; i < 8; ++i)
    xyz.insert(xyz.end(), {double(i & 1), double((i >> 1) & 1), double((i >> 2) & 1) + 0.01 * i});
  FILE* err = std::tmpfile();
  qhT qh;
  qh_zero(&qh, err);
  char options[] = "qhull v Qbb";
  ASSERT_EQ(qh_new_qhull(&qh, 3, 8, xyz.data(), False, options, nullptr, err), 0);
  // Without the guard the same call exits the process (what every later call risked).
  EXPECT_EXIT(qh_errexit(&qh, qh_ERRqhull, nullptr, nullptr),
              ::testing::ExitedWithCode(qh_ERRqhull), "");
  EXPECT_FALSE(
      pcl::ibs::detail::qhullGuarded(&qh, [&] { qh_errexit(&qh, qh_ERRqhull, nullptr, nullptr); }));
  EXPECT_TRUE(pcl::ibs::detail::qhullGuarded(&qh, [&] { qh_vertexneighbors(&qh); }));
  int curlong = 0, totlong = 0;
  qh_freeqhull(&qh, !qh_ALL);
  qh_memfreeshort(&qh, &curlong, &totlong);
  std::fclose(err);
}

} // namespace
