#include <pcl/ibs/motion/interaction_clip_generator.h>

#include "interaction_script.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace pcl {
namespace ibs {

namespace {

struct ClassName {
  InteractionClass label;
  const char* name;
};
constexpr ClassName kNames[] = {{InteractionClass::PickUp, "pick_up"},
                                {InteractionClass::PutDown, "put_down"},
                                {InteractionClass::Carry, "carry"},
                                {InteractionClass::SitDown, "sit_down"},
                                {InteractionClass::StandUp, "stand_up"},
                                {InteractionClass::Kick, "kick"},
                                {InteractionClass::Lean, "lean"},
                                {InteractionClass::Swing, "swing"},
                                {InteractionClass::StepOver, "step_over"},
                                {InteractionClass::StepThrough, "step_through"},
                                {InteractionClass::Push, "push"},
                                {InteractionClass::WalkPast, "walk_past"},
                                {InteractionClass::SquatBeside, "squat_beside"},
                                {InteractionClass::ReachPast, "reach_past"},
                                {InteractionClass::HandsOnBox, "hands_on_box"}};

/** s(u) = 10u^3 - 15u^4 + 6u^5: minimum jerk from rest to rest. */
float minimumJerk(float u) {
  return u * u * u * (10.f + u * (-15.f + 6.f * u));
}

Eigen::Isometry3f blend(const Eigen::Isometry3f& a, const Eigen::Isometry3f& b, float s) {
  Eigen::Isometry3f out = Eigen::Isometry3f::Identity();
  out.linear() =
      Eigen::Quaternionf(a.linear()).slerp(s, Eigen::Quaternionf(b.linear())).toRotationMatrix();
  out.translation() = (1.f - s) * a.translation() + s * b.translation();
  return out;
}

Eigen::Isometry3f objectAt(const detail::ScriptObject& o, double t) {
  if (t <= o.keys.front().time)
    return o.keys.front().pose;
  for (std::size_t k = 1; k < o.keys.size(); ++k)
    if (t <= o.keys[k].time) {
      const double span = o.keys[k].time - o.keys[k - 1].time;
      const float u = span > 0.0 ? static_cast<float>((t - o.keys[k - 1].time) / span) : 1.f;
      return blend(o.keys[k - 1].pose, o.keys[k].pose, o.linear ? u : minimumJerk(u));
    }
  return o.keys.back().pose;
}

/** Splits a seed and an index into an independent stream (splitmix64's finaliser). */
unsigned clipSeed(unsigned seed, std::size_t index) {
  std::uint64_t z = (static_cast<std::uint64_t>(seed) << 32) ^ (index + 0x9e3779b97f4a7c15ULL);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return static_cast<unsigned>((z ^ (z >> 31)) & 0xffffffffu);
}

} // namespace

const char* interactionClassName(InteractionClass c) {
  for (const auto& n : kNames)
    if (n.label == c)
      return n.name;
  return "?";
}

InteractionClass parseInteractionClass(const std::string& name) {
  std::string all;
  for (const auto& n : kNames) {
    if (name == n.name)
      return n.label;
    all += all.empty() ? n.name : std::string(", ") + n.name;
  }
  throw std::invalid_argument("unknown interaction class '" + name + "' (one of " + all + ")");
}

std::vector<InteractionClass> allInteractionClasses() {
  std::vector<InteractionClass> out;
  for (const auto& n : kNames)
    out.push_back(n.label);
  return out;
}

std::vector<InteractionClass> singleObjectInteractionClasses() {
  using C = InteractionClass;
  return {C::PickUp, C::PutDown, C::Carry, C::SitDown, C::StandUp,
          C::Kick,   C::Lean,    C::Swing, C::StepOver};
}

std::vector<InteractionClass> pooledInteractionClasses() {
  using C = InteractionClass;
  return {C::PickUp,      C::PutDown, C::Carry, C::SitDown, C::StepOver,
          C::StepThrough, C::Push,    C::Lean,  C::WalkPast};
}

std::vector<InteractionClass> contrastInteractionClasses() {
  using C = InteractionClass;
  return {C::SitDown, C::SquatBeside, C::PickUp, C::ReachPast, C::Lean, C::HandsOnBox};
}

InteractionClipParameters pooledClipParameters(InteractionClipParameters base) {
  base.pool_variants = true;
  base.classes = pooledInteractionClasses();
  base.free_arm_share = 0.75f;
  return base;
}

InteractionClipParameters contrastClipParameters(InteractionClipParameters base) {
  base = pooledClipParameters(base);
  base.contrast_variants = true;
  base.classes = contrastInteractionClasses();
  return base;
}

InteractionClipGenerator::InteractionClipGenerator(const Skeleton& skeleton, float unit,
                                                   const InteractionClipParameters& params)
    : skeleton_(skeleton), unit_(unit), params_(params) {
  const auto positive = [](float v) { return std::isfinite(v) && v > 0.f; };
  if (!positive(unit) || !positive(params.unit))
    throw std::invalid_argument("interaction clips: units must be positive metres");
  if (!(params.frame_rate > 0.0 && params.frame_rate <= 1000.0))
    throw std::invalid_argument("interaction clips: the frame rate must be in (0, 1000]");
  if (!positive(params.scale_min) || !(params.scale_max >= params.scale_min) ||
      !(params.scale_max <= 2.f))
    throw std::invalid_argument("interaction clips: need 0 < scale_min <= scale_max <= 2");
  if (!(params.limb_jitter >= 0.f && params.limb_jitter < 0.2f))
    throw std::invalid_argument("interaction clips: limb_jitter must be in [0, 0.2)");
  if (!positive(params.tempo_min) || !(params.tempo_max >= params.tempo_min) ||
      !(params.tempo_max <= 10.f))
    throw std::invalid_argument("interaction clips: need 0 < tempo_min <= tempo_max <= 10");
  if (!(params.hand_clearance >= 0.f && params.hand_clearance < 0.2f) ||
      !(params.sole >= 0.f && params.sole < 0.2f))
    throw std::invalid_argument("interaction clips: hand_clearance and sole must be in [0, 0.2)");
  if (!(params.mirror_share >= 0.f && params.mirror_share <= 1.f) ||
      !(params.sideways_share >= 0.f && params.sideways_share <= 1.f) ||
      !(params.low_hold_share >= 0.f && params.low_hold_share <= 1.f) ||
      !(params.free_arm_share >= 0.f && params.free_arm_share <= 1.f))
    throw std::invalid_argument("interaction clips: mirror_share, sideways_share, "
                                "low_hold_share and free_arm_share must be in [0, 1]");
  if (params.classes.empty())
    throw std::invalid_argument("interaction clips: no class to generate");
  // Checks the joints (throws naming the first missing one).
  detail::Rig(skeleton_, unit_, params_.sole);
}

GeneratedClip InteractionClipGenerator::generate(std::size_t index) const {
  return generate(params_.classes[index % params_.classes.size()], clipSeed(params_.seed, index));
}

GeneratedClip InteractionClipGenerator::generate(InteractionClass label, unsigned seed) const {
  // A body whose draws leave a placement out of its reach (a short character and a high table,
  // say) is drawn again from a seed derived from this one, so a clip still depends on its seed
  // alone.
  constexpr unsigned kAttempts = 8;
  for (unsigned attempt = 0;; ++attempt) {
    try {
      return generateOnce(label, attempt == 0 ? seed : clipSeed(seed, attempt));
    } catch (const std::runtime_error&) {
      if (attempt + 1 == kAttempts)
        throw;
    }
  }
}

GeneratedClip InteractionClipGenerator::generateOnce(InteractionClass label, unsigned seed) const {
  std::mt19937 rng(seed);
  GeneratedClip clip;
  clip.label = label;
  clip.seed = seed;
  clip.scale = detail::uniform(rng, params_.scale_min, params_.scale_max);
  const float arm = 1.f + detail::uniform(rng, -params_.limb_jitter, params_.limb_jitter);
  const float leg = 1.f + detail::uniform(rng, -params_.limb_jitter, params_.limb_jitter);
  const float tempo = detail::uniform(rng, params_.tempo_min, params_.tempo_max);

  // The skeleton in the written unit, scaled, its limbs jittered (left and right alike).
  Skeleton skeleton = skeleton_;
  const float to_file = unit_ * clip.scale / params_.unit;
  for (Joint& j : skeleton.joints) {
    float factor = to_file;
    for (const char* s : {"LeftForeArm", "RightForeArm", "LeftHand", "RightHand"})
      if (j.name == s)
        factor *= arm;
    for (const char* s : {"LeftLeg", "RightLeg", "LeftFoot", "RightFoot"})
      if (j.name == s)
        factor *= leg;
    j.offset *= factor;
    j.end_site *= factor;
  }
  const detail::Rig rig(skeleton, params_.unit, params_.sole);
  detail::Script script = detail::makeScript(label, rig, rng, tempo, params_);
  clip.variant = script.variant;
  if (detail::uniform(rng, 0.f, 1.f) < params_.mirror_share)
    detail::mirror(script);
  // Its own stream (from the clip's seed), so a clip's other draws are those it had without it.
  std::mt19937 arms(seed ^ 0x5bd1e995u);
  detail::varyFreeArms(script, rig, arms, params_.free_arm_share);

  // Key times on the frame grid, so a key (a kick's contact) is a frame.
  const double dt = 1.0 / params_.frame_rate;
  std::vector<std::size_t> key_frame(script.keys.size(), 0);
  for (std::size_t k = 1; k < script.keys.size(); ++k) {
    const auto frames = std::max<long>(1, std::lround(script.keys[k].duration / dt));
    key_frame[k] = key_frame[k - 1] + static_cast<std::size_t>(frames);
    script.keys[k].duration = static_cast<double>(frames) * dt;
  }
  const std::size_t frame_count = key_frame.back() + 1;

  // The character's place and heading in the world.
  Eigen::Isometry3f world = Eigen::Isometry3f::Identity();
  world.translation() =
      Eigen::Vector3f(detail::uniform(rng, -1.f, 1.f), detail::uniform(rng, -1.f, 1.f), 0.f);
  world.linear() =
      Eigen::AngleAxisf(detail::uniform(rng, -static_cast<float>(M_PI), static_cast<float>(M_PI)),
                        Eigen::Vector3f::UnitZ())
          .toRotationMatrix();

  clip.motion.skeleton = skeleton;
  clip.motion.frame_time = dt;
  clip.motion.source = std::string(interactionClassName(label)) + " (generated)";
  clip.pose.unit = params_.unit;
  clip.pose.up = Eigen::Vector3f::UnitY();
  for (const auto& o : script.objects) {
    clip.objects.push_back(o.object);
    if (o.object.placement == GeneratedObject::Placement::Fixed)
      clip.objects.back().transform = world * o.keys.front().pose;
  }

  std::size_t segment = 1;
  for (std::size_t f = 0; f < frame_count; ++f) {
    while (segment + 1 < script.keys.size() && f > key_frame[segment])
      ++segment;
    const detail::KeyPose &a = script.keys[segment - 1], &b = script.keys[segment];
    const float u = static_cast<float>(f - key_frame[segment - 1]) /
                    static_cast<float>(key_frame[segment] - key_frame[segment - 1]);
    const float s = minimumJerk(std::clamp(u, 0.f, 1.f));
    const double t = static_cast<double>(f) * dt;
    std::vector<Eigen::Isometry3f> object_pose(script.objects.size());
    for (std::size_t i = 0; i < script.objects.size(); ++i) {
      // An attached object moves with its joint (clip.h); no anchor refers to it.
      if (script.objects[i].object.placement == GeneratedObject::Placement::Attached)
        continue;
      object_pose[i] = world * objectAt(script.objects[i], t);
      if (script.objects[i].object.placement == GeneratedObject::Placement::Track)
        clip.objects[i].track.push_back(object_pose[i]);
    }
    const Eigen::Vector3f root = (1.f - s) * a.root + s * b.root;
    const float bend = (1.f - s) * a.bend + s * b.bend, twist = (1.f - s) * a.twist + s * b.twist;
    std::array<Eigen::Vector3f, 2> ankle;
    for (int side = 0; side < 2; ++side)
      ankle[side] = world * ((1.f - s) * a.ankle[side] + s * b.ankle[side]);
    // A shoulder-anchored wrist follows the shoulder of this frame's trunk.
    const JointFrames trunk = rig.trunk(world, root, bend, twist);
    const auto target = [&](const detail::WristAnchor& w, int side) -> Eigen::Vector3f {
      if (w.kind == detail::WristAnchor::Kind::Object)
        return object_pose.at(w.object) * w.point;
      return trunk[rig.arm[side]].translation() + world.linear() * w.point;
    };
    std::array<Eigen::Vector3f, 2> wrist;
    for (int side = 0; side < 2; ++side)
      wrist[side] = (1.f - s) * target(a.wrist[side], side) + s * target(b.wrist[side], side);
    const detail::PoseState state = rig.pose(world, root, bend, twist, ankle, wrist);
    const std::vector<float> values = rig.encode(state.frames);
    clip.motion.values.insert(clip.motion.values.end(), values.begin(), values.end());
    clip.frames.push_back(state.frames);
    // A body through a table or a shelf is redrawn (generate's retry), not written.
    detail::requireClearOfSolids(rig, state.frames, script.objects, object_pose);

    for (int side = 0; side < 2; ++side) {
      const detail::WristAnchor &wa = a.wrist[side], &wb = b.wrist[side];
      if (wa.kind == detail::WristAnchor::Kind::Object &&
          wb.kind == detail::WristAnchor::Kind::Object && wa.object == wb.object &&
          wa.point.isApprox(wb.point))
        clip.contacts.push_back({f, skeleton.joints[rig.hand[side]].name, wa.object, wa.point,
                                 state.wrist_residual[side]});
    }
    const detail::KeyPose* kick = f == key_frame[segment] && b.kick       ? &b
                                  : f == key_frame[segment - 1] && a.kick ? &a
                                                                          : nullptr;
    if (kick)
      clip.contacts.push_back(
          {f, skeleton.joints[rig.foot[kick->kick_side]].name, kick->kick_object,
           object_pose[kick->kick_object].inverse() * state.ankle_target[kick->kick_side],
           state.ankle_residual[kick->kick_side]});
  }
  return clip;
}

} // namespace ibs
} // namespace pcl
