#pragma once
/**
 * \file body_regions.h
 * The multiresolution body hierarchy of thesis 5.3.1 (fig. 5.3): 2, 6, 14, 28 and 38 regions.
 *
 * Level 1: upper / lower body. Level 2: head, torso, two arms, two legs. Level 3: the rigid
 * bones (head, torso, upper arm, forearm, hand, thigh, shin, foot). Level 4: each level-3 region
 * cut in two along its axis (proximal / distal half). Level 5: some level-4 regions cut around
 * their circumference (front / back).
 *
 * The thesis shows the regions only in a picture, so two choices are ours and stated here:
 * - Level 3 has 14 regions, so the pelvis and collar bones belong to the torso and the neck to
 *   the head (head, torso and 3 bones per limb: 2 + 12); the lower body is the legs from the hip
 *   joint down.
 * - Level 5 adds 10 regions: the front/back cut is made where front and back touch different
 *   things, on the broad parts: both torso halves and both halves of each upper arm and each thigh
 *   (2 + 4 + 4). Carrying against the chest or on the back, sitting on the back of the thighs, a
 *   stick under the arm (fig. 5.1 b) differ there.
 *
 * One table maps the bones of a skeleton (a segment from a joint to a child joint or its End
 * Site) to their regions; cmuBoneRegions() is the table for the CMU skeleton of the cgspeed BVH
 * conversion (01_01.bvh's joint names). Radii are those of a cylinder with an adult's typical
 * girth there (thigh 0.075 m, i.e. 47 cm round; upper arm 0.045 m, 28 cm), so a capsule's surface
 * is near the skin.
 */
#include <cstdint>
#include <string>
#include <vector>

namespace pcl {
namespace ibs {

/** Levels of the hierarchy; the thesis's level r is index r - 1. */
constexpr int kBodyLevels = 5;

/** Level 2 regions; level 1 is Lower for the legs and Upper for the rest. */
enum class BodyPart : std::uint8_t { Head, Torso, LeftArm, RightArm, LeftLeg, RightLeg };

/** Level 4: which half of its level-3 region a bone is, or cut at its own middle. */
enum class AxialHalf : std::uint8_t { Proximal, Distal, Split };

struct BoneRegion {
  /** The joint the bone moves with (it starts at this joint's origin). */
  std::string from;
  /** The child joint the bone ends at; empty: the End Site of \a from. */
  std::string to;
  BodyPart part = BodyPart::Torso;
  /** Level-3 region (a rigid bone, or bones moving nearly as one: "left hand"). */
  std::string bone;
  AxialHalf half = AxialHalf::Split;
  /** Level 5: cut around the circumference into front and back. Must be the same for every
   * bone of one level-4 region. */
  bool front_back = false;
  /** Capsule radius (metres). */
  float radius = 0.05f;
};

/** The table for the CMU skeleton (cgspeed BVH: Hips, LHipJoint, LeftUpLeg, ..., RThumb). Its
 * zero-length segments (Hips -> LHipJoint, Spine1 -> Neck, LeftHand -> LThumb, ...) are no
 * bones and are not listed. */
const std::vector<BoneRegion>& cmuBoneRegions();

/** The table for the skeleton of Boxing_Toes.bvh (Hips, Ab, Chest, Neck, Head, Left/RightCollar,
 * -Shoulder, -Elbow, -Wrist, Left/RightHip, -Knee, -Ankle, -Toes), with the regions of
 * cmuBoneRegions(): the pelvis, abdomen, chest and collar bones are the torso, the wrist's End
 * Site the hand (one bone: its distal half the fist). Its Chest -> collar segments lie along
 * Chest -> Neck; they are thin capsules inside the chest's. */
const std::vector<BoneRegion>& boxingBoneRegions();

struct Skeleton;
/** The first of cmuBoneRegions() and boxingBoneRegions() whose every joint \a skeleton has.
 * \throws std::invalid_argument (one line) if neither fits. */
const std::vector<BoneRegion>& boneRegionsFor(const Skeleton& skeleton);

} // namespace ibs
} // namespace pcl
