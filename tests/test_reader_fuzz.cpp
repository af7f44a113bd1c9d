// Every reader behind loadScene (PCD ascii and binary, PLY cloud and mesh, OBJ, binary STL,
// JSON scene) against mutated copies of valid files: flipped bytes, truncation, inflated header
// counts, spliced chunks. Each load runs in a child process, so a crash or a hang is caught and
// its input saved; the contract is "a scene or a SceneError", nothing else. Inputs that once
// broke a reader live in tests/data/reader_regressions and are replayed on every run.
#include <pcl/ibs/primitives.h>
#include <pcl/ibs/scene_io.h>
#include <pcl/io/pcd_io.h>
#include <pcl/io/ply_io.h>
#include <pcl/io/vtk_lib_io.h>

#include "scratch_dir.h"
#include "test_paths.h"

#include <gtest/gtest.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <fstream>
#include <random>
#include <regex>

namespace {
namespace fs = std::filesystem;

std::string readAll(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}
void writeAll(const fs::path& p, const std::string& bytes) {
  std::ofstream(p, std::ios::binary) << bytes;
}

/** Valid seed files of every kind, small enough to mutate quickly. */
std::vector<fs::path> writeSeeds(const fs::path& dir) {
  pcl::PointCloud<pcl::PointXYZL> cloud;
  for (int i = 0; i < 40; ++i) {
    pcl::PointXYZL p;
    p.x = 0.01f * i;
    p.y = 0.02f * (i % 7);
    p.z = 0.03f * (i % 5);
    p.label = 1 + i % 2;
    cloud.push_back(p);
  }
  pcl::io::savePCDFileASCII((dir / "ascii.pcd").string(), cloud);
  pcl::io::savePCDFileBinary((dir / "binary.pcd").string(), cloud);
  pcl::io::savePLYFileASCII((dir / "cloud.ply").string(), cloud);
  const auto box = pcl::ibs::primitives::makeBox({0, 0, 0}, {1, 1, 1});
  pcl::io::savePLYFileBinary((dir / "mesh.ply").string(), box);
  pcl::io::savePolygonFile((dir / "mesh.obj").string(), box);
  pcl::io::savePolygonFileSTL((dir / "mesh.stl").string(), box, true);
  writeAll(
      dir / "scene.json",
      R"({"up": [0, 0, 1], "objects": [{"name": "a", "mesh": "mesh.obj"},)"
      R"( {"name": "b", "cloud": "ascii.pcd", "transform": [1,0,0,2, 0,1,0,0, 0,0,1,0, 0,0,0,1]}]})");
  return {dir / "ascii.pcd", dir / "binary.pcd", dir / "cloud.ply", dir / "mesh.ply",
          dir / "mesh.obj",  dir / "mesh.stl",   dir / "scene.json"};
}

std::string mutate(const std::string& in, std::mt19937& rng) {
  std::string s = in;
  auto at = [&](std::size_t n) { return std::uniform_int_distribution<std::size_t>(0, n)(rng); };
  switch (at(4)) {
  case 0: // flip a few bytes
    for (int k = 0, n = 1 + int(at(7)); k < n && !s.empty(); ++k)
      s[at(s.size() - 1)] = static_cast<char>(at(255));
    break;
  case 1: // truncate
    s.resize(at(s.size()));
    break;
  case 2: { // inflate a number (a header count, a coordinate, an index)
    static const std::regex digits("[0-9]+");
    std::vector<std::pair<std::size_t, std::size_t>> numbers;
    for (auto it = std::sregex_iterator(s.begin(), s.end(), digits); it != std::sregex_iterator();
         ++it)
      numbers.emplace_back(it->position(), it->length());
    if (numbers.empty())
      break;
    const auto [pos, len] = numbers[at(numbers.size() - 1)];
    static const char* big[] = {"99999999999", "4294967295", "-1", "0", "2147483648"};
    s.replace(pos, len, big[at(4)]);
    break;
  }
  case 3: { // splice a chunk of the file elsewhere
    if (s.size() < 2)
      break;
    const std::size_t a = at(s.size() - 1), len = std::min<std::size_t>(at(64), s.size() - a);
    s.insert(at(s.size()), s.substr(a, len));
    break;
  }
  default: // insert random bytes
    for (int k = 0, n = 1 + int(at(15)); k < n; ++k)
      s.insert(s.begin() + long(at(s.size())), static_cast<char>(at(255)));
  }
  return s;
}

/** Loads the scene in a child process: 0 = a scene or a SceneError, 1 = another exception,
 * 2 = killed by a signal (crash), 3 = over the time limit (hang). */
int loadInChild(const fs::path& path) {
  const pid_t pid = fork();
  if (pid == 0) {
    // A mutated header can make a reader allocate gigabytes: with this limit that is a failed
    // allocation in the child (a verdict), not a machine out of memory.
    const rlim_t limit = rlim_t(2) << 30;
    const rlimit as{limit, limit};
    setrlimit(RLIMIT_AS, &as);
    alarm(20);
    int code = 0;
    try {
      pcl::ibs::loadScene(path.string());
    } catch (const pcl::ibs::SceneError&) {
    } catch (...) {
      code = 1;
    }
    _exit(code);
  }
  int status = 0;
  waitpid(pid, &status, 0);
  if (WIFSIGNALED(status))
    return WTERMSIG(status) == SIGALRM ? 3 : 2;
  return WEXITSTATUS(status);
}

const char* kVerdict[] = {"ok", "a non-SceneError exception", "a crash", "a hang"};

TEST(ReaderFuzz, MutatedFilesGiveASceneOrASceneError) {
  pcl::console::setVerbosityLevel(pcl::console::L_ALWAYS); // PCL's readers complain a lot
  pcl_ibs_test::ScratchDir dir("reader_fuzz");
  const auto seeds = writeSeeds(dir.path());
  for (const auto& seed : seeds)
    ASSERT_EQ(loadInChild(seed), 0) << seed << ": the seed itself must load";
  // A longer hunt: PCL_IBS_FUZZ_ITERATIONS=5000 PCL_IBS_FUZZ_SEED=7 ./test_reader_fuzz
  const char* seed_env = std::getenv("PCL_IBS_FUZZ_SEED");
  const char* n_env = std::getenv("PCL_IBS_FUZZ_ITERATIONS");
  std::mt19937 rng(seed_env ? static_cast<unsigned>(std::atoi(seed_env)) : 20261216u);
  const int kPerSeed = n_env ? std::atoi(n_env) : 150;
  for (const auto& seed : seeds) {
    const std::string original = readAll(seed);
    for (int k = 0; k < kPerSeed; ++k) {
      const std::string bytes = mutate(original, rng);
      writeAll(seed, bytes);
      const int verdict = loadInChild(seed);
      if (verdict != 0) {
        const fs::path keep =
            fs::path(::testing::TempDir()) /
            ("reader_fuzz_found_" + std::to_string(k) + "_" + seed.filename().string());
        writeAll(keep, bytes);
        ADD_FAILURE() << seed.filename() << " mutation " << k << " gave " << kVerdict[verdict]
                      << "; input kept at " << keep;
      }
    }
    writeAll(seed, original);
  }
}

TEST(ReaderFuzz, KeptRegressionInputsAreRefusedCleanly) {
  pcl::console::setVerbosityLevel(pcl::console::L_ALWAYS);
  const fs::path dir = fs::path(pcl_ibs_test::sourceDir()) / "tests/data/reader_regressions";
  int files = 0;
  for (const auto& entry : fs::directory_iterator(dir)) {
    if (entry.path().extension() == ".md")
      continue;
    ++files;
    EXPECT_EQ(loadInChild(entry.path()), 0) << entry.path();
    EXPECT_THROW(pcl::ibs::loadScene(entry.path().string()), pcl::ibs::SceneError)
        << entry.path() << " must be refused";
  }
  EXPECT_GT(files, 0);
}

// The header claims 10^11 vertices in a file of a few hundred bytes: refused by the header
// check (the message says so) before any reader allocates what it claims.
TEST(ReaderFuzz, AHeaderClaimingMoreThanTheFileHoldsIsRefusedAtOnce) {
  const fs::path dir = fs::path(pcl_ibs_test::sourceDir()) / "tests/data/reader_regressions";
  for (const char* name : {"huge_vertex_count.ply", "huge_point_count.pcd"}) {
    try {
      pcl::ibs::loadScene((dir / name).string());
      ADD_FAILURE() << name << " loaded";
    } catch (const pcl::ibs::SceneError& e) {
      EXPECT_NE(std::string(e.what()).find("header claims"), std::string::npos) << e.what();
    }
  }
}

// 300 bytes of binary_compressed PCD whose header claims 10^9 points: the sizes agree with each
// other, so only LZF's largest expansion (88x) shows the 200 compressed bytes cannot hold 4 GB.
// Before that bound PCL allocated the 4 GB first (in a child with the memory limit: an
// allocation failure, not a SceneError).
TEST(ReaderFuzz, ACompressedPCDThatCannotExpandToItsClaimIsRefused) {
  pcl_ibs_test::ScratchDir dir("reader_lzf");
  const fs::path path = dir.path() / "lzf_bomb.pcd";
  std::string bytes = "# .PCD v0.7\nVERSION 0.7\nFIELDS x\nSIZE 4\nTYPE F\nCOUNT 1\n"
                      "WIDTH 1000000000\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\n"
                      "POINTS 1000000000\nDATA binary_compressed\n";
  const std::uint32_t compressed = 200, uncompressed = 4000000000u;
  bytes.append(reinterpret_cast<const char*>(&compressed), 4);
  bytes.append(reinterpret_cast<const char*>(&uncompressed), 4);
  bytes.append(compressed, '\x1f');
  writeAll(path, bytes);
  EXPECT_EQ(loadInChild(path), 0) << kVerdict[std::min(loadInChild(path), 3)];
  try {
    pcl::ibs::loadScene(path.string());
    ADD_FAILURE() << "loaded";
  } catch (const pcl::ibs::SceneError& e) {
    EXPECT_NE(std::string(e.what()).find("cannot expand"), std::string::npos) << e.what();
  }
}

} // namespace
