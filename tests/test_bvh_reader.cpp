// BVH reading and forward kinematics: the three CMU clips load as their files state, FK keeps
// every bone at its declared length in every frame and stands the character on the floor, channel
// orders compose as declared, and each kind of malformed file gives one clear error line.
#include "test_paths.h"

#include <pcl/ibs/motion/bvh_reader.h>
#include <pcl/ibs/motion/forward_kinematics.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <random>
#include <sstream>
#include <string>

namespace {

using namespace pcl::ibs;

const float kCmuUnit = 0.056444f; // cgspeed: 1/0.45 inch per unit

std::string motionFile(const std::string& name) {
  return pcl_ibs_test::dataDir() + "/motion/" + name + ".bvh";
}

// A two-joint skeleton whose poses are easy to work out by hand (lines 1-18 the hierarchy and
// header, frames from line 19).
const std::string kHeader = "HIERARCHY\n"
                            "ROOT Hips\n"
                            "{\n"
                            "  OFFSET 0 0 0\n"
                            "  CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation "
                            "Yrotation\n"
                            "  JOINT Arm\n"
                            "  {\n"
                            "    OFFSET 1 0 0\n"
                            "    CHANNELS 3 Zrotation Xrotation Yrotation\n"
                            "    End Site\n"
                            "    {\n"
                            "      OFFSET 0 2 0\n"
                            "    }\n"
                            "  }\n"
                            "}\n"
                            "MOTION\n";
const std::string kFrames = "Frames: 2\n"
                            "Frame Time: 0.5\n"
                            "0 0 0 0 0 0 0 0 0\n"
                            "1 2 3 0 0 0 90 90 0\n";

Motion parse(const std::string& text) {
  std::istringstream in(text);
  return parseBVH(in, "test.bvh", {});
}

/** what() of the BVHError the text raises, or "no error"; any other exception fails. */
std::string errorOf(const std::string& text) {
  try {
    parse(text);
  } catch (const BVHError& e) {
    return e.what();
  }
  return "no error";
}

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return at == std::string::npos ? text : text.replace(at, from.size(), to);
}

#define EXPECT_BVH_ERROR(text, line, words)                                                        \
  do {                                                                                             \
    const std::string message = errorOf(text);                                                     \
    EXPECT_EQ(message.rfind("'test.bvh':" + std::to_string(line) + ": ", 0), 0u) << message;       \
    EXPECT_NE(message.find(words), std::string::npos) << message;                                  \
    EXPECT_EQ(message.find('\n'), std::string::npos) << message;                                   \
  } while (0)

PoseParameters zUp() {
  PoseParameters p;
  p.up = Eigen::Vector3f::UnitZ(); // world axes = file axes
  return p;
}

TEST(BVHReader, SmallFileReadsAsWritten) {
  const Motion m = parse(kHeader + kFrames);
  ASSERT_EQ(m.skeleton.joints.size(), 2u);
  EXPECT_EQ(m.skeleton.joints[0].name, "Hips");
  EXPECT_EQ(m.skeleton.joints[1].parent, 0);
  EXPECT_EQ(m.skeleton.channel_count, 9u);
  EXPECT_EQ(m.skeleton.joints[1].first_channel, 6u);
  ASSERT_EQ(m.skeleton.joints[1].channels.size(), 3u);
  EXPECT_EQ(m.skeleton.joints[1].channels[0], Channel::Zrotation);
  EXPECT_EQ(m.skeleton.joints[1].channels[1], Channel::Xrotation);
  EXPECT_TRUE(m.skeleton.joints[1].has_end_site);
  EXPECT_FALSE(m.skeleton.joints[0].has_end_site);
  EXPECT_EQ(m.frameCount(), 2u);
  EXPECT_DOUBLE_EQ(m.frame_time, 0.5);
  EXPECT_FLOAT_EQ(m.frame(1)[6], 90.f);
}

// Frame 1: root at (1,2,3) unrotated; Arm at root + (1,0,0) with Z 90 then X 90. The End Site
// (0,2,0) under Rz(90) Rx(90): Rx takes it to (0,0,2), Rz leaves that: (2,2,5). Declared as
// X then Z, the same numbers give Rx(90) Rz(90) (0,2,0) = Rx(90) (-2,0,0) = (-2,0,0): (0,2,3).
TEST(BVHReader, RotationsComposeInDeclaredOrder) {
  JointFrames frames;
  const Motion zx = parse(kHeader + kFrames);
  jointFrames(zx, 1, zUp(), frames);
  EXPECT_TRUE(frames[1].translation().isApprox(Eigen::Vector3f(2, 2, 3), 1e-6f));
  EXPECT_TRUE(
      endSitePosition(zx.skeleton, 1, frames, zUp()).isApprox(Eigen::Vector3f(2, 2, 5), 1e-5f));

  const Motion xz =
      parse(replaced(kHeader, "CHANNELS 3 Zrotation Xrotation", "CHANNELS 3 Xrotation Zrotation") +
            kFrames);
  jointFrames(xz, 1, zUp(), frames);
  EXPECT_TRUE(
      endSitePosition(xz.skeleton, 1, frames, zUp()).isApprox(Eigen::Vector3f(0, 2, 3), 1e-5f));
}

// The world is metres with z up: a y-up file's (x, y, z) lands at unit * (x, -z, y).
TEST(BVHReader, UnitAndUpAxis) {
  const Motion m = parse(kHeader + kFrames);
  PoseParameters p;
  p.unit = 0.01f;
  JointFrames frames;
  jointFrames(m, 1, p, frames);
  EXPECT_TRUE(frames[0].translation().isApprox(Eigen::Vector3f(0.01f, -0.03f, 0.02f), 1e-6f));
  EXPECT_NEAR(frames[1].linear().determinant(), 1.f, 1e-5f);
  EXPECT_THROW(jointFrames(m, 2, p, frames), std::out_of_range);
  p.unit = 0.f;
  EXPECT_THROW(jointFrames(m, 1, p, frames), std::invalid_argument);
}

struct CmuFile {
  const char* name;
  std::size_t joints, end_sites, channels, frames, surplus;
  double frame_time;
  float unit;
};

// As the files state: JOINT/End Site counts of the hierarchy, "Frames:", "Frame Time:".
// Boxing_Toes declares 3069 frames and holds 3070 lines of 66 numbers: the declared count wins.
const CmuFile kCmu[] = {{"01_01", 31, 7, 96, 2752, 0, 0.0083333, kCmuUnit},
                        {"01_03", 31, 7, 96, 4511, 0, 0.0083333, kCmuUnit},
                        {"Boxing_Toes", 21, 5, 66, 3069, 1, 0.01, 0.01f}};

TEST(BVHReader, CmuFilesLoadAsTheyState) {
  for (const CmuFile& f : kCmu) {
    SCOPED_TRACE(f.name);
    const Motion m = readBVH(motionFile(f.name));
    EXPECT_EQ(m.skeleton.joints.size(), f.joints);
    EXPECT_EQ(std::count_if(m.skeleton.joints.begin(), m.skeleton.joints.end(),
                            [](const Joint& j) { return j.has_end_site; }),
              static_cast<long>(f.end_sites));
    EXPECT_EQ(m.skeleton.channel_count, f.channels);
    EXPECT_EQ(m.frameCount(), f.frames);
    EXPECT_EQ(m.surplus_lines, f.surplus);
    EXPECT_DOUBLE_EQ(m.frame_time, f.frame_time);
    EXPECT_EQ(m.skeleton.joints[0].name, "Hips");
    EXPECT_EQ(m.skeleton.joints[0].channels.size(), 6u);
  }
  // Channel orders differ between the two exporters.
  const Motion cmu = readBVH(motionFile("01_01"));
  EXPECT_EQ(cmu.skeleton.joints[0].channels[3], Channel::Zrotation);
  EXPECT_EQ(cmu.skeleton.joints[0].channels[4], Channel::Yrotation);
  const Motion boxing = readBVH(motionFile("Boxing_Toes"));
  EXPECT_EQ(boxing.skeleton.joints[0].channels[4], Channel::Xrotation);
  EXPECT_EQ(boxing.skeleton.joints[0].channels[5], Channel::Yrotation);
}

// Rigid bones: in every frame, a joint is as far from its parent as its offset says (no joint of
// these files has position channels but the root).
TEST(BVHReader, BoneLengthsHoldInEveryFrame) {
  for (const CmuFile& f : kCmu) {
    SCOPED_TRACE(f.name);
    const Motion m = readBVH(motionFile(f.name));
    PoseParameters p;
    p.unit = f.unit;
    JointFrames frames;
    double worst = 0.0;
    for (std::size_t frame = 0; frame < m.frameCount(); ++frame) {
      jointFrames(m, frame, p, frames);
      for (std::size_t j = 1; j < m.skeleton.joints.size(); ++j) {
        const Joint& joint = m.skeleton.joints[j];
        const double length = (frames[j].translation() - frames[joint.parent].translation()).norm();
        worst = std::max(worst, std::abs(length - f.unit * joint.offset.norm()));
        if (joint.has_end_site) {
          const double end =
              (endSitePosition(m.skeleton, j, frames, p) - frames[j].translation()).norm();
          worst = std::max(worst, std::abs(end - f.unit * joint.end_site.norm()));
        }
      }
    }
    EXPECT_LT(worst, 1e-5) << "metres";
  }
}

// A standing frame: the lowest joint or End Site is a foot's, on the floor (y = 0 in these files,
// z = 0 in the world) within the thickness of a foot, and the head is an adult's height above it.
TEST(BVHReader, StandingFrameHasFeetOnTheFloor) {
  const std::pair<const char*, std::size_t> standing[] = {{"01_01", 1}, {"Boxing_Toes", 0}};
  for (const auto& [name, frame] : standing) {
    SCOPED_TRACE(name);
    const CmuFile& f = *std::find_if(std::begin(kCmu), std::end(kCmu),
                                     [&](const CmuFile& c) { return std::string(c.name) == name; });
    const Motion m = readBVH(motionFile(name));
    PoseParameters p;
    p.unit = f.unit;
    JointFrames frames;
    jointFrames(m, frame, p, frames);
    float lowest = 1e9f, head = -1e9f;
    std::string lowest_name;
    for (std::size_t j = 0; j < frames.size(); ++j) {
      std::vector<Eigen::Vector3f> points{frames[j].translation()};
      if (m.skeleton.joints[j].has_end_site)
        points.push_back(endSitePosition(m.skeleton, j, frames, p));
      for (const auto& q : points) {
        if (q.z() < lowest) {
          lowest = q.z();
          lowest_name = m.skeleton.joints[j].name;
        }
        if (m.skeleton.joints[j].name == "Head")
          head = std::max(head, q.z());
      }
    }
    EXPECT_TRUE(lowest_name.find("Toe") != std::string::npos ||
                lowest_name.find("Foot") != std::string::npos ||
                lowest_name.find("Ankle") != std::string::npos)
        << lowest_name;
    EXPECT_GT(lowest, -0.05f);
    EXPECT_LT(lowest, 0.10f);
    EXPECT_GT(head - lowest, 1.3f);
    EXPECT_LT(head - lowest, 1.9f);
  }
}

// 01_01's root: the first and last frames' positions as the file writes them (x y z in units,
// y up), and a playground walk of about 3.2 m along the file's z while the hips stay at standing
// height.
TEST(BVHReader, RootTrajectoryOf0101) {
  const Motion m = readBVH(motionFile("01_01"));
  PoseParameters p;
  p.unit = kCmuUnit;
  JointFrames frames;
  jointFrames(m, 0, p, frames);
  const Eigen::Vector3f first = frames[0].translation();
  EXPECT_TRUE(first.isApprox(kCmuUnit * Eigen::Vector3f(9.3722f, 17.3198f, 17.8693f), 1e-5f));
  jointFrames(m, m.frameCount() - 1, p, frames);
  const Eigen::Vector3f last = frames[0].translation();
  EXPECT_TRUE(last.isApprox(kCmuUnit * Eigen::Vector3f(8.8787f, -38.5426f, 17.8124f), 1e-5f));
  EXPECT_NEAR((last - first).head<2>().norm(), kCmuUnit * 55.86, 0.01);
  for (std::size_t f = 0; f < m.frameCount(); ++f) {
    jointFrames(m, f, p, frames);
    const float* v = m.frame(f);
    ASSERT_TRUE(
        frames[0].translation().isApprox(kCmuUnit * Eigen::Vector3f(v[0], -v[2], v[1]), 1e-5f))
        << "frame " << f;
    EXPECT_GT(frames[0].translation().z(), 0.5f);
    EXPECT_LT(frames[0].translation().z(), 1.5f);
  }
}

TEST(BVHReader, TruncatedHierarchy) {
  const std::string text = kHeader + kFrames;
  EXPECT_BVH_ERROR(text.substr(0, text.find("    End Site")), 9, "ends inside joint 'Arm'");
  EXPECT_BVH_ERROR(text.substr(0, text.find(" 0 0\n  CHANNELS 6")), 4, "ends inside");
  EXPECT_BVH_ERROR(text.substr(0, text.find("MOTION")), 15, "no MOTION block");
  EXPECT_BVH_ERROR("", 0, "does not start with HIERARCHY");
}

TEST(BVHReader, TruncatedMotionBlock) {
  EXPECT_BVH_ERROR(kHeader, 16, "ends before 'Frames:'");
  EXPECT_BVH_ERROR(kHeader + "Frames: 2\n", 17, "ends before 'Frame Time:'");
  // The last frame cut in the middle.
  const std::string text = kHeader + kFrames;
  EXPECT_BVH_ERROR(text.substr(0, text.size() - 8), 20, "frame 1 has 6 numbers");
}

TEST(BVHReader, FrameWithTooFewOrTooManyNumbers) {
  EXPECT_BVH_ERROR(kHeader + replaced(kFrames, "0 0 0 0 0 0 0 0 0\n", "0 0 0 0 0 0 0 0\n"), 19,
                   "frame 0 has 8 numbers; the hierarchy's channels need 9");
  EXPECT_BVH_ERROR(kHeader + replaced(kFrames, "90 90 0\n", "90 90 0 7\n"), 20,
                   "frame 1 has 10 numbers; the hierarchy's channels need 9");
}

TEST(BVHReader, NonFiniteAndNonNumbers) {
  EXPECT_BVH_ERROR(kHeader + replaced(kFrames, "90 90 0\n", "nan 90 0\n"), 20,
                   "frame 1, Arm Zrotation is not finite");
  EXPECT_BVH_ERROR(kHeader + replaced(kFrames, "1 2 3", "1 inf 3"), 20,
                   "frame 1, Hips Yposition is not finite");
  EXPECT_BVH_ERROR(kHeader + replaced(kFrames, "1 2 3", "1 -INF 3"), 20, "is not finite");
  EXPECT_BVH_ERROR(replaced(kHeader, "OFFSET 1 0 0", "OFFSET 1 NaN 0") + kFrames, 8,
                   "joint 'Arm' OFFSET is not finite");
  EXPECT_BVH_ERROR(kHeader + replaced(kFrames, "1 2 3", "1 2 3x"), 20, "'3x' is not a number");
  EXPECT_BVH_ERROR(kHeader + replaced(kFrames, "1 2 3", "1 2 3,5"), 20, "'3,5' is not a number");
}

TEST(BVHReader, UnknownOrRepeatedChannel) {
  EXPECT_BVH_ERROR(replaced(kHeader, "3 Zrotation Xrotation", "3 Zrotation Wrotation") + kFrames, 9,
                   "joint 'Arm': unknown channel 'Wrotation'");
  EXPECT_BVH_ERROR(replaced(kHeader, "3 Zrotation Xrotation", "3 Zrotation Zrotation") + kFrames, 9,
                   "channel 'Zrotation' appears twice");
  EXPECT_BVH_ERROR(replaced(kHeader, "CHANNELS 3", "CHANNELS 7") + kFrames, 9,
                   "channel count must be a whole number 0..6");
}

TEST(BVHReader, DeclaredFramesTheFileDoesNotHold) {
  EXPECT_BVH_ERROR(kHeader + replaced(kFrames, "Frames: 2", "Frames: 5"), 20,
                   "declares 5 frames but holds 2");
  // A huge declared count allocates nothing before the frames are there.
  EXPECT_BVH_ERROR(kHeader + replaced(kFrames, "Frames: 2", "Frames: 100000000000"), 20,
                   "declares 100000000000 frames but holds 2");
  EXPECT_BVH_ERROR(kHeader + replaced(kFrames, "Frames: 2", "Frames: -1"), 17,
                   "frame count must be a whole number");
  // One frame more than declared is kept out and counted.
  const Motion m = parse(kHeader + replaced(kFrames, "Frames: 2", "Frames: 1"));
  EXPECT_EQ(m.frameCount(), 1u);
  EXPECT_EQ(m.surplus_lines, 1u);
}

TEST(BVHReader, LeafJointWithoutEndSite) {
  const std::string no_end =
      replaced(kHeader, "    End Site\n    {\n      OFFSET 0 2 0\n    }\n", "");
  EXPECT_BVH_ERROR(no_end + kFrames, 6, "joint 'Arm' has neither child joints nor an End Site");
}

TEST(BVHReader, HugeValues) {
  EXPECT_BVH_ERROR(kHeader + replaced(kFrames, "1 2 3", "1 2 3e7"), 20,
                   "frame 1, Hips Zposition is 3e+07, beyond the limit of 1e+06");
  EXPECT_BVH_ERROR(replaced(kHeader, "OFFSET 0 2 0", "OFFSET 0 1e300 0") + kFrames, 12,
                   "beyond the limit");
  // Beyond double's range too.
  EXPECT_BVH_ERROR(kHeader + replaced(kFrames, "1 2 3", "1 2 1e400"), 20,
                   "Hips Zposition '1e400' is beyond the limit of 1e+06");
  // The limit is a parameter.
  BVHReadParameters loose;
  loose.max_abs_value = 1e8;
  std::istringstream in(kHeader + replaced(kFrames, "1 2 3", "1 2 3e7"));
  EXPECT_NO_THROW(parseBVH(in, "test.bvh", loose));
}

TEST(BVHReader, OtherStructuralErrors) {
  EXPECT_BVH_ERROR(replaced(kHeader, "JOINT Arm", "JOINT Hips") + kFrames, 6,
                   "joint name 'Hips' is used twice");
  EXPECT_BVH_ERROR(replaced(kHeader, "    OFFSET 1 0 0\n", "") + kFrames, 8,
                   "joint 'Arm': expected OFFSET");
  EXPECT_BVH_ERROR(kHeader + replaced(kFrames, "Frame Time: 0.5", "Frame Time: 0"), 18,
                   "frame time must be a number of seconds");
}

// No prefix of a valid file crashes the reader or throws anything but a BVHError.
TEST(BVHReader, EveryPrefixParsesOrFailsCleanly) {
  const std::string text = kHeader + kFrames;
  for (std::size_t n = 0; n <= text.size(); ++n) {
    const std::string message = errorOf(text.substr(0, n));
    EXPECT_EQ(message.find('\n'), std::string::npos);
  }
}

// Seeded mutations (flipped, deleted, repeated and inserted bytes and lines) of the small file
// and of 01_01's hierarchy with a few frames: each parses or is one BVHError line, never anything
// else (the parse runs in process: a crash fails the test).
TEST(BVHReader, MutatedFilesParseOrFailCleanly) {
  std::string cmu;
  {
    std::ifstream in(motionFile("01_01"));
    std::string line;
    for (int n = 0; n < 190 && std::getline(in, line); ++n)
      cmu += (line.rfind("Frames:", 0) == 0 ? "Frames: 2" : line) + "\n";
  }
  const std::string seeds[] = {kHeader + kFrames, cmu};
  const char* tokens[] = {"{",          "}",   "JOINT X", "End Site",  "OFFSET",
                          "CHANNELS 3", "nan", "1e308",   "-",         "MOTION",
                          "Frames: 99", "\n",  " ",       "Xrotation", "ROOT"};
  std::mt19937 rng(19);
  std::size_t parsed = 0, failed = 0;
  for (const std::string& seed : seeds)
    for (int k = 0; k < 1500; ++k) {
      std::string text = seed;
      const int edits = 1 + static_cast<int>(rng() % 4);
      for (int e = 0; e < edits && !text.empty(); ++e) {
        const std::size_t at = rng() % text.size();
        switch (rng() % 4) {
        case 0:
          text[at] = static_cast<char>(rng() % 256);
          break;
        case 1:
          text.erase(at, 1 + rng() % 40);
          break;
        case 2:
          text.insert(at, text.substr(at, 1 + rng() % 60));
          break;
        default:
          text.insert(at, tokens[rng() % (sizeof tokens / sizeof *tokens)]);
        }
      }
      try {
        parse(text);
        ++parsed;
      } catch (const BVHError& e) {
        ++failed;
        ASSERT_EQ(std::string(e.what()).find('\n'), std::string::npos) << e.what();
        ASSERT_EQ(std::string(e.what()).rfind("'test.bvh':", 0), 0u) << e.what();
      }
    }
  EXPECT_GT(failed, 1000u);
  EXPECT_GT(parsed, 10u); // edits in numbers or names can keep a file valid
}

TEST(BVHReader, MissingFile) {
  try {
    readBVH(pcl_ibs_test::dataDir() + "/motion/no_such_clip.bvh");
    FAIL() << "no error";
  } catch (const BVHError& e) {
    EXPECT_NE(std::string(e.what()).find("no_such_clip.bvh': cannot open"), std::string::npos);
  }
}

} // namespace
