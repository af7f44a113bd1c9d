// The synthesis experiments' new shapes (generators/furniture_set.h): what each shape is, checked
// on the written mesh in its own unit and frame, undone through the manifest's unit and up only.
#include <pcl/common/io.h>
#include <pcl/ibs/filters/mesh_closure.h>
#include <pcl/ibs/filters/mesh_sampling.h>
#include <pcl/ibs/generators/furniture_set.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>

namespace {

using pcl::ibs::FurnitureSet;
using pcl::ibs::FurnitureSetParameters;
using pcl::ibs::FurnitureShape;

std::vector<Eigen::Vector3f> vertices(const pcl::PolygonMesh& mesh) {
  pcl::PointCloud<pcl::PointXYZ> cloud;
  pcl::fromPCLPointCloud2(mesh.cloud, cloud);
  std::vector<Eigen::Vector3f> out;
  for (const auto& p : cloud)
    out.push_back(p.getVector3fMap());
  return out;
}

/** Extent along the manifest's up, in metres. */
float heightInMetres(const FurnitureShape& s) {
  float lo = 1e30f, hi = -1e30f;
  for (const auto& v : vertices(s.mesh)) {
    lo = std::min(lo, v.dot(s.up));
    hi = std::max(hi, v.dot(s.up));
  }
  return static_cast<float>((hi - lo) * s.metres_per_unit);
}

TEST(FurnitureSet, SameSeedSameShapesOtherSeedOthers) {
  FurnitureSetParameters params;
  const FurnitureSet a = pcl::ibs::generateFurnitureSet(params);
  const FurnitureSet b = pcl::ibs::generateFurnitureSet(params);
  params.seed = 2;
  const FurnitureSet c = pcl::ibs::generateFurnitureSet(params);
  ASSERT_EQ(a.shapes.size(), 25u);
  ASSERT_EQ(c.shapes.size(), 25u);
  std::size_t differ = 0;
  for (std::size_t i = 0; i < a.shapes.size(); ++i) {
    EXPECT_EQ(a.shapes[i].mesh.cloud.data, b.shapes[i].mesh.cloud.data) << a.shapes[i].name;
    differ += a.shapes[i].mesh.cloud.data != c.shapes[i].mesh.cloud.data;
  }
  EXPECT_EQ(differ, a.shapes.size());
}

TEST(FurnitureSet, EveryShapeIsClosedAndAsTallAsItsKindInItsOwnUnitAndUp) {
  // Heights in metres a user would expect of each kind (desk: its top; chair: its back or a
  // stool's seat; the rest whole), read off the file through the manifest's unit and up only.
  const std::map<std::string, std::pair<float, float>> range = {{"desk", {0.70f, 0.78f}},
                                                                {"chair", {0.42f, 1.05f}},
                                                                {"lamp", {0.2f, 0.6f}},
                                                                {"rack", {0.25f, 0.5f}},
                                                                {"bag", {0.1f, 0.23f}}};
  std::map<std::string, std::size_t> units, ups, variants;
  for (unsigned seed : {1u, 7u, 23u}) {
    FurnitureSetParameters params;
    params.seed = seed;
    for (const FurnitureShape& s : pcl::ibs::generateFurnitureSet(params).shapes) {
      SCOPED_TRACE(s.name + " (" + s.variant + ") seed " + std::to_string(seed));
      const pcl::ibs::MeshClosure closure = pcl::ibs::analyseClosure(s.mesh);
      EXPECT_TRUE(closure.closed()) << closure.boundary_edges << " boundary, "
                                    << closure.nonmanifold_edges << " non-manifold edges";
      const float h = heightInMetres(s);
      EXPECT_GE(h, range.at(s.kind).first);
      EXPECT_LE(h, range.at(s.kind).second);
      ++units[std::to_string(s.metres_per_unit)];
      ++ups[s.up.y() > 0.5f ? "y" : "z"];
      ++variants[s.kind + "/" + s.variant];
    }
  }
  EXPECT_EQ(units.size(), 3u); // metres, centimetres and millimetres all occur
  EXPECT_EQ(ups.size(), 2u);
  EXPECT_EQ(variants.size(), 3u + 4u + 3u + 1u + 1u);
}

TEST(FurnitureSet, EveryDeskLeavesKneeSpaceForAChair) {
  // A 0.5 m wide, 0.4 m deep, 0.6 m high box (a chair's seat and the sitter's knees) fits under
  // every desk's top somewhere along its width: no surface sample (1 cm apart) inside it.
  FurnitureSetParameters params;
  params.vary_units = params.vary_pose = false; // canonical: metres, z up, front +y
  for (unsigned seed : {1u, 2u, 3u}) {
    params.seed = seed;
    for (const FurnitureShape& s : pcl::ibs::generateFurnitureSet(params).shapes) {
      if (s.kind != "desk")
        continue;
      SCOPED_TRACE(s.name + " (" + s.variant + ") seed " + std::to_string(seed));
      pcl::ibs::MeshSampling sampling;
      sampling.setInputMesh(pcl::PolygonMesh::ConstPtr(new pcl::PolygonMesh(s.mesh)));
      sampling.setSpacing(0.01f);
      pcl::PointCloud<pcl::PointXYZ> samples;
      ASSERT_TRUE(sampling.filter(samples));
      bool fits = false;
      for (float x = -0.6f; x <= 0.6f && !fits; x += 0.02f) {
        fits = std::none_of(samples.begin(), samples.end(), [&](const pcl::PointXYZ& p) {
          return std::abs(p.x - x) < 0.25f && std::abs(p.y) < 0.2f && p.z > 0.01f && p.z < 0.6f;
        });
      }
      EXPECT_TRUE(fits);
    }
  }
}

TEST(FurnitureSet, WritesTheManifestAndRefusesAForeignFolder) {
  const std::string dir = ::testing::TempDir() + "/furniture_set_test";
  std::filesystem::remove_all(dir);
  FurnitureSetParameters params;
  params.desks = params.chairs = params.lamps = params.racks = params.bags = 1;
  const FurnitureSet set = pcl::ibs::generateFurnitureSet(params);
  pcl::ibs::writeFurnitureSet(set, dir, false);
  EXPECT_TRUE(std::filesystem::exists(dir + "/manifest.json"));
  EXPECT_TRUE(std::filesystem::exists(dir + "/desk_01.obj"));
  EXPECT_THROW(pcl::ibs::writeFurnitureSet(set, dir, false), std::runtime_error);
  EXPECT_NO_THROW(pcl::ibs::writeFurnitureSet(set, dir, true)); // a set of ours: replaced
  const std::string foreign = ::testing::TempDir() + "/furniture_set_foreign";
  std::filesystem::create_directories(foreign);
  { std::ofstream(foreign + "/notes.txt") << "a user's file\n"; }
  EXPECT_THROW(pcl::ibs::writeFurnitureSet(set, foreign, true), std::runtime_error);
  EXPECT_TRUE(std::filesystem::exists(foreign + "/notes.txt"));
  std::filesystem::remove_all(dir);
  std::filesystem::remove_all(foreign);
}

} // namespace
