// SynthesisParameters::resting_stands_upright: an object that rests on a support in the example
// stands on the new support's top, upright, at its own size, even when a tilted fit keeps the
// example's distances better. The case, known by construction: the example's desk and the lamp
// on it (desk_chair_lamp.json without the chair), the desk offered back as it is and the lamp
// shrunk to 1 / 2.5 of its size, its unit given (its real size is the small lamp's, and
// ScalePrior::RealSize keeps it within 1.25 x of that, at most half the example lamp's): a lamp
// of that size cannot keep the example lamp's distances to the desk upright (at 1 / 1.8 it
// still can, within the margin: the rule before accepts it there). What must be true of the result
// is judged by the placement oracle (no IBS, no code shared with the synthesis): the lamp upright,
// its base touching the desk's top over at least 4 cm^2, its centre of mass over the top, nothing
// penetrating. The rule before (the margin asked of it) refuses the lamp: no result.
#include "support/test_paths.h"

#include <pcl/ibs/primitives.h>
#include <pcl/ibs/registration/similarity_scale.h>
#include <pcl/ibs/scene_io.h>
#include <pcl/ibs/synthesis/placement_oracle.h>
#include <pcl/ibs/synthesis/scene_synthesis.h>

#include <gtest/gtest.h>

#include <cstdio>
#include <map>

namespace {

constexpr float kShrink = 1.f / 2.5f;

struct Outcome {
  pcl::ibs::Scene example;
  pcl::ibs::SynthesisResult result;
  std::map<std::string, pcl::ibs::CandidateObject::Ptr> candidates; ///< by example object
};

/** The example's desk and lamp; the lamp offered back shrunk (and turned, moved), the desk as
 * it is; each a mesh in metres, its unit stated. */
Outcome synthesizeShrunkLamp(bool resting_stands_upright) {
  Outcome out;
  const pcl::ibs::Scene full =
      pcl::ibs::loadScene(pcl_ibs_test::sourceDir() + "/data/scenes/desk_chair_lamp.json");
  out.example = full;
  out.example.objects.clear();
  for (const auto& o : full.objects)
    if (o.name != "chair")
      out.example.objects.push_back(o);
  const Eigen::Vector3f up = out.example.up.normalized();
  pcl::ibs::SynthesisParameters params;
  params.scale_prior = pcl::ibs::SynthesisParameters::ScalePrior::RealSize;
  params.resting_stands_upright = resting_stands_upright;
  pcl::ibs::SceneSynthesis synthesis;
  synthesis.setParameters(params);
  synthesis.setExample(out.example);
  for (const auto& o : out.example.objects) {
    const bool lamp = o.name == "lamp";
    const Eigen::Affine3f move = lamp ? Eigen::Translation3f(0.2f, 0.f, 0.3f) *
                                            Eigen::AngleAxisf(0.7f, up) * Eigen::Scaling(kShrink)
                                      : Eigen::Affine3f::Identity();
    auto mesh = std::make_shared<pcl::PolygonMesh>(pcl::ibs::primitives::transform(*o.mesh, move));
    auto candidate = std::make_shared<pcl::ibs::CandidateObject>(o.name + "_new", mesh, up);
    candidate->setMetresPerUnit(1.f); // its real size is known, not guessed
    synthesis.addCandidate(o.name, candidate);
    out.candidates[o.name] = candidate;
  }
  out.result = synthesis.compute();
  for (const auto& fit : out.result.fits)
    std::printf("stands upright %d: %s = %s, scale %.3f, tilt %.1f, error %.3f, %s (%s)\n",
                resting_stands_upright, fit.object.c_str(), fit.candidate.c_str(), fit.scale,
                fit.tilt_degrees, fit.relativeError(), fit.accepted ? "accepted" : "refused",
                fit.reason.c_str());
  std::printf("stands upright %d: %zu scenes\n", resting_stands_upright, out.result.scenes.size());
  return out;
}

/** The synthesized scene `s` as a scene of meshes the oracle reads. */
pcl::ibs::Scene placedScene(const Outcome& o, const pcl::ibs::SynthesizedScene& s) {
  pcl::ibs::Scene scene;
  scene.up = o.example.up;
  for (std::size_t i = 0; i < o.example.objects.size(); ++i) {
    const std::string& name = o.example.objects[i].name;
    const Eigen::Affine3f placement(s.placements[i]);
    scene.objects.push_back({name, static_cast<std::uint32_t>(i + 1),
                             std::make_shared<pcl::PolygonMesh>(pcl::ibs::primitives::transform(
                                 *o.candidates.at(name)->mesh(), placement)),
                             nullptr});
  }
  return scene;
}

TEST(RestingStandsUpright, AShrunkLampStandsUprightOnTheDesksTop) {
  const Outcome o = synthesizeShrunkLamp(true);
  ASSERT_FALSE(o.result.scenes.empty());
  const pcl::ibs::SynthesizedScene& best = o.result.scenes.front();
  const std::size_t lamp = 1; // the example's order: desk, lamp
  ASSERT_EQ(o.example.objects[lamp].name, "lamp");
  // Upright and at its own size (the window of its real size).
  const auto& candidate = *o.candidates.at("lamp");
  EXPECT_LE(pcl::ibs::tiltDegrees(best.placements[lamp], candidate.up(), o.example.up), 20.f);
  const float scale = pcl::ibs::similarityScale(best.placements[lamp]);
  EXPECT_GE(scale, 0.8f - 1e-4f);
  EXPECT_LE(scale, 1.25f + 1e-4f);
  // On the desk's top, by the oracle: its base touching it, its centre of mass over it, no
  // penetration.
  const pcl::ibs::Scene placed = placedScene(o, best);
  const pcl::ibs::PlacementVerdict v = pcl::ibs::judgePlacement(
      placed, o.example, "lamp", "desk", pcl::ibs::PlacementRelation::OnTopOf);
  std::printf("oracle: %s (contact %.2g m^2, gap %.3g, penetration %.3g)\n",
              v.valid ? "valid" : v.reason.c_str(), v.contact_area, v.contact_gap,
              v.penetration_depth);
  EXPECT_TRUE(v.valid) << v.reason;
  EXPECT_GE(v.contact_area, 4e-4f);
  EXPECT_TRUE(v.com_over_support);
}

TEST(RestingStandsUpright, TheRuleBeforeRefusesTheShrunkLamp) {
  // The premise: judged as every other object (the margin asked of it), the lamp at its size
  // fits only tilted and is refused, so the example gets no result.
  const Outcome o = synthesizeShrunkLamp(false);
  bool lamp_accepted = false;
  for (const auto& fit : o.result.fits)
    lamp_accepted |= fit.object == "lamp" && fit.accepted;
  EXPECT_FALSE(lamp_accepted);
  EXPECT_TRUE(o.result.scenes.empty());
}

} // namespace
