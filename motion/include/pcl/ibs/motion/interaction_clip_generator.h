#pragma once
/**
 * \file interaction_clip_generator.h
 * Seeded interaction clips on a CMU skeleton (issue 19, item 5), standing in for the Edinburgh
 * Interaction Database the thesis evaluates on (ch. 5.5): a character picks up or puts down a
 * box, carries one, sits on a chair or stands up from it, kicks a ball, leans on a table,
 * swings a stick or steps over a hoop lying on the floor (the one-object set); or, pooled
 * (InteractionClipParameters::pool_variants), classes defined by the interaction whose clips
 * draw one of several objects and motions, and classes that share a motion with another but not
 * its interaction (push, step through, walk past).
 *
 * A clip is a script of key poses (the root's place, a spine bend and twist, where each ankle and
 * wrist goes) joined by minimum-jerk curves; each frame is posed from the rest pose by the root
 * and the spine, then two-bone IK (reachTwoBone) puts the ankles and wrists on their targets
 * (the feet kept level), and encodePose turns it into channel values. A wrist's target is tied
 * to an anchor: the shoulder (a free arm) or an object (a grasp), evaluated at the frame, so a
 * held box moves with the hands. Each clip draws its own body proportions (a scale of the whole
 * skeleton and a jitter of each limb), durations of every phase, object sizes and placements,
 * and the character's place and heading in the world.
 *
 * The class is ground truth for evaluation only: the clip file carries it as "class" and the
 * set's manifest lists it; nothing of the generator's script is written into the clip.
 */
#include <pcl/ibs/motion/forward_kinematics.h>
#include <pcl/ibs/motion/skeleton.h>

#include <pcl/PolygonMesh.h>

#include <Eigen/Geometry>

#include <functional>
#include <string>
#include <vector>

namespace pcl {
namespace ibs {

/** The interaction classes the generator knows (thesis 5.5.1's, those with one object), and
 * three that share a motion with one of them but not the interaction: stepping through an
 * upright hoop (step over's walk), pushing a box without taking it (pick up's crouch), walking
 * past a table, chair or box (lean's walk up to it). */
enum class InteractionClass {
  PickUp,
  PutDown,
  Carry,
  SitDown,
  StandUp,
  Kick,
  Lean,
  Swing,
  StepOver,
  StepThrough,
  Push,
  WalkPast,
  SquatBeside,
  ReachPast,
  HandsOnBox
};

/** "pick_up", "put_down", "carry", "sit_down", "stand_up", "kick", "lean", "swing",
 * "step_over", "step_through", "push", "walk_past", "squat_beside", "reach_past",
 * "hands_on_box". */
const char* interactionClassName(InteractionClass c);
/** The class of a name of interactionClassName. \throws std::invalid_argument naming them. */
InteractionClass parseInteractionClass(const std::string& name);
/** Every class, in enum order. */
std::vector<InteractionClass> allInteractionClasses();
/** The nine classes of the one-object generator (pick_up ... step_over, each one object and
 * one script): InteractionClipParameters' default. */
std::vector<InteractionClass> singleObjectInteractionClasses();
/** The nine classes of the pooled generator (pool_variants): pick_up, put_down, carry,
 * sit_down, step_over, step_through, push, lean, walk_past. */
std::vector<InteractionClass> pooledInteractionClasses();
/** The six classes of the contrast set (contrast_variants), three pairs that share the body's
 * motion but not the interaction: sit_down / squat_beside, pick_up / reach_past, lean /
 * hands_on_box. */
std::vector<InteractionClass> contrastInteractionClasses();

struct InteractionClipParameters {
  /** Seed of the set; clip i draws from (seed, i) alone, so a clip does not depend on how many
   * come before it. */
  unsigned seed = 1;
  /** The classes, dealt round-robin: clip i has classes[i % size]. */
  std::vector<InteractionClass> classes = singleObjectInteractionClasses();
  /** Classes defined by the interaction, as the thesis's are (5.5.3), each pooling objects and
   * motions: a clip draws one of its class's variants (motion/README.md, "Pooled classes"):
   * pick up / put down a box with both hands, a ball or a stick with one, a hoop with both;
   * carry one of them; sit on a chair, stool, box or bench; step over a hoop, a stick or a
   * beam lying on the floor; lean on a table, a chair's back or a tall box after walking up to
   * it; and push, step through and walk past (InteractionClass). Off: every class its one
   * object and script (the earlier generator). */
  bool pool_variants = false;
  /** With pool_variants: each class of a contrast pair (contrastInteractionClasses) draws only
   * the objects its twin has, so the two share the body's motion and differ in the interaction
   * alone: pick up and reach past from the floor (a box, a ball, a hoop, a stick), sit down and
   * squat beside on a chair, stool, box or bench, lean and hands on a box at a table after
   * walking up to it (motion/README.md, "Contrast set"). */
  bool contrast_variants = false;
  /** Frames per second of the written BVH. */
  double frame_rate = 30.0;
  /** Metres per unit of the written BVH and meshes (centimetres). */
  float unit = 0.01f;
  /** The whole skeleton is scaled by a factor drawn from [scale_min, scale_max]... */
  float scale_min = 0.9f, scale_max = 1.1f;
  /** ... and each limb (arm, leg; left and right alike) by 1 +- up to this. */
  float limb_jitter = 0.03f;
  /** Every phase's duration is its nominal one times a factor drawn from [tempo_min, tempo_max]
   * (one factor per clip, the character's speed) times one drawn from [0.85, 1.15] per phase. */
  float tempo_min = 0.75f, tempo_max = 1.35f;
  /** A grasping wrist stops this far outside the object's surface (the hand's thickness). */
  float hand_clearance = 0.04f;
  /** Height of the toes' End Sites above the floor when standing (the toe capsule's radius). */
  float sole = 0.03f;
  /** The share of clips done by the other side of the body (mirrored: the left foot kicks, the
   * left hand swings). Actors of a capture database are not all right-handed or right-footed,
   * and one actor takes either hand or foot (the Edinburgh Interaction Database the thesis
   * uses has several actors per interaction); 0 gives every clip its script's side. */
  float mirror_share = 0.5f;
  /** The share of sit-down and stand-up clips on a chair turned by 75-90 degrees (sitting
   * sideways, the back at one's side). */
  float sideways_share = 0.4f;
  /** The share of pick-up, put-down and carry clips that hold the box low, at the hips with the
   * arms nearly straight (as a heavier box is carried), rather than at the chest. */
  float low_hold_share = 0.5f;
  /** The share of free arms (per side, per clip) not left hanging: an arm no key of the script
   * places (the other hand holds a ball, both walk past a table, step over a hoop, wait before
   * a grasp) held on the hip, on the belly, behind the back or raised in front of the chest for
   * the whole clip, as actors hold an idle arm. 0 (the default) leaves them hanging. */
  float free_arm_share = 0.f;
};

/** \brief The pooled set's parameters (what `pcl_ibs motion generate --set pooled` makes):
 * \p base with pool_variants on, the pooled classes, and free_arm_share 0.75, so idle arms vary
 * as the set's objects and motions do (motion/README.md, "Free arms"); set free_arm_share to 0
 * for the set as it was before (hanging arms).
 * \param base the other parameters (seed, frame rate, ...), kept
 * \return the pooled set's parameters */
InteractionClipParameters pooledClipParameters(InteractionClipParameters base = {});

/** \brief The contrast set's parameters (`pcl_ibs motion generate --set contrast`): the pooled
 * set's (pooledClipParameters) with contrast_variants on and the contrast classes.
 * \param base the other parameters (seed, frame rate, ...), kept
 * \return the contrast set's parameters */
InteractionClipParameters contrastClipParameters(InteractionClipParameters base = {});

/** An object of a generated clip, in metres, world z up. */
struct GeneratedObject {
  enum class Placement { Fixed, Track, Attached };
  std::string name;
  /** The mesh in the object's own frame (metres). */
  pcl::PolygonMesh mesh;
  Placement placement = Placement::Fixed;
  /** Fixed: world_from_object; Attached: joint_from_object (metres, the joint's frame). */
  Eigen::Isometry3f transform = Eigen::Isometry3f::Identity();
  /** Attached: the joint's name. */
  std::string joint;
  /** Track: world_from_object at every frame. */
  std::vector<Eigen::Isometry3f> track;
};

/** A limb on an object point at a frame (what the script asked of the IK). */
struct GeneratedContact {
  std::size_t frame = 0;
  /** The joint placed on it ("RightHand", "RightFoot", ...). */
  std::string joint;
  /** The object and the point in its frame (metres) the joint's origin was sent to. */
  std::size_t object = 0;
  Eigen::Vector3f point = Eigen::Vector3f::Zero();
  /** What the IK left between the joint and the point (metres). */
  float residual = 0.f;
};

struct GeneratedClip {
  InteractionClass label = InteractionClass::PickUp;
  /** Which of the class's objects and motions it is ("box", "ball", "stool", ...; evaluation
   * only, like the class). */
  std::string variant;
  /** The skeleton (scaled) and its frames, in the written units (InteractionClipParameters). */
  Motion motion;
  /** unit and up (y, as BVH) to read motion with. */
  PoseParameters pose;
  /** The joint frames the generator posed (world, metres), one per frame. */
  std::vector<JointFrames> frames;
  std::vector<GeneratedObject> objects;
  /** Every grasp or kick the script asked for, frame by frame. */
  std::vector<GeneratedContact> contacts;
  /** The skeleton's scale and the seed the clip drew from. */
  float scale = 1.f;
  unsigned seed = 0;
};

/**
 * Interaction clips on a CMU skeleton (that of 01_01.bvh, say). The skeleton must have CMU's
 * joints: Hips, LowerBack, Spine, Spine1, Left/RightArm, -ForeArm, -Hand, Left/RightUpLeg, -Leg,
 * -Foot, -ToeBase (with an End Site), each with three rotation channels (and the root its
 * positions).
 */
class InteractionClipGenerator {
public:
  /** \a unit: metres per unit of \a skeleton's offsets (CMU: 0.056444).
   * \throws std::invalid_argument (one line) for a skeleton without those joints or channels, or
   * parameters out of range. */
  InteractionClipGenerator(const Skeleton& skeleton, float unit,
                           const InteractionClipParameters& params = {});

  const InteractionClipParameters& parameters() const { return params_; }

  /** Clip \a index of the set: class classes[index % size], drawn from (seed, index). */
  GeneratedClip generate(std::size_t index) const;

  /** A clip of a given class drawn from \a seed (GeneratedClip::seed: the seed it was drawn
   * from, a seed derived from \a seed when the first draw's placements were out of reach). */
  GeneratedClip generate(InteractionClass label, unsigned seed) const;

private:
  /** One draw of a clip; \throws std::runtime_error if a placement is out of the body's reach. */
  GeneratedClip generateOnce(InteractionClass label, unsigned seed) const;

  Skeleton skeleton_;
  float unit_;
  InteractionClipParameters params_;
};

/** Writes the clip file FOLDER/NAME.json (clip.h) whose skeleton is \a skeleton (a path relative
 * to the folder, written as given) and \a objects, each as NAME_OBJECT.ply (and
 * NAME_OBJECT_track.json if tracked) in the units and axes of \a pose; \a label is its "class"
 * (left out if empty). Creates the folder. Returns the clip file's path. \throws
 * std::runtime_error (one line) if a file cannot be written. */
std::string writeClipFile(const std::vector<GeneratedObject>& objects, const PoseParameters& pose,
                          const std::string& label, const std::string& skeleton,
                          const std::string& folder, const std::string& name);

/** Writes \a clip as NAME.json (the clip file of clip.h), NAME.bvh, NAME_OBJECT.ply per object
 * and NAME_OBJECT_track.json per tracked object into \a folder (created if missing). Returns the
 * clip file's path. \throws std::runtime_error (one line) if a file cannot be written. */
std::string writeGeneratedClip(const GeneratedClip& clip, const std::string& folder,
                               const std::string& name);

/** Generates clips 0 .. count-1 into \a folder (clip_0000.json, ...) and a manifest.json
 * ({"seed", "count", "pooled", "clips": [{"clip", "class", "variant", "seed", "frames",
 * "scale"}]}, for evaluation only). \a progress (optional) is called after each clip. Returns the
 * clip files' paths. */
std::vector<std::string>
writeGeneratedClipSet(const InteractionClipGenerator& generator, std::size_t count,
                      const std::string& folder,
                      const std::function<void(std::size_t)>& progress = {});

} // namespace ibs
} // namespace pcl
