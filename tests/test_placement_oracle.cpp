// The geometric oracle (no IBS, no classifier) on scenes whose verdict is known by construction:
// the shipped examples are valid; moved, raised, shifted, hovering, overhanging and sunk copies
// fail the check they break.
#include <pcl/ibs/primitives.h>
#include <pcl/ibs/scene_io.h>
#include <pcl/ibs/synthesis/placement_oracle.h>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <pcl/conversions.h>

#include <array>
#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <vector>

#include "scratch_dir.h"
#include "test_paths.h"

namespace {

using pcl::ibs::judgePlacement;
using pcl::ibs::PlacementRelation;
using pcl::ibs::Scene;
using pcl_ibs_test::sourceDir;

Scene example(const std::string& name) {
  return pcl::ibs::loadScene(sourceDir() + "/data/scenes/" + name + ".json");
}

/** A copy of the scene with object `name` moved by `offset`. */
Scene moved(const Scene& scene, const std::string& name, const Eigen::Vector3f& offset) {
  Scene out = scene;
  for (auto& o : out.objects)
    if (o.name == name)
      o.mesh = std::make_shared<pcl::PolygonMesh>(
          pcl::ibs::primitives::transform(*o.mesh, Eigen::Affine3f(Eigen::Translation3f(offset))));
  return out;
}

/** A 1.2 x 0.6 m table block 0.75 m high (z up), and a 20 cm box resting on it at (x, y). */
Scene boxOnTable(float x, float y, float lift) {
  Scene s;
  s.up = Eigen::Vector3f::UnitZ();
  pcl::ibs::SceneObject table{"table", 1, nullptr, nullptr}, box{"box", 2, nullptr, nullptr};
  table.mesh = std::make_shared<pcl::PolygonMesh>(pcl::ibs::primitives::makeBox(
      Eigen::Vector3f(-0.6f, -0.3f, 0.f), Eigen::Vector3f(0.6f, 0.3f, 0.75f)));
  box.mesh = std::make_shared<pcl::PolygonMesh>(
      pcl::ibs::primitives::makeBox(Eigen::Vector3f(x - 0.1f, y - 0.1f, 0.75f + lift),
                                    Eigen::Vector3f(x + 0.1f, y + 0.1f, 0.95f + lift)));
  s.objects = {table, box};
  return s;
}

TEST(PlacementOracle, ShippedExamplesAreValid) {
  const Scene chair = example("chair_under_desk");
  const auto tucked = judgePlacement(chair, chair, "chair", "desk", PlacementRelation::TuckedUnder);
  EXPECT_TRUE(tucked.valid) << tucked.reason;
  EXPECT_TRUE(tucked.floor_checked);
  EXPECT_GE(tucked.tucked_share, 0.2f);

  const Scene bag = example("bag_on_rack");
  const auto hanging = judgePlacement(bag, bag, "bag", "rack", PlacementRelation::HangingOn);
  EXPECT_TRUE(hanging.valid) << hanging.reason << " gap " << hanging.hanging_gap_deg;
  EXPECT_FALSE(hanging.floor_checked); // the bag hangs: not on the rack's floor
  EXPECT_GT(hanging.com_below_peg, 0.f);

  const Scene three = example("desk_chair_lamp");
  EXPECT_TRUE(judgePlacement(three, three, "chair", "desk", PlacementRelation::TuckedUnder).valid);
  const auto lamp = judgePlacement(three, three, "lamp", "desk", PlacementRelation::OnTopOf);
  EXPECT_TRUE(lamp.valid) << lamp.reason << " area " << lamp.contact_area;
  EXPECT_TRUE(lamp.com_over_support);
}

TEST(PlacementOracle, ChairMovedOutOrRaisedFails) {
  const Scene chair = example("chair_under_desk");
  const auto out = judgePlacement(moved(chair, "chair", {0.f, 0.f, 1.f}), chair, "chair", "desk",
                                  PlacementRelation::TuckedUnder);
  EXPECT_FALSE(out.valid);
  EXPECT_EQ(out.reason, "seat not under the top");
  EXPECT_EQ(out.tucked_share, 0.f);

  const auto raised = judgePlacement(moved(chair, "chair", {0.f, 0.05f, 0.f}), chair, "chair",
                                     "desk", PlacementRelation::TuckedUnder);
  EXPECT_FALSE(raised.valid);
  EXPECT_EQ(raised.reason, "not on one floor");
  EXPECT_NEAR(raised.floor_offset, 0.05f, 1e-3f);
}

TEST(PlacementOracle, BagOffThePegFails) {
  const Scene bag = example("bag_on_rack");
  for (const float side : {-0.1f, 0.1f}) {
    const auto off = judgePlacement(moved(bag, "bag", {0.f, side, 0.f}), bag, "bag", "rack",
                                    PlacementRelation::HangingOn);
    EXPECT_FALSE(off.valid) << side;
    EXPECT_FALSE(off.reason.empty());
  }
  // Slid along the peg past its end (the peg runs along x).
  const auto slid = judgePlacement(moved(bag, "bag", {0.05f, 0.f, 0.f}), bag, "bag", "rack",
                                   PlacementRelation::HangingOn);
  EXPECT_FALSE(slid.valid);
  EXPECT_EQ(slid.reason, "no peg in the handle's reach");
}

TEST(PlacementOracle, BoxOnTable) {
  const Scene resting = boxOnTable(0.f, 0.f, 0.f);
  const auto ok = judgePlacement(resting, resting, "box", "table", PlacementRelation::OnTopOf);
  EXPECT_TRUE(ok.valid) << ok.reason;
  EXPECT_NEAR(ok.contact_area, 0.04f, 0.01f);

  const auto hovering = judgePlacement(boxOnTable(0.f, 0.f, 0.03f), resting, "box", "table",
                                       PlacementRelation::OnTopOf);
  EXPECT_FALSE(hovering.valid);
  EXPECT_EQ(hovering.reason, "no contact with the support's top");

  // Its centre 5 cm beyond the table's edge, its bottom still half on the table.
  const auto overhanging = judgePlacement(boxOnTable(0.65f, 0.f, 0.f), resting, "box", "table",
                                          PlacementRelation::OnTopOf);
  EXPECT_FALSE(overhanging.valid);
  EXPECT_EQ(overhanging.reason, "centre of mass not over the support");

  const auto sunk = judgePlacement(boxOnTable(0.f, 0.f, -0.01f), resting, "box", "table",
                                   PlacementRelation::OnTopOf);
  EXPECT_FALSE(sunk.valid);
  EXPECT_EQ(sunk.reason, "penetration");
  EXPECT_NEAR(sunk.penetration_depth, 0.01f, 2e-3f);
}

/** Quads (each 4 corners, counter-clockwise seen from the sensor's side) as one open mesh. */
pcl::PolygonMesh quads(const std::vector<std::array<Eigen::Vector3f, 4>>& faces) {
  pcl::PointCloud<pcl::PointXYZ> vertices;
  pcl::PolygonMesh mesh;
  for (const auto& q : faces) {
    const auto first = static_cast<pcl::index_t>(vertices.size());
    for (const auto& c : q)
      vertices.push_back(pcl::PointXYZ(c.x(), c.y(), c.z()));
    for (const pcl::index_t k : {1, 2}) {
      pcl::Vertices triangle;
      triangle.vertices = {first, first + k, first + k + 1};
      mesh.polygons.push_back(triangle);
    }
  }
  pcl::toPCLPointCloud2(vertices, mesh.cloud);
  return mesh;
}

/** A synthetic scan of a 10 x 6 x 20 cm box on a 40 x 30 x 8 cm box (z up), seen from -y and
 * above as a Kinect sees mOSD's stacked boxes: the top box's front and top faces only (its
 * bottom, on the other box, is hidden), the bottom box's front face and the part of its top the
 * top box neither covers nor shadows (in front of it and beside it). The top box `lift` above
 * the bottom's top and `dx` along x from its middle. */
Scene scannedBoxOnBox(float lift, float dx) {
  using V = Eigen::Vector3f;
  const float x0 = dx - 0.05f, x1 = dx + 0.05f, y0 = -0.03f, y1 = 0.03f, z0 = 0.08f + lift,
              z1 = 0.28f + lift;
  const float bx = 0.2f, by = 0.15f, bz = 0.08f;
  const auto top = quads({{V(x0, y0, z0), V(x1, y0, z0), V(x1, y0, z1), V(x0, y0, z1)},
                          {V(x0, y0, z1), V(x1, y0, z1), V(x1, y1, z1), V(x0, y1, z1)}});
  std::vector<std::array<V, 4>> seen = {
      {V(-bx, -by, 0), V(bx, -by, 0), V(bx, -by, bz), V(-bx, -by, bz)},
      {V(-bx, -by, bz), V(bx, -by, bz), V(bx, y0, bz), V(-bx, y0, bz)},
      {V(-bx, y0, bz), V(x0, y0, bz), V(x0, by, bz), V(-bx, by, bz)}};
  if (x1 < bx) // beside the top box, unless it reaches past the edge
    seen.push_back({V(x1, y0, bz), V(bx, y0, bz), V(bx, by, bz), V(x1, by, bz)});
  const auto bottom = quads(seen);
  Scene s;
  s.up = V::UnitZ();
  pcl::ibs::SceneObject a{"top", 1, nullptr, nullptr}, b{"bottom", 2, nullptr, nullptr};
  a.mesh = std::make_shared<pcl::PolygonMesh>(top);
  b.mesh = std::make_shared<pcl::PolygonMesh>(bottom);
  s.objects = {a, b};
  return s;
}

TEST(PlacementOracle, AScannedBoxOnABoxRestsByItsSeenGapAndFootprint) {
  // The scan hides the faces that touch: judged as meshes, the top box's bottom as seen is the
  // front face's lower edge, no contact area at all.
  pcl::ibs::PlacementOracleParameters meshes, scan;
  scan.hidden_contact_gap = pcl::ibs::PlacementOracleParameters::kScanContactGap;
  const Scene resting = scannedBoxOnBox(0.f, 0.f);
  const auto as_meshes =
      judgePlacement(resting, resting, "top", "bottom", PlacementRelation::OnTopOf, meshes);
  EXPECT_FALSE(as_meshes.valid);
  EXPECT_EQ(as_meshes.reason, "no contact with the support's top");
  EXPECT_LT(as_meshes.contact_area, 4e-4f);
  // As a scan: seen at the bottom's top (gap 0), its footprint over it is the contact, the
  // 10 x 6 cm = 60 cm^2 of its top face's plan.
  const auto ok =
      judgePlacement(resting, resting, "top", "bottom", PlacementRelation::OnTopOf, scan);
  EXPECT_TRUE(ok.valid) << ok.reason;
  EXPECT_NEAR(ok.contact_area, 6e-3f, 1e-3f);
  EXPECT_LT(ok.contact_gap, 1e-3f);
  // Within the sensor's noise (3 mm above): still resting; 2 cm above: floating.
  const auto noisy = judgePlacement(scannedBoxOnBox(0.003f, 0.f), resting, "top", "bottom",
                                    PlacementRelation::OnTopOf, scan);
  EXPECT_TRUE(noisy.valid) << noisy.reason;
  const auto floating = judgePlacement(scannedBoxOnBox(0.02f, 0.f), resting, "top", "bottom",
                                       PlacementRelation::OnTopOf, scan);
  EXPECT_FALSE(floating.valid);
  EXPECT_EQ(floating.reason, "no contact with the support's top");
  // Its middle 2 cm beyond the bottom box's edge (x = 0.2): its footprint over the top is 3 x
  // 6 cm, its centre of mass over nothing.
  const auto overhanging = judgePlacement(scannedBoxOnBox(0.f, 0.22f), resting, "top", "bottom",
                                          PlacementRelation::OnTopOf, scan);
  EXPECT_FALSE(overhanging.valid);
  EXPECT_EQ(overhanging.reason, "centre of mass not over the support");
}

TEST(PlacementOracle, BadInputHasAReason) {
  const Scene chair = example("chair_under_desk");
  const auto missing =
      judgePlacement(chair, chair, "chair", "sofa", PlacementRelation::TuckedUnder);
  EXPECT_FALSE(missing.valid);
  EXPECT_NE(missing.reason.find("sofa"), std::string::npos);
  PlacementRelation r;
  EXPECT_TRUE(pcl::ibs::parsePlacementRelation("hanging_on", r));
  EXPECT_EQ(r, PlacementRelation::HangingOn);
  EXPECT_FALSE(pcl::ibs::parsePlacementRelation("beside", r));
}

/** A synthesis run's folder by hand: result 1 is the example itself, result 2 a table in the
 * desk's place with the chair a metre back. `pcl_ibs oracle` must judge both. */
TEST(PlacementOracle, CliWritesVerdictsIntoResults) {
  const pcl_ibs_test::ScratchDir dir("oracle_cli");
  const std::string furniture = pcl_ibs_test::dataDir() + "/meshes/furniture/";
  const nlohmann::json chair = {
      {"name", "chair"},
      {"mesh", furniture + "chair2.obj"},
      {"transform", {-1, 0, 0, 0.2, 0, 1, 0, -0.545, 0, 0, -1, 0.4, 0, 0, 0, 1}}};
  nlohmann::json back = chair;
  back["transform"][11] = 1.4;
  const nlohmann::json desk = {{"name", "desk"}, {"mesh", furniture + "desk.obj"}},
                       table = {{"name", "desk"}, {"mesh", furniture + "table.obj"}};
  auto write = [&](const std::string& name, const nlohmann::json& json) {
    std::ofstream(dir.path() / name) << json.dump();
  };
  write("result_01.json", {{"up", {0, 1, 0}}, {"objects", {desk, chair}}});
  write("result_02.json", {{"up", {0, 1, 0}}, {"objects", {table, back}}});
  write("results.json",
        {{"example", sourceDir() + "/data/scenes/chair_under_desk.json"},
         {"results",
          {{{"rank", 1}, {"scene", "result_01.json"}, {"objects", {desk, chair}}},
           {{"rank", 2}, {"scene", "result_02.json"}, {"objects", {table, back}}}}}});
  const std::string command = pcl_ibs_test::cliPath() + " oracle " + dir.path().string() +
                              " --relation chair,desk=tucked_under --quiet";
  ASSERT_EQ(std::system(command.c_str()), 0) << command;
  const auto results = nlohmann::json::parse(std::ifstream(dir.path() / "results.json"));
  EXPECT_TRUE(results["example_oracle"]["valid"].get<bool>());
  const auto& first = results["results"][0]["oracle"];
  EXPECT_TRUE(first["valid"].get<bool>());
  EXPECT_TRUE(first["is_example"].get<bool>());
  const auto& second = results["results"][1]["oracle"];
  EXPECT_FALSE(second["valid"].get<bool>());
  EXPECT_FALSE(second["is_example"].get<bool>());
  EXPECT_EQ(second["example_meshes"].get<int>(), 1); // the chair is the example's own
  EXPECT_EQ(second["pairs"][0]["reason"].get<std::string>(), "not on one floor");
  // A relation naming no object of the example is a usage error.
  EXPECT_NE(std::system((pcl_ibs_test::cliPath() + " oracle " + dir.path().string() +
                         " --relation chair,sofa=on_top_of --quiet 2>/dev/null")
                            .c_str()),
            0);
}

} // namespace
