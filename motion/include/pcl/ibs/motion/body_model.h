#pragma once
/**
 * \file body_model.h
 * The character's body as the IBS sees it (thesis 5.3.1): each bone a capsule (the thesis's
 * cylinders, with round ends so that neighbouring bones close at the joints), sampled on its
 * surface. Samples are placed once per skeleton, in the coordinates of the joint their bone moves
 * with, and moved to a frame by its joint frames (forward_kinematics.h): a frame costs one
 * rigid transform per sample, and a sample keeps its place on the body, and its regions, in every
 * frame.
 *
 * Sampling: a capsule's area is uniform in the axial coordinate over [-r, L + r] (Archimedes:
 * a sphere's zone has the area of its cylinder's), so a golden-angle spiral with evenly spaced
 * axial steps covers cylinder and caps at one density. Capsules get samples in proportion to
 * their area (largest remainders).
 */
#include <pcl/ibs/motion/body_regions.h>
#include <pcl/ibs/motion/forward_kinematics.h>

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <array>
#include <memory>
#include <string>
#include <vector>

namespace pcl {
namespace ibs {

struct BodyModelParameters {
  /** Samples on the whole body (the body of 3,000 samples; the thesis does not say). */
  std::size_t samples = 3000;
  /** The way the character faces in its rest pose (all channels 0), in the file's axes: front /
   * back of level 5 is the side of the bone towards / away from it. CMU's skeletons face +z. */
  Eigen::Vector3f forward = Eigen::Vector3f::UnitZ();
  /** Segments shorter than this (metres) are no bones: BVH exporters put several joints at one
   * place (CMU: Hips, LHipJoint, RHipJoint, LowerBack). */
  float min_bone_length = 0.005f;
  /** Bones and their regions (the CMU skeleton's by default). */
  std::vector<BoneRegion> regions = cmuBoneRegions();
};

/** One bone's capsule, in the coordinates of the joint it moves with (metres). */
struct Capsule {
  int joint = -1;
  /** The segment: from the joint's origin (a = 0) to the child's origin or the End Site. */
  Eigen::Vector3f a = Eigen::Vector3f::Zero(), b = Eigen::Vector3f::Zero();
  float radius = 0.f;
  /** The row of BodyModelParameters::regions it comes from. */
  std::size_t table_row = 0;
};

/** A point of the body surface, fixed to its bone. */
struct BodySample {
  /** The joint that moves it, and its capsule (index in BodyModel::capsules()). */
  int joint = -1;
  int capsule = -1;
  /** Position and outward unit normal in joint coordinates (metres). */
  Eigen::Vector3f position = Eigen::Vector3f::Zero(), normal = Eigen::Vector3f::Zero();
  /** Its region at each level (index < BodyModel::regionCount(level)). */
  std::array<std::uint16_t, kBodyLevels> region{};
};

class BodyModel {
public:
  using Ptr = std::shared_ptr<BodyModel>;
  using ConstPtr = std::shared_ptr<const BodyModel>;

  /** Build the capsules, the regions and the samples of a skeleton. \a pose gives its unit.
   * \throws std::invalid_argument (one line) if a bone of the skeleton has no row in the table,
   * a row names a joint or segment the skeleton lacks, the rows do not nest (one level-3 region
   * in two parts, a level-4 region cut at level 5 only in part), a front/back cut is asked of a
   * bone along the forward direction, or a parameter is out of range. */
  BodyModel(const Skeleton& skeleton, const PoseParameters& pose,
            const BodyModelParameters& params = {});

  const BodyModelParameters& parameters() const { return params_; }
  const std::vector<Capsule>& capsules() const { return capsules_; }
  const std::vector<BodySample>& samples() const { return samples_; }

  /** Regions at a level (0-based: 2, 6, 14, 28, 38 for the CMU table). */
  std::size_t regionCount(int level) const { return names_.at(level).size(); }
  /** "left thigh distal back"; level 0: "upper" / "lower". */
  const std::string& regionName(int level, std::size_t region) const {
    return names_.at(level).at(region);
  }
  /** The level - 1 region containing a region of \a level (level >= 1). */
  std::size_t parentRegion(int level, std::size_t region) const {
    return parents_.at(level).at(region);
  }

  /** The samples at a frame: world positions and normals, in samples() order. */
  void pose(const JointFrames& frames, pcl::PointCloud<pcl::PointNormal>& out) const;

private:
  BodyModelParameters params_;
  std::vector<Capsule> capsules_;
  std::vector<BodySample> samples_;
  std::array<std::vector<std::string>, kBodyLevels> names_;
  std::array<std::vector<std::size_t>, kBodyLevels> parents_;
};

} // namespace ibs
} // namespace pcl
