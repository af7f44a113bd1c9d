// Scene loading: JSON scenes (meshes, clouds, transforms, units), labelled clouds, mOSD relabelling
// and the one-line SceneError messages users see.
#include "test_paths.h"

#include <pcl/conversions.h>
#include <pcl/ibs/scene_io.h>
#include <pcl/io/pcd_io.h>
#include <pcl/io/ply_io.h>

#include <pcl/common/io.h>
#include <pcl/common/point_tests.h>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>

namespace {

using pcl::ibs::loadScene;
using pcl::ibs::Scene;
using pcl::ibs::SceneError;

class SceneIoTest : public ::testing::Test {
protected:
  void SetUp() override {
    std::string pattern = ::testing::TempDir() + "scene_io_XXXXXX";
    ASSERT_NE(mkdtemp(pattern.data()), nullptr);
    dir_ = pattern + "/";
  }

  void TearDown() override { std::filesystem::remove_all(dir_); }

  std::string write(const std::string& name, const std::string& text) const {
    std::ofstream(dir_ + name) << text;
    return dir_ + name;
  }

  /** Unit cube [0,1]^3 as 8 vertices and 6 quads, with texture coordinates so that VTK's reader
   * has a reason to split vertices. */
  std::string writeCube(const std::string& name = "cube.obj") const {
    return write(name, "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0 0 1\nv 1 0 1\nv 1 1 1\nv 0 1 1\n"
                       "vt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\n"
                       "f 1/1 4/2 3/3 2/4\nf 5/1 6/2 7/3 8/4\nf 1/1 2/2 6/3 5/4\n"
                       "f 2/1 3/2 7/3 6/4\nf 3/1 4/2 8/3 7/4\nf 4/1 1/2 5/3 8/4\n");
  }

  std::string dir_;
};

void expectBox(const Eigen::AlignedBox3f& box, const Eigen::Vector3f& min,
               const Eigen::Vector3f& max) {
  ASSERT_FALSE(box.isEmpty());
  for (int k = 0; k < 3; ++k) {
    EXPECT_NEAR(box.min()[k], min[k], 1e-5) << "axis " << k;
    EXPECT_NEAR(box.max()[k], max[k], 1e-5) << "axis " << k;
  }
}

/** Calls loadScene expecting a SceneError; returns its message after checking it is one line
 * that names \a file. */
std::string expectSceneError(const std::string& path, const std::string& file,
                             const pcl::ibs::SceneLoadOptions& options = {}) {
  try {
    loadScene(path, options);
  } catch (const SceneError& e) {
    const std::string message = e.what();
    EXPECT_EQ(message.find('\n'), std::string::npos) << message;
    EXPECT_NE(message.find(file), std::string::npos) << "'" << message << "' misses " << file;
    return message;
  } catch (const std::exception& e) {
    ADD_FAILURE() << "not a SceneError: " << e.what();
    return {};
  }
  ADD_FAILURE() << "no SceneError for " << path;
  return {};
}

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

TEST_F(SceneIoTest, JsonMeshIsTranslatedRowMajor) {
  writeCube();
  // Translation (2, 3, 4) in elements 3, 7, 11: row-major.
  const auto json = write("s.json", R"({"objects": [{"name": "cube", "mesh": "cube.obj",
      "transform": [1,0,0,2, 0,1,0,3, 0,0,1,4, 0,0,0,1]}]})");
  const Scene scene = loadScene(json);
  ASSERT_EQ(scene.objects.size(), 1u);
  const auto& cube = scene.objects[0];
  EXPECT_EQ(cube.name, "cube");
  EXPECT_EQ(cube.label, 1u);
  ASSERT_TRUE(cube.mesh);
  EXPECT_FALSE(cube.cloud);
  EXPECT_EQ(scene.source, json);
  EXPECT_FLOAT_EQ(scene.unit, 1.0f);
  EXPECT_TRUE(scene.up.isApprox(Eigen::Vector3f::UnitZ()));
  // The file has 8 vertices and 6 quads: seams are welded, quads survive.
  EXPECT_EQ(cube.mesh->cloud.width * cube.mesh->cloud.height, 8u);
  ASSERT_EQ(cube.mesh->polygons.size(), 6u);
  for (const auto& polygon : cube.mesh->polygons)
    EXPECT_EQ(polygon.vertices.size(), 4u);
  expectBox(pcl::ibs::sceneBounds(scene), {2, 3, 4}, {3, 4, 5});
}

TEST_F(SceneIoTest, UnitScalesAfterTransform) {
  writeCube();
  const auto json = write("s.json", R"({"unit": 0.01, "up": [0, 2, 0], "objects": [
      {"name": "cube", "mesh": "cube.obj", "transform": [1,0,0,2, 0,1,0,3, 0,0,1,4, 0,0,0,1]}]})");
  const Scene scene = loadScene(json);
  EXPECT_FLOAT_EQ(scene.unit, 0.01f);
  EXPECT_TRUE(scene.up.isApprox(Eigen::Vector3f::UnitY())); // normalised
  expectBox(pcl::ibs::sceneBounds(scene), {0.02f, 0.03f, 0.04f}, {0.03f, 0.04f, 0.05f});
}

TEST_F(SceneIoTest, RotationIsReadRowMajor) {
  writeCube();
  // 90 degrees about z, row-major: x -> y. Read column-major it would send x -> -y.
  const auto json = write("s.json", R"({"objects": [{"name": "cube", "mesh": "cube.obj",
      "transform": [0,-1,0,0, 1,0,0,0, 0,0,1,0, 0,0,0,1]}]})");
  expectBox(pcl::ibs::sceneBounds(loadScene(json)), {-1, 0, 0}, {0, 1, 1});
}

TEST_F(SceneIoTest, ColumnMajorTransformIsRejected) {
  writeCube();
  const auto json = write("s.json", R"({"objects": [{"name": "cube", "mesh": "cube.obj",
      "transform": [1,0,0,0, 0,1,0,0, 0,0,1,0, 2,3,4,1]}]})");
  EXPECT_TRUE(contains(expectSceneError(json, "s.json"), "objects[0].transform"));
}

TEST_F(SceneIoTest, JsonCloudsAndMeshesGetLabelsInFileOrder) {
  writeCube();
  pcl::PointCloud<pcl::PointXYZL> cup;
  cup.push_back(pcl::PointXYZL(0, 0, 0, 7));
  cup.push_back(pcl::PointXYZL(1, 1, 1, 9));
  cup.push_back(pcl::PointXYZL(std::numeric_limits<float>::quiet_NaN(), 0, 0, 9));
  pcl::io::savePCDFileBinary(dir_ + "cup.pcd", cup);
  const auto json = write("s.json", R"({"unit": 2, "objects": [
      {"name": "cup", "cloud": "cup.pcd", "transform": [1,0,0,10, 0,1,0,0, 0,0,1,0, 0,0,0,1]},
      {"name": "box", "mesh": "cube.obj"}]})");
  const Scene scene = loadScene(json);
  ASSERT_EQ(scene.objects.size(), 2u);
  EXPECT_EQ(scene.objects[0].name, "cup");
  EXPECT_EQ(scene.objects[0].label, 1u);
  EXPECT_EQ(scene.objects[1].name, "box");
  EXPECT_EQ(scene.objects[1].label, 2u);
  const auto& cloud = scene.objects[0].cloud;
  ASSERT_TRUE(cloud);
  EXPECT_FALSE(scene.objects[0].mesh);
  ASSERT_EQ(cloud->size(), 2u); // label field ignored, NaN dropped
  EXPECT_TRUE((*cloud)[0].getVector3fMap().isApprox(Eigen::Vector3f(20, 0, 0)));
  EXPECT_TRUE((*cloud)[1].getVector3fMap().isApprox(Eigen::Vector3f(22, 2, 2)));
  expectBox(pcl::ibs::sceneBounds(scene), {0, 0, 0}, {22, 2, 2});
  EXPECT_NO_THROW(pcl::ibs::requireAtLeastTwoObjects(scene));
}

TEST_F(SceneIoTest, LabelledPcdBecomesOneObjectPerLabel) {
  pcl::PointCloud<pcl::PointXYZL> cloud;
  const std::map<std::uint32_t, int> counts = {{3, 10}, {5, 20}, {12, 30}};
  for (const auto& [label, n] : counts)
    for (int i = 0; i < n; ++i)
      cloud.push_back(pcl::PointXYZL(float(i), float(label), 0.5f, label));
  const float nan = std::numeric_limits<float>::quiet_NaN();
  cloud.push_back(pcl::PointXYZL(nan, nan, nan, 5));
  cloud.push_back(pcl::PointXYZL(1, nan, 1, 99)); // its label disappears with it
  pcl::io::savePCDFileBinary(dir_ + "labelled.pcd", cloud);

  const Scene scene = loadScene(dir_ + "labelled.pcd");
  EXPECT_FALSE(scene.unlabelled);
  ASSERT_EQ(scene.objects.size(), 3u);
  auto expected = counts.begin();
  for (const auto& object : scene.objects) {
    EXPECT_EQ(object.label, expected->first);
    EXPECT_EQ(object.name, "label_" + std::to_string(expected->first));
    ASSERT_TRUE(object.cloud);
    EXPECT_EQ(object.cloud->size(), std::size_t(expected->second));
    for (const auto& p : *object.cloud)
      EXPECT_FLOAT_EQ(p.y, float(expected->first));
    ++expected;
  }
}

// A scan saved in millimetres, loaded with its unit, is the same scene in metres; a JSON scene
// states its own unit, so the option is refused there.
TEST_F(SceneIoTest, CloudUnitScalesToMetres) {
  pcl::PointCloud<pcl::PointXYZL> cloud;
  cloud.push_back(pcl::PointXYZL(1000.f, -250.f, 40.f, 1));
  cloud.push_back(pcl::PointXYZL(0.f, 500.f, 2.f, 2));
  pcl::io::savePCDFileBinary(dir_ + "mm.pcd", cloud);
  pcl::ibs::SceneLoadOptions mm;
  mm.cloud_unit = 0.001f;
  const Scene scene = loadScene(dir_ + "mm.pcd", mm);
  ASSERT_EQ(scene.objects.size(), 2u);
  EXPECT_FLOAT_EQ(scene.unit, 0.001f);
  EXPECT_NEAR((*scene.objects[0].cloud)[0].x, 1.0f, 1e-6f);
  EXPECT_NEAR((*scene.objects[0].cloud)[0].y, -0.25f, 1e-6f);
  EXPECT_NEAR((*scene.objects[1].cloud)[0].z, 0.002f, 1e-7f);
  const std::string json = write("s.json", R"({"objects": [{"name": "a", "cloud": "mm.pcd"}]})");
  EXPECT_TRUE(contains(expectSceneError(json, "s.json", mm), "unit"));
  mm.cloud_unit = -1.f;
  expectSceneError(dir_ + "mm.pcd", "mm.pcd", mm);
}

// The viewpoint is where the points say the sensor is, in the loaded frame: a point saved at the
// viewpoint (in millimetres) is at the loaded sensor origin, for an unlabelled scan and for an
// organized labelled one (the camera's up and "seen from above" read rays from it).
TEST_F(SceneIoTest, ViewpointMovesAndScalesWithThePoints) {
  const Eigen::Vector4f eye_mm(500.f, -200.f, 1000.f, 0.f);
  pcl::PointCloud<pcl::PointXYZL> cloud(3, 2);
  for (std::size_t i = 0; i < cloud.size(); ++i)
    cloud[i] = pcl::PointXYZL(100.f * float(i), 3000.f, 40.f * float(i), i < 3 ? 1 : 2);
  cloud.at(2, 1) = pcl::PointXYZL(eye_mm.x(), eye_mm.y(), eye_mm.z(), 2);
  cloud.sensor_origin_ = eye_mm;
  pcl::io::savePCDFileBinary(dir_ + "labelled_mm.pcd", cloud);
  pcl::PointCloud<pcl::PointXYZ> plain;
  pcl::copyPointCloud(cloud, plain);
  pcl::io::savePCDFileBinary(dir_ + "plain_mm.pcd", plain);
  pcl::ibs::SceneLoadOptions mm;
  mm.cloud_unit = 0.001f;
  const Scene scene = loadScene(dir_ + "plain_mm.pcd", mm);
  ASSERT_TRUE(scene.unlabelled);
  const Eigen::Vector3f seen = scene.unlabelled->at(2, 1).getVector3fMap();
  EXPECT_LT((scene.unlabelled->sensor_origin_.head<3>() - seen).norm(), 1e-6f)
      << scene.unlabelled->sensor_origin_.transpose() << " vs " << seen.transpose();
  const pcl::ibs::OrganizedScan scan = pcl::ibs::loadOrganizedScan(dir_ + "labelled_mm.pcd", mm);
  const Eigen::Vector3f at = scan.cloud->at(2, 1).getVector3fMap();
  EXPECT_LT((scan.cloud->sensor_origin_.head<3>() - at).norm(), 1e-6f)
      << scan.cloud->sensor_origin_.transpose() << " vs " << at.transpose();
}

TEST_F(SceneIoTest, LabelledPlyAndRgblAreRead) {
  pcl::PointCloud<pcl::PointXYZRGBL> cloud;
  for (int i = 0; i < 6; ++i) {
    pcl::PointXYZRGBL p;
    p.x = float(i);
    p.y = p.z = 0;
    p.r = 255;
    p.label = i < 2 ? 1 : 2;
    cloud.push_back(p);
  }
  pcl::io::savePLYFileBinary(dir_ + "rgbl.ply", cloud);
  pcl::io::savePCDFileASCII(dir_ + "rgbl.pcd", cloud);
  for (const std::string file : {"rgbl.ply", "rgbl.pcd"}) {
    const Scene scene = loadScene(dir_ + file);
    ASSERT_EQ(scene.objects.size(), 2u) << file;
    EXPECT_EQ(scene.objects[0].cloud->size(), 2u) << file;
    EXPECT_EQ(scene.objects[1].cloud->size(), 4u) << file;
  }
}

TEST_F(SceneIoTest, UnlabelledOrganizedCloudKeepsItsGrid) {
  pcl::PointCloud<pcl::PointXYZ> cloud(4, 2); // organized, like a Kinect frame
  for (auto& p : cloud)
    p = pcl::PointXYZ(1, 2, 3);
  cloud.at(1, 0).z = std::numeric_limits<float>::quiet_NaN();
  cloud.at(3, 1).x = std::numeric_limits<float>::infinity();
  cloud.is_dense = false;
  pcl::io::savePCDFileBinary(dir_ + "plain.pcd", cloud);
  const Scene scene = loadScene(dir_ + "plain.pcd");
  EXPECT_TRUE(scene.objects.empty());
  ASSERT_TRUE(scene.unlabelled);
  // The grid is kept (the camera's up is read from it, camera_up.h); the two invalid pixels
  // are NaN, the other six the file's points.
  ASSERT_EQ(scene.unlabelled->width, 4u);
  ASSERT_EQ(scene.unlabelled->height, 2u);
  std::size_t finite = 0;
  for (const auto& p : *scene.unlabelled)
    finite += pcl::isFinite(p) ? 1 : 0;
  EXPECT_EQ(finite, 6u);
  EXPECT_FALSE(pcl::isFinite(scene.unlabelled->at(1, 0)));
  EXPECT_FALSE(pcl::isFinite(scene.unlabelled->at(3, 1)));
  expectBox(pcl::ibs::sceneBounds(scene), {1, 2, 3}, {1, 2, 3});
}

TEST_F(SceneIoTest, MosdRelabellingMatchesFileLabels) {
  const std::string path = pcl_ibs_test::dataDir() + "/scans/mosd_test43.pcd";
  // Independent count: read the file's own labels and apply docs/ibs.md's rule by hand.
  pcl::PointCloud<pcl::PointXYZL> raw;
  ASSERT_EQ(pcl::io::loadPCDFile(path, raw), 0);
  std::map<std::uint32_t, std::size_t> file_labels, expected;
  for (const auto& p : raw) {
    ++file_labels[p.label];
    if (p.label == 0 || !std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
      continue;
    ++expected[p.label <= 9 ? 1 : p.label / 10];
  }
  std::cout << "mosd_test43: " << raw.size() << " points; file labels:";
  for (const auto& [label, n] : file_labels)
    std::cout << " " << label << ":" << n;
  std::cout << "\n";

  pcl::ibs::SceneLoadOptions options;
  options.label_scheme = pcl::ibs::LabelScheme::MOSD;
  const Scene scene = loadScene(path, options);
  ASSERT_EQ(scene.objects.size(), expected.size());
  ASSERT_GE(scene.objects.size(), 3u); // the table and at least two objects
  auto it = expected.begin();
  std::cout << "mosd_test43 (MOSD):";
  for (const auto& object : scene.objects) {
    EXPECT_EQ(object.label, it->first);
    EXPECT_EQ(object.cloud->size(), it->second) << object.name;
    std::cout << " " << object.name << ":" << object.cloud->size();
    ++it;
  }
  std::cout << "\n";
  EXPECT_EQ(scene.objects.front().label, 1u); // the table

  // As-is keeps every finite point's own label (label 0 marks NaN points only).
  const Scene as_is = loadScene(path);
  std::size_t finite = 0;
  for (const auto& object : as_is.objects)
    finite += object.cloud->size();
  std::size_t expected_finite = 0;
  for (const auto& [label, n] : expected)
    expected_finite += n;
  EXPECT_GE(finite, expected_finite);
}

TEST_F(SceneIoTest, RealOffMeshesLoad) {
  const std::string meshes = pcl_ibs_test::dataDir() + "/meshes/";
  const auto json = write("s.json", R"({"unit": 0.01, "up": [0,1,0], "objects": [
      {"name": "chair", "mesh": ")" + meshes +
                                        R"(furniture/chair.obj"},
      {"name": "backpack", "mesh": ")" + meshes +
                                        R"(hanging/backpack_0.obj"}]})");
  const Scene scene = loadScene(json);
  ASSERT_EQ(scene.objects.size(), 2u);
  // chair.obj: 72 'v' lines and 54 quads ('f' lines of 4 indices), no .mtl.
  const auto& chair = *scene.objects[0].mesh;
  EXPECT_EQ(chair.cloud.width * chair.cloud.height, 72u);
  ASSERT_EQ(chair.polygons.size(), 54u);
  for (const auto& polygon : chair.polygons)
    EXPECT_EQ(polygon.vertices.size(), 4u);
  // backpack_0.obj names a missing .mtl and has more normals than vertices (PCL's OBJ reader
  // overruns its buffer on it): 590 'v' lines, 1040 triangles.
  const auto& backpack = *scene.objects[1].mesh;
  EXPECT_LE(backpack.cloud.width * backpack.cloud.height, 590u);
  EXPECT_GT(backpack.cloud.width * backpack.cloud.height, 0u);
  EXPECT_EQ(backpack.polygons.size(), 1040u);
}

TEST_F(SceneIoTest, PlyAndStlMeshes) {
  write("tri.ply", "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\n"
                   "property float z\nelement face 1\nproperty list uchar int vertex_indices\n"
                   "end_header\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n4 0 1 2 3\n");
  write("tri.stl", "solid t\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 2 0 0\n"
                   "vertex 0 2 0\nendloop\nendfacet\nendsolid t\n");
  const auto json = write("s.json", R"({"objects": [{"name": "quad", "mesh": "tri.ply"},
      {"name": "tri", "mesh": "tri.stl", "transform": [1,0,0,0, 0,1,0,0, 0,0,1,5, 0,0,0,1]}]})");
  const Scene scene = loadScene(json);
  ASSERT_EQ(scene.objects.size(), 2u);
  ASSERT_EQ(scene.objects[0].mesh->polygons.size(), 1u);
  EXPECT_EQ(scene.objects[0].mesh->polygons[0].vertices.size(), 4u);
  EXPECT_EQ(scene.objects[1].mesh->polygons.size(), 1u);
  EXPECT_EQ(scene.objects[1].mesh->cloud.width * scene.objects[1].mesh->cloud.height, 3u);
  expectBox(pcl::ibs::sceneBounds(scene), {0, 0, 0}, {2, 2, 5});
}

TEST_F(SceneIoTest, FileErrors) {
  EXPECT_TRUE(contains(expectSceneError(dir_ + "nope.pcd", "nope.pcd"), "no such file"));
  write("scene.xyz", "1 2 3\n");
  EXPECT_TRUE(contains(expectSceneError(dir_ + "scene.xyz", "scene.xyz"), "unknown"));
  writeCube();
  EXPECT_TRUE(contains(expectSceneError(dir_ + "cube.obj", "cube.obj"), "mesh"));
  write("tri.ply", "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                   "property float z\nelement face 1\nproperty list uchar int vertex_indices\n"
                   "end_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n");
  EXPECT_TRUE(contains(expectSceneError(dir_ + "tri.ply", "tri.ply"), "mesh"));
  write("broken.pcd", "this is not a pcd\n");
  expectSceneError(dir_ + "broken.pcd", "broken.pcd");
  write("broken.ply", "this is not a ply\n");
  expectSceneError(dir_ + "broken.ply", "broken.ply");
  write("truncated.pcd", "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\n"
                         "WIDTH 5\nHEIGHT 1\nPOINTS 5\nDATA binary\nabc");
  expectSceneError(dir_ + "truncated.pcd", "truncated.pcd");
  write("zero.pcd", "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\n"
                    "WIDTH 0\nHEIGHT 1\nPOINTS 0\nDATA ascii\n");
  EXPECT_TRUE(contains(expectSceneError(dir_ + "zero.pcd", "zero.pcd"), "no points"));
  write("garbage.obj", "hello\n");
  const auto json = write("garbage.json", R"({"objects": [{"name": "g", "mesh": "garbage.obj"}]})");
  EXPECT_TRUE(contains(expectSceneError(json, "garbage.obj"), "garbage.json"));

  pcl::PointCloud<pcl::PointXYZ> nan_cloud;
  const float nan = std::numeric_limits<float>::quiet_NaN();
  nan_cloud.push_back(pcl::PointXYZ(nan, nan, nan));
  nan_cloud.push_back(pcl::PointXYZ(nan, 0, 0));
  nan_cloud.is_dense = false;
  pcl::io::savePCDFileBinary(dir_ + "nan.pcd", nan_cloud);
  EXPECT_TRUE(contains(expectSceneError(dir_ + "nan.pcd", "nan.pcd"), "all points are NaN"));
}

TEST_F(SceneIoTest, JsonErrors) {
  writeCube();
  write("nofaces.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\n");
  write("nothing.obj", "# no vertices\n");
  pcl::PointCloud<pcl::PointXYZ> nan_cloud;
  nan_cloud.push_back(pcl::PointXYZ(std::numeric_limits<float>::quiet_NaN(), 0, 0));
  nan_cloud.is_dense = false;
  pcl::io::savePCDFileBinary(dir_ + "nan.pcd", nan_cloud);

  const std::string cube = R"({"name": "a", "mesh": "cube.obj"})";
  const std::vector<std::pair<std::string, std::string>> cases = {
      {R"({"objects": [)", "malformed JSON"},
      {R"([1, 2])", "JSON object"},
      {R"({"up": "z", "objects": []})", "up must be"},
      {R"({"up": [0, 0, 0], "objects": []})", "up must be"},
      {R"({"unit": -1, "objects": []})", "unit must be"},
      {R"({"unit": "cm", "objects": []})", "unit must be"},
      {R"({"objects": {"a": 1}})", "objects must be an array"},
      {R"({})", "objects must be an array"},
      {R"({"objects": [3]})", "objects[0] must be a JSON object"},
      {R"({"objects": [{"mesh": "cube.obj"}]})", "objects[0].name"},
      {R"({"objects": [{"name": 7, "mesh": "cube.obj"}]})", "objects[0].name"},
      {R"({"objects": [{"name": "a"}]})", "exactly one of"},
      {R"({"objects": [{"name": "a", "mesh": "cube.obj", "cloud": "nan.pcd"}]})", "exactly one of"},
      {R"({"objects": [{"name": "a", "mesh": 5}]})", "objects[0].mesh must be"},
      {"{\"objects\": [" + cube + R"(, {"name": "b", "mesh": "cube.obj", "transform": [1,2]}]})",
       "objects[1].transform must have 16 numbers"},
      {"{\"objects\": [" + cube + R"(, {"name": "b", "mesh": "cube.obj", "transform": "id"}]})",
       "objects[1].transform must have 16 numbers"},
      {"{\"objects\": [" + cube + ", " + cube + "]}", "duplicate object name 'a'"},
      {R"({"objects": [{"name": "a", "mesh": "missing.obj"}]})", "missing.obj"},
      {R"({"objects": [{"name": "a", "mesh": "nofaces.obj"}]})", "empty mesh"},
      {R"({"objects": [{"name": "a", "mesh": "nothing.obj"}]})", "empty mesh"},
      {R"({"objects": [{"name": "a", "mesh": "nan.pcd"}]})", "unknown mesh type"},
      {R"({"objects": [{"name": "a", "cloud": "cube.obj"}]})", "unknown point cloud type"},
      {R"({"objects": [{"name": "a", "cloud": "nan.pcd"}]})", "all points are NaN"},
  };
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const std::string name = "bad" + std::to_string(i) + ".json";
    const std::string message = expectSceneError(write(name, cases[i].first), name);
    EXPECT_TRUE(contains(message, cases[i].second))
        << cases[i].first << " -> '" << message << "' (expected '" << cases[i].second << "')";
  }
}

TEST_F(SceneIoTest, RequireAtLeastTwoObjects) {
  writeCube();
  const auto json = write("one.json", R"({"objects": [{"name": "a", "mesh": "cube.obj"}]})");
  const Scene scene = loadScene(json); // one object is fine for loading
  try {
    pcl::ibs::requireAtLeastTwoObjects(scene);
    ADD_FAILURE() << "no SceneError";
  } catch (const SceneError& e) {
    EXPECT_TRUE(contains(e.what(), "scene has only one object; the IBS needs at least two"));
    EXPECT_TRUE(contains(e.what(), "one.json"));
  }
  EXPECT_THROW(pcl::ibs::requireAtLeastTwoObjects(Scene()), SceneError);
  EXPECT_TRUE(pcl::ibs::sceneBounds(Scene()).isEmpty());
}

} // namespace
