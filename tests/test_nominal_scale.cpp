// The size a new object gets in the scene before it is fitted (SynthesisParameters::ScalePrior):
// the example object's diagonal (the default), or the object's real size, from its unit given
// or guessed from its height among mm, cm and m.
#include "support/test_paths.h"

#include <pcl/ibs/generators/furniture_set.h>
#include <pcl/ibs/primitives.h>
#include <pcl/ibs/scene_io.h>
#include <pcl/ibs/synthesis/mesh_heights.h>
#include <pcl/ibs/synthesis/object_fitting.h>

#include <gtest/gtest.h>

#include <map>
#include <string>

namespace {

using pcl::ibs::CandidateObject;
using pcl::ibs::ExampleObject;
using pcl::ibs::SynthesisParameters;

/** A w x d x h box (file units) as a candidate, z up. */
CandidateObject box(float w, float d, float h) {
  const auto mesh = std::make_shared<pcl::PolygonMesh>(pcl::ibs::primitives::makeBox(
      Eigen::Vector3f(-w / 2, -d / 2, 0), Eigen::Vector3f(w / 2, d / 2, h)));
  return CandidateObject("box", mesh, Eigen::Vector3f::UnitZ());
}

ExampleObject exampleOfDiagonal(float diagonal) {
  ExampleObject o;
  o.diagonal = diagonal;
  return o;
}

/** An example object of this diagonal and height (metres). */
ExampleObject exampleOf(float diagonal, float height) {
  ExampleObject o = exampleOfDiagonal(diagonal);
  o.height = height;
  return o;
}

TEST(NominalScale, DiagonalMakesEveryCandidateTheExampleObjectsSize) {
  const SynthesisParameters params;                     // ScalePrior::Diagonal
  const CandidateObject stool = box(0.4f, 0.4f, 0.45f); // metres, diagonal 0.72
  EXPECT_NEAR(pcl::ibs::nominalScale(exampleOfDiagonal(0.98f), stool, params),
              0.98f / stool.diagonal(), 1e-6f);
}

TEST(NominalScale, RealSizeReadsAFilesUnitAndKeepsAStoolStoolSized) {
  SynthesisParameters params;
  params.scale_prior = SynthesisParameters::ScalePrior::RealSize;
  // The example's chair (chair2.obj in chair_under_desk.json): 1.05 m across, 0.79 m tall.
  const ExampleObject chair = exampleOf(1.053f, 0.794f);
  // A stool 0.43 m tall, 0.65 m across (generated seed 40's chair_01), 0.54 of the chair's
  // height, in metres, millimetres and centimetres: each read in its own unit. (By the
  // diagonals, 0.62 of the chair's, the centimetres were nearer to inches: 2.2 x its size.)
  EXPECT_FLOAT_EQ(pcl::ibs::nominalScale(chair, box(0.345f, 0.345f, 0.43f), params), 1.f);
  EXPECT_FLOAT_EQ(pcl::ibs::nominalScale(chair, box(345, 345, 430), params), 0.001f);
  EXPECT_FLOAT_EQ(pcl::ibs::nominalScale(chair, box(34.5f, 34.5f, 43), params), 0.01f);
  // A chair 1.02 m tall (1.3 x the example's) in centimetres.
  EXPECT_FLOAT_EQ(pcl::ibs::nominalScale(chair, box(50, 50, 102), params), 0.01f);
  // A unit the user states wins over the guess (inches, say, which are not guessed).
  CandidateObject known = box(17.7f, 17.7f, 17.f);
  known.setMetresPerUnit(0.0254f);
  EXPECT_FLOAT_EQ(pcl::ibs::nominalScale(chair, known, params), 0.0254f);
}

TEST(NominalScale, RealSizeReadsAnObjectTurnedAboutUpInTheSameUnit) {
  SynthesisParameters params;
  params.scale_prior = SynthesisParameters::ScalePrior::RealSize;
  const ExampleObject lamp = exampleOf(0.798f, 0.499f); // lamp.obj of desk_chair_lamp.json
  // A lamp 0.26 m tall with a 0.36 x 0.1 m arm, in centimetres, square to its axes and turned
  // 45 degrees about up: its box's diagonal grows from 0.45 to 0.51 m, its height stays.
  const auto mesh = std::make_shared<pcl::PolygonMesh>(pcl::ibs::primitives::transform(
      pcl::ibs::primitives::makeBox(Eigen::Vector3f(-18, -5, 0), Eigen::Vector3f(18, 5, 26)),
      Eigen::Affine3f(Eigen::AngleAxisf(static_cast<float>(M_PI / 4), Eigen::Vector3f::UnitZ()))));
  const CandidateObject turned("lamp", mesh, Eigen::Vector3f::UnitZ());
  EXPECT_FLOAT_EQ(pcl::ibs::nominalScale(lamp, box(36, 10, 26), params), 0.01f);
  EXPECT_FLOAT_EQ(pcl::ibs::nominalScale(lamp, turned, params), 0.01f);
}

/** The example object `name` of a shipped example scene: its diagonal and its height along the
 * scene's up. */
ExampleObject shippedExampleObject(const std::string& scene_file, const std::string& name) {
  const pcl::ibs::Scene scene =
      pcl::ibs::loadScene(pcl_ibs_test::sourceDir() + "/data/scenes/" + scene_file);
  for (const auto& o : scene.objects)
    if (o.name == name) {
      const CandidateObject as_is(name, o.mesh, scene.up);
      return exampleOf(as_is.diagonal(), pcl::ibs::heightAlong(*o.mesh, scene.up.normalized()));
    }
  ADD_FAILURE() << "no " << name << " in " << scene_file;
  return {};
}

TEST(NominalScale, EveryGeneratedShapeOfTheDevSeedsIsReadInItsFilesUnit) {
  // Seeds 1-20 of `pcl_ibs dataset furniture`, each shape in m, cm or mm (its manifest's unit,
  // known by construction), offered for the example object of its kind in scripts/synthesis.sh.
  SynthesisParameters params;
  params.scale_prior = SynthesisParameters::ScalePrior::RealSize;
  const std::map<std::string, ExampleObject> examples = {
      {"desk", shippedExampleObject("chair_under_desk.json", "desk")},
      {"chair", shippedExampleObject("chair_under_desk.json", "chair")},
      {"lamp", shippedExampleObject("desk_chair_lamp.json", "lamp")},
      {"rack", shippedExampleObject("bag_on_rack.json", "rack")},
      {"bag", shippedExampleObject("bag_on_rack.json", "bag")}};
  std::size_t shapes = 0;
  for (unsigned seed = 1; seed <= 20; ++seed) {
    pcl::ibs::FurnitureSetParameters set_params;
    set_params.seed = seed;
    for (const auto& shape : pcl::ibs::generateFurnitureSet(set_params).shapes) {
      const CandidateObject candidate(shape.name, std::make_shared<pcl::PolygonMesh>(shape.mesh),
                                      shape.up);
      EXPECT_FLOAT_EQ(pcl::ibs::nominalScale(examples.at(shape.kind), candidate, params),
                      static_cast<float>(shape.metres_per_unit))
          << "seed " << seed << " " << shape.name << " (" << shape.variant << ")";
      ++shapes;
    }
  }
  EXPECT_EQ(shapes, 500u);
}

} // namespace
