// The pair data set folder: what writePairDataset records, readPairIndex reads back (the two sit
// side by side in generators/src/pair_dataset_io.cpp), the mesh files hold the very vertices
// generated, and a path that is not a folder is refused without being touched.
#include <pcl/conversions.h>
#include <pcl/ibs/generators/pair_dataset.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <unistd.h>

namespace fs = std::filesystem;

namespace {

pcl::PointCloud<pcl::PointXYZ> verticesOf(const pcl::PolygonMesh& mesh) {
  pcl::PointCloud<pcl::PointXYZ> cloud;
  pcl::fromPCLPointCloud2(mesh.cloud, cloud);
  return cloud;
}

class PairDatasetFolder : public ::testing::Test {
protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("pcl_ibs_pair_io_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

} // namespace

TEST_F(PairDatasetFolder, TheIndexReadBackIsTheOneWritten) {
  // 5 complex pairs and one per simple class: 16 pairs, one per class.
  const auto samples = pcl::ibs::generatePairDataset(16, 3, 5);
  pcl::ibs::writePairDataset(samples, dir_.string());
  const pcl::ibs::PairIndex index = pcl::ibs::readPairIndex(dir_.string());
  EXPECT_EQ(index.seed, 3);
  EXPECT_EQ(index.classes, pcl::ibs::relationClassNames());
  ASSERT_EQ(index.pairs.size(), samples.size());
  for (std::size_t i = 0; i < samples.size(); ++i) { // ids are zero-padded: file order is id order
    const auto& e = index.pairs[i];
    EXPECT_EQ(e.scene_file, samples[i].id + ".json");
    EXPECT_EQ(e.id, samples[i].id);
    EXPECT_EQ(e.class_id, samples[i].class_id);
    EXPECT_EQ(e.class_name, samples[i].class_name);
    EXPECT_EQ(e.complex, samples[i].complex);
  }
}

TEST_F(PairDatasetFolder, MeshFilesHoldTheGeneratedVerticesExactly) {
  // The classifier's figures are computed from the files: their "v" lines must parse back to the
  // generated floats, not to approximations of them. (Read as text: a mesh loader may weld
  // vertices.)
  const auto samples = pcl::ibs::generatePairDataset(16, 5, 5);
  pcl::ibs::writePairDataset(samples, dir_.string());
  for (const auto& s : samples)
    for (const auto& o : s.scene.objects) {
      const auto want = verticesOf(*o.mesh);
      std::ifstream in(dir_ / (s.id + "_" + o.name + ".obj"));
      std::size_t i = 0, faces = 0;
      for (std::string line; std::getline(in, line);) {
        if (line.rfind("f ", 0) == 0)
          ++faces;
        if (line.rfind("v ", 0) != 0)
          continue;
        ASSERT_LT(i, want.size()) << s.id << o.name;
        char* end = &line[1];
        const float x = std::strtof(end, &end), y = std::strtof(end, &end),
                    z = std::strtof(end, &end);
        EXPECT_EQ(Eigen::Vector3f(x, y, z), want[i].getVector3fMap()) << s.id << o.name << " " << i;
        ++i;
      }
      EXPECT_EQ(i, want.size()) << s.id << o.name;
      EXPECT_EQ(faces, o.mesh->polygons.size()) << s.id << o.name;
    }
}

TEST_F(PairDatasetFolder, AFileInPlaceOfTheFolderIsRefusedAndKept) {
  fs::create_directories(dir_);
  const fs::path file = dir_ / "pairs";
  { std::ofstream(file) << "precious\n"; }
  try {
    pcl::ibs::writePairDataset(pcl::ibs::generatePairDataset(16, 1, 5), file.string());
    ADD_FAILURE() << "wrote over a file";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("not a folder"), std::string::npos) << e.what();
  }
  std::ifstream in(file);
  std::string content;
  std::getline(in, content);
  EXPECT_EQ(content, "precious");
}

TEST_F(PairDatasetFolder, AHandWrittenIndexNeedsOnlyClassIds) {
  fs::create_directories(dir_);
  { std::ofstream(dir_ / "index.json") << R"({"pairs": {"mine.json": {"class_id": 4}}})"; }
  const auto index = pcl::ibs::readPairIndex(dir_.string());
  ASSERT_EQ(index.pairs.size(), 1u);
  EXPECT_EQ(index.pairs[0].id, "mine"); // the scene file's stem
  EXPECT_EQ(index.pairs[0].class_id, 4);
  EXPECT_FALSE(index.pairs[0].complex);
  EXPECT_EQ(index.seed, -1);

  { std::ofstream(dir_ / "index.json") << R"({"pairs": {"mine.json": {"class_id": 0}}})"; }
  EXPECT_THROW(pcl::ibs::readPairIndex(dir_.string()), std::runtime_error); // ids start at 1
}
