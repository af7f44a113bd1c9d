// A scene far from the origin (issue 23, item 5: a survey's UTM frame, x = 4e5, y = 5.6e6) must
// give the IBS of the same scene at the origin, moved: a float there has a spacing of 3 cm (x)
// and 50 cm (y), so the scene has to be centred while its coordinates are still doubles (a JSON
// transform, a PLY or PCD of double x y z) and put back where the results leave the library.
// The reference is the same scene at 0, which the far one must match to 1 mm; nothing here is
// read off the implementation's own rule.
#include "canonical_scenes.h"
#include "cli_run.h"
#include "scratch_dir.h"
#include "test_paths.h"

#include <pcl/ibs/analysis/scene_ibs.h>
#include <pcl/ibs/betti_numbers.h>
#include <pcl/ibs/filters/scene_sampler.h>
#include <pcl/ibs/ibs_computation.h>
#include <pcl/ibs/primitives.h>
#include <pcl/ibs/scene_io.h>
#include <pcl/ibs/scene_origin.h>
#include <pcl/ibs/visualization/ibs_view_io.h>

#include <pcl/conversions.h>
#include <pcl/io/pcd_io.h>
#include <pcl/io/ply_io.h>
#include <pcl/kdtree/kdtree_flann.h>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iomanip>
#include <limits>
#include <string>

namespace {

using pcl_ibs_test::ScratchDir;
namespace fs = std::filesystem;

/** A UTM-like easting, northing and height, not whole metres, so the origin (a whole metre) is
 * not it; the fractions are exact in float, so the scene at 0 placed where the far frame puts it
 * (kFar - origin) has the same floats as the far one. */
const Eigen::Vector3d kFar(412345.25, 5601234.75, 120.125);

pcl::ibs::SceneIBSParameters smallRun() {
  pcl::ibs::SceneIBSParameters p;
  p.sampling.samples_per_object = 800;
  return p;
}

/** Writes the scene's meshes as float PLYs at 0 and a JSON scene placing them with
 * `translation` (a row-major transform, numbers in full double precision). */
std::string writeJsonScene(const pcl::ibs::Scene& scene, const fs::path& dir,
                           const std::string& name, const Eigen::Vector3d& translation) {
  nlohmann::json objects = nlohmann::json::array();
  for (const auto& o : scene.objects) {
    const std::string mesh = o.name + ".ply";
    if (!fs::exists(dir / mesh))
      pcl::io::savePLYFileBinary((dir / mesh).string(), *o.mesh);
    objects.push_back({{"name", o.name},
                       {"mesh", mesh},
                       {"transform",
                        {1, 0, 0, translation.x(), 0, 1, 0, translation.y(), 0, 0, 1,
                         translation.z(), 0, 0, 0, 1}}});
  }
  const fs::path path = dir / name;
  std::ofstream(path) << std::setprecision(17) << nlohmann::json{{"objects", objects}}.dump();
  return path.string();
}

/** Largest distance from a vertex of `moved` (plus `shift`) to the nearest vertex of `at_zero`. */
double largestVertexOffset(const pcl::ibs::IBSMesh& moved, const Eigen::Vector3d& shift,
                           const pcl::ibs::IBSMesh& at_zero) {
  auto cloud = pcl::make_shared<pcl::PointCloud<pcl::PointXYZ>>(at_zero.vertices);
  pcl::KdTreeFLANN<pcl::PointXYZ> tree;
  tree.setInputCloud(cloud);
  double worst = 0.0;
  std::vector<int> k(1);
  std::vector<float> d2(1);
  for (const auto& v : moved.vertices) {
    pcl::PointXYZ q;
    q.getVector3fMap() = (v.getVector3fMap().cast<double>() + shift).cast<float>();
    tree.nearestKSearch(q, 1, k, d2);
    worst = std::max(worst, std::sqrt(static_cast<double>(d2[0])));
  }
  return worst;
}

/** The far IBS is the near one moved by `offset` (far's input = near's input + offset): same
 * Betti numbers, area within 1 %, and, with `vertices`, every vertex within 1 mm of one of the
 * other's, both ways. */
void expectSameIBSMoved(const pcl::ibs::Scene& far, const pcl::ibs::Scene& near,
                        const Eigen::Vector3d& offset, bool vertices = true) {
  const auto a = pcl::ibs::computeSceneIBS(far, smallRun());
  const auto b = pcl::ibs::computeSceneIBS(near, smallRun());
  const pcl::ibs::IBSMesh& fa = a.surface->getIBS();
  const pcl::ibs::IBSMesh& nb = b.surface->getIBS();
  ASSERT_FALSE(fa.empty());
  ASSERT_FALSE(nb.empty());
  const pcl::ibs::BettiNumbers betti_far = pcl::ibs::computeBettiNumbers(fa);
  const pcl::ibs::BettiNumbers betti_near = pcl::ibs::computeBettiNumbers(nb);
  EXPECT_EQ(betti_far.b0, betti_near.b0);
  EXPECT_EQ(betti_far.b1, betti_near.b1);
  EXPECT_EQ(betti_far.b2, betti_near.b2);
  const double area_far = fa.area(fa.allPolygons()), area_near = nb.area(nb.allPolygons());
  EXPECT_NEAR(area_far, area_near, 0.01 * area_near);
  // The far scene's frame is offset - origin from the near one's.
  const Eigen::Vector3d shift = far.origin - offset - near.origin;
  const double far_to_near = largestVertexOffset(fa, shift, nb);
  const double near_to_far = largestVertexOffset(nb, -shift, fa);
  if (vertices) {
    EXPECT_LT(far_to_near, 1e-3);
    EXPECT_LT(near_to_far, 1e-3);
  }
  std::printf("far: b = (%d, %d, %d), area %.6f, %zu vertices; at 0: b = (%d, %d, %d), area %.6f, "
              "%zu vertices; largest vertex offset %.3g / %.3g m\n",
              betti_far.b0, betti_far.b1, betti_far.b2, area_far, fa.vertices.size(), betti_near.b0,
              betti_near.b1, betti_near.b2, area_near, nb.vertices.size(), far_to_near,
              near_to_far);
}

TEST(SceneOrigin, OnlyScenesFarFromZeroAreCentredOnARoundNumber) {
  // A Kinect scan in its sensor's frame (0.5-3 m deep) keeps its frame.
  const Eigen::AlignedBox3d scan(Eigen::Vector3d(-1.0, -0.8, 0.5), Eigen::Vector3d(1.0, 0.8, 3.0));
  EXPECT_TRUE(pcl::ibs::sceneOriginFor(scan, pcl::ibs::kCentreBeyondDiagonals).isZero());
  // A 2 m scene at x = 4e5 is centred on its centre rounded to a metre (diagonal 2.4 m).
  const Eigen::AlignedBox3d far(Eigen::Vector3d(400000.2, 10.1, 0.0),
                                Eigen::Vector3d(400002.2, 11.1, 0.8));
  const Eigen::Vector3d origin = pcl::ibs::sceneOriginFor(far, pcl::ibs::kCentreBeyondDiagonals);
  EXPECT_EQ(origin, Eigen::Vector3d(400001.0, 11.0, 0.0));
  EXPECT_FALSE(pcl::ibs::isFarFromOrigin(far, std::numeric_limits<double>::infinity()));
  EXPECT_FALSE(pcl::ibs::sceneOriginFor(scan, 0.0).isZero()) << "0 always centres";
}

// The transform's 4e5 used to be read as a float and applied in float: the meshes came out on a
// grid of 3 cm (x) and 50 cm (y). Read and applied in double, then centred, they keep their
// millimetres, and the IBS is the one at 0 moved.
TEST(FarCoordinates, AJsonTransformFarFromZeroGivesTheIBSAtZeroMoved) {
  ScratchDir dir("far_json");
  const auto ring = pcl_ibs_test::ringAroundPole();
  const std::string far_path = writeJsonScene(ring.scene, dir.path(), "far.json", kFar);
  const std::string near_path =
      writeJsonScene(ring.scene, dir.path(), "near.json", Eigen::Vector3d::Zero());
  const pcl::ibs::Scene far = pcl::ibs::loadScene(far_path);
  const pcl::ibs::Scene near = pcl::ibs::loadScene(near_path);
  EXPECT_TRUE(near.origin.isZero()) << "a scene at 0 keeps its frame";
  ASSERT_FALSE(far.origin.isZero());
  EXPECT_LT((far.origin - kFar).norm(), 2.0) << "the origin lies in the scene";
  std::printf("origin chosen: %.3f %.3f %.3f\n", far.origin.x(), far.origin.y(), far.origin.z());
  // Every vertex where the transform puts it, to a float's spacing near 0.
  for (std::size_t k = 0; k < far.objects.size(); ++k) {
    pcl::PointCloud<pcl::PointXYZ> f, n;
    pcl::fromPCLPointCloud2(far.objects[k].mesh->cloud, f);
    pcl::fromPCLPointCloud2(near.objects[k].mesh->cloud, n);
    ASSERT_EQ(f.size(), n.size());
    double worst = 0.0;
    for (std::size_t i = 0; i < f.size(); ++i)
      worst = std::max(worst, (f[i].getVector3fMap().cast<double>() + far.origin - kFar -
                               n[i].getVector3fMap().cast<double>())
                                  .norm());
    EXPECT_LT(worst, 1e-5) << far.objects[k].name;
  }
  // Against the scene at 0 the inputs differ by a sub-micrometre move of every vertex (the
  // origin is not kFar, so the floats round differently), which far from the objects moves
  // Voronoi vertices of nearly degenerate cells by millimetres: topology and area are compared.
  expectSameIBSMoved(far, near, kFar, false);
  // The same scene at 0 placed where the far frame puts it (kFar - origin, under a metre) gives
  // the same floats, so its IBS is the far one to the vertex.
  const Eigen::Vector3d placed = kFar - far.origin;
  const pcl::ibs::Scene near_placed =
      pcl::ibs::loadScene(writeJsonScene(ring.scene, dir.path(), "placed.json", placed));
  EXPECT_TRUE(near_placed.origin.isZero());
  expectSameIBSMoved(far, near_placed, kFar - placed);
  EXPECT_EQ(
      pcl::ibs::computeBettiNumbers(pcl::ibs::computeSceneIBS(far, smallRun()).surface->getIBS())
          .b1,
      ring.expected.b1)
      << ring.why;
}

// What the scene looked like before: never centring (the loader's old behaviour, in float) puts
// the vertices off by centimetres to decimetres. This is the error the tests above catch.
TEST(FarCoordinates, WithoutCentringTheFarSceneIsQuantised) {
  ScratchDir dir("far_quantised");
  const auto ring = pcl_ibs_test::ringAroundPole();
  const std::string far_path = writeJsonScene(ring.scene, dir.path(), "far.json", kFar);
  pcl::ibs::SceneLoadOptions never;
  never.centre_beyond_diagonals = std::numeric_limits<double>::infinity();
  const pcl::ibs::Scene far = pcl::ibs::loadScene(far_path, never);
  ASSERT_TRUE(far.origin.isZero());
  pcl::PointCloud<pcl::PointXYZ> f, n;
  pcl::fromPCLPointCloud2(far.objects[0].mesh->cloud, f);
  pcl::fromPCLPointCloud2(ring.scene.objects[0].mesh->cloud, n);
  double worst = 0.0;
  for (std::size_t i = 0; i < f.size(); ++i)
    worst = std::max(
        worst, (f[i].getVector3fMap().cast<double>() - kFar - n[i].getVector3fMap().cast<double>())
                   .norm());
  EXPECT_GT(worst, 0.01) << "a float at y = 5.6e6 has a spacing of 50 cm";
  std::printf("never centred: vertices up to %.3g m from where the transform puts them\n", worst);
}

/** The scene's objects sampled (at 0) into one labelled cloud. */
pcl::PointCloud<pcl::PointXYZL> labelledSamples(const pcl::ibs::Scene& scene) {
  return *pcl::ibs::sampleScene(scene, smallRun().sampling).samples;
}

/** Writes `samples` + `offset` as an ASCII PLY of double x y z and a uint label. */
std::string writeDoublePly(const pcl::PointCloud<pcl::PointXYZL>& samples,
                           const Eigen::Vector3d& offset, const fs::path& path) {
  std::ofstream out(path);
  out << "ply\nformat ascii 1.0\nelement vertex " << samples.size()
      << "\nproperty double x\nproperty double y\nproperty double z\nproperty uint label\n"
         "end_header\n"
      << std::setprecision(17);
  for (const auto& p : samples) {
    const Eigen::Vector3d q = p.getVector3fMap().cast<double>() + offset;
    out << q.x() << ' ' << q.y() << ' ' << q.z() << ' ' << p.label << '\n';
  }
  return path.string();
}

// A labelled cloud of double x y z used to be refused ("must be a 32-bit float"); far from 0
// it is centred in double and gives the IBS of the same cloud at 0.
TEST(FarCoordinates, ALabelledCloudOfDoublesFarFromZeroGivesTheIBSAtZeroMoved) {
  ScratchDir dir("far_cloud");
  const auto boxes = pcl_ibs_test::twoBoxesSideBySide();
  const auto samples = labelledSamples(boxes.scene);
  const pcl::ibs::Scene far =
      pcl::ibs::loadScene(writeDoublePly(samples, kFar, dir.path() / "far.ply"));
  const pcl::ibs::Scene near = pcl::ibs::loadScene(
      writeDoublePly(samples, Eigen::Vector3d::Zero(), dir.path() / "near.ply"));
  ASSERT_EQ(far.objects.size(), 2u);
  ASSERT_FALSE(far.origin.isZero());
  EXPECT_TRUE(near.origin.isZero());
  // Grid-sampled boxes are cospherical, so a sub-micrometre move changes which degenerate
  // Voronoi vertices come out: against the cloud at 0, topology and area; against the cloud
  // at 0 placed where the far frame puts it (the same floats), every vertex.
  expectSameIBSMoved(far, near, kFar, false);
  const Eigen::Vector3d placed = kFar - far.origin;
  const pcl::ibs::Scene near_placed =
      pcl::ibs::loadScene(writeDoublePly(samples, placed, dir.path() / "placed.ply"));
  EXPECT_TRUE(near_placed.origin.isZero());
  expectSameIBSMoved(far, near_placed, kFar - placed);
}

// Float samples that far out are already quantised: the core cannot repair them, so it says so,
// once, naming the cure; samples near 0 compute silently.
TEST(FarCoordinates, FloatSamplesFarFromZeroAreReportedWithTheirCure) {
  const auto boxes = pcl_ibs_test::twoBoxesSideBySide();
  auto samples = pcl::make_shared<pcl::PointCloud<pcl::PointXYZL>>(labelledSamples(boxes.scene));
  pcl::ibs::IBSParameters params;
  testing::internal::CaptureStderr();
  pcl::ibs::computeIBS(*samples, nullptr, nullptr, params);
  const std::string near = testing::internal::GetCapturedStderr();
  EXPECT_EQ(near.find("origin"), std::string::npos) << near;
  for (auto& p : *samples)
    p.x += 400000.f;
  testing::internal::CaptureStderr();
  pcl::ibs::computeIBS(*samples, nullptr, nullptr, params);
  const std::string far = testing::internal::GetCapturedStderr();
  EXPECT_NE(far.find("subtract an origin in double"), std::string::npos) << far;
  EXPECT_NE(far.find("0.0312"), std::string::npos) << "names the float spacing: " << far;
}

/** x y z of point i of `blob`, which must be doubles. */
Eigen::Vector3d doubleXYZ(const pcl::PCLPointCloud2& blob, std::size_t i) {
  Eigen::Vector3d p;
  for (int a = 0; a < 3; ++a) {
    const pcl::PCLPointField& f = blob.fields[a];
    EXPECT_EQ(f.datatype, pcl::PCLPointField::FLOAT64) << f.name;
    std::memcpy(&p[a], &blob.data[i * blob.point_step + f.offset], sizeof(double));
  }
  return p;
}

// The files a far scene's IBS is written to are in the input's frame, in double; the .ply reads
// back into the scene's frame (what `pcl_ibs render` does).
TEST(FarCoordinates, TheWrittenIBSAndSamplesAreInTheInputsFrame) {
  ScratchDir dir("far_files");
  const auto ring = pcl_ibs_test::ringAroundPole();
  const pcl::ibs::Scene far =
      pcl::ibs::loadScene(writeJsonScene(ring.scene, dir.path(), "far.json", kFar));
  const auto result = pcl::ibs::computeSceneIBS(far, smallRun());
  const pcl::ibs::IBSMesh& ibs = result.surface->getIBS();
  pcl::ibs::IBSViewParameters view;
  view.origin = far.origin;
  const std::string ply = (dir.path() / "ibs.ply").string();
  ASSERT_TRUE(pcl::ibs::saveColouredIBS(ibs, ply, view));
  pcl::PolygonMesh back;
  ASSERT_EQ(pcl::io::loadPLYFile(ply, back), 0);
  ASSERT_EQ(back.cloud.width * back.cloud.height, ibs.vertices.size());
  double worst = 0.0;
  for (std::size_t i = 0; i < ibs.vertices.size(); ++i)
    worst = std::max(worst, (doubleXYZ(back.cloud, i) - far.origin -
                             ibs.vertices[i].getVector3fMap().cast<double>())
                                .norm());
  EXPECT_LT(worst, 1e-9);
  pcl::PolygonMesh in_scene;
  ASSERT_EQ(pcl::ibs::loadColouredIBS(ply, far.origin, in_scene), "");
  pcl::PointCloud<pcl::PointXYZ> v;
  pcl::fromPCLPointCloud2(in_scene.cloud, v);
  ASSERT_EQ(in_scene.polygons.size(), ibs.polygons.size());
  EXPECT_FALSE(
      pcl::ibs::loadColouredIBS((dir.path() / "ibs.vtk").string(), far.origin, in_scene).empty())
      << "a far scene's .vtk comes back as floats: refused, naming the .ply";

  const std::string pcd = (dir.path() / "samples.pcd").string();
  ASSERT_TRUE(pcl::ibs::saveColouredSamples(*result.surface->getSamples(), pcd, far.origin));
  pcl::PCLPointCloud2 samples;
  ASSERT_EQ(pcl::io::loadPCDFile(pcd, samples), 0);
  const auto& s = *result.surface->getSamples();
  ASSERT_EQ(samples.width * samples.height, s.size());
  worst = 0.0;
  for (std::size_t i = 0; i < s.size(); ++i)
    worst = std::max(
        worst, (doubleXYZ(samples, i) - far.origin - s[i].getVector3fMap().cast<double>()).norm());
  EXPECT_LT(worst, 1e-9);
}

// End to end: `pcl_ibs compute` on the far scene records the origin and writes the IBS where the
// input is, so it lies beside the input in a viewer.
TEST(FarCoordinates, ComputeWritesTheIBSBesideTheInputAndRecordsTheOrigin) {
  ScratchDir dir("far_cli");
  const auto ring = pcl_ibs_test::ringAroundPole();
  const std::string far_path = writeJsonScene(ring.scene, dir.path(), "far.json", kFar);
  const std::string ply = (dir.path() / "ibs.ply").string();
  const std::string summary = (dir.path() / "summary.json").string();
  std::string err;
  ASSERT_EQ(pcl_ibs_test::runCli(pcl_ibs_test::cliPath(),
                                 "compute '" + far_path + "' --output '" + ply + "' --summary '" +
                                     summary + "' --samples 800 --quiet",
                                 (dir.path() / "err.txt").string(), err),
            0)
      << err;
  const nlohmann::json s = nlohmann::json::parse(std::ifstream(summary));
  const Eigen::Vector3d origin(s["origin"][0].get<double>(), s["origin"][1].get<double>(),
                               s["origin"][2].get<double>());
  EXPECT_LT((origin - kFar).norm(), 2.0);
  pcl::PolygonMesh back;
  ASSERT_EQ(pcl::io::loadPLYFile(ply, back), 0);
  // The ring and the pole lie within a metre of kFar; so does the part of their IBS near them.
  std::size_t near_input = 0;
  for (std::size_t i = 0; i < back.cloud.width * back.cloud.height; ++i)
    near_input += (doubleXYZ(back.cloud, i) - kFar).norm() < 1.0;
  EXPECT_GT(near_input, 100u);
}

} // namespace
