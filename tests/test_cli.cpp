// The pcl_ibs command-line tool, run as a user runs it: the real binary on generated inputs in a
// fresh temporary folder. Bad inputs must give a non-zero exit, exactly one stderr line
// "pcl_ibs compute: error: ..." naming the problem, and no output files; a two-box scene must give
// the IBS geometry and topology says it has.
#include "display_launcher.h"
#include "shaded_pixels.h"
#include "test_paths.h"
#include "text_lines.h"

#include <pcl/ibs/analysis/scene_relation_pipeline.h>
#include <pcl/ibs/scene_io.h>

#include <pcl/PCLPointCloud2.h>
#include <pcl/PolygonMesh.h>
#include <pcl/conversions.h>
#include <pcl/io/pcd_io.h>
#include <pcl/io/ply_io.h>
#include <pcl/io/vtk_lib_io.h>
#include <pcl/point_types.h>

#include <nlohmann/json.hpp>

#include <gtest/gtest.h>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include <sys/wait.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <random>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;

const char* kErrorPrefix = "pcl_ibs compute: error:";

struct RunResult {
  int exit_code = -1; ///< WEXITSTATUS, or -1 if the process did not exit normally
  std::string out;    ///< stdout
  std::string err;    ///< stderr
};

std::string readFile(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

std::string shellQuote(const std::string& s) {
  std::string q = "'";
  for (const char c : s)
    q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

using pcl_ibs_test::lines;

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

/** Unit cube [0,1]^3: 8 vertices, 6 outward quads. */
const char* kCubeObj = "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0 0 1\nv 1 0 1\nv 1 1 1\nv 0 1 1\n"
                       "f 1 4 3 2\nf 5 6 7 8\nf 1 2 6 5\nf 2 3 7 6\nf 3 4 8 7\nf 4 1 5 8\n";

/** Two unit cubes, the second moved by 2 along x: [0,1]^3 and [2,3]x[0,1]^2. */
const char* kTwoCubesJson = R"({
  "objects": [
    {"name": "left_box", "mesh": "cube.obj"},
    {"name": "right_box", "mesh": "cube.obj",
     "transform": [1, 0, 0, 2,  0, 1, 0, 0,  0, 0, 1, 0,  0, 0, 0, 1]}
  ]
})";

class CliTest : public ::testing::Test {
protected:
  void SetUp() override {
    ASSERT_TRUE(fs::is_regular_file(pcl_ibs_test::cliPath())) << pcl_ibs_test::cliPath();
    std::string pattern = ::testing::TempDir() + "pcl_ibs_cli_XXXXXX";
    ASSERT_NE(mkdtemp(pattern.data()), nullptr);
    dir_ = fs::path(pattern);
  }

  void TearDown() override {
    std::error_code ec;
    fs::remove_all(dir_, ec);
  }

  fs::path path(const std::string& name) const { return dir_ / name; }

  std::string write(const std::string& name, const std::string& bytes) const {
    std::ofstream(path(name), std::ios::binary) << bytes;
    return path(name).string();
  }

  std::string writeTwoCubeScene() const {
    write("cube.obj", kCubeObj);
    return write("two_boxes.json", kTwoCubesJson);
  }

  /** How to run a command that draws (display_launcher.h). False if it cannot be had. */
  static bool displayLauncher(std::vector<std::string>& launcher) {
    return pcl_ibs_test::displayLauncher("1024x768x24", launcher);
  }

  /** Runs the CLI with \a args (stdout and stderr captured in files outside dir_'s listing),
   * through \a launcher when given (e.g. xvfb-run). */
  RunResult run(const std::vector<std::string>& args,
                const std::vector<std::string>& launcher = {}) const {
    const fs::path out_file = dir_.string() + ".stdout", err_file = dir_.string() + ".stderr";
    std::string command;
    for (const auto& word : launcher)
      command += shellQuote(word) + " ";
    command += shellQuote(pcl_ibs_test::cliPath());
    for (const auto& a : args)
      command += " " + shellQuote(a);
    command += " >" + shellQuote(out_file.string()) + " 2>" + shellQuote(err_file.string()) +
               " </dev/null";
    const int status = std::system(command.c_str());
    RunResult r;
    if (status != -1 && WIFEXITED(status))
      r.exit_code = WEXITSTATUS(status);
    r.out = readFile(out_file);
    r.err = readFile(err_file);
    std::error_code ec;
    fs::remove(out_file, ec);
    fs::remove(err_file, ec);
    return r;
  }

  /** Every file and folder under dir_, relative to it. */
  std::set<std::string> listing() const {
    std::set<std::string> names;
    for (const auto& e : fs::recursive_directory_iterator(dir_))
      names.insert(fs::relative(e.path(), dir_).string());
    return names;
  }

  /** Runs `compute SCENE --output out.ply --summary out.json --scene-cloud out.pcd --quiet` plus
   * \a extra and checks the failure contract: non-zero exit (or exactly \a expected_code when it
   * is not 0), one stderr line starting with the error prefix and containing every string of
   * \a must_name (case-insensitive), and no new file in the folder. Returns the error line. */
  std::string expectComputeError(const std::string& scene, const std::vector<std::string>& extra,
                                 const std::vector<std::string>& must_name,
                                 int expected_code = 0) const {
    std::vector<std::string> args = {"compute",       scene,
                                     "--output",      path("out.ply").string(),
                                     "--summary",     path("out.json").string(),
                                     "--scene-cloud", path("out.pcd").string(),
                                     "--quiet"};
    args.insert(args.end(), extra.begin(), extra.end());
    return expectFailure(args, must_name, expected_code);
  }

  std::string expectFailure(const std::vector<std::string>& args,
                            const std::vector<std::string>& must_name, int expected_code = 0,
                            const std::string& prefix = kErrorPrefix) const {
    const auto before = listing();
    const RunResult r = run(args);
    std::string joined;
    for (const auto& a : args)
      joined += a + " ";
    if (expected_code != 0) {
      EXPECT_EQ(r.exit_code, expected_code) << joined << "\nstderr: " << r.err;
    } else {
      EXPECT_GT(r.exit_code, 0) << joined << "\nstderr: " << r.err;
    }
    const auto err_lines = lines(r.err);
    EXPECT_EQ(err_lines.size(), 1u) << joined << "\nstderr:\n" << r.err;
    EXPECT_FALSE(r.err.empty() || r.err.back() != '\n') << "stderr does not end a line: " << r.err;
    const std::string line = err_lines.empty() ? std::string() : err_lines.front();
    EXPECT_EQ(line.rfind(prefix, 0), 0u) << "stderr: " << r.err;
    for (const auto& part : must_name)
      EXPECT_TRUE(contains(lower(line), lower(part)))
          << "'" << line << "' does not name '" << part << "'";
    EXPECT_EQ(listing(), before) << joined << ": files were created or removed";
    EXPECT_TRUE(r.out.empty()) << "stdout: " << r.out;
    return line;
  }

  fs::path dir_;
};

std::string pcdHeader(const std::string& fields, const std::string& size, const std::string& type,
                      const std::string& count, std::size_t points, const std::string& data) {
  return "# .PCD v0.7 - Point Cloud Data file format\nVERSION 0.7\nFIELDS " + fields + "\nSIZE " +
         size + "\nTYPE " + type + "\nCOUNT " + count + "\nWIDTH " + std::to_string(points) +
         "\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS " + std::to_string(points) + "\nDATA " +
         data + "\n";
}

// ---------------------------------------------------------------------------------------------
// Bad scenes

TEST_F(CliTest, MissingSceneFile) {
  expectComputeError(path("no_such_scene.json").string(), {}, {"no_such_scene.json", "no such"});
}

TEST_F(CliTest, MalformedJson) {
  write("cube.obj", kCubeObj);
  const auto scene =
      write("broken.json", "{\"objects\": [{\"name\": \"a\", \"mesh\": \"cube.obj\"");
  expectComputeError(scene, {}, {"broken.json", "JSON"});
}

TEST_F(CliTest, GarbagePcd) {
  std::mt19937 rng(7);
  std::string bytes(4096, '\0');
  for (auto& b : bytes)
    b = static_cast<char>(rng() & 0xff);
  const auto scene = write("garbage.pcd", bytes);
  expectComputeError(scene, {}, {"garbage.pcd", "PCD"});
}

TEST_F(CliTest, PcdHeaderWithoutFields) {
  // Looks like a PCD (version, sizes, types, data) but has no FIELDS line.
  const auto scene = write("no_fields.pcd", "# .PCD v0.7\nVERSION 0.7\nSIZE 4 4 4 4\nTYPE F F F U\n"
                                            "COUNT 1 1 1 1\nWIDTH 3\nHEIGHT 1\n"
                                            "VIEWPOINT 0 0 0 1 0 0 0\nPOINTS 3\nDATA ascii\n"
                                            "0 0 0 1\n1 0 0 1\n5 0 0 2\n");
  expectComputeError(scene, {}, {"no_fields.pcd", "FIELDS"});
}

TEST_F(CliTest, TruncatedBinaryPcd) {
  std::string bytes = pcdHeader("x y z label", "4 4 4 4", "F F F U", "1 1 1 1", 1000, "binary");
  bytes += std::string(100, '\x01'); // 100 bytes where 16000 are promised
  const auto scene = write("truncated.pcd", bytes);
  expectComputeError(scene, {}, {"truncated.pcd", "PCD"});
}

TEST_F(CliTest, UnknownExtension) {
  const auto scene = write("points.xyz", "0 0 0\n1 0 0\n0 1 0\n5 5 5\n");
  expectComputeError(scene, {}, {"points.xyz", ".xyz"});
}

TEST_F(CliTest, LabelledCloudWithOneLabel) {
  pcl::PointCloud<pcl::PointXYZL> cloud;
  for (int i = 0; i < 10; ++i)
    for (int j = 0; j < 10; ++j) {
      pcl::PointXYZL p;
      p.x = 0.1f * i, p.y = 0.1f * j, p.z = 0.f, p.label = 5;
      cloud.push_back(p);
    }
  ASSERT_EQ(pcl::io::savePCDFileASCII(path("one_label.pcd").string(), cloud), 0);
  expectComputeError(path("one_label.pcd").string(), {}, {"one_label.pcd", "one object"});
}

TEST_F(CliTest, AllNaNLabelledCloud) {
  pcl::PointCloud<pcl::PointXYZL> cloud;
  for (std::uint32_t i = 0; i < 20; ++i) {
    pcl::PointXYZL p;
    p.x = p.y = p.z = std::numeric_limits<float>::quiet_NaN();
    p.label = 1 + i % 2;
    cloud.push_back(p);
  }
  cloud.is_dense = false;
  ASSERT_EQ(pcl::io::savePCDFileASCII(path("all_nan.pcd").string(), cloud), 0);
  expectComputeError(path("all_nan.pcd").string(), {}, {"all_nan.pcd", "NaN"});
}

TEST_F(CliTest, JsonSceneWithEmptyMesh) {
  write("cube.obj", kCubeObj);
  write("no_faces.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\n");
  const auto scene = write("empty_mesh.json", R"({"objects": [
      {"name": "box", "mesh": "cube.obj"},
      {"name": "nothing", "mesh": "no_faces.obj"}]})");
  expectComputeError(scene, {}, {"no_faces.obj", "empty mesh"});
}

TEST_F(CliTest, JsonSceneWithOneObject) {
  write("cube.obj", kCubeObj);
  const auto scene = write("single.json", R"({"objects": [{"name": "box", "mesh": "cube.obj"}]})");
  expectComputeError(scene, {}, {"single.json", "one object"});
}

TEST_F(CliTest, UnlabelledCloudThatCannotBeSegmented) {
  // Random points filling a ball: no table plane with objects on it, and no labels.
  std::mt19937 rng(11);
  std::uniform_real_distribution<float> u(-1.f, 1.f);
  pcl::PointCloud<pcl::PointXYZ> cloud;
  while (cloud.size() < 3000) {
    const pcl::PointXYZ p(u(rng), u(rng), u(rng));
    if (p.getVector3fMap().squaredNorm() <= 1.f)
      cloud.push_back(p);
  }
  ASSERT_EQ(pcl::io::savePCDFileBinary(path("ball.pcd").string(), cloud), 0);
  const std::string line = expectComputeError(path("ball.pcd").string(), {}, {"ball.pcd"});
  EXPECT_TRUE(contains(lower(line), "segment") || contains(lower(line), "label")) << line;
}

// ---------------------------------------------------------------------------------------------
// Outputs that cannot or must not be written

TEST_F(CliTest, OutputInMissingFolder) {
  const auto scene = writeTwoCubeScene();
  expectFailure({"compute", scene, "--output", path("no_such_folder/ibs.ply").string(), "--quiet"},
                {"no_such_folder", "does not exist"});
}

TEST_F(CliTest, OutputIsADirectory) {
  const auto scene = writeTwoCubeScene();
  fs::create_directory(path("a_folder"));
  expectFailure({"compute", scene, "--output", path("a_folder").string(), "--quiet"},
                {"a_folder", "directory"});
}

TEST_F(CliTest, SummaryInMissingFolderWritesNoIbs) {
  // Checked before any work: the IBS must not be written when the summary cannot be.
  const auto scene = writeTwoCubeScene();
  expectFailure({"compute", scene, "--output", path("ibs.ply").string(), "--summary",
                 path("missing/summary.json").string(), "--quiet"},
                {"missing", "does not exist"});
}

TEST_F(CliTest, ExistingOutputRefusedWithoutOverwrite) {
  const auto scene = writeTwoCubeScene();
  const std::string original = "not an IBS, and it must stay that way\n\x01\x02\x03";
  write("ibs.ply", original);
  expectFailure(
      {"compute", scene, "--output", path("ibs.ply").string(), "--samples", "400", "--quiet"},
      {"ibs.ply", "exists", "--overwrite"});
  EXPECT_EQ(readFile(path("ibs.ply")), original);

  // An existing summary is protected the same way, and the IBS is then not written either.
  const std::string summary = "{\"mine\": true}\n";
  write("summary.json", summary);
  expectFailure({"compute", scene, "--output", path("ibs2.ply").string(), "--summary",
                 path("summary.json").string(), "--samples", "400", "--quiet"},
                {"summary.json", "exists"});
  EXPECT_EQ(readFile(path("summary.json")), summary);

  // With --overwrite the same command replaces the file with a real PLY.
  const RunResult r = run({"compute", scene, "--output", path("ibs.ply").string(), "--samples",
                           "400", "--overwrite", "--quiet"});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  pcl::PolygonMesh mesh;
  ASSERT_EQ(pcl::io::loadPLYFile(path("ibs.ply").string(), mesh), 0);
  EXPECT_GT(mesh.polygons.size(), 0u);
}

// section: a cut through the two cubes shows both outlines and the bisector plane between them;
// a bad axis, a bad window or an existing PNG are refused with one line, nothing written.
TEST_F(CliTest, SectionDrawsTheCutAndRefusesBadInput) {
  const auto scene = writeTwoCubeScene();
  const std::string png = path("cut.png").string();
  const RunResult r = run({"section", scene, "--output", png, "--samples", "400", "--normal", "z",
                           "--size", "300", "--quiet"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string bytes = readFile(png);
  ASSERT_GT(bytes.size(), 8u);
  EXPECT_EQ(bytes.substr(1, 3), "PNG");
  const char* prefix = "pcl_ibs section: error:";
  expectFailure({"section", scene, "--output", png, "--quiet"}, {"cut.png", "exists"}, 2, prefix);
  expectFailure({"section", scene, "--output", path("c2.png").string(), "--normal", "w"},
                {"--normal"}, 2, prefix);
  expectFailure({"section", scene, "--output", path("c3.png").string(), "--window", "1,1,0,0"},
                {"--window"}, 2, prefix);
  expectFailure({"section", scene, "--output", path("c4.jpg").string()}, {".png"}, 2, prefix);
}

// render: the two cubes and the plane between them, drawn in their colours beside a legend; bad
// input refused with one line before any display is needed, nothing written.
TEST_F(CliTest, RenderDrawsTheObjectsAndTheirIBSAndRefusesBadInput) {
  const auto scene = writeTwoCubeScene();
  const std::string ibs = path("ibs.ply").string(), png = path("view.png").string();
  ASSERT_EQ(run({"compute", scene, "--output", ibs, "--samples", "400", "--quiet"}).exit_code, 0);

  const char* prefix = "pcl_ibs render: error:";
  expectFailure({"render", path("no_such.json").string(), "--ibs", ibs, "--output", png},
                {"no_such.json"}, 1, prefix);
  expectFailure({"render", scene, "--ibs", path("no_such.ply").string(), "--output", png},
                {"no_such.ply"}, 1, prefix);
  expectFailure({"render", scene, "--ibs", ibs, "--output", path("view.jpg").string()}, {".png"}, 2,
                prefix);
  expectFailure({"render", scene, "--ibs", ibs, "--output", png, "--opacity", "0"}, {"--opacity"},
                2, prefix);
  const std::string existing = write("existing.png", "keep me");
  expectFailure({"render", scene, "--ibs", ibs, "--output", existing}, {"exists"}, 2, prefix);
  EXPECT_EQ(readFile(existing), "keep me");

  std::vector<std::string> launcher;
  if (!displayLauncher(launcher))
    GTEST_SKIP() << "no X display and no xvfb-run";
  const RunResult r =
      run({"render", scene, "--ibs", ibs, "--output", png, "--width", "640", "--height", "480"},
          launcher);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const cv::Mat image = cv::imread(png, cv::IMREAD_COLOR);
  ASSERT_FALSE(image.empty()) << png << " is not an image";
  EXPECT_EQ(image.cols, 640);
  EXPECT_EQ(image.rows, 480);
  // The legend (top left: three lines) holds every colour as a swatch; the scene must show them
  // outside it. The palette's first two object colours and first pair colour (scene_view.cpp).
  const cv::Rect legend(0, 0, 320, 100);
  EXPECT_GT(pcl_ibs_test::shadedPixels(image, {0xc9, 0xa7, 0x7c}, legend), 500)
      << "no left_box pixels";
  EXPECT_GT(pcl_ibs_test::shadedPixels(image, {0x8d, 0xa0, 0xcb}, legend), 500)
      << "no right_box pixels";
  int ibs_pixels = 0, white = 0;
  for (int y = 0; y < image.rows; ++y)
    for (int x = 0; x < image.cols; ++x) {
      const cv::Vec3b bgr = image.at<cv::Vec3b>(y, x);
      white += bgr[0] > 250 && bgr[1] > 250 && bgr[2] > 250;
      // The red IBS seen through (45 % over white or an object): red well above green and blue.
      ibs_pixels += !legend.contains({x, y}) && bgr[2] > bgr[1] + 50 && bgr[2] > bgr[0] + 50;
    }
  EXPECT_GT(ibs_pixels, 200) << "no IBS pixels";
  EXPECT_GT(white, image.rows * image.cols / 10) << "no background: the camera is too close";

  // An existing picture is replaced only with --overwrite.
  expectFailure({"render", scene, "--ibs", ibs, "--output", png}, {"exists"}, 2, prefix);
}

// ---------------------------------------------------------------------------------------------
// Bad option values: usage errors, exit 2

// scf: the cube's centre sees its walls on every ray at distances 0.5 .. 0.87 (known VDF), a
// point far outside sees nothing; the PCD has one field per signature value; bad inputs (a NaN
// query point, an empty mesh, an existing output) are one-line errors that write nothing.
TEST_F(CliTest, ScfWritesOneFieldPerValueAndRefusesBadInput) {
  const std::string cube = write("cube.obj", kCubeObj);
  const std::string points =
      write("points.pcd",
            pcdHeader("x y z", "4 4 4", "F F F", "1 1 1", 2, "ascii") + "0.5 0.5 0.5\n1e7 0 0\n");
  const RunResult r = run({"scf", cube, "--points", points, "--output", path("f.pcd").string(),
                           "--summary", path("s.json").string(), "--quiet"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  pcl::PCLPointCloud2 cloud;
  ASSERT_EQ(pcl::io::loadPCDFile(path("f.pcd").string(), cloud), 0);
  ASSERT_EQ(cloud.width * cloud.height, 2u);
  for (int k = 0; k < 10; ++k)
    EXPECT_GE(pcl::getFieldIndex(cloud, "scf_" + std::to_string(k)), 0) << k;
  pcl::PointCloud<pcl::PointXYZ> xyz;
  pcl::fromPCLPointCloud2(cloud, xyz);
  EXPECT_FLOAT_EQ(xyz[0].x, 0.5f);
  float a00 = 0.f;
  const auto& field = cloud.fields[pcl::getFieldIndex(cloud, "scf_0")];
  std::memcpy(&a00, cloud.data.data() + field.offset, sizeof(float));
  // VDF = 0.5 / d over the cube's walls seen from its centre; a_00 = sqrt(4 pi) x the mean VDF,
  // which for the unit cube is 0.5 x the mean of 1/d, between 0.5/0.87 and 1.
  EXPECT_GT(a00, std::sqrt(4 * M_PI) * 0.5 / 0.87);
  EXPECT_LT(a00, std::sqrt(4 * M_PI));
  const auto summary = nlohmann::json::parse(readFile(path("s.json")));
  EXPECT_EQ(summary["points"], 2);
  EXPECT_EQ(summary["rays_per_point"], 400);
  EXPECT_EQ(summary["points_seeing_nothing"], 1);
  for (const char* key : {"build", "cast", "transform", "total"})
    EXPECT_TRUE(summary["timings_ms"].contains(key)) << key;

  const std::string prefix = "pcl_ibs scf: error:";
  const std::string nan_points =
      write("nan.pcd",
            pcdHeader("x y z", "4 4 4", "F F F", "1 1 1", 2, "ascii") + "0.5 0.5 0.5\nnan 0 0\n");
  expectFailure(
      {"scf", cube, "--points", nan_points, "--output", path("g.pcd").string(), "--quiet"},
      {"query point 1", "not finite"}, 0, prefix);
  const std::string empty = write("empty.obj", "v 0 0 0\nv 1 0 0\n");
  expectFailure({"scf", empty, "--points", points, "--output", path("g.pcd").string(), "--quiet"},
                {"empty.obj"}, 0, prefix);
  expectFailure({"scf", cube, "--points", points, "--output", path("f.pcd").string(), "--quiet"},
                {"exists", "--overwrite"}, 0, prefix);
  expectFailure({"scf", cube, "--points", points, "--output", path("g.pcd").string(), "--degrees",
                 "11", "--quiet"},
                {"[1, B]"}, 0, prefix);
  expectFailure({"scf", cube, "--points", points, "--open-space", "10", "--output",
                 path("g.pcd").string(), "--quiet"},
                {"--points", "--open-space"}, 0, prefix);

  // --open-space: exactly N points, none inside the (closed) cube, each with an SCF.
  const RunResult open = run({"scf", cube, "--open-space", "50", "--output", path("o.pcd").string(),
                              "--summary", path("o.json").string(), "--quiet"});
  ASSERT_EQ(open.exit_code, 0) << open.err;
  const auto open_summary = nlohmann::json::parse(readFile(path("o.json")));
  EXPECT_EQ(open_summary["points"], 50);
  EXPECT_EQ(open_summary["points_inside_a_closed_mesh"], 0);
  pcl::PointCloud<pcl::PointXYZ> open_points;
  ASSERT_EQ(pcl::io::loadPCDFile(path("o.pcd").string(), open_points), 0);
  for (const auto& p : open_points)
    EXPECT_FALSE(p.x > 0.f && p.x < 1.f && p.y > 0.f && p.y < 1.f && p.z > 0.f && p.z < 1.f) << p;
}

TEST_F(CliTest, SamplesNotANumber) {
  const auto scene = writeTwoCubeScene();
  expectComputeError(scene, {"--samples", "abc"}, {"--samples", "abc"}, 2);
}

TEST_F(CliTest, SamplesNegative) {
  const auto scene = writeTwoCubeScene();
  expectComputeError(scene, {"--samples", "-3"}, {"--samples", "-3"}, 2);
}

TEST_F(CliTest, SamplesTooFewOrMissingValue) {
  const auto scene = writeTwoCubeScene();
  expectComputeError(scene, {"--samples", "3"}, {"--samples"}, 2);
  expectComputeError(scene, {"--samples", ""}, {"--samples"}, 2);
  expectComputeError(scene, {"--samples"}, {"--samples"}, 2);
}

TEST_F(CliTest, UnknownOption) {
  const auto scene = writeTwoCubeScene();
  expectComputeError(scene, {"--frobnicate"}, {"--frobnicate"}, 2);
}

TEST_F(CliTest, BadLabelSchemeAndMissingArguments) {
  const auto scene = writeTwoCubeScene();
  expectComputeError(scene, {"--label-scheme", "rainbow"}, {"--label-scheme", "rainbow"}, 2);
  expectFailure({"compute", scene, "--quiet"}, {"--output"}, 2);
  expectFailure({"compute", "--output", path("ibs.ply").string(), "--quiet"}, {"SCENE"}, 2);
}

// A number with trailing garbage is refused, not read as its numeric prefix.
TEST_F(CliTest, SphereScaleWithTrailingGarbage) {
  const auto scene = writeTwoCubeScene();
  expectComputeError(scene, {"--sphere-scale", "2abc"}, {"--sphere-scale"}, 2);
}

TEST_F(CliTest, OutputWithUnknownMeshExtension) {
  const auto scene = writeTwoCubeScene();
  expectFailure({"compute", scene, "--output", path("ibs.txt").string(), "--quiet"},
                {"ibs.txt", ".vtk"}, 2);
}

// Two outputs naming one file would have the summary replace the IBS: refused up front.
TEST_F(CliTest, SummaryAndOutputSameFile) {
  const auto scene = writeTwoCubeScene();
  expectFailure({"compute", scene, "--output", path("ibs.ply").string(), "--summary",
                 path("ibs.ply").string(), "--samples", "400", "--quiet"},
                {"ibs.ply"});
}

// ---------------------------------------------------------------------------------------------
// Help

TEST_F(CliTest, HelpExitsZeroAndPrintsUsage) {
  const RunResult top = run({"--help"});
  EXPECT_EQ(top.exit_code, 0) << top.err;
  EXPECT_TRUE(contains(top.out, "usage: pcl_ibs")) << top.out;
  EXPECT_TRUE(contains(top.out, "compute")) << top.out;
  EXPECT_TRUE(contains(top.out, "render")) << top.out;

  const RunResult compute = run({"compute", "--help"});
  EXPECT_EQ(compute.exit_code, 0) << compute.err;
  EXPECT_TRUE(contains(compute.out, "usage: pcl_ibs compute")) << compute.out;
  for (const char* option :
       {"--output", "--summary", "--scene-cloud", "--samples", "--refine-rounds", "--seed",
        "--label-scheme", "--keep-all-points", "--overwrite", "--quiet"})
    EXPECT_TRUE(contains(compute.out, option)) << option << " missing from:\n" << compute.out;

  const RunResult render = run({"render", "--help"});
  EXPECT_EQ(render.exit_code, 0) << render.err;
  EXPECT_TRUE(contains(render.out, "usage: pcl_ibs render")) << render.out;
  for (const char* option : {"SCENE", "--ibs", "--output", "--min-weight", "--overwrite"})
    EXPECT_TRUE(contains(render.out, option)) << option << " missing from:\n" << render.out;

  // Help wins over everything else and writes nothing.
  const auto before = listing();
  const RunResult help_with_args =
      run({"compute", "whatever.json", "--output", path("x.ply").string(), "--help"});
  EXPECT_EQ(help_with_args.exit_code, 0) << help_with_args.err;
  EXPECT_EQ(listing(), before);
}

TEST_F(CliTest, NoCommandOrUnknownCommandIsAUsageError) {
  const RunResult none = run({});
  EXPECT_EQ(none.exit_code, 2);
  EXPECT_TRUE(contains(none.err, "usage: pcl_ibs")) << none.err;
  const RunResult unknown = run({"frobnicate"});
  EXPECT_EQ(unknown.exit_code, 2);
  EXPECT_EQ(lines(unknown.err).size(), 1u) << unknown.err;
  EXPECT_TRUE(contains(unknown.err, "frobnicate")) << unknown.err;
}

// ---------------------------------------------------------------------------------------------
// A real run: two unit boxes 1 apart along x

/** Vertices of a PLY mesh as x, y, z. */
pcl::PointCloud<pcl::PointXYZ> meshVertices(const pcl::PolygonMesh& mesh) {
  pcl::PointCloud<pcl::PointXYZ> v;
  pcl::fromPCLPointCloud2(mesh.cloud, v);
  return v;
}

// pcl_viewer opens meshes as legacy VTK. compute writes the .ply (the whole surface) and the
// .vtk in one run; the .vtk keeps the part of the IBS near the objects (--min-weight, default
// 0.2) unless told to keep it all, and carries the per-vertex fields.
TEST_F(CliTest, VtkOutputKeepsTheIBSNearTheObjects) {
  const auto scene = writeTwoCubeScene();
  const std::string ply = path("ibs.ply").string(), vtk = path("ibs.vtk").string(),
                    full = path("full.vtk").string();
  ASSERT_EQ(run({"compute", scene, "--output", ply, "--output", vtk, "--samples", "400", "--quiet"})
                .exit_code,
            0);
  ASSERT_EQ(
      run({"compute", scene, "--output", full, "--min-weight", "0", "--samples", "400", "--quiet"})
          .exit_code,
      0);
  pcl::PolygonMesh from_ply, from_vtk, from_full;
  ASSERT_EQ(pcl::io::loadPLYFile(ply, from_ply), 0);
  ASSERT_GT(pcl::io::loadPolygonFileVTK(vtk, from_vtk), 0);
  ASSERT_GT(pcl::io::loadPolygonFileVTK(full, from_full), 0);
  EXPECT_EQ(from_full.polygons.size(), from_ply.polygons.size());
  ASSERT_GT(from_vtk.polygons.size(), 0u);
  EXPECT_LT(from_vtk.polygons.size(), from_ply.polygons.size());

  // The boxes [0,1]^3 and [2,3]x[0,1]^2: the IBS is the plane x = 1.5, at distance
  // d = sqrt(0.25 + r^2) from the boxes, r how far (y, z) lies outside the unit square. Half the
  // scene's diagonal is D = sqrt(11) / 2; the weight (1 - d/D)^20 is at least 0.2 times its
  // largest (at d = 0.5) up to d = D - 0.2^(1/20) (D - 0.5) = 0.59, i.e. r <= 0.31. A polygon is
  // kept by its centroid's distance to its generating samples, which lie on the boxes, so no
  // kept centroid is farther out than that (0.05 more: the nearest polygon's samples lie a
  // little over 0.5 from it on a 400-sample cube, which moves the bound out by as much).
  const auto outside = [](float u) { return std::max({0.f, -u, u - 1.f}); };
  const auto farthest_centroid = [&](const pcl::PolygonMesh& mesh, bool on_plane) {
    const auto v = meshVertices(mesh);
    float farthest = 0.f;
    for (const auto& polygon : mesh.polygons) {
      Eigen::Vector3f c = Eigen::Vector3f::Zero();
      for (const auto i : polygon.vertices)
        c += v[i].getVector3fMap();
      c /= static_cast<float>(polygon.vertices.size());
      if (on_plane) { // near the boxes the samples' bisector is the mid plane
        EXPECT_NEAR(c.x(), 1.5f, 0.05f);
      }
      farthest = std::max(farthest, std::hypot(outside(c.y()), outside(c.z())));
    }
    return farthest;
  };
  EXPECT_LE(farthest_centroid(from_vtk, true), 0.31f + 0.05f);
  EXPECT_GT(farthest_centroid(from_ply, false), 0.5f); // the whole surface reaches out much farther

  std::ifstream in(vtk, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  for (const char* field : {"pair", "label_a", "label_b", "weight", "distance"})
    EXPECT_NE(bytes.find(field), std::string::npos) << field;
}

TEST_F(CliTest, TwoBoxesGiveOneDiskOnTheBisectorPlane) {
  const auto scene = writeTwoCubeScene();
  const std::string ibs_path = path("ibs.ply").string(),
                    summary_path = path("summary.json").string(),
                    cloud_path = path("samples.pcd").string();
  const RunResult r = run({"compute", scene, "--output", ibs_path, "--summary", summary_path,
                           "--scene-cloud", cloud_path, "--samples", "400", "--seed", "3"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_FALSE(contains(lower(r.err), "error")) << r.err;
  for (const auto& line : lines(r.err)) // without --quiet, progress lines only
    EXPECT_EQ(line.rfind("[pcl_ibs]", 0), 0u) << line;

  // The IBS: a mesh pcl_viewer can load.
  pcl::PolygonMesh mesh;
  ASSERT_EQ(pcl::io::loadPLYFile(ibs_path, mesh), 0);
  ASSERT_GT(mesh.polygons.size(), 0u);
  const auto vertices = meshVertices(mesh);
  ASSERT_GT(vertices.size(), 0u);
  for (const auto& polygon : mesh.polygons) {
    ASSERT_GE(polygon.vertices.size(), 3u);
    for (const auto v : polygon.vertices)
      ASSERT_LT(v, vertices.size());
  }

  // Geometry: the boxes [0,1]^3 and [2,3]x[0,1]^2 face each other across the gap 1 < x < 2, so
  // between the facing faces the IBS is the mid plane x = 1.5.
  std::size_t in_window = 0;
  for (const auto& p : vertices) {
    if (std::abs(p.y - 0.5f) < 0.4f && std::abs(p.z - 0.5f) < 0.4f && p.x > 0.f && p.x < 3.f) {
      ++in_window;
      EXPECT_NEAR(p.x, 1.5f, 0.05f) << "vertex (" << p.x << ", " << p.y << ", " << p.z << ")";
    }
  }
  EXPECT_GE(in_window, 10u) << "too few IBS vertices between the facing faces";
  // Nothing of the IBS lies inside either box.
  for (const auto& p : vertices) {
    const bool in_y_z = p.y > 0.02f && p.y < 0.98f && p.z > 0.02f && p.z < 0.98f;
    EXPECT_FALSE(in_y_z && ((p.x > 0.02f && p.x < 0.98f) || (p.x > 2.02f && p.x < 2.98f)))
        << "vertex inside a box: (" << p.x << ", " << p.y << ", " << p.z << ")";
  }

  // The summary.
  nlohmann::json s;
  ASSERT_NO_THROW(s = nlohmann::json::parse(readFile(summary_path))) << readFile(summary_path);
  ASSERT_TRUE(s.contains("objects") && s["objects"].is_array());
  ASSERT_EQ(s["objects"].size(), 2u);
  EXPECT_EQ(s["objects"][0]["name"], "left_box");
  EXPECT_EQ(s["objects"][1]["name"], "right_box");
  EXPECT_EQ(s["objects"][0]["label"], 1);
  EXPECT_EQ(s["objects"][1]["label"], 2);
  for (const auto& o : s["objects"]) {
    ASSERT_TRUE(o.contains("samples") && o["samples"].is_number_integer()) << o.dump();
    EXPECT_EQ(o["samples"].get<long>(), 400) << o.dump();
  }

  ASSERT_TRUE(s.contains("betti"));
  EXPECT_EQ(s["betti"]["b0"], 1) << s["betti"].dump();
  EXPECT_EQ(s["betti"]["b1"], 0) << s["betti"].dump();
  EXPECT_EQ(s["betti"]["b2"], 0) << s["betti"].dump();

  ASSERT_TRUE(s.contains("pairs") && s["pairs"].is_array());
  ASSERT_EQ(s["pairs"].size(), 1u) << s["pairs"].dump();
  const std::set<std::string> pair_names = {s["pairs"][0]["a"].get<std::string>(),
                                            s["pairs"][0]["b"].get<std::string>()};
  EXPECT_EQ(pair_names, (std::set<std::string>{"left_box", "right_box"}));
  // The gap is 1, so the closest the IBS comes to the boxes is about half of it.
  ASSERT_TRUE(s["pairs"][0].contains("min_distance"));
  EXPECT_NEAR(s["pairs"][0]["min_distance"].get<double>(), 0.5, 0.05);

  ASSERT_TRUE(s.contains("refinement"));
  ASSERT_TRUE(s["refinement"].contains("rounds") && s["refinement"]["rounds"].is_number_integer());
  ASSERT_TRUE(s["refinement"].contains("penetrations_left") &&
              s["refinement"]["penetrations_left"].is_number_integer());
  EXPECT_EQ(s["refinement"]["penetrations_left"], 0);

  ASSERT_TRUE(s.contains("timings_ms") && s["timings_ms"].is_object());
  EXPECT_FALSE(s["timings_ms"].empty());
  for (const auto& [stage, ms] : s["timings_ms"].items()) {
    EXPECT_TRUE(ms.is_number()) << stage << ": " << ms.dump();
    if (ms.is_number()) {
      EXPECT_GE(ms.get<double>(), 0.0) << stage;
    }
  }

  // The scene cloud: the samples, labelled 1 and 2.
  pcl::PointCloud<pcl::PointXYZL> samples;
  ASSERT_EQ(pcl::io::loadPCDFile(cloud_path, samples), 0);
  std::set<std::uint32_t> labels;
  for (const auto& p : samples)
    labels.insert(p.label);
  EXPECT_EQ(labels, (std::set<std::uint32_t>{1, 2}));
  EXPECT_GE(samples.size(), 800u);
}

TEST_F(CliTest, TwoBoxesBisectorPlaneHoldsForOtherSeeds) {
  // The mid-plane position must not depend on the luck of one sampling.
  const auto scene = writeTwoCubeScene();
  for (const char* seed : {"1", "2", "17"}) {
    const std::string ibs_path = path(std::string("ibs_") + seed + ".ply").string();
    const RunResult r = run(
        {"compute", scene, "--output", ibs_path, "--samples", "400", "--seed", seed, "--quiet"});
    ASSERT_EQ(r.exit_code, 0) << "seed " << seed << ": " << r.err;
    EXPECT_TRUE(r.err.empty()) << "--quiet, yet: " << r.err;
    pcl::PolygonMesh mesh;
    ASSERT_EQ(pcl::io::loadPLYFile(ibs_path, mesh), 0);
    ASSERT_GT(mesh.polygons.size(), 0u);
    std::size_t in_window = 0;
    for (const auto& p : meshVertices(mesh))
      if (std::abs(p.y - 0.5f) < 0.4f && std::abs(p.z - 0.5f) < 0.4f && p.x > 0.f && p.x < 3.f) {
        ++in_window;
        EXPECT_NEAR(p.x, 1.5f, 0.05f) << "seed " << seed;
      }
    EXPECT_GE(in_window, 10u) << "seed " << seed;
  }
}

} // namespace

// ---------------------------------------------------------------------------------------------
// pcl_ibs features

namespace {
// A unit cube resting 0.5 above another (z up): the IBS between them is the plane z = 1.25.
const char* kStackedCubesJson = R"({
  "up": [0, 0, 1],
  "objects": [
    {"name": "bottom", "mesh": "cube.obj"},
    {"name": "top", "mesh": "cube.obj",
     "transform": [1, 0, 0, 0,  0, 1, 0, 0,  0, 0, 1, 1.5,  0, 0, 0, 1]}
  ]
})";
} // namespace

TEST_F(CliTest, FeaturesOfStackedCubesFollowTheGeometry) {
  write("cube.obj", kCubeObj);
  const std::string scene = write("stacked.json", kStackedCubesJson);
  const std::string out = path("f.json").string(), cloud = path("f.pcd").string();
  const RunResult r = run({"features", scene, "--reference", "top", "--output", out, "--ibs-cloud",
                           cloud, "--samples", "600", "--ibs-samples", "300", "--quiet"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::ifstream in(out);
  const auto j = nlohmann::json::parse(in);
  ASSERT_EQ(j["relations"].size(), 1u);
  const auto& rel = j["relations"][0];
  EXPECT_EQ(rel["reference"], "top");
  EXPECT_EQ(rel["other"], "bottom");
  EXPECT_EQ(rel["ibs_samples"], 300);
  EXPECT_EQ(rel["shape"].size(), 250u);
  // The samples concentrate where the cubes face each other, whose normals point up, toward the
  // reference: most of the direction histogram is in its first bin.
  const std::vector<float> dir = rel["direction"];
  ASSERT_EQ(dir.size(), 10u);
  EXPECT_GT(dir[0], 0.5f);
  // Two separate boxes: IBS(a, b) is one disk, b1 = b2 = 0. DIS: centres 1.5 apart vertically,
  // none horizontally.
  EXPECT_EQ(rel["betti"], (std::vector<float>{0.f, 0.f}));
  EXPECT_NEAR(rel["dis"][0].get<float>(), 1.5f, 0.05f);
  EXPECT_NEAR(rel["dis"][1].get<float>(), 0.f, 0.05f);
  // The importance samples, saved for pcl_viewer, keep their fields.
  pcl::PCLPointCloud2 blob;
  ASSERT_EQ(pcl::io::loadPCDFile(cloud, blob), 0);
  EXPECT_EQ(blob.width * blob.height, 300u);
  std::set<std::string> fields;
  for (const auto& f : blob.fields)
    fields.insert(f.name);
  for (const char* f : {"normal_z", "label_a", "label_b", "weight", "distance"})
    EXPECT_TRUE(fields.count(f)) << f;

  // Swapping the reference mirrors the direction histogram.
  const std::string out2 = path("g.json").string();
  ASSERT_EQ(run({"features", scene, "--reference", "bottom", "--other", "top", "--output", out2,
                 "--samples", "600", "--ibs-samples", "300", "--quiet"})
                .exit_code,
            0);
  std::ifstream in2(out2);
  const std::vector<float> mirrored = nlohmann::json::parse(in2)["relations"][0]["direction"];
  EXPECT_GT(mirrored[9], 0.5f);
}

TEST_F(CliTest, FeaturesOfAnUnknownObjectIsAUsageError) {
  const auto scene = writeTwoCubeScene();
  expectFailure({"features", scene, "--reference", "teapot", "--output", path("f.json").string(),
                 "--samples", "400", "--quiet"},
                {"teapot", "left_box"}, 2, "pcl_ibs features: error:");
}

// writeSynthesisPictures through `synthesize --render`: two boxes replaced by the same cube give
// one result; its panel is 480 pixels square beside its scene file, and the overview is the
// example's panel (both boxes in their colours) beside that same panel, pixel for pixel.
TEST_F(CliTest, SynthesizeRenderPutsTheExampleBesideEachResultsPanel) {
  const auto scene = writeTwoCubeScene();
  const std::string cube = path("cube.obj").string(), out = path("synthesis").string();
  std::vector<std::string> launcher;
  if (!displayLauncher(launcher))
    GTEST_SKIP() << "no X display and no xvfb-run";
  const RunResult r = run({"synthesize", scene, "--new", "left_box=" + cube, "--new",
                           "right_box=" + cube, "--open-space", "500", "--feature-points", "20",
                           "--top", "2", "--render", "--output", out, "--quiet"},
                          launcher);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const cv::Mat overview = cv::imread(out + "/overview.png", cv::IMREAD_COLOR);
  const cv::Mat result = cv::imread(out + "/result_01.png", cv::IMREAD_COLOR);
  ASSERT_FALSE(result.empty()) << "no result_01.png beside result_01.json";
  EXPECT_TRUE(fs::is_regular_file(out + "/result_01.json"));
  EXPECT_FALSE(fs::exists(out + "/result_02.png"));
  EXPECT_EQ(result.cols, 480);
  EXPECT_EQ(result.rows, 480);
  ASSERT_EQ(overview.cols, 2 * 480);
  ASSERT_EQ(overview.rows, 480);
  EXPECT_EQ(cv::norm(overview(cv::Rect(480, 0, 480, 480)), result, cv::NORM_INF), 0.0);
  // The example's panel: both boxes, in the palette's first two object colours (scene_view.cpp),
  // outside the legend.
  const cv::Mat example = overview(cv::Rect(0, 0, 480, 480)).clone();
  const cv::Rect legend(0, 0, 300, 110);
  EXPECT_GT(pcl_ibs_test::shadedPixels(example, {0xc9, 0xa7, 0x7c}, legend), 500);
  EXPECT_GT(pcl_ibs_test::shadedPixels(example, {0x8d, 0xa0, 0xcb}, legend), 500);
}

TEST_F(CliTest, SynthesizeBadInputsAreOneLineErrorsAndWriteNothing) {
  const auto scene = writeTwoCubeScene();
  const std::string cube = path("cube.obj").string(), out = path("synthesis").string();
  const std::string prefix = "pcl_ibs synthesize: error:";
  // An object the example does not have.
  expectFailure({"synthesize", scene, "--new", "teapot=" + cube, "--new", "left_box=" + cube,
                 "--output", out, "--quiet"},
                {"teapot", "left_box"}, 2, prefix);
  // A mesh that does not load.
  expectFailure({"synthesize", scene, "--new", "left_box=" + path("missing.obj").string(), "--new",
                 "right_box=" + cube, "--output", out, "--quiet"},
                {"missing.obj"}, 1, prefix);
  // An example object left without a replacement.
  expectFailure({"synthesize", scene, "--new", "left_box=" + cube, "--output", out, "--quiet"},
                {"right_box"}, 2, prefix);
  // An example of one object: nothing to relate.
  const std::string single =
      write("one_box.json", R"({"objects": [{"name": "box", "mesh": "cube.obj"}]})");
  expectFailure({"synthesize", single, "--new", "box=" + cube, "--output", out, "--quiet"},
                {"one_box.json"}, 1, prefix);
  // A scan example: its objects must be named, by labels it has; scan options need a scan.
  const std::string scan = pcl_ibs_test::dataDir() + "/scans/mosd_test16.pcd";
  expectFailure({"synthesize", scan, "--new", "top=" + cube, "--output", out, "--quiet"},
                {"--scan-object"}, 2, prefix);
  expectFailure({"synthesize", scan, "--scan-object", "top=3", "--scan-object", "bottom=7",
                 "--label-scheme", "mosd", "--new", "top=" + cube, "--new", "bottom=" + cube,
                 "--output", out, "--quiet"},
                {"label 7"}, 1, prefix);
  expectFailure({"synthesize", scan, "--scan-object", "top=x", "--new", "top=" + cube, "--output",
                 out, "--quiet"},
                {"whole number"}, 2, prefix);
  expectFailure({"synthesize", scan, "--scan-object", "top=3", "--scan-object", "bottom=2",
                 "--label-scheme", "mosd", "--new", "top=" + scan + ":8", "--new", "bottom=" + cube,
                 "--output", out, "--quiet"},
                {"label 8"}, 1, prefix);
  expectFailure({"synthesize", scene, "--support", "1", "--new", "left_box=" + cube, "--new",
                 "right_box=" + cube, "--output", out, "--quiet"},
                {"--scan-object"}, 2, prefix);
  // An option of a way of fitting that is not asked for is refused, not silently ignored.
  expectFailure({"synthesize", scene, "--new", "left_box=" + cube, "--new", "right_box=" + cube,
                 "--independent", "--rest-fit-judged", "--output", out, "--quiet"},
                {"--rest-fit-judged"}, 2, prefix);
}

// ---------------------------------------------------------------------------------------------
// pcl_ibs dataset pairs

TEST_F(CliTest, DatasetPairsWritesEveryClassAndLoadableScenes) {
  const std::string dir = path("pairs").string();
  const RunResult r =
      run({"dataset", "pairs", "--output", dir, "--count", "40", "--seed", "3", "--quiet"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::ifstream in(dir + "/index.json");
  const auto index = nlohmann::json::parse(in);
  std::set<int> classes;
  std::string first_scene;
  std::size_t entries = 0;
  for (const auto& [file, entry] : index["pairs"].items()) {
    classes.insert(entry["class_id"].get<int>());
    if (first_scene.empty())
      first_scene = dir + "/" + file;
    ++entries;
  }
  EXPECT_GE(entries, 40u);
  EXPECT_EQ(classes.size(), 16u);
  // A generated scene is an ordinary JSON scene: compute takes it as it is.
  const RunResult c = run({"compute", first_scene, "--output", path("pair.ply").string(),
                           "--samples", "300", "--quiet"});
  EXPECT_EQ(c.exit_code, 0) << c.err;
}

TEST_F(CliTest, DatasetRefusesAForeignFolder) {
  write("precious.txt", "user data");
  expectFailure({"dataset", "pairs", "--output", dir_.string(), "--count", "20", "--quiet"},
                {"refusing"}, 1, "pcl_ibs dataset: error:");
  std::ifstream in(path("precious.txt"));
  EXPECT_EQ(std::string(std::istreambuf_iterator<char>(in), {}), "user data");
}

// ---------------------------------------------------------------------------------------------
// pcl_ibs dataset scenes

TEST_F(CliTest, DatasetScenesWritesLoadableScenesAndRolesAndRefusesToOverwrite) {
  const std::string dir = path("scenes").string();
  const std::vector<std::string> args = {"dataset", "scenes", "--output",      dir, "--count", "2",
                                         "--seed",  "3",      "--max-objects", "20"};
  const RunResult r = run(args);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_GE(lines(r.out).size(), 2u) << r.out; // a line per scene
  std::ifstream in(dir + "/roles.json");
  const auto roles = nlohmann::json::parse(in);
  ASSERT_EQ(roles["scenes"].size(), 2u);
  for (const auto& [id, objects] : roles["scenes"].items()) {
    const auto scene = pcl::ibs::loadScene(dir + "/" + id + ".json");
    EXPECT_EQ(scene.objects.size(), objects.size());
    EXPECT_GE(scene.objects.size(), 10u);
    EXPECT_LE(scene.objects.size(), 20u);
  }
  const std::string prefix = "pcl_ibs dataset: error:";
  expectFailure(args, {"--overwrite"}, 2, prefix);
  expectFailure({"dataset", "scenes", "--output", path("s2").string(), "--count", "x"}, {"--count"},
                2, prefix);
  expectFailure({"dataset", "scenes", "--output", path("s2").string(), "--min-objects", "30",
                 "--max-objects", "20"},
                {"--min-objects"}, 2, prefix);
  expectFailure({"dataset", "scenes", "--output", path("s2").string(), "--furniture-sizes", "huge"},
                {"--furniture-sizes"}, 2, prefix);
  std::vector<std::string> again = args;
  again.push_back("--overwrite");
  again.push_back("--quiet");
  const RunResult o = run(again);
  EXPECT_EQ(o.exit_code, 0) << o.err;
  EXPECT_TRUE(o.out.empty());
}

// ---------------------------------------------------------------------------------------------
// pcl_ibs classify

class ClassifyCliTest : public CliTest {
protected:
  /** A small data set (every class) and a model trained on it, made once for the suite. */
  static void SetUpTestSuite() {
    std::string pattern = ::testing::TempDir() + "pcl_ibs_classify_XXXXXX";
    ASSERT_NE(mkdtemp(pattern.data()), nullptr);
    shared_ = pattern;
    const std::string cli = shellQuote(pcl_ibs_test::cliPath());
    const std::string data = shellQuote((shared_ / "pairs").string());
    const std::string model = shellQuote((shared_ / "model.yml").string());
    ASSERT_EQ(
        std::system((cli + " dataset pairs --count 48 --seed 3 --quiet --output " + data).c_str()),
        0);
    ASSERT_EQ(std::system((cli + " classify train " + data + " --model " + model +
                           " --samples 300 --ibs-samples 200 --max-rounds 1 --quiet >/dev/null")
                              .c_str()),
              0);
  }
  static void TearDownTestSuite() {
    std::error_code ec;
    fs::remove_all(shared_, ec);
  }
  static std::string dataset() { return (shared_ / "pairs").string(); }
  static std::string model() { return (shared_ / "model.yml").string(); }
  static fs::path shared_;
};
fs::path ClassifyCliTest::shared_;

TEST_F(ClassifyCliTest, PredictPrintsTheClassAndEveryClassVotesForEachOrderedPair) {
  const std::string scene = dataset() + "/pair_00000.json";
  const RunResult r = run({"classify", "predict", "--model", model(), scene, "--quiet"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["feature_set"], "PDDB");
  ASSERT_EQ(j["relations"].size(), 2u) << "a w.r.t. b and b w.r.t. a";
  std::set<std::string> names;
  for (const auto& n :
       {"enclosed_by", "encloses", "encircled_by", "encircles", "interlocked",
        "side_by_side_similar", "tucked_under", "has_tucked_under", "side_by_side_higher",
        "side_by_side_lower", "loosely_above", "loosely_below", "on_top_of", "supports",
        "partially_inside", "partially_contains"})
    names.insert(n);
  for (const auto& rel : j["relations"]) {
    EXPECT_TRUE(names.count(rel["class"].get<std::string>())) << rel["class"];
    ASSERT_EQ(rel["votes"].size(), 16u);
    ASSERT_EQ(rel["decision_values"].size(), 16u);
    int votes = 0;
    for (const auto& [name, v] : rel["votes"].items()) {
      EXPECT_TRUE(names.count(name)) << name;
      votes += v.get<int>();
    }
    EXPECT_EQ(votes, 16 * 15 / 2) << "one vote per pairwise SVM";
    int most = 0;
    for (const auto& [name, v] : rel["votes"].items())
      most = std::max(most, v.get<int>());
    EXPECT_GE(rel["votes"][rel["class"].get<std::string>()].get<int>(), most - 1)
        << "the predicted class wins the vote (within one contest in a near-tie)";
  }
  // --reference keeps the relations of that object only.
  const RunResult a =
      run({"classify", "predict", "--model", model(), scene, "--reference", "a", "--quiet"});
  ASSERT_EQ(a.exit_code, 0) << a.err;
  const auto ja = nlohmann::json::parse(a.out);
  ASSERT_EQ(ja["relations"].size(), 1u);
  EXPECT_EQ(ja["relations"][0]["reference"], "a");
  EXPECT_EQ(ja["relations"][0]["class"], j["relations"][0]["class"]);
}

TEST_F(ClassifyCliTest, TheLibraryPipelineClassifiesAsTheCommandLineDoes) {
  // The model remembers how its training pairs were described (train ran with --samples 300
  // --ibs-samples 200), and SceneRelationPipeline with that model gives what predict prints.
  auto model_file = std::make_shared<pcl::ibs::RelationClassifier>();
  ASSERT_TRUE(model_file->load(model())) << model_file->getLastError();
  const auto& trained = model_file->getDescriptionParameters();
  EXPECT_EQ(trained.sampling.samples_per_object, 300u);
  EXPECT_EQ(trained.relation.ibs_samples, 200u);

  const std::string scene_path = dataset() + "/pair_00005.json";
  const RunResult r = run({"classify", "predict", "--model", model(), scene_path, "--quiet"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto cli = nlohmann::json::parse(r.out)["relations"];

  pcl::ibs::SceneRelationPipeline pipeline;
  pipeline.setClassifier(model_file);
  const pcl::ibs::SceneRelations lib = pipeline.compute(pcl::ibs::loadScene(scene_path));
  ASSERT_EQ(lib.relations.size(), cli.size());
  for (std::size_t i = 0; i < cli.size(); ++i) {
    const auto& rel = lib.relations[i];
    EXPECT_EQ(rel.reference, cli[i]["reference_label"].get<std::uint32_t>());
    EXPECT_EQ(rel.other, cli[i]["other_label"].get<std::uint32_t>());
    ASSERT_TRUE(rel.described()) << rel.error;
    EXPECT_EQ(model_file->className(rel.prediction.class_id), cli[i]["class"]);
    for (std::size_t k = 0; k < model_file->classes().size(); ++k)
      EXPECT_DOUBLE_EQ(
          rel.prediction.decision[k],
          cli[i]["decision_values"][model_file->className(model_file->classes()[k])].get<double>());
  }
}

TEST_F(ClassifyCliTest, FeaturesAndPredictDescribeAPairTheSameWay) {
  // Two cubes side by side and a third over the gap between them: in the scene-wide IBS the
  // third takes the upper part of the two cubes' bisector, so a description on it would differ
  // from the pair's own. Both commands describe the pair alone: the same numbers as for the two
  // cubes without the third, with the parameters the model was trained with.
  write("cube.obj", kCubeObj);
  const std::string three = write("three.json", R"({
    "objects": [
      {"name": "left_box", "mesh": "cube.obj"},
      {"name": "right_box", "mesh": "cube.obj",
       "transform": [1, 0, 0, 2,  0, 1, 0, 0,  0, 0, 1, 0,  0, 0, 0, 1]},
      {"name": "lid", "mesh": "cube.obj",
       "transform": [1, 0, 0, 1,  0, 1, 0, 0,  0, 0, 1, 1.3,  0, 0, 0, 1]}
    ]
  })");
  const std::string two = write("two_boxes.json", kTwoCubesJson);
  const std::vector<std::string> trained = {"--samples", "300", "--ibs-samples", "200", "--quiet"};
  auto features = [&](const std::string& scene, const std::string& out) {
    std::vector<std::string> args = {"features", scene,       "--reference", "left_box",
                                     "--other",  "right_box", "--output",    path(out).string()};
    args.insert(args.end(), trained.begin(), trained.end());
    const RunResult r = run(args);
    EXPECT_EQ(r.exit_code, 0) << r.err;
    std::ifstream in(path(out));
    const auto relations = nlohmann::json::parse(in)["relations"];
    EXPECT_EQ(relations.size(), 1u);
    return relations.at(0);
  };
  const auto in_three = features(three, "three.json.out"), alone = features(two, "two.json.out");

  const RunResult p =
      run({"classify", "predict", "--model", model(), three, "--reference", "left_box", "--quiet"});
  ASSERT_EQ(p.exit_code, 0) << p.err;
  const auto predicted = nlohmann::json::parse(p.out)["relations"];
  const auto it = std::find_if(predicted.begin(), predicted.end(),
                               [](const auto& r) { return r["other"] == "right_box"; });
  ASSERT_NE(it, predicted.end()) << "the side-by-side cubes share IBS in the scene";
  for (const char* part : {"shape", "direction", "distance", "betti", "dis"}) {
    EXPECT_EQ(in_three[part], (*it)["descriptor"][part]) << part << ": features vs predict";
    EXPECT_EQ(in_three[part], alone[part]) << part << ": the pair in the scene vs alone";
  }
}

TEST_F(ClassifyCliTest, BadInputsAreOneLineErrors) {
  const std::string prefix = "pcl_ibs classify: error:";
  const std::string scene = dataset() + "/pair_00000.json";
  expectFailure({"classify", "train", dataset(), "--quiet"}, {"--model"}, 2, prefix);
  expectFailure({"classify", "train", dataset(), "--model", path("m.yml").string(), "--features",
                 "XYZ", "--quiet"},
                {"XYZ"}, 2, prefix);
  expectFailure({"classify", "train", dir_.string(), "--model", path("m.yml").string(), "--quiet"},
                {"index.json"}, 1, prefix);
  expectFailure({"classify", "predict", "--model", path("none.yml").string(), scene, "--quiet"},
                {"none.yml"}, 1, prefix);
  const std::string not_a_model = write("not_a_model.yml", "%YAML:1.0\n---\nanswer: 42\n");
  expectFailure({"classify", "predict", "--model", not_a_model, scene, "--quiet"},
                {"not_a_model.yml"}, 1, prefix);
  expectFailure({"classify", "predict", "--model", model(), scene, "--reference", "c", "--quiet"},
                {"'c'"}, 2, prefix);
  expectFailure({"classify", "predict", "--model", model(), scene, "--up", "0,0", "--quiet"},
                {"--up"}, 2, prefix);
  expectFailure({"classify", "report", dataset(), "--quiet"}, {"--output"}, 2, prefix);
  expectFailure({"classify", "report", dataset(), "--test", dataset(), "--output",
                 path("report").string(), "--quiet"},
                {"seed"}, 2, prefix);
  // The layout part (features/ibs_layout.h): a set that needs it cannot go without it, and the
  // report's rows are for benchmark data sets only.
  expectFailure({"classify", "train", dataset(), "--model", path("m.yml").string(), "--features",
                 "PDIL", "--layout-samples", "0", "--quiet"},
                {"--layout-samples"}, 2, prefix);
  expectFailure({"classify", "report", dataset(), "--sets", "PDDB", "--output",
                 path("report").string(), "--quiet"},
                {"--sets"}, 2, prefix);
  expectFailure({"classify", "fly", "--quiet"}, {"train"}, 2, prefix);
  // classify scans: hand labels that do not cover a scan, a negative contact tolerance, an
  // unknown table-contact rule.
  const std::string labels = write("labels.json", R"({"scans": {"other_scan": {"rests_on": []}}})");
  expectFailure({"classify", "scans", "--model", model(), scene, "--labels", labels, "--quiet"},
                {"pair_00000"}, 2, prefix);
  expectFailure(
      {"classify", "scans", "--model", model(), scene, "--contact-spacings", "-1", "--quiet"},
      {"--contact-spacings"}, 2, prefix);
  expectFailure(
      {"classify", "scans", "--model", model(), scene, "--table-contact", "floor", "--quiet"},
      {"--table-contact"}, 2, prefix);
  // An unknown level rule, and a scan labelled in two label files.
  expectFailure(
      {"classify", "scans", "--model", model(), scene, "--level-rule", "maybe", "--quiet"},
      {"--level-rule"}, 2, prefix);
  expectFailure(
      {"classify", "scans", "--model", model(), scene, "--hidden-contact", "yes", "--quiet"},
      {"--hidden-contact"}, 2, prefix);
  expectFailure({"classify", "scans", "--model", model(), scene, "--table-rest", "1", "--quiet"},
                {"--table-rest"}, 2, prefix);
  expectFailure(
      {"classify", "scans", "--model", model(), scene, "--hidden-guard", "yes", "--quiet"},
      {"--hidden-guard"}, 2, prefix);
  const std::string twice =
      write("twice.json", R"({"scans": {"pair_00000": {"rests_on": [[2, 1]]}}})");
  expectFailure({"classify", "scans", "--model", model(), scene, "--labels", twice, "--labels",
                 twice, "--quiet"},
                {"two label files"}, 2, prefix);
  expectFailure({"classify", "train", dataset(), "--model", path("m.yml").string(),
                 "--refine-rounds", "9", "--quiet"},
                {"--refine-rounds", "classify train"}, 2, prefix);
  expectFailure({"classify", "report", dataset(), "--output", path("r").string(), "--reference",
                 "a", "--quiet"},
                {"--reference"}, 2, prefix);
  expectFailure(
      {"classify", "report", dataset(), "--output", path("new/deep/report").string(), "--quiet"},
      {"does not exist"}, 2, prefix);
  const std::string existing = write("existing.yml", "keep me");
  expectFailure({"classify", "train", dataset(), "--model", existing, "--quiet"}, {"exists"}, 2,
                prefix);
  EXPECT_EQ(readFile(existing), "keep me");
}

TEST_F(ClassifyCliTest, DatasetPicturesRefusesBadInputBeforeRendering) {
  const std::string prefix = "pcl_ibs dataset: error:";
  expectFailure({"dataset", "pictures", dataset(), "--quiet"}, {"--output"}, 2, prefix);
  expectFailure({"dataset", "pictures", dataset(), "--output", path("sheet.jpg").string()},
                {".png"}, 2, prefix);
  expectFailure({"dataset", "pictures", dir_.string(), "--output", path("sheet.png").string()},
                {"index.json"}, 1, prefix);
  expectFailure({"dataset", "pictures", dataset(), "--output", path("sheet.png").string(),
                 "--per-class", "0"},
                {"--per-class"}, 2, prefix);
  expectFailure({"dataset", "pairs", "--output", path("p").string(), "--per-class", "3"},
                {"--per-class", "dataset pairs"}, 2, prefix);
  const std::string existing = write("sheet.png", "keep me");
  expectFailure({"dataset", "pictures", dataset(), "--output", existing}, {"exists"}, 2, prefix);
  EXPECT_EQ(readFile(existing), "keep me");
}
