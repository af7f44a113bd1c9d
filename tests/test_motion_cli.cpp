// pcl_ibs motion describe: a clip's frames described as JSON (V^r per level summing to 1, Betti
// numbers), and its errors as one line with exit 2 (usage) or 1 (input).
#include "test_paths.h"

#include <nlohmann/json.hpp>

#include <gtest/gtest.h>

#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace {

namespace fs = std::filesystem;

class MotionCliTest : public ::testing::Test {
protected:
  void SetUp() override {
    std::string pattern = ::testing::TempDir() + "motion_cli_XXXXXX";
    ASSERT_NE(mkdtemp(pattern.data()), nullptr);
    dir_ = pattern + "/";
    write("cube.obj", "v -0.5 -0.5 -0.5\nv 0.5 -0.5 -0.5\nv 0.5 0.5 -0.5\nv -0.5 0.5 -0.5\n"
                      "v -0.5 -0.5 0.5\nv 0.5 -0.5 0.5\nv 0.5 0.5 0.5\nv -0.5 0.5 0.5\n"
                      "f 1 4 3 2\nf 5 6 7 8\nf 1 2 6 5\nf 2 3 7 6\nf 3 4 8 7\nf 4 1 5 8\n");
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::string write(const std::string& name, const std::string& text) const {
    std::ofstream(dir_ + name) << text;
    return dir_ + name;
  }
  /** Exit code; stderr into err. */
  int run(const std::string& args, std::string& err) const {
    const std::string err_file = dir_ + "stderr.txt";
    const int status = std::system(
        (pcl_ibs_test::cliPath() + " " + args + " 2>" + err_file + " >/dev/null").c_str());
    std::ifstream in(err_file);
    std::stringstream text;
    text << in.rdbuf();
    err = text.str();
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  }

  std::string dir_;
};

TEST_F(MotionCliTest, DescribeWritesFramesWithVectors) {
  // A 10 cm cube (0.056444 m a unit: 1.77 units) held beyond the right hand of 01_01.
  const std::string clip =
      write("clip.json", "{\"skeleton\": \"" + pcl_ibs_test::dataDir() +
                             "/motion/01_01.bvh\", \"unit\": 0.056444, \"class\": \"hold\", "
                             "\"objects\": [{\"name\": \"ball\", \"mesh\": \"cube.obj\", "
                             "\"attach\": {\"joint\": \"RightHand\", \"transform\": "
                             "[1.77,0,0,-2.8, 0,1.77,0,0, 0,0,1.77,0, 0,0,0,1]}}]}");
  std::string err;
  // A scaled attach transform is refused: one line, exit 1.
  EXPECT_EQ(run("motion describe " + clip + " --output " + dir_ + "d.json --quiet", err), 1);
  EXPECT_NE(err.find("pcl_ibs motion describe: error: '" + clip +
                     "': objects[0].attach.transform "
                     "must be rigid"),
            std::string::npos)
      << err;
  EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1);

  write("cube.obj", "v -0.9 -0.9 -0.9\nv 0.9 -0.9 -0.9\nv 0.9 0.9 -0.9\nv -0.9 0.9 -0.9\n"
                    "v -0.9 -0.9 0.9\nv 0.9 -0.9 0.9\nv 0.9 0.9 0.9\nv -0.9 0.9 0.9\n"
                    "f 1 4 3 2\nf 5 6 7 8\nf 1 2 6 5\nf 2 3 7 6\nf 3 4 8 7\nf 4 1 5 8\n");
  write("clip.json", "{\"skeleton\": \"" + pcl_ibs_test::dataDir() +
                         "/motion/01_01.bvh\", \"unit\": 0.056444, \"class\": \"hold\", "
                         "\"objects\": [{\"name\": \"ball\", \"mesh\": \"cube.obj\", "
                         "\"attach\": {\"joint\": \"RightHand\", \"transform\": "
                         "[1,0,0,-2.8, 0,1,0,0, 0,0,1,0, 0,0,0,1]}}]}");
  ASSERT_EQ(run("motion describe " + clip + " --output " + dir_ +
                    "d.json --frames 100:300 --step 100 --body-samples 600 --object-samples 200 "
                    "--refinement-rounds 0 --threads 2 --quiet",
                err),
            0)
      << err;
  const nlohmann::json d = nlohmann::json::parse(std::ifstream(dir_ + "d.json"));
  EXPECT_EQ(d["class"], "hold");
  EXPECT_EQ(d["skeleton"]["frames"], 2752);
  EXPECT_EQ(d["body"]["samples"], 600);
  EXPECT_EQ(d["objects"][0]["samples"], 200);
  ASSERT_EQ(d["frames"].size(), 2u);
  const std::size_t sizes[] = {2, 6, 14, 28, 38};
  for (std::size_t k = 0; k < 2; ++k) {
    const nlohmann::json& f = d["frames"][k];
    EXPECT_EQ(f["frame"], 100 + 100 * k);
    EXPECT_EQ(f["betti"].size(), 3u);
    EXPECT_EQ(f["pfh"].size(), 250u);
    EXPECT_EQ(f["pos_obj"].size(), 3u * (31 + 1));
    ASSERT_EQ(f["V"].size(), 5u);
    for (std::size_t level = 0; level < 5; ++level) {
      ASSERT_EQ(f["V"][level].size(), sizes[level]);
      EXPECT_EQ(d["body"]["levels"][level]["regions"].size(), sizes[level]);
      double sum = 0.0;
      for (const auto& v : f["V"][level])
        sum += v.get<double>();
      EXPECT_NEAR(sum, 1.0, 1e-9);
    }
  }
  EXPECT_EQ(
      run("motion describe " + clip + " --output " + dir_ + "d.json --frames 9:3 --overwrite", err),
      2);
  EXPECT_NE(err.find("--frames 9:3 holds no frame"), std::string::npos) << err;
  EXPECT_EQ(run("motion shake", err), 2);
}

} // namespace
