// The capsule body model of thesis 5.3.1 on the CMU skeleton: 2/6/14/28/38 regions that nest,
// samples that stay on their bones' capsules in every frame of a clip, front and back where the
// character faces, and sample counts in proportion to the capsules' areas.
#include "test_paths.h"

#include <pcl/ibs/motion/body_model.h>
#include <pcl/ibs/motion/bvh_reader.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

namespace {

using namespace pcl::ibs;

PoseParameters cmuPose() {
  PoseParameters p;
  p.unit = 0.056444f;
  return p;
}

const Motion& clip0101() {
  static const Motion m = readBVH(pcl_ibs_test::dataDir() + "/motion/01_01.bvh");
  return m;
}

/** Distance from p to the segment [a, b]. */
double segmentDistance(const Eigen::Vector3f& p, const Eigen::Vector3f& a,
                       const Eigen::Vector3f& b) {
  const Eigen::Vector3d ab = (b - a).cast<double>(), ap = (p - a).cast<double>();
  const double t = std::clamp(ap.dot(ab) / ab.squaredNorm(), 0.0, 1.0);
  return (ap - t * ab).norm();
}

TEST(BodyModel, RegionCountsPerLevel) {
  const BodyModel body(clip0101().skeleton, cmuPose());
  const std::size_t expected[kBodyLevels] = {2, 6, 14, 28, 38};
  for (int level = 0; level < kBodyLevels; ++level)
    EXPECT_EQ(body.regionCount(level), expected[level]) << "level " << level + 1;
  // 27 bones: the 31 joints' segments less the zero-length ones (CMU stacks joints at the hips,
  // the neck base, the shoulders' base and the hands).
  EXPECT_EQ(body.capsules().size(), 27u);
  EXPECT_EQ(body.samples().size(), 3000u);
  EXPECT_EQ(body.regionName(0, 0), "upper");
  EXPECT_EQ(body.regionName(0, 1), "lower");
}

// Each region of level r + 1 lies in one region of level r, read off the samples themselves
// (and the model's own parent table agrees); every region holds samples.
TEST(BodyModel, HierarchyNests) {
  const BodyModel body(clip0101().skeleton, cmuPose());
  for (int level = 1; level < kBodyLevels; ++level) {
    std::map<std::size_t, std::set<std::size_t>> parents;
    for (const BodySample& s : body.samples())
      parents[s.region[level]].insert(s.region[level - 1]);
    EXPECT_EQ(parents.size(), body.regionCount(level)) << "level " << level + 1;
    for (const auto& [region, above] : parents) {
      EXPECT_EQ(above.size(), 1u) << body.regionName(level, region);
      EXPECT_EQ(*above.begin(), body.parentRegion(level, region)) << body.regionName(level, region);
    }
  }
  // Level 1 splits legs from the rest: every sample of a leg bone is "lower".
  for (const BodySample& s : body.samples()) {
    const std::string& bone = body.regionName(2, s.region[2]);
    const bool leg = bone.find("thigh") != std::string::npos ||
                     bone.find("shin") != std::string::npos ||
                     bone.find("foot") != std::string::npos;
    EXPECT_EQ(body.regionName(0, s.region[0]), leg ? "lower" : "upper") << bone;
  }
}

// Moved by forward kinematics, every sample stays on its capsule: at the radius from the segment
// between the bone's two joints, as FK places those joints (not the model's own segment), with
// its normal pointing straight away from the segment. Every frame of 01_01.
TEST(BodyModel, SamplesStayOnCapsulesInEveryFrame) {
  const Motion& m = clip0101();
  const PoseParameters pose = cmuPose();
  const BodyModel body(m.skeleton, pose);
  const auto& table = BodyModelParameters().regions;
  JointFrames frames;
  pcl::PointCloud<pcl::PointNormal> cloud;
  double worst = 0.0, worst_normal = 0.0;
  for (std::size_t f = 0; f < m.frameCount(); ++f) {
    jointFrames(m, f, pose, frames);
    body.pose(frames, cloud);
    ASSERT_EQ(cloud.size(), body.samples().size());
    // The segments from the table's joint names and FK.
    std::vector<std::pair<Eigen::Vector3f, Eigen::Vector3f>> segments;
    for (const Capsule& c : body.capsules()) {
      const BoneRegion& row = table[c.table_row];
      const int from = m.skeleton.find(row.from);
      const Eigen::Vector3f a = frames[from].translation();
      const Eigen::Vector3f b = row.to.empty() ? endSitePosition(m.skeleton, from, frames, pose)
                                               : frames[m.skeleton.find(row.to)].translation();
      segments.emplace_back(a, b);
    }
    for (std::size_t i = 0; i < cloud.size(); ++i) {
      const BodySample& s = body.samples()[i];
      const auto& [a, b] = segments[s.capsule];
      const Eigen::Vector3f p = cloud[i].getVector3fMap();
      const double r = body.capsules()[s.capsule].radius;
      worst = std::max(worst, std::abs(segmentDistance(p, a, b) - r));
      // The normal: from the closest point of the segment to the sample, unit length.
      const Eigen::Vector3f n = cloud[i].getNormalVector3fMap();
      const Eigen::Vector3f inner = p - static_cast<float>(r) * n;
      worst_normal = std::max(worst_normal, segmentDistance(inner, a, b));
      worst_normal = std::max(worst_normal, std::abs(n.norm() - 1.0));
    }
  }
  EXPECT_LT(worst, 2e-5) << "metres";
  EXPECT_LT(worst_normal, 2e-5);
}

// In the rest pose the character faces the file's +z; a "front" sample lies on the forward side
// of its bone's axis, a "back" sample behind it.
TEST(BodyModel, FrontFacesForward) {
  const Motion& m = clip0101();
  const PoseParameters pose = cmuPose();
  const BodyModel body(m.skeleton, pose);
  const std::vector<float> rest(m.skeleton.channel_count, 0.f);
  JointFrames frames;
  jointFrames(m.skeleton, rest.data(), pose, frames);
  pcl::PointCloud<pcl::PointNormal> cloud;
  body.pose(frames, cloud);
  const Eigen::Vector3f forward = worldFromFile(pose).linear() * Eigen::Vector3f::UnitZ();
  std::size_t front = 0, back = 0;
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    const std::string& name = body.regionName(4, body.samples()[i].region[4]);
    const Capsule& c = body.capsules()[body.samples()[i].capsule];
    const Eigen::Vector3f a = frames[c.joint] * c.a, b = frames[c.joint] * c.b;
    const Eigen::Vector3f d = (b - a).normalized();
    Eigen::Vector3f radial = cloud[i].getVector3fMap() - a;
    radial -= radial.dot(d) * d;
    const float side = radial.dot((forward - forward.dot(d) * d).normalized());
    if (name.size() > 6 && name.compare(name.size() - 6, 6, " front") == 0) {
      EXPECT_GE(side, -1e-5f) << name;
      ++front;
    } else if (name.size() > 5 && name.compare(name.size() - 5, 5, " back") == 0) {
      EXPECT_LE(side, 1e-5f) << name;
      ++back;
    }
  }
  EXPECT_GT(front, 100u);
  EXPECT_GT(back, 100u);
}

// Samples follow area: each capsule holds its share of the samples, within one.
TEST(BodyModel, SamplesInProportionToArea) {
  BodyModelParameters params;
  params.samples = 5000;
  const BodyModel body(clip0101().skeleton, cmuPose(), params);
  std::vector<double> area;
  for (const Capsule& c : body.capsules())
    area.push_back(2 * M_PI * c.radius * ((c.b - c.a).norm() + 2 * c.radius));
  double total = 0;
  for (double x : area)
    total += x;
  std::vector<std::size_t> count(area.size(), 0);
  for (const BodySample& s : body.samples())
    ++count[s.capsule];
  for (std::size_t c = 0; c < area.size(); ++c)
    EXPECT_LE(std::abs(static_cast<double>(count[c]) - params.samples * area[c] / total), 1.0);
}

TEST(BodyModel, OtherSkeletonNeedsItsOwnTable) {
  const Motion boxing = readBVH(pcl_ibs_test::dataDir() + "/motion/Boxing_Toes.bvh");
  PoseParameters pose;
  pose.unit = 0.01f;
  try {
    BodyModel body(boxing.skeleton, pose);
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("bone 'Hips' -> 'Ab' has no row"), std::string::npos)
        << e.what();
  }
  // Tables that do not nest are refused, each with its reason.
  const auto errorOf = [](const BodyModelParameters& params) -> std::string {
    try {
      BodyModel body(clip0101().skeleton, cmuPose(), params);
    } catch (const std::invalid_argument& e) {
      return e.what();
    }
    return "no error";
  };
  BodyModelParameters two_parts; // "left upper arm" in the left arm and in the torso
  for (BoneRegion& row : two_parts.regions)
    if (row.from == "LeftForeArm") {
      row.part = BodyPart::Torso;
      row.bone = "left upper arm";
      row.front_back = true;
    }
  EXPECT_NE(errorOf(two_parts).find("region 'left upper arm' lies in two regions"),
            std::string::npos)
      << errorOf(two_parts);
  BodyModelParameters partly_cut; // half the upper torso cut front/back, half not
  for (BoneRegion& row : partly_cut.regions)
    if (row.from == "Spine")
      row.front_back = false;
  EXPECT_NE(errorOf(partly_cut).find("'torso distal' is cut front/back for some of its bones only"),
            std::string::npos)
      << errorOf(partly_cut);
  BodyModelParameters twice;
  twice.regions.push_back(twice.regions.front());
  EXPECT_NE(errorOf(twice).find("has two rows"), std::string::npos) << errorOf(twice);
  BodyModelParameters missing;
  missing.regions.pop_back();
  EXPECT_NE(errorOf(missing).find("bone 'RightToeBase' -> its End Site has no row"),
            std::string::npos)
      << errorOf(missing);
}

} // namespace
