// Scene synthesis (thesis 6.4-6.5): offered back moved and scaled, the example's own chair
// lands where the example had it and its desk over the chair again; a new object whose declared up
// cannot be made upright is rejected; the penetration check measures known overlaps of boxes, a
// box sunk into the open desk's top, and no penetration of the bag hung with 1 mm clearance;
// the desk's side under the lamp is left out of the desk's fit.
#include "support/test_paths.h"

#include <pcl/conversions.h>
#include <pcl/ibs/primitives.h>
#include <pcl/ibs/scene_io.h>
#include <pcl/ibs/synthesis/placement_penetration.h>
#include <pcl/ibs/synthesis/scene_synthesis.h>

#include <gtest/gtest.h>

#include <cstdio>
#include <limits>
#include <map>
#include <set>
#include <utility>
#include <vector>

namespace {

const std::string& exampleScene() {
  static const std::string path = pcl_ibs_test::sourceDir() + "/data/scenes/chair_under_desk.json";
  return path;
}

/** A similarity: turn about `up` by `degrees`, scale, shift. */
Eigen::Affine3f similarity(const Eigen::Vector3f& up, float degrees, float scale,
                           const Eigen::Vector3f& shift) {
  return Eigen::Translation3f(shift) *
         Eigen::AngleAxisf(degrees * static_cast<float>(M_PI / 180.0), up.normalized()) *
         Eigen::Scaling(scale);
}

/** Mean distance between the example object's vertices and the same vertices of its moved copy
 * carried back by the fit's placement. */
double placementError(const pcl::PolygonMesh& original, const Eigen::Affine3f& moved,
                      const Eigen::Matrix4f& placement) {
  pcl::PointCloud<pcl::PointXYZ> vertices;
  pcl::fromPCLPointCloud2(original.cloud, vertices);
  double sum = 0.0;
  for (const auto& v : vertices) {
    const Eigen::Vector3f back = (placement * (moved * v.getVector3fMap()).homogeneous()).head<3>();
    sum += (back - v.getVector3fMap()).norm();
  }
  return sum / vertices.size();
}

/** Share of the chair's vertices under the desk's top: inside the footprint of the top (the
 * desk's vertices within 1 % of its height of its highest) and below it. The desk's vertices are
 * mapped by `desk_pose` first. */
double shareUnderTop(const pcl::PolygonMesh& desk, const Eigen::Matrix4f& desk_pose,
                     const pcl::PolygonMesh& chair, const Eigen::Vector3f& up) {
  pcl::PointCloud<pcl::PointXYZ> desk_vertices, chair_vertices;
  pcl::fromPCLPointCloud2(desk.cloud, desk_vertices);
  pcl::fromPCLPointCloud2(chair.cloud, chair_vertices);
  std::vector<Eigen::Vector3f> placed;
  float top = -std::numeric_limits<float>::infinity(), bottom = -top;
  for (const auto& v : desk_vertices) {
    placed.push_back((desk_pose * v.getVector3fMap().homogeneous()).head<3>());
    top = std::max(top, up.dot(placed.back()));
    bottom = std::min(bottom, up.dot(placed.back()));
  }
  const Eigen::Vector3f a = up.unitOrthogonal(), b = up.cross(a);
  Eigen::AlignedBox2f footprint;
  for (const auto& p : placed)
    if (up.dot(p) > top - 0.01f * (top - bottom))
      footprint.extend(Eigen::Vector2f(a.dot(p), b.dot(p)));
  std::size_t under = 0;
  for (const auto& v : chair_vertices) {
    const Eigen::Vector3f p = v.getVector3fMap();
    under += footprint.contains(Eigen::Vector2f(a.dot(p), b.dot(p))) && up.dot(p) < top;
  }
  return static_cast<double>(under) / chair_vertices.size();
}

TEST(SceneSynthesis, OwnObjectsMovedAndScaledLandWhereTheExampleHadThem) {
  const pcl::ibs::Scene scene = pcl::ibs::loadScene(exampleScene());
  pcl::ibs::SceneSynthesis synthesis;
  synthesis.setExample(scene);
  const Eigen::Vector3f up = scene.up;
  // Each object offered back turned about up, scaled and shifted (its up turns with it).
  const std::vector<Eigen::Affine3f> moves = {
      similarity(up, 40.f, 1.7f, Eigen::Vector3f(3.f, -1.f, 2.f)),
      similarity(up, -75.f, 0.6f, Eigen::Vector3f(-2.f, 0.5f, 4.f))};
  for (std::size_t i = 0; i < scene.objects.size(); ++i) {
    auto moved = std::make_shared<pcl::PolygonMesh>(
        pcl::ibs::primitives::transform(*scene.objects[i].mesh, moves[i]));
    synthesis.addCandidate(scene.objects[i].name,
                           std::make_shared<pcl::ibs::CandidateObject>(
                               scene.objects[i].name + "_moved", moved, moves[i].linear() * up));
  }
  const pcl::ibs::SynthesisResult result = synthesis.compute();
  ASSERT_EQ(result.scenes.size(), 1u)
      << (result.rejected.empty() ? std::string("no result") : result.rejected[0].reason);
  const auto& best = result.scenes[0];
  EXPECT_EQ(best.penetration_depth, 0.f); // the example does not penetrate, nor may its copy
  for (std::size_t i = 0; i < scene.objects.size(); ++i) {
    const auto& fit = result.fits[best.fits[i]];
    const float diagonal = synthesis.getExample().objects[i].diagonal;
    const double error = placementError(*scene.objects[i].mesh, moves[i], fit.placement);
    std::printf("%s: scale %.3f (expected %.3f), tilt %.2f deg, mean vertex offset %.4f m "
                "(%.1f %% of its diagonal), relative distance error %.3f\n",
                fit.object.c_str(), fit.scale, 1.f / moves[i].linear().col(0).norm(),
                fit.tilt_degrees, error, 100.0 * error / diagonal, fit.relativeError());
    EXPECT_LT(fit.tilt_degrees, 5.f) << fit.object;
    EXPECT_NEAR(fit.scale * moves[i].linear().col(0).norm(), 1.f, 0.1f) << fit.object;
    if (fit.object == "desk") {
      // The desk's side of this IBS (its knee space: the top's underside, the drawer unit's side
      // and the right panel) is the same turned half round about the knee space, so the desk
      // may come back with its drawers on the other side. What must hold either way: as much of
      // the chair is under the desk's top as in the example.
      const double example_share = shareUnderTop(
          *scene.objects[i].mesh, Eigen::Matrix4f::Identity(), *scene.objects[1].mesh, up);
      const double share = shareUnderTop(*scene.objects[i].mesh, fit.placement * moves[i].matrix(),
                                         *scene.objects[1].mesh, up);
      std::printf("desk: %.1f %% of the chair's vertices under its top (example %.1f %%)\n",
                  100.0 * share, 100.0 * example_share);
      EXPECT_GT(example_share, 0.2); // the example does tuck the chair in
      EXPECT_NEAR(share, example_share, 0.05);
      continue;
    }
    EXPECT_LT(error, 0.08 * diagonal) << fit.object;
  }
}

/** Lowest height along `up` of the mesh's vertices, placed. */
float lowestVertex(const pcl::PolygonMesh& mesh, const Eigen::Matrix4f& placement,
                   const Eigen::Vector3f& up) {
  pcl::PointCloud<pcl::PointXYZ> vertices;
  pcl::fromPCLPointCloud2(mesh.cloud, vertices);
  float low = std::numeric_limits<float>::infinity();
  for (const auto& v : vertices)
    low = std::min(low, up.dot((placement * v.getVector3fMap().homogeneous()).head<3>()));
  return low;
}

TEST(SceneSynthesis, NewChairsAndDesksStandOnTheExamplesFloor) {
  // The example's desk and chair stand on one floor. New chairs and tables of other shapes (and
  // the desk offered back in its own file), in
  // centimetres, must stand on it too in every result: their lowest vertices at the example's
  // lowest. Fitted freely (the thesis's way) the same chairs ended 2-18 cm above or below it.
  const pcl::ibs::Scene scene = pcl::ibs::loadScene(exampleScene());
  const Eigen::Vector3f up = scene.up.normalized();
  float floor = std::numeric_limits<float>::infinity();
  for (const auto& o : scene.objects)
    floor = std::min(floor, lowestVertex(*o.mesh, Eigen::Matrix4f::Identity(), up));
  pcl::ibs::SceneSynthesis synthesis;
  synthesis.setExample(scene);
  const std::string furniture = pcl_ibs_test::dataDir() + "/meshes/furniture/";
  std::map<std::string, pcl::PolygonMesh::Ptr> meshes;
  for (const auto& [object, file] :
       std::vector<std::pair<std::string, std::string>>{{"desk", "desk.obj"},
                                                        {"desk", "squareTable.obj"},
                                                        {"chair", "chair.obj"},
                                                        {"chair", "stool.obj"}}) {
    meshes[file] = pcl::ibs::loadMesh(furniture + file);
    synthesis.addCandidate(object,
                           std::make_shared<pcl::ibs::CandidateObject>(file, meshes[file], up));
  }
  const pcl::ibs::SynthesisResult result = synthesis.compute();
  int placed = 0;
  for (const auto& fit : result.fits) {
    if (!fit.accepted)
      continue;
    const float low = lowestVertex(*meshes[fit.candidate], fit.placement, up);
    std::printf("%s = %s: lowest vertex %.5f m from the floor\n", fit.object.c_str(),
                fit.candidate.c_str(), low - floor);
    EXPECT_NEAR(low, floor, 1e-3f) << fit.candidate;
    ++placed;
  }
  EXPECT_GE(placed, 3) << "most of the new objects fit";
  // The results too: the combination's adjustments slide objects across the floor, never off it.
  EXPECT_FALSE(result.scenes.empty());
  for (const auto& scene : result.scenes)
    for (std::size_t i = 0; i < scene.fits.size(); ++i) {
      const auto& fit = result.fits[scene.fits[i]];
      EXPECT_NEAR(lowestVertex(*meshes[fit.candidate], scene.placements[i], up), floor, 1e-3f)
          << "result " << scene.rank << ": " << fit.candidate;
    }
}

TEST(SceneSynthesis, ObjectWhoseUpCannotBeMadeUprightIsRejected) {
  const pcl::ibs::Scene scene = pcl::ibs::loadScene(exampleScene());
  pcl::ibs::SceneSynthesis synthesis;
  synthesis.setExample(scene);
  // The chair offered as it is, but declared upside down: its SCF magnitudes about -up are those
  // of the upright chair (a half turn about a horizontal axis keeps |a_lm|), so the fit still
  // finds the example's pose, which leaves the declared up 180 degrees off the scene's.
  const Eigen::Vector3f upside_down = -scene.up;
  synthesis.addCandidate(
      "desk", std::make_shared<pcl::ibs::CandidateObject>("desk", scene.objects[0].mesh, scene.up));
  synthesis.addCandidate("chair", std::make_shared<pcl::ibs::CandidateObject>(
                                      "chair_upside_down", scene.objects[1].mesh, upside_down));
  const pcl::ibs::SynthesisResult result = synthesis.compute();
  EXPECT_TRUE(result.scenes.empty());
  bool chair_rejected_as_tilted = false;
  for (const auto& fit : result.fits)
    if (fit.candidate == "chair_upside_down") {
      EXPECT_FALSE(fit.accepted);
      EXPECT_GT(fit.tilt_degrees, 160.f);
      // Stood upright it was refined too, and found forced: far worse than the 180 degree fit.
      chair_rejected_as_tilted = fit.reason.find("tilted") != std::string::npos &&
                                 fit.reason.find("upright it fits") != std::string::npos;
    }
  EXPECT_TRUE(chair_rejected_as_tilted);
}

TEST(SynthesisExample, TheDesksSideUnderTheLampIsLeftOutOfTheDesksFit) {
  // The lamp stands on the desk's top and the chair is tucked under it (known by the scene):
  // the desk is placed by the chair's IBS, the lamp put on whatever desk replaces it, so the
  // desk's feature points are all on its side of the chair's IBS; the lamp keeps its side of
  // the desk's. With the option off (the thesis) the desk has both sides.
  const pcl::ibs::Scene scene =
      pcl::ibs::loadScene(pcl_ibs_test::sourceDir() + "/data/scenes/desk_chair_lamp.json");
  auto partnersOf = [&](const pcl::ibs::SynthesisExample& example, const std::string& name) {
    const auto& partners = example.objects[example.find(name)].partners;
    return std::set<std::uint32_t>(partners.begin(), partners.end());
  };
  auto labelOf = [&](const pcl::ibs::SynthesisExample& example, const std::string& name) {
    return example.objects[example.find(name)].label;
  };
  pcl::ibs::SynthesisParameters params;
  params.feature_points = 60;
  const auto example = pcl::ibs::prepareSynthesisExample(scene, params);
  ASSERT_EQ(example.objects[example.find("lamp")].rests_on, example.find("desk"));
  EXPECT_EQ(partnersOf(example, "desk"), std::set<std::uint32_t>{labelOf(example, "chair")});
  EXPECT_EQ(partnersOf(example, "lamp"), std::set<std::uint32_t>{labelOf(example, "desk")});
  params.support_ignores_resting = false;
  const auto thesis = pcl::ibs::prepareSynthesisExample(scene, params);
  EXPECT_EQ(partnersOf(thesis, "desk"),
            (std::set<std::uint32_t>{labelOf(thesis, "chair"), labelOf(thesis, "lamp")}));
}

TEST(PlacementPenetration, DepthOfOverlappingBoxesIsTheirOverlap) {
  pcl::ibs::SynthesisParameters params;
  params.penetration_samples = 20000;
  auto unit_box = std::make_shared<pcl::PolygonMesh>(
      pcl::ibs::primitives::makeBox(Eigen::Vector3f::Zero(), Eigen::Vector3f::Ones()));
  pcl::ibs::CandidateObject a("a", unit_box, Eigen::Vector3f::UnitZ());
  pcl::ibs::CandidateObject b("b", unit_box, Eigen::Vector3f::UnitZ());
  const auto& sa = a.solid(params);
  const auto& sb = b.solid(params);
  const Eigen::Matrix4f at_origin = Eigen::Matrix4f::Identity();
  // b, doubled, shifted along x so that it overlaps a by 0.3: a's face x = 1 runs 0.3 into b;
  // a sample of that face in b is at most 0.3 from b's face x = 0.7 (and at most as far
  // from b's other faces, which lie 0.7 or more away).
  Eigen::Matrix4f shifted =
      similarity(Eigen::Vector3f::UnitZ(), 0.f, 2.f, Eigen::Vector3f(0.7f, -0.5f, -0.5f)).matrix();
  const float depth = pcl::ibs::penetrationDepth(sa, at_origin, sb, shifted, 0);
  std::printf("overlap 0.3: depth %.4f\n", depth);
  EXPECT_NEAR(depth, 0.3f, 0.02f);
  // Apart by 0.1: nothing inside.
  shifted(0, 3) = 1.1f;
  EXPECT_EQ(pcl::ibs::penetrationDepth(sa, at_origin, sb, shifted, 0), 0.f);
  // Touching (b's face on a's): contact is not penetration beyond round-off.
  shifted(0, 3) = 1.0f;
  EXPECT_LT(pcl::ibs::penetrationDepth(sa, at_origin, sb, shifted, 0), 1e-4f);
}

TEST(PlacementPenetration, BoxSunkIntoTheOpenDesksTopIsFoundByItsWindingNumber) {
  // desk.obj has holes (48 boundary edges); its top is the slab -0.01 <= y <= 0.01. A 10 cm box
  // standing on it sunk by 1 cm: its bottom's samples lie 1 cm from both faces of the top.
  const auto desk = pcl::ibs::loadMesh(pcl_ibs_test::dataDir() + "/meshes/furniture/desk.obj");
  ASSERT_TRUE(desk);
  auto box = std::make_shared<pcl::PolygonMesh>(
      pcl::ibs::primitives::makeBox(Eigen::Vector3f::Zero(), Eigen::Vector3f::Constant(0.1f)));
  const Eigen::Matrix4f at_origin = Eigen::Matrix4f::Identity();
  Eigen::Matrix4f sunk = at_origin, resting = at_origin;
  sunk.topRightCorner<3, 1>() = Eigen::Vector3f(-0.05f, 0.0f, -0.05f);
  resting.topRightCorner<3, 1>() = Eigen::Vector3f(-0.05f, 0.011f, -0.05f);
  for (const bool open_meshes : {true, false}) {
    pcl::ibs::SynthesisParameters params;
    params.penetrate_open_meshes = open_meshes;
    pcl::ibs::CandidateObject d("desk", desk, Eigen::Vector3f::UnitY());
    pcl::ibs::CandidateObject b("box", box, Eigen::Vector3f::UnitY());
    const auto& sd = d.solid(params);
    const auto& sb = b.solid(params);
    const pcl::ibs::Penetration in = pcl::ibs::mutualPenetration(sb, sunk, sd, at_origin, 0.f, 0);
    const float above = pcl::ibs::penetrationDepth(sb, resting, sd, at_origin, 0);
    std::printf("open meshes %s: box sunk 1 cm: depth %.4f, %.1f %% of samples inside; 1 mm "
                "above: depth %.4f\n",
                open_meshes ? "on" : "off", in.depth, 100.0 * in.fraction, above);
    EXPECT_EQ(above, 0.f);
    if (open_meshes) {
      EXPECT_NEAR(in.depth, 0.01f, 0.001f);
      EXPECT_GT(in.fraction, 0.1f) << "the box's bottom is a sixth of its surface";
    } else {
      // Only the desk's samples inside the watertight box are seen: 1 cm deep too, but a
      // share of the whole desk's surface far under the fraction tolerance.
      EXPECT_LT(in.fraction, params.penetration_fraction);
    }
  }
}

TEST(PlacementPenetration, BagHungWithClearanceOnThePegDoesNotPenetrate) {
  // bag_on_rack.json hangs the open bag's handle on the rack's peg with 1 mm clearance: the peg
  // runs through the handle's hole, next to the bag's opening, where its winding number must
  // stay under 1/2.
  const pcl::ibs::Scene scene =
      pcl::ibs::loadScene(pcl_ibs_test::sourceDir() + "/data/scenes/bag_on_rack.json");
  ASSERT_EQ(scene.objects.size(), 2u);
  pcl::ibs::SynthesisParameters params;
  pcl::ibs::CandidateObject rack("rack", scene.objects[0].mesh, scene.up);
  pcl::ibs::CandidateObject bag("bag", scene.objects[1].mesh, scene.up);
  ASSERT_TRUE(bag.solid(params).inside.byWindingNumber());
  const Eigen::Matrix4f placed = Eigen::Matrix4f::Identity(); // loadScene placed the meshes
  const pcl::ibs::Penetration p =
      pcl::ibs::mutualPenetration(rack.solid(params), placed, bag.solid(params), placed, 0.f, 0);
  std::printf("bag on the peg: depth %.5f, %.2f %% of samples inside\n", p.depth,
              100.0 * p.fraction);
  EXPECT_EQ(p.depth, 0.f);
}

} // namespace
