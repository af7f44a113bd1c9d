// A standing object whose diagonal understates its size (SynthesisParameters::
// nominal_stood_scale_factor): the example's own desk with a floor plate behind it, offered for
// the desk, is the example's desk at scale 1 by construction, while the diagonal prior reads it
// at 0.70. Hashing is made to match nothing (no basis pair is alike), so the fit rests on the
// stood starts alone: from the nominal scale they cannot reach scale 1 (DF-ICP changes a start's
// scale by 0.8-1.25), from a refinement's reach above it they do, the top at the example's
// height.
#include "support/test_paths.h"

#include <pcl/common/common.h>
#include <pcl/conversions.h>
#include <pcl/ibs/primitives.h>
#include <pcl/ibs/scene_io.h>
#include <pcl/ibs/synthesis/scene_synthesis.h>

#include <gtest/gtest.h>

#include <cstdio>
#include <limits>

namespace {

/** Highest height along `up` of the mesh's vertices, placed. */
float highestVertex(const pcl::PolygonMesh& mesh, const Eigen::Matrix4f& placement,
                    const Eigen::Vector3f& up) {
  pcl::PointCloud<pcl::PointXYZ> vertices;
  pcl::fromPCLPointCloud2(mesh.cloud, vertices);
  float high = -std::numeric_limits<float>::infinity();
  for (const auto& v : vertices)
    high = std::max(high, up.dot((placement * v.getVector3fMap().homogeneous()).head<3>()));
  return high;
}

struct DeskFit {
  float scale = 0.f;      ///< of the fit, in the example's desk's units (1: its size)
  float top_offset = 0.f; ///< the fitted desk's highest vertex over the example's (metres)
  bool accepted = false;
};

/** The plated desk, moved by `move`, fitted to the example's desk with stood starts at the
 * nominal scale / and x `factor` (1: the nominal only). */
DeskFit fitPlatedDesk(float factor) {
  const std::string example_path = pcl_ibs_test::sourceDir() + "/data/scenes/chair_under_desk.json";
  const pcl::ibs::Scene scene = pcl::ibs::loadScene(example_path);
  const Eigen::Vector3f up = scene.up.normalized();
  const pcl::PolygonMesh& desk = *scene.objects.at(0).mesh;
  EXPECT_EQ(scene.objects.at(0).name, "desk");
  // desk.obj: x -0.70..0.70, y (up) -0.76..0.01, z -0.33..0.35, the chair in front (z > 0). A
  // 1 cm plate on the floor 1.2 m behind it, far from the chair: the diagonal goes from 1.74 to
  // 2.47 m, the desk's side of its IBS with the chair stays.
  Eigen::Vector4f lo, hi;
  pcl::PointCloud<pcl::PointXYZ> vertices;
  pcl::fromPCLPointCloud2(desk.cloud, vertices);
  pcl::getMinMax3D(vertices, lo, hi);
  const pcl::PolygonMesh plate =
      pcl::ibs::primitives::makeBox(Eigen::Vector3f(lo.x(), lo.y(), lo.z() - 1.2f),
                                    Eigen::Vector3f(hi.x(), lo.y() + 0.01f, lo.z()));
  // In its own frame: turned a quarter round about up (its box, and so its diagonal, unchanged),
  // in centimetres, shifted.
  const Eigen::Affine3f move = Eigen::Translation3f(30.f, 5.f, -40.f) *
                               Eigen::AngleAxisf(static_cast<float>(M_PI / 2.0), up) *
                               Eigen::Scaling(100.f);
  auto plated = std::make_shared<pcl::PolygonMesh>(
      pcl::ibs::primitives::transform(pcl::ibs::primitives::merge({desk, plate}), move));

  pcl::ibs::SynthesisParameters params;
  params.basis_shape_tolerance = -1.f; // no basis pair alike: hashing matches nothing
  params.nominal_stood_scale_factor = factor;
  pcl::ibs::SceneSynthesis synthesis;
  synthesis.setParameters(params);
  synthesis.setExample(scene);
  pcl::ibs::CandidateObject candidate("plated_desk", plated, up);
  const pcl::ibs::ObjectFit fit = synthesis.fit("desk", candidate);
  DeskFit out;
  out.accepted = fit.accepted;
  out.scale = fit.scale * 100.f;
  out.top_offset = highestVertex(*plated, fit.placement, up) -
                   highestVertex(desk, Eigen::Matrix4f::Identity(), up);
  const float nominal =
      pcl::ibs::nominalScale(synthesis.getExample().objects[0], candidate, params);
  std::printf("stood starts at the nominal scale / and x %.2f: %s, scale %.3f of the example "
              "desk's (nominal %.3f), top %.4f m over the example's, relative error %.3f (%s)\n",
              factor, fit.accepted ? "accepted" : "not accepted", out.scale, nominal * 100.f,
              out.top_offset, fit.relativeError(), fit.reason.c_str());
  return out;
}

TEST(SynthesisStoodScales, ADeskWhoseDiagonalUnderstatesItsSizeIsFittedAtItsSize) {
  const DeskFit fit = fitPlatedDesk(1.25f);
  ASSERT_TRUE(fit.accepted);
  EXPECT_NEAR(fit.scale, 1.f, 0.03f);
  EXPECT_NEAR(fit.top_offset, 0.f, 0.03f); // the top where the example's was, over the chair
}

TEST(SynthesisStoodScales, FromTheNominalScaleAloneTheDeskStaysSmall) {
  // The construction's premise: the diagonal's guess (0.70) is beyond a refinement's reach.
  const DeskFit fit = fitPlatedDesk(1.f);
  EXPECT_LT(fit.scale, 0.9f);
  EXPECT_LT(fit.top_offset, -0.07f);
}

} // namespace
