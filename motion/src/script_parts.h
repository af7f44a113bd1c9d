#pragma once
// The parts the classes' scripts are made of (private to motion/): wrist anchors, the standing
// pose, reach checks, holding and lifting a box, a walk. Shared by the one-object scripts
// (interaction_scripts.cpp) and the pooled ones (pooled_scripts.cpp).
#include "interaction_script.h"

#include <functional>
#include <string>

namespace pcl {
namespace ibs {
namespace detail {

/** Draws of a placement before giving up; the share of an arm's (a leg's) length a target may be
 * from its shoulder (hip). */
constexpr int kTries = 200;
constexpr float kArmReach = 0.96f, kLegReach = 0.95f;

/** Scales a nominal duration by the clip's tempo and a per-phase factor. */
struct Timing {
  std::mt19937& rng;
  float tempo;
  double operator()(double nominal) const { return nominal * tempo * uniform(rng, 0.85f, 1.15f); }
};

/** The poses of lifting an object (a box, a ball, a hoop, a stick) from the floor to a hold,
 * shared by pick up, put down and carry. \a holds: which hands (left, right) grasp it; a free
 * hand's anchors stay on its shoulder. */
struct BoxLift {
  Eigen::Vector3f half;
  std::array<Eigen::Vector3f, 2> grasp;
  std::array<bool, 2> holds{{true, true}};
  /** Where it rests (the floor; a table, shelf or rack for raisedLift) and where it is held. */
  Eigen::Isometry3f on_floor, at_chest;
  /** The pose that grasps it where it rests (a crouch to the floor, a reach to a support). */
  KeyPose crouch, stand_hold;
};

/** An object that one or both hands lift (from the floor, a table, a shelf or a rack). */
struct Liftable {
  ScriptObject object;
  /** From its origin to its nearest point toward the character (along -x), its origin's height
   * above what it rests on, and its y lying there. */
  float near = 0.f, rest_z = 0.f, lateral = 0.f;
  std::array<Eigen::Vector3f, 2> grasp{{Eigen::Vector3f::Zero(), Eigen::Vector3f::Zero()}};
  std::array<bool, 2> holds{{true, true}};
  /** Where a hand waits before taking it (object axes, y mirrored for the right hand). */
  Eigen::Vector3f approach{0.f, 0.08f, 0.06f};
  /** Its rotation when held (character axes). */
  Eigen::Matrix3f held_rotation = Eigen::Matrix3f::Identity();
  /** The crouch that reaches it on the floor: the root lowered and the spine bent by draws from
   * these (a box's grasp is 20-30 cm up; a hoop's or a stick's a few centimetres: a deeper
   * crouch). */
  float drop_min = 0.5f, drop_max = 0.65f, bend_min = 1.2f, bend_max = 1.5f;
};

/** A ball (1), a hoop lying flat (2) or a stick lying across (3), drawn (pooled_scripts.cpp). */
Liftable liftable(int which, const Rig& rig, std::mt19937& rng, float clearance);
/** The crouch that takes \a l from the floor (as boxLift's, a free hand braced on the knee) and
 * the hold standing (holdStanding). */
BoxLift liftOf(const Rig& rig, std::mt19937& rng, const Liftable& l);
/** The farthest holding hand's grasp from its shoulder, over the arm's reach. */
float holdStretch(const Rig& rig, const KeyPose& k, const Liftable& l,
                  const Eigen::Isometry3f& pose);
/** The holding hands on the object, the others on \a free. */
std::array<WristAnchor, 2> holding(const Liftable& l, std::array<WristAnchor, 2> free);
/** Standing holding \a l (not a box: both hands in front at the waist, or one hand at the side,
 * the arm nearly straight): sets \a b's stand_hold and at_chest. */
void holdStanding(const Rig& rig, std::mt19937& rng, const Liftable& l, BoxLift& b);

/** A mesh of boxes (furniture's solid parts). */
pcl::PolygonMesh boxesMesh(const std::vector<Eigen::AlignedBox3f>& boxes);

/** What pick up and put down take from or leave on a support at another height than the floor
 * (raised_lift.cpp): a box on a table or a shelf, a ball on a table, a stick on a rack. */
enum class Raised { BoxOnTable, BoxOnShelf, BallOnTable, StickOnRack };
/** Picking \a what up from its support (standing at it, reaching, lifting it clear, a step back
 * to the hold) or, the same played backwards, putting it down there. The object is the script's
 * first object (POS+OBJ's), the support its second. */
Script raisedLift(const Rig& rig, std::mt19937& rng, const Timing& time,
                  const InteractionClipParameters& params, Raised what, bool pick_up);

/** What a seat is (sit down / stand up). */
enum class Seat { Chair, Stool, Box, Bench };
/** A seat drawn (sit down's sizes: seat 40-48 cm high, 40-48 deep, 42-50 wide, a bench 2.4-3.2
 * times as wide, a chair's back 35-50 cm), its object (fixed) and measures; `bounds` is its
 * whole box in its frame (the chair's back included). */
struct SeatDraw {
  ScriptObject object;
  float height = 0.f, hd = 0.f, hw = 0.f, back = 0.f, t = 0.04f;
  Eigen::AlignedBox3f bounds;
};
SeatDraw drawSeat(Seat kind, std::mt19937& rng);
/** What is stepped over (or, an upright hoop, through). */
enum class Obstacle { FlatHoop, UprightHoop, Stick, Beam };
/** What is leaned on or walked past. */
enum class SupportKind { Table, ChairBack, TallBox };

/** Something to lean on, walk past or take from: the top the palms (an object) go on (its
 * height, the x of its near edge in the object's frame, how far in from that edge the palms go)
 * and its half width. */
struct Support {
  ScriptObject object;
  float top = 0.f, edge = 0.f, in_min = 0.f, in_max = 0.f, half_width = 0.f;
  /** The boxes its mesh is made of (its frame; a table's, a shelf's, a rack's). */
  std::vector<Eigen::AlignedBox3f> parts;
};

Eigen::Isometry3f placed(const Eigen::Vector3f& t);
WristAnchor onShoulder(const Eigen::Vector3f& point);
WristAnchor onObject(std::size_t object, const Eigen::Vector3f& point);
/** Arms hanging, the hands a little forward and out. */
std::array<WristAnchor, 2> freeArms(const Rig& rig);
/** Upright, the feet under the hips, the arms hanging. */
KeyPose standing(const Rig& rig);
/** \a k reached \a seconds after the previous key. */
KeyPose after(KeyPose k, double seconds);
/** The shoulders of a trunk pose (character coordinates). */
std::array<Eigen::Vector3f, 2> shoulders(const Rig& rig, const KeyPose& k);
/** The farther wrist target's distance from its shoulder, over the arm's reach. */
float armStretch(const Rig& rig, const KeyPose& k, const std::array<Eigen::Vector3f, 2>& wrists);
bool armsReach(const Rig& rig, const KeyPose& k, const std::array<Eigen::Vector3f, 2>& wrists);
/** A box's grasp points on its left and right faces, \a clearance out. */
std::array<Eigen::Vector3f, 2> boxGrasp(const Eigen::Vector3f& half, float clearance);
std::array<Eigen::Vector3f, 2> worldPoints(const Eigen::Isometry3f& pose,
                                           const std::array<Eigen::Vector3f, 2>& p);
/** Both wrists on points of \a object, moved \a away (y mirrored for the right hand). */
std::array<WristAnchor, 2> grasp(std::size_t object, const std::array<Eigen::Vector3f, 2>& p,
                                 const Eigen::Vector3f& away = Eigen::Vector3f::Zero());
/** Holding a box in front with both hands, at the chest or (\a low) at the hips; sets
 * \a at_chest to the box's pose. */
KeyPose holdingBox(const Rig& rig, std::mt19937& rng, const Eigen::Vector3f& half,
                   const std::array<Eigen::Vector3f, 2>& grasp, bool low,
                   Eigen::Isometry3f& at_chest);
/** Whether a clip holds its box low (InteractionClipParameters::low_hold_share). */
bool holdLow(std::mt19937& rng, const InteractionClipParameters& params);
/** A box drawn, placed on the floor in front of the toes, the crouch that grasps it and the hold
 * that lifts it. */
BoxLift boxLift(const Rig& rig, std::mt19937& rng, const InteractionClipParameters& params);
/** A tracked box of half extents \a half. */
ScriptObject boxObject(const Eigen::Vector3f& half);
/** Object keys at the keys' times: \a poses[i] at key i. */
void keyObject(ScriptObject& o, const std::vector<KeyPose>& keys,
               const std::vector<Eigen::Isometry3f>& poses);
/** A walk forward (+x) from \a k of \a steps steps (interaction_scripts.cpp). */
void walk(std::mt19937& rng, const Timing& time, KeyPose& k, float step, int steps, int swing,
          float lift_min, float lift_max, const std::function<void(const KeyPose&, double)>& add);
/** A step's length drawn for the rig's legs. */
float stepLength(const Rig& rig, std::mt19937& rng);
/** Distance in the floor plane from a point to a hoop's rim (a circle of \a radius). */
float toRim(const Eigen::Vector3f& p, const Eigen::Vector3f& centre, float radius);

/** A table, a chair (its back's top) or a tall box, drawn (interaction_scripts.cpp). */
Support makeSupport(SupportKind kind, std::mt19937& rng);

/** The classes' scripts (interaction_scripts.cpp); the pooled scripts (pooled_scripts.cpp)
 * reuse them with other objects. */
/** Pick up (put down) the lifted object: crouch, grasp, stand holding it (and back); before
 * (after) the grasp the holding hands wait \a approach off their grasp points (object axes, y
 * mirrored for the right hand). */
Script liftScript(const Rig& rig, const BoxLift& b, ScriptObject object, const Timing& time,
                  bool pick_up,
                  const Eigen::Vector3f& approach = Eigen::Vector3f(0.f, 0.08f, 0.06f));
Script pickUpOrPutDown(const Rig& rig, std::mt19937& rng, const Timing& time,
                       const InteractionClipParameters& params, bool pick_up);
/** A walk of 3-5 steps holding \a object, at \a held (character frame) in the \a hold pose. */
Script carryHeld(const Rig& rig, std::mt19937& rng, const Timing& time, const KeyPose& hold,
                 const Eigen::Isometry3f& held, ScriptObject object);
Script carry(const Rig& rig, std::mt19937& rng, const Timing& time,
             const InteractionClipParameters& params);
Script stepOver(const Rig& rig, std::mt19937& rng, const Timing& time,
                Obstacle obstacle = Obstacle::FlatHoop);
Script sitOrStand(const Rig& rig, std::mt19937& rng, const Timing& time,
                  const InteractionClipParameters& params, bool sit, Seat seat = Seat::Chair);
Script kick(const Rig& rig, std::mt19937& rng, const Timing& time);
/** A box standing on a support's top that the palms go on instead of the support (hands on a
 * box at a table: contrast_scripts.cpp): its half extents, how far its near face is in from the
 * support's near edge, and whether the palms go on its top or on its left and right faces. */
struct BoxOnTop {
  Eigen::Vector3f half = Eigen::Vector3f::Zero();
  float in = 0.f;
  bool sides = false;
};
/** Leaning with both palms on a support's top, standing in front of it or (\a walk_in) after
 * walking up to it. With \a box, the same walk and bend with the palms on that box, which is
 * the script's first object (POS+OBJ's), the support its second; both are solid to the body
 * (requireClearOfSolids). */
Script lean(const Rig& rig, std::mt19937& rng, const Timing& time,
            const InteractionClipParameters& params, SupportKind kind = SupportKind::Table,
            bool walk_in = false, const BoxOnTop* box = nullptr);
Script swing(const Rig& rig, std::mt19937& rng, const Timing& time);

/** The pooled classes' own scripts (pooled_scripts.cpp). */
/** Both hands pushing a box on the floor (crouched) or a tall box (standing) some centimetres
 * away, then letting go: pick up's and put down's motion without the hold. */
Script push(const Rig& rig, std::mt19937& rng, const Timing& time,
            const InteractionClipParameters& params, bool tall);
/** A walk past a support 45-65 cm beside the path, never touching it. */
Script walkPast(const Rig& rig, std::mt19937& rng, const Timing& time, SupportKind kind);
/** A class's script with its object and motion drawn from the class's pool (README). */
Script makePooledScript(InteractionClass label, const Rig& rig, std::mt19937& rng,
                        const Timing& time, const InteractionClipParameters& params);
/** Picking up (putting down) object \a which from (onto) the floor: a box (0), a ball (1), a
 * hoop (2) or a stick (3). */
Script floorLift(const Rig& rig, std::mt19937& rng, const Timing& time,
                 const InteractionClipParameters& params, int which, bool pick_up);

/** The contrast set's twins (contrast_scripts.cpp). */
/** Squatting beside a seat (\a seat drawn as sit down's; the seat is there, not sat on): sit
 * down's descent to a squat, the hips at about a seat's height, the trunk forward, the hands on
 * the knees; the seat beside the squatting body, no bone within 5 cm (legs) or 10 cm (trunk). */
Script squatBeside(const Rig& rig, std::mt19937& rng, const Timing& time,
                   const InteractionClipParameters& params, Seat seat);
/** Crouching over object \a which on the floor (floorLift's) and touching the floor beside it
 * (past it) with the hands that would take it, then standing up without it. */
Script reachPast(const Rig& rig, std::mt19937& rng, const Timing& time,
                 const InteractionClipParameters& params, int which);
/** Walking up to a table and putting both hands on a box standing on it (lean's walk and bend). */
Script handsOnBox(const Rig& rig, std::mt19937& rng, const Timing& time,
                  const InteractionClipParameters& params);
/** A class's script in the contrast set (contrast_variants): the pairs' classes drawn from the
 * objects they share; any other class as makePooledScript. */
Script makeContrastScript(InteractionClass label, const Rig& rig, std::mt19937& rng,
                          const Timing& time, const InteractionClipParameters& params);

} // namespace detail
} // namespace ibs
} // namespace pcl
