// pcl::ibs::contactSceneReport (motion/contact_scene_report.h), what `pcl_ibs motion scene`
// prints, on a scene made by hand whose counts are known: a ladder with two contacts (one of
// them 2 cm inside) and four frames through it, a bar with one contact and none. Each prop's
// count is the number of contacts that name it, the clearance keeps its sign, the cylinders
// their radius and heights.
#include "text_lines.h"
#include <pcl/ibs/motion/contact_scene_report.h>

#include <gtest/gtest.h>

#include <sstream>
#include <vector>

namespace {

pcl::ibs::ContactScene ladderAndBar() {
  pcl::ibs::ContactScene scene;
  scene.label = "climb_hang";
  scene.objects.resize(2);
  scene.objects[0].name = "ladder";
  scene.objects[1].name = "bar";
  pcl::ibs::SceneRod rung;
  rung.a = Eigen::Vector3f(0, 0, 0.3f);
  rung.b = Eigen::Vector3f(0.4f, 0, 0.3f);
  rung.radius = 0.02f;
  pcl::ibs::SceneRod bar = rung;
  bar.a.z() = bar.b.z() = 2.1f;
  scene.parts = {{rung, rung}, {bar}};
  scene.contacts = {{0, "left foot", 10, 40, 0.004f},
                    {1, "right hand", 50, 90, 0.001f},
                    {0, "right foot", 12, 44, -0.02f}};
  scene.penetrated_frames = {4, 0};
  return scene;
}

using pcl_ibs_test::lines;

TEST(ContactSceneReport, ALineAContactThenEachPropsCylindersAndCounts) {
  const std::vector<std::string> report = lines(pcl::ibs::contactSceneReport(ladderAndBar(), 120));
  ASSERT_EQ(report.size(), 1u + 3u + 2u + 2u);
  EXPECT_EQ(report[0], "120 frames; contacts (object, body region, frames, least clearance in m):");
  EXPECT_EQ(report[1], "  ladder  left foot      10-40    +0.004");
  EXPECT_EQ(report[3], "  ladder  right foot     12-44    -0.020"); // inside: the sign stays
  EXPECT_EQ(report[4], "ladder: cylinders (radius, ends' heights in m, world z): (0.020, "
                       "0.30-0.30) (0.020, 0.30-0.30)");
  EXPECT_EQ(report[5], "bar: cylinders (radius, ends' heights in m, world z): (0.020, 2.10-2.10)");
  EXPECT_EQ(report[6],
            "ladder: 2 contacts, the body deeper than 3 cm inside it at 4 of 120 frames");
  EXPECT_EQ(report[7], "bar: 1 contacts, the body deeper than 3 cm inside it at 0 of 120 frames");
}

TEST(ContactSceneReport, StatesTheDepthTheFramesWereCountedBy) {
  const std::string report = pcl::ibs::contactSceneReport(ladderAndBar(), 120, 0.05f);
  EXPECT_NE(report.find("deeper than 5 cm inside it at 4 of 120 frames"), std::string::npos);
}

} // namespace
