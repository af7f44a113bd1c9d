// pcl_ibs motion describe: a clip's frames described as JSON (V^r per level summing to 1, Betti
// numbers), and its errors as one line with exit 2 (usage) or 1 (input).
#include "cli_run.h"
#include "display_launcher.h"
#include "shaded_pixels.h"
#include "test_paths.h"

#include <pcl/ibs/motion/motion_ibs.h>

#include <nlohmann/json.hpp>

#include <gtest/gtest.h>

#include <opencv2/imgcodecs.hpp>

#include <sys/wait.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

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
    return pcl_ibs_test::runCli(pcl_ibs_test::cliPath(), args, dir_ + "stderr.txt", err);
  }

  /** clip.json: 01_01 with cube.obj attached to the right hand by \a transform (16 numbers). */
  std::string cubeInTheRightHand(const std::string& transform) const {
    return write("clip.json", "{\"skeleton\": \"" + pcl_ibs_test::dataDir() +
                                  "/motion/01_01.bvh\", \"unit\": 0.056444, \"class\": \"hold\", "
                                  "\"objects\": [{\"name\": \"ball\", \"mesh\": \"cube.obj\", "
                                  "\"attach\": {\"joint\": \"RightHand\", \"transform\": [" +
                                  transform + "]}}]}");
  }

  std::string dir_;
};

TEST_F(MotionCliTest, DescribeWritesFramesWithVectors) {
  // A 10 cm cube (0.056444 m a unit: 1.77 units) held beyond the right hand of 01_01.
  const std::string clip = cubeInTheRightHand("1.77,0,0,-2.8, 0,1.77,0,0, 0,0,1.77,0, 0,0,0,1");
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
  cubeInTheRightHand("1,0,0,-2.8, 0,1,0,0, 0,0,1,0, 0,0,0,1");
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

// motion scene: a punching bag around Boxing_Toes written as a clip file that names the shipped
// BVH by a relative path; motion describe reads it (the Boxing skeleton's own region table), and
// an existing output or an unknown kind is refused with one line.
TEST_F(MotionCliTest, SceneWritesAClipThatDescribes) {
  const std::string bvh = pcl_ibs_test::dataDir() + "/motion/Boxing_Toes.bvh";
  const std::string clip = dir_ + "boxing.json";
  std::string err;
  ASSERT_EQ(
      run("motion scene " + bvh + " --kind punch --unit 0.01 --output " + clip + " --quiet", err),
      0)
      << err;
  const nlohmann::json c = nlohmann::json::parse(std::ifstream(clip));
  EXPECT_EQ(c["class"], "punch");
  const fs::path skeleton(c["skeleton"].get<std::string>());
  EXPECT_TRUE(skeleton.is_relative()) << skeleton;
  EXPECT_TRUE(fs::equivalent(fs::path(dir_) / skeleton, bvh)) << skeleton;
  ASSERT_EQ(c["objects"].size(), 1u);
  EXPECT_TRUE(c["objects"][0].contains("track")) << "the bag swings";
  ASSERT_EQ(run("motion describe " + clip + " --output " + dir_ +
                    "d.json --frames 650:652 --body-samples 600 --object-samples 200 "
                    "--refinement-rounds 0 --quiet",
                err),
            0)
      << err;
  const nlohmann::json d = nlohmann::json::parse(std::ifstream(dir_ + "d.json"));
  ASSERT_EQ(d["frames"].size(), 2u);
  EXPECT_EQ(d["frames"][0]["V"][1].size(), 6u);
  EXPECT_EQ(run("motion scene " + bvh + " --kind punch --unit 0.01 --output " + clip, err), 2);
  EXPECT_NE(err.find("exists; pass --overwrite"), std::string::npos) << err;
  EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1);
  EXPECT_EQ(
      run("motion scene " + bvh + " --kind jump --unit 0.01 --output " + dir_ + "j.json", err), 2);
  EXPECT_NE(err.find("--kind must be climb-hang or punch"), std::string::npos) << err;
  EXPECT_FALSE(fs::exists(dir_ + "j.json"));
}

/** V of a described frame, read back from the JSON. */
pcl::ibs::CorrespondenceVectors vectorsOf(const nlohmann::json& frame) {
  pcl::ibs::CorrespondenceVectors v;
  for (int level = 0; level < pcl::ibs::kBodyLevels; ++level) {
    const auto values = frame["V"][level].get<std::vector<double>>();
    v.level[level] = Eigen::Map<const Eigen::VectorXd>(values.data(), values.size());
  }
  return v;
}

// The keyframes of the description obey the thesis's rule on the V it wrote: keyframes farther
// than the threshold apart, every described frame within it of one; threshold 0 keeps every
// frame (all differ); a negative threshold is a usage error.
TEST_F(MotionCliTest, DescribeWritesKeyframes) {
  // The 1 unit (5.6 cm) cube of SetUp, 2.8 units out along the hand.
  const std::string clip = cubeInTheRightHand("1,0,0,-2.8, 0,1,0,0, 0,0,1,0, 0,0,0,1");
  const std::string light = " --frames 0: --step 250 --body-samples 600 --object-samples 200 "
                            "--refinement-rounds 0 --shape-samples 0 --threads 2 --quiet";
  std::string err;
  for (const double threshold : {0.03, 0.0}) {
    ASSERT_EQ(run("motion describe " + clip + " --output " + dir_ + "d.json --overwrite" + light +
                      " --keyframe-threshold " + std::to_string(threshold),
                  err),
              0)
        << err;
    const nlohmann::json d = nlohmann::json::parse(std::ifstream(dir_ + "d.json"));
    const nlohmann::json& frames = d["frames"];
    ASSERT_EQ(frames.size(), 12u); // 0, 250, .. 2750
    const nlohmann::json& keys = d["keyframes"];
    EXPECT_DOUBLE_EQ(keys["threshold"].get<double>(), threshold);
    std::vector<std::size_t> index; // positions in "frames"
    for (const auto& k : keys["frames"]) {
      const std::size_t frame = k.get<std::size_t>();
      ASSERT_EQ(frame % 250, 0u);
      index.push_back(frame / 250);
    }
    ASSERT_FALSE(index.empty());
    EXPECT_TRUE(std::is_sorted(index.begin(), index.end()));
    EXPECT_EQ(keys["chosen"].size(), index.size());
    for (std::size_t a = 0; a < index.size(); ++a)
      for (std::size_t b = a + 1; b < index.size(); ++b)
        EXPECT_GT(pcl::ibs::multiresolutionDistance(vectorsOf(frames[index[a]]),
                                                    vectorsOf(frames[index[b]])),
                  threshold);
    double coverage = 0.0;
    for (const auto& f : frames) {
      double nearest = 1e9;
      for (std::size_t k : index)
        nearest = std::min(nearest,
                           pcl::ibs::multiresolutionDistance(vectorsOf(f), vectorsOf(frames[k])));
      EXPECT_LE(nearest, threshold);
      coverage = std::max(coverage, nearest);
    }
    EXPECT_NEAR(keys["coverage"].get<double>(), coverage, 1e-9);
    if (threshold == 0.0) {
      EXPECT_EQ(index.size(), frames.size());
    } else
      EXPECT_LT(index.size(), frames.size());
  }
  EXPECT_EQ(run("motion describe " + clip + " --output " + dir_ + "d.json --overwrite" + light +
                    " --keyframe-threshold -0.1",
                err),
            2);
  EXPECT_NE(err.find("--keyframe-threshold must be a number >= 0"), std::string::npos) << err;
}

// motion generate --set contrast deals the six classes of the three pairs round-robin (each
// clip's class in the manifest and its clip file); a set it does not know is a usage error.
TEST_F(MotionCliTest, GenerateContrastSetWritesItsPairs) {
  std::string err;
  ASSERT_EQ(
      run("motion generate --output " + dir_ + "clips --count 6 --seed 5 --set contrast --quiet",
          err),
      0)
      << err;
  std::ifstream in(dir_ + "clips/manifest.json");
  const nlohmann::json manifest = nlohmann::json::parse(in);
  std::vector<std::string> classes;
  for (const auto& c : manifest.at("clips")) {
    classes.push_back(c.at("class"));
    std::ifstream clip(dir_ + "clips/" + c.at("clip").get<std::string>());
    EXPECT_EQ(nlohmann::json::parse(clip).at("class"), c.at("class"));
  }
  EXPECT_EQ(classes, (std::vector<std::string>{"sit_down", "squat_beside", "pick_up", "reach_past",
                                               "lean", "hands_on_box"}));
  EXPECT_EQ(run("motion generate --output " + dir_ + "other --set paired --quiet", err), 2);
  EXPECT_NE(err.find("--set must be pooled, contrast or single, not 'paired'"), std::string::npos)
      << err;
}

// motion render draws a frame offscreen: the body (grey) and the object in its colour outside
// the legend. The clip is generated (pooled, seed 101, clip 19: a ball put down with the left
// hand) and frame 30 is one where the right leg's IBS lies wholly outside the picture's crop,
// which crashed the renderer (a null VTK actor for the empty mesh).
TEST_F(MotionCliTest, RenderDrawsTheBodyAndTheObject) {
  std::vector<std::string> display;
  if (!pcl_ibs_test::displayLauncher("1600x1200x24", display))
    GTEST_SKIP() << "no X display and no xvfb-run";
  const std::string launcher = pcl_ibs_test::shellPrefix(display) + pcl_ibs_test::cliPath();
  std::string err;
  ASSERT_EQ(run("motion generate --output " + dir_ + "clips --count 20 --seed 101 --quiet", err), 0)
      << err;
  const std::string png = dir_ + "frame.png";
  const int code =
      pcl_ibs_test::runCli(launcher,
                           "motion render " + dir_ + "clips/clip_0019.json --frame 30 --output " +
                               png + " --width 800 --height 640",
                           dir_ + "stderr.txt", err);
  ASSERT_EQ(code, 0) << err;
  const cv::Mat image = cv::imread(png, cv::IMREAD_COLOR);
  ASSERT_FALSE(image.empty()) << png << " is not an image";
  EXPECT_EQ(image.cols, 800);
  EXPECT_EQ(image.rows, 640);
  // The legend (top left: the object and up to 6 regions, 24 px a line) holds the colours as
  // swatches; the scene must show them outside it. Body: 0.75 grey; the first object: the
  // palette's second colour (scene_view.cpp).
  const cv::Rect legend(0, 0, 360, 200);
  EXPECT_GT(pcl_ibs_test::shadedPixels(image, {191, 191, 191}, legend), 500) << "no body pixels";
  EXPECT_GT(pcl_ibs_test::shadedPixels(image, {0x8d, 0xa0, 0xcb}, legend), 500) << "no ball pixels";
}

} // namespace
