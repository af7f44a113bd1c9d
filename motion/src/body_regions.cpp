#include <pcl/ibs/motion/body_regions.h>
#include <pcl/ibs/motion/skeleton.h>

#include <stdexcept>

namespace pcl {
namespace ibs {

const std::vector<BoneRegion>& cmuBoneRegions() {
  using P = BodyPart;
  using H = AxialHalf;
  // Sides are the character's: CMU's Left* joints are the left arm and leg.
  static const std::vector<BoneRegion> table = {
      // Torso: pelvis, abdomen (lower half); chest, collar bones (upper half).
      {"LHipJoint", "LeftUpLeg", P::Torso, "torso", H::Proximal, true, 0.09f},
      {"RHipJoint", "RightUpLeg", P::Torso, "torso", H::Proximal, true, 0.09f},
      {"LowerBack", "Spine", P::Torso, "torso", H::Proximal, true, 0.13f},
      {"Spine", "Spine1", P::Torso, "torso", H::Distal, true, 0.13f},
      {"LeftShoulder", "LeftArm", P::Torso, "torso", H::Distal, true, 0.05f},
      {"RightShoulder", "RightArm", P::Torso, "torso", H::Distal, true, 0.05f},
      // Head: neck (proximal), skull (distal).
      {"Neck", "Neck1", P::Head, "head", H::Proximal, false, 0.055f},
      {"Neck1", "Head", P::Head, "head", H::Proximal, false, 0.05f},
      {"Head", "", P::Head, "head", H::Distal, false, 0.095f},
      // Arms.
      {"LeftArm", "LeftForeArm", P::LeftArm, "left upper arm", H::Split, true, 0.045f},
      {"LeftForeArm", "LeftHand", P::LeftArm, "left forearm", H::Split, false, 0.035f},
      {"LeftFingerBase", "LFingers", P::LeftArm, "left hand", H::Proximal, false, 0.03f},
      {"LFingers", "", P::LeftArm, "left hand", H::Distal, false, 0.02f},
      {"LThumb", "", P::LeftArm, "left hand", H::Distal, false, 0.015f},
      {"RightArm", "RightForeArm", P::RightArm, "right upper arm", H::Split, true, 0.045f},
      {"RightForeArm", "RightHand", P::RightArm, "right forearm", H::Split, false, 0.035f},
      {"RightFingerBase", "RFingers", P::RightArm, "right hand", H::Proximal, false, 0.03f},
      {"RFingers", "", P::RightArm, "right hand", H::Distal, false, 0.02f},
      {"RThumb", "", P::RightArm, "right hand", H::Distal, false, 0.015f},
      // Legs: foot = foot (proximal) and toes (distal).
      {"LeftUpLeg", "LeftLeg", P::LeftLeg, "left thigh", H::Split, true, 0.075f},
      {"LeftLeg", "LeftFoot", P::LeftLeg, "left shin", H::Split, false, 0.05f},
      {"LeftFoot", "LeftToeBase", P::LeftLeg, "left foot", H::Proximal, false, 0.04f},
      {"LeftToeBase", "", P::LeftLeg, "left foot", H::Distal, false, 0.03f},
      {"RightUpLeg", "RightLeg", P::RightLeg, "right thigh", H::Split, true, 0.075f},
      {"RightLeg", "RightFoot", P::RightLeg, "right shin", H::Split, false, 0.05f},
      {"RightFoot", "RightToeBase", P::RightLeg, "right foot", H::Proximal, false, 0.04f},
      {"RightToeBase", "", P::RightLeg, "right foot", H::Distal, false, 0.03f},
  };
  return table;
}

const std::vector<BoneRegion>& boxingBoneRegions() {
  using P = BodyPart;
  using H = AxialHalf;
  static const std::vector<BoneRegion> table = {
      // Torso: pelvis, abdomen (lower half); chest, collar bones (upper half).
      {"Hips", "LeftHip", P::Torso, "torso", H::Proximal, true, 0.09f},
      {"Hips", "RightHip", P::Torso, "torso", H::Proximal, true, 0.09f},
      {"Hips", "Ab", P::Torso, "torso", H::Proximal, true, 0.12f},
      {"Ab", "Chest", P::Torso, "torso", H::Proximal, true, 0.13f},
      {"Chest", "Neck", P::Torso, "torso", H::Distal, true, 0.13f},
      {"Chest", "LeftCollar", P::Torso, "torso", H::Distal, true, 0.05f},
      {"Chest", "RightCollar", P::Torso, "torso", H::Distal, true, 0.05f},
      {"LeftCollar", "LeftShoulder", P::Torso, "torso", H::Distal, true, 0.05f},
      {"RightCollar", "RightShoulder", P::Torso, "torso", H::Distal, true, 0.05f},
      // Head: neck (proximal), skull (distal).
      {"Neck", "Head", P::Head, "head", H::Proximal, false, 0.055f},
      {"Head", "", P::Head, "head", H::Distal, false, 0.095f},
      // Arms: the wrist's End Site is the hand, a fist.
      {"LeftShoulder", "LeftElbow", P::LeftArm, "left upper arm", H::Split, true, 0.045f},
      {"LeftElbow", "LeftWrist", P::LeftArm, "left forearm", H::Split, false, 0.035f},
      {"LeftWrist", "", P::LeftArm, "left hand", H::Split, false, 0.04f},
      {"RightShoulder", "RightElbow", P::RightArm, "right upper arm", H::Split, true, 0.045f},
      {"RightElbow", "RightWrist", P::RightArm, "right forearm", H::Split, false, 0.035f},
      {"RightWrist", "", P::RightArm, "right hand", H::Split, false, 0.04f},
      // Legs: foot = foot (proximal) and toes (distal).
      {"LeftHip", "LeftKnee", P::LeftLeg, "left thigh", H::Split, true, 0.075f},
      {"LeftKnee", "LeftAnkle", P::LeftLeg, "left shin", H::Split, false, 0.05f},
      {"LeftAnkle", "LeftToes", P::LeftLeg, "left foot", H::Proximal, false, 0.04f},
      {"LeftToes", "", P::LeftLeg, "left foot", H::Distal, false, 0.03f},
      {"RightHip", "RightKnee", P::RightLeg, "right thigh", H::Split, true, 0.075f},
      {"RightKnee", "RightAnkle", P::RightLeg, "right shin", H::Split, false, 0.05f},
      {"RightAnkle", "RightToes", P::RightLeg, "right foot", H::Proximal, false, 0.04f},
      {"RightToes", "", P::RightLeg, "right foot", H::Distal, false, 0.03f},
  };
  return table;
}

const std::vector<BoneRegion>& boneRegionsFor(const Skeleton& skeleton) {
  const auto fits = [&](const std::vector<BoneRegion>& table) {
    for (const BoneRegion& row : table)
      if (skeleton.find(row.from) < 0 || (!row.to.empty() && skeleton.find(row.to) < 0))
        return false;
    return true;
  };
  for (const auto* table : {&cmuBoneRegions(), &boxingBoneRegions()})
    if (fits(*table))
      return *table;
  throw std::invalid_argument("no body region table fits the skeleton (rooted at '" +
                              (skeleton.joints.empty() ? std::string() : skeleton.joints[0].name) +
                              "'): it has neither CMU's joints nor Boxing_Toes's");
}

} // namespace ibs
} // namespace pcl
