// SynthesisParameters::max_real_size_change: with ScalePrior::RealSize a new object's fitted
// scale stays within [s0 / c, s0 x c] of its real size s0, whatever refines it after hashing
// (DF-ICP from a hashed pose, the stood refinement about the floor, the starts stood at s0).
// The case: the example's own desk and chair, each shrunk to 1 / 1.8 of their size, their unit
// given (so s0 = 1 by construction, no guess), offered back: the fit that keeps the example's
// distances best wants them at 1.8 x their real size, beyond the window. Every fit and every
// synthesized scene the library returns must have its scale within it; with a window of 2.5
// the same fits leave 1.25 (the premise: the window, not the case, keeps them in).
#include "support/test_paths.h"

#include <pcl/ibs/primitives.h>
#include <pcl/ibs/registration/similarity_scale.h>
#include <pcl/ibs/scene_io.h>
#include <pcl/ibs/synthesis/scene_synthesis.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>

namespace {

constexpr float kShrink = 1.f / 1.8f;

struct Scales {
  float lowest = 1e9f, highest = 0.f; ///< over every fit with a pose and every scene's object
  bool accepted_desk = false;
};

/** The example's object `index`, shrunk by kShrink, turned about up and moved (a new mesh in
 * metres, its unit stated). */
pcl::ibs::CandidateObject::Ptr shrunk(const pcl::ibs::Scene& scene, std::size_t index,
                                      const Eigen::Vector3f& up) {
  const auto& o = scene.objects.at(index);
  const Eigen::Affine3f move = Eigen::Translation3f(0.3f, 0.f, -0.4f) *
                               Eigen::AngleAxisf(0.6f, up) * Eigen::Scaling(kShrink);
  auto mesh = std::make_shared<pcl::PolygonMesh>(pcl::ibs::primitives::transform(*o.mesh, move));
  auto candidate = std::make_shared<pcl::ibs::CandidateObject>(o.name + "_small", mesh, up);
  candidate->setMetresPerUnit(1.f); // s0 = 1: its real size is known, not guessed
  return candidate;
}

Scales synthesizeShrunk(float window) {
  const pcl::ibs::Scene scene =
      pcl::ibs::loadScene(pcl_ibs_test::sourceDir() + "/data/scenes/chair_under_desk.json");
  const Eigen::Vector3f up = scene.up.normalized();
  pcl::ibs::SynthesisParameters params;
  params.scale_prior = pcl::ibs::SynthesisParameters::ScalePrior::RealSize;
  params.max_real_size_change = window;
  pcl::ibs::SceneSynthesis synthesis;
  synthesis.setParameters(params);
  synthesis.setExample(scene);
  for (std::size_t i = 0; i < scene.objects.size(); ++i)
    synthesis.addCandidate(scene.objects[i].name, shrunk(scene, i, up));
  const pcl::ibs::SynthesisResult result = synthesis.compute();
  Scales out;
  const auto see = [&](const Eigen::Matrix4f& placement) {
    const float s = pcl::ibs::similarityScale(placement);
    out.lowest = std::min(out.lowest, s);
    out.highest = std::max(out.highest, s);
  };
  for (const auto& fit : result.fits) {
    std::printf("window %.2f: %s = %s, scale %.3f, %s (%s)\n", window, fit.object.c_str(),
                fit.candidate.c_str(), fit.scale, fit.accepted ? "accepted" : "not accepted",
                fit.reason.c_str());
    if (!fit.placement.isIdentity()) // a fit with a pose
      see(fit.placement);
    out.accepted_desk |= fit.accepted && fit.object == "desk";
  }
  for (const auto& s : result.scenes)
    for (const auto& placement : s.placements)
      see(placement);
  std::printf("window %.2f: %zu scenes, scales %.3f-%.3f\n", window, result.scenes.size(),
              out.lowest, out.highest);
  return out;
}

TEST(RealSizeWindow, EveryFittedScaleStaysWithinTheWindowOfTheRealSize) {
  const Scales s = synthesizeShrunk(1.25f);
  ASSERT_TRUE(s.accepted_desk);
  EXPECT_GE(s.lowest, 1.f / 1.25f - 1e-4f);
  EXPECT_LE(s.highest, 1.25f + 1e-4f);
}

TEST(RealSizeWindow, AWiderWindowLetsTheSameFitsLeaveIt) {
  // The premise: the fits would go beyond 1.25 if the window let them.
  const Scales s = synthesizeShrunk(2.5f);
  EXPECT_GT(s.highest, 1.3f);
  EXPECT_LE(s.highest, 2.5f + 1e-4f);
}

} // namespace
