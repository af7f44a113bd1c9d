// The size a new object gets in the scene before it is fitted (SynthesisParameters::ScalePrior):
// the example object's diagonal (the default), or the object's real size, from its unit given
// or guessed among the units files come in.
#include <pcl/ibs/primitives.h>
#include <pcl/ibs/synthesis/object_fitting.h>

#include <gtest/gtest.h>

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

TEST(NominalScale, DiagonalMakesEveryCandidateTheExampleObjectsSize) {
  const SynthesisParameters params;                     // ScalePrior::Diagonal
  const CandidateObject stool = box(0.4f, 0.4f, 0.45f); // metres, diagonal 0.72
  EXPECT_NEAR(pcl::ibs::nominalScale(exampleOfDiagonal(0.98f), stool, params),
              0.98f / stool.diagonal(), 1e-6f);
}

TEST(NominalScale, RealSizeReadsAFilesUnitAndKeepsAStoolStoolSized) {
  SynthesisParameters params;
  params.scale_prior = SynthesisParameters::ScalePrior::RealSize;
  const ExampleObject chair = exampleOfDiagonal(0.98f); // a chair of the example, metres
  // A stool in metres is 1.35 x smaller than the chair: still metres, not blown up.
  EXPECT_FLOAT_EQ(pcl::ibs::nominalScale(chair, box(0.4f, 0.4f, 0.45f), params), 1.f);
  // The same stool in millimetres, in centimetres, in inches.
  EXPECT_FLOAT_EQ(pcl::ibs::nominalScale(chair, box(400, 400, 450), params), 0.001f);
  EXPECT_FLOAT_EQ(pcl::ibs::nominalScale(chair, box(40, 40, 45), params), 0.01f);
  EXPECT_FLOAT_EQ(pcl::ibs::nominalScale(chair, box(15.7f, 15.7f, 17.7f), params), 0.0254f);
  // A unit the user states wins over the guess.
  CandidateObject known = box(2.f, 2.f, 4.f);
  known.setMetresPerUnit(0.06f);
  EXPECT_FLOAT_EQ(pcl::ibs::nominalScale(chair, known, params), 0.06f);
}

} // namespace
