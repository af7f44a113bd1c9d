// The segments an unlabelled scan is scored on, written out (labelledSceneCloud, `pcl_ibs
// segment`) so they can be labelled by hand: on a table with two floating boxes whose points are
// known by construction, the written cloud holds exactly each box's points under the label the
// segmentation gave it, and reading it back (or preparing the unlabelled file as `classify
// scans` does) gives the same objects; meshes, empty scenes and bad outputs are one-line errors.
#include "cli_run.h"
#include "scratch_dir.h"
#include "test_paths.h"

#include <pcl/ibs/analysis/scene_preparation.h>
#include <pcl/ibs/filters/scene_segmentation.h>
#include <pcl/ibs/scene_io.h>
#include <pcl/io/pcd_io.h>

#include <gtest/gtest.h>

#include <array>
#include <map>
#include <set>
#include <string>

namespace {

using Point = std::array<float, 3>;
using PointSet = std::set<Point>;

/** A 1 x 1 m table at z = 0 (1 cm grid) and two boxes floating 3 cm above it (1 cm grid): the
 * larger, 20 x 10 x 10 cm, round x = -0.25, the smaller, 10 x 10 x 6 cm, round x = +0.25. Every
 * box point lies above the segmenter's slab over the plane and 50 cm from the other box. */
struct TwoBoxTable {
  pcl::PointCloud<pcl::PointXYZ> cloud;
  PointSet large, small;
  TwoBoxTable() {
    for (int i = 0; i <= 100; ++i)
      for (int j = 0; j <= 100; ++j)
        cloud.push_back(pcl::PointXYZ(-0.5f + 0.01f * i, -0.5f + 0.01f * j, 0.f));
    addBox(-0.35f, 21, 11, 11, large);
    addBox(0.2f, 11, 11, 7, small);
  }
  void addBox(float x0, int nx, int ny, int nz, PointSet& into) {
    for (int i = 0; i < nx; ++i)
      for (int j = 0; j < ny; ++j)
        for (int k = 0; k < nz; ++k) {
          const pcl::PointXYZ p(x0 + 0.01f * i, -0.05f + 0.01f * j, 0.03f + 0.01f * k);
          cloud.push_back(p);
          into.insert({p.x, p.y, p.z});
        }
  }
};

std::map<std::uint32_t, PointSet> byLabel(const pcl::PointCloud<pcl::PointXYZL>& cloud) {
  std::map<std::uint32_t, PointSet> out;
  for (const auto& p : cloud)
    out[p.label].insert({p.x, p.y, p.z});
  return out;
}

std::map<std::uint32_t, PointSet> byObject(const pcl::ibs::Scene& scene) {
  std::map<std::uint32_t, PointSet> out;
  for (const auto& o : scene.objects)
    for (const auto& p : *o.cloud)
      out[o.label].insert({p.x, p.y, p.z});
  return out;
}

TEST(SegmentOutput, EachBoxUnderItsLabelAndReadBackAsTheSameObjects) {
  pcl_ibs_test::ScratchDir dir("segment_output");
  const TwoBoxTable table;
  const std::string scan = (dir.path() / "scan.pcd").string();
  ASSERT_EQ(pcl::io::savePCDFileBinary(scan, table.cloud), 0);

  const pcl::ibs::Scene segmented = pcl::ibs::segmentUnlabelledScene(pcl::ibs::loadScene(scan));
  const pcl::PointCloud<pcl::PointXYZL> written = pcl::ibs::labelledSceneCloud(segmented);
  const auto groups = byLabel(written);
  ASSERT_EQ(groups.size(), 3u) << "the table and the two boxes";
  // Objects are numbered by decreasing size: the larger box is 2, the smaller 3, each whole.
  EXPECT_EQ(groups.at(2), table.large);
  EXPECT_EQ(groups.at(3), table.small);
  EXPECT_EQ(groups.at(1).size(), 101u * 101u);
  for (const auto& p : groups.at(1))
    EXPECT_EQ(p[2], 0.f) << "only plane points in the table";

  // Read back as a labelled cloud, and the unlabelled scan prepared as classify scans prepares
  // it: the same labels hold the same points, so labels made on the written cloud name the
  // objects the scoring sees.
  const std::string segments = (dir.path() / "segments.pcd").string();
  ASSERT_EQ(pcl::io::savePCDFileBinary(segments, written), 0);
  const pcl::ibs::Scene reread = pcl::ibs::loadScene(segments);
  EXPECT_EQ(byObject(reread), groups);
  const pcl::ibs::Scene prepared = pcl::ibs::loadPreparedScene(scan, {}).scene;
  EXPECT_EQ(byObject(prepared), groups);
}

TEST(SegmentOutput, AFarSceneIsWrittenWhereItWas) {
  // loadScene centres a scene far from 0 (Scene::origin); the cloud goes back to the input frame.
  pcl::ibs::Scene scene;
  scene.origin = Eigen::Vector3d(4.0e5, -2.0e3, 10.0);
  pcl::ibs::SceneObject o;
  o.label = 7;
  o.name = "object_6";
  o.cloud = std::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
  o.cloud->push_back(pcl::PointXYZ(0.5f, -0.25f, 1.f));
  scene.objects.push_back(o);
  const auto out = pcl::ibs::labelledSceneCloud(scene);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].label, 7u);
  EXPECT_NEAR(out[0].x, 400000.5, 0.04); // float spacing at 4e5 is 3 cm
  EXPECT_NEAR(out[0].y, -2000.25, 1e-3);
  EXPECT_NEAR(out[0].z, 11.0, 1e-5);
}

TEST(SegmentOutput, MeshesAndEmptyScenesAreErrors) {
  pcl::ibs::Scene empty;
  EXPECT_THROW(pcl::ibs::labelledSceneCloud(empty), pcl::ibs::SceneError);
  pcl::ibs::Scene with_mesh;
  pcl::ibs::SceneObject mesh;
  mesh.name = "box";
  mesh.label = 1;
  mesh.mesh = pcl::PolygonMesh::Ptr(new pcl::PolygonMesh);
  with_mesh.objects.push_back(mesh);
  try {
    pcl::ibs::labelledSceneCloud(with_mesh);
    FAIL() << "a mesh has no scan points to write";
  } catch (const pcl::ibs::SceneError& e) {
    EXPECT_NE(std::string(e.what()).find("'box' is a mesh"), std::string::npos) << e.what();
  }
}

TEST(SegmentOutput, TheCommandWritesTheSegmentsAndRefusesBadOutputs) {
  pcl_ibs_test::ScratchDir dir("segment_cli");
  const TwoBoxTable table;
  const std::string scan = (dir.path() / "scan.pcd").string();
  ASSERT_EQ(pcl::io::savePCDFileBinary(scan, table.cloud), 0);
  const std::string err_file = (dir.path() / "err.txt").string(), cli = pcl_ibs_test::cliPath();
  std::string err;
  const std::string out = (dir.path() / "segments.pcd").string();
  ASSERT_EQ(
      pcl_ibs_test::runCli(cli, "segment " + scan + " --output " + out + " --quiet", err_file, err),
      0)
      << err;
  pcl::PointCloud<pcl::PointXYZL> written;
  ASSERT_EQ(pcl::io::loadPCDFile(out, written), 0);
  const auto groups = byLabel(written);
  ASSERT_EQ(groups.size(), 3u);
  EXPECT_EQ(groups.at(2), table.large);
  EXPECT_EQ(groups.at(3), table.small);

  EXPECT_EQ(pcl_ibs_test::runCli(cli, "segment " + scan + " --quiet", err_file, err), 2);
  EXPECT_EQ(err, "pcl_ibs segment: error: --output SEGMENTS.pcd is required\n");
  EXPECT_EQ(pcl_ibs_test::runCli(cli, "segment " + scan + " --output s.ply --quiet", err_file, err),
            2);
  EXPECT_EQ(err, "pcl_ibs segment: error: --output 's.ply' must end in .pcd\n");
  EXPECT_EQ(
      pcl_ibs_test::runCli(cli, "segment " + scan + " --output " + out + " --quiet", err_file, err),
      2)
      << "an existing output is kept without --overwrite";
}

} // namespace
