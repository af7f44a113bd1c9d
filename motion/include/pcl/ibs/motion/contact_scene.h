#pragma once
/**
 * \file contact_scene.h
 * Scenes built around a captured motion (issue 19, item 5's last sentence): the CMU clips come
 * without their props, so the props are placed where the motion's own contacts say they were.
 * From the joint trajectories (forward kinematics of every frame, the body's capsules):
 *
 * - ladderAndBarScene (01_03.bvh, "climb a ladder, hang on a bar"): where a foot rests above the
 *   floor it stands on a rung (the rung's top under the foot's lowest point); where a hand rests
 *   while a foot does, it holds a rail of the same ladder; where a hand rests above its shoulder
 *   while the feet do not stand on the ladder, it holds the bar. A rest is a stretch of frames
 *   in which the hand's or foot's reference point moves slower than a speed threshold.
 * - punchingBagScene (Boxing_Toes.bvh): a punch is a fist at its farthest reach from the shoulder
 *   (a local maximum, beyond a share of the arm's length, thrown forward by a standing body); the
 *   bag, a vertical cylinder on a rope, is where each punch meets its surface and swings (a
 *   track) from one punch's place to the next; a punch it could only reach too fast, or by
 *   swinging through the body, is left out. The boxer of Boxing_Toes moves about half a metre
 *   back and forth: a fixed bag met 2 of its punches.
 *
 * The objects are fixed in the world (the clip's frame, metres, z up); the clip file of clip.h
 * names the BVH by a relative path, so the captured data is referenced, never copied.
 */
#include <pcl/ibs/motion/body_model.h>
#include <pcl/ibs/motion/interaction_clip_generator.h>

#include <string>
#include <vector>

namespace pcl {
namespace ibs {

struct ContactSceneParameters {
  /** A hand or foot whose reference point moves slower than this (m/s) rests on something. */
  float rest_speed = 0.3f;
  /** ... for at least this long (s). */
  double min_rest = 0.25;
  /** The speed is taken over this span (s), centred on the frame (mocap jitters frame to frame). */
  double speed_span = 0.1;
  /** A foot resting higher than this above the floor (m) stands on something. */
  float floor_clearance = 0.1f;
  /** Rests whose heights differ by less than this (m) are on one rung. */
  float rung_merge = 0.06f;
  /** The palm's normal in the hand joint's coordinates. CMU: the palms face -y in the T pose
   * (the thumbs' End Sites point +z, forward). A held rail or bar lies that way from the hand. */
  Eigen::Vector3f palm = -Eigen::Vector3f::UnitY();
  /** Radii (m): ladder rungs and rails, the bar and its posts. */
  float rung_radius = 0.02f, rail_radius = 0.025f, bar_radius = 0.02f, post_radius = 0.03f;
  /** A rail or the bar is moved by up to this (m; on a grid of shift_step) from where the hands'
   * holds put it, to where the holds touch it at the most frames and the body goes through it at
   * the fewest (the mocap's hands slide and turn on what they hold). */
  float shift_range = 0.1f, shift_step = 0.01f;
  /** ... a frame the body goes through it costs this many frames of touch. */
  int penetration_weight = 4;
  /** The ladder and the bar reach this far (m) beyond the outermost contact on either side. */
  float side_margin = 0.15f;
  /** The bag: radius (m) and how far it reaches above and below the punches that meet it. */
  float bag_radius = 0.18f, bag_margin = 0.35f;
  /** Its rope: radius and height of its top (m above the floor). */
  float rope_radius = 0.015f, rope_top = 2.6f;
  /** A punch reaches at least this share of the arm's length (shoulder to fist, horizontally). */
  float punch_reach = 0.75f;
  /** ... thrown within this angle (radians) of the way the pelvis faces ... */
  float punch_angle = 1.3f;
  /** ... and is the farthest within this many seconds either side. */
  double punch_window = 0.15;
  /** A hand touches a rail or the bar at a frame when its capsules' clearance to it is within
   * this (m). */
  float contact_tolerance = 0.03f;
  /** The body is through the bag at a frame when a capsule is deeper than this inside it (m) ... */
  float penetration = 0.03f;
  /** ... and a punch is met only if the bag's swing to it is so at no more than this share of
   * the frames since the last punch met. */
  float max_penetrated_share = 0.02f;
  /** The bag swings from punch to punch no faster than this (m/s): a heavy bag on a rope. */
  float bag_speed = 1.0f;
};

/** A cylinder of a placed object: the axis from a to b (world, metres) and the radius. */
struct SceneRod {
  Eigen::Vector3f a = Eigen::Vector3f::Zero(), b = Eigen::Vector3f::Zero();
  float radius = 0.f;
};

/** A hand or foot touching a placed object during a stretch of frames. */
struct SceneContact {
  /** Index in ContactScene::objects. */
  std::size_t object = 0;
  /** The level-3 body region ("left foot", "right hand"). */
  std::string effector;
  std::size_t first = 0, last = 0;
  /** The least clearance (m) between the region's capsules and the object's part it touches
   * over those frames: about 0 for a contact, negative if it went inside. */
  float clearance = 0.f;
};

struct ContactScene {
  /** "climb_hang", "punch". */
  std::string label;
  std::vector<GeneratedObject> objects;
  /** Per object, the cylinders its mesh is made of (capped, 32 sides), in the object's frame
   * (the world's for a fixed object). */
  std::vector<std::vector<SceneRod>> parts;
  std::vector<SceneContact> contacts;
  /** Per object, the frames at which some body capsule is deeper than
   * ContactSceneParameters::penetration inside one of its parts. */
  std::vector<std::size_t> penetrated_frames;
};

/** A ladder (rungs where the feet and hands rest while climbing, two rails) and a bar (where the
 * hands rest above the shoulders with the feet off the ladder) for a climbing clip such as CMU
 * 01_03. \a body gives the capsules (its region table must name "left/right hand/foot").
 * \throws std::runtime_error (one line) if the motion has no foot resting above the floor or no
 * hand resting above its shoulder. */
ContactScene ladderAndBarScene(const Motion& motion, const PoseParameters& pose,
                               const BodyModel& body, const ContactSceneParameters& params = {});

/** A hanging punching bag where the fists strike, for a boxing clip such as Boxing_Toes (a
 * tracked object: it swings between punches).
 * \throws std::runtime_error (one line) if no punch is found or none can be met without the bag
 * going through the body. */
ContactScene punchingBagScene(const Motion& motion, const PoseParameters& pose,
                              const BodyModel& body, const ContactSceneParameters& params = {});

/** Writes \a scene as the clip file FOLDER/NAME.json (clip.h) whose skeleton is \a bvh (referred
 * to by its path relative to the folder), NAME_OBJECT.ply per object in the BVH's units and axes.
 * Returns the clip file's path. \throws std::runtime_error (one line) if a file cannot be
 * written. */
std::string writeContactScene(const ContactScene& scene, const PoseParameters& pose,
                              const std::string& bvh, const std::string& folder,
                              const std::string& name);

} // namespace ibs
} // namespace pcl
