// A punching bag around a boxing clip (Boxing_Toes): the punches are the fists' farthest reaches
// from the shoulders; at each the bag's surface is at the fist, and between punches the bag
// swings straight from one place to the next (a heavy bag on a rope, pushed by the punches). The
// boxer moves about half a metre back and forth, so a fixed bag would meet two of the punches.
#include "contact_geometry.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace pcl {
namespace ibs {
namespace {

using detail::PosedBody;
using detail::Rod;

struct Punch {
  std::string hand;
  std::size_t frame = 0;
};

/** The fist: the hand capsule's end farthest from the shoulder. */
Eigen::Vector3f fist(const PosedBody& body, std::size_t f, const std::vector<std::size_t>& hand,
                     const Eigen::Vector3f& shoulder) {
  Eigen::Vector3f best = body.frames[f][hand.front()].b;
  for (std::size_t c : hand)
    for (const Eigen::Vector3f& p : {body.frames[f][c].a, body.frames[f][c].b})
      if ((p - shoulder).norm() > (best - shoulder).norm())
        best = p;
  return best;
}

float horizontal(const Eigen::Vector3f& v) {
  return std::hypot(v.x(), v.y());
}

/** Punches: a fist at its farthest reach in its window, beyond punch_reach of the arm, thrown
 * forward (within punch_angle of the way the pelvis faces) by a body standing (the pelvis above
 * 0.7 of its median height: not the reach of an arm on the floor after a fall). */
std::vector<Punch> punches(const PosedBody& body, const Eigen::Vector3f& rest_forward, float floor,
                           const ContactSceneParameters& params) {
  std::vector<Punch> out;
  const std::size_t n = body.frames.size();
  std::vector<float> pelvis(n);
  for (std::size_t f = 0; f < n; ++f)
    pelvis[f] = detail::midPoint(body, f, detail::capsulesOf(body, "torso")).z() - floor;
  std::vector<float> sorted = pelvis;
  std::nth_element(sorted.begin(), sorted.begin() + static_cast<std::ptrdiff_t>(n / 2),
                   sorted.end());
  const float standing = 0.7f * sorted[n / 2];
  const float min_cos = std::cos(params.punch_angle);
  const auto window = std::max<std::size_t>(
      1, static_cast<std::size_t>(std::lround(params.punch_window / body.frame_time)));
  for (const char* side : {"left", "right"}) {
    const std::string hand_name = std::string(side) + " hand";
    const auto hand = detail::capsulesOf(body, hand_name);
    const auto upper = detail::capsulesOf(body, std::string(side) + " upper arm");
    const auto fore = detail::capsulesOf(body, std::string(side) + " forearm");
    float arm = 0.f;
    for (const auto* part : {&upper, &fore, &hand}) {
      float longest = 0.f; // a hand of several capsules: its longest
      for (std::size_t c : *part)
        longest = std::max(longest, (body.frames[0][c].b - body.frames[0][c].a).norm());
      arm += longest;
    }
    std::vector<float> reach(n);
    for (std::size_t f = 0; f < n; ++f) {
      const Eigen::Vector3f shoulder = body.frames[f][upper.front()].a;
      reach[f] = horizontal(fist(body, f, hand, shoulder) - shoulder);
    }
    for (std::size_t f = 0; f < n; ++f) {
      if (reach[f] < params.punch_reach * arm)
        continue;
      const std::size_t lo = f >= window ? f - window : 0, hi = std::min(n - 1, f + window);
      bool peak = true; // the farthest in its window, the first of equals
      for (std::size_t g = lo; g <= hi && peak; ++g)
        peak = reach[g] < reach[f] || (reach[g] == reach[f] && g >= f);
      if (!peak || pelvis[f] < standing)
        continue;
      const Eigen::Vector3f shoulder = body.frames[f][upper.front()].a;
      Eigen::Vector3f thrown = fist(body, f, hand, shoulder) - shoulder,
                      facing = body.rotations[f][0] * rest_forward;
      thrown.z() = 0.f;
      facing.z() = 0.f;
      if (thrown.normalized().dot(facing.normalized()) >= min_cos)
        out.push_back({hand_name, f});
    }
  }
  return out;
}

} // namespace

ContactScene punchingBagScene(const Motion& motion, const PoseParameters& pose,
                              const BodyModel& body_model, const ContactSceneParameters& params) {
  const PosedBody body = detail::poseBody(motion, pose, body_model);
  const std::size_t n = body.frames.size();
  const float floor = detail::floorHeight(body);
  std::vector<Punch> all =
      punches(body, body_model.parameters().forward.normalized(), floor, params);
  if (all.empty())
    throw std::runtime_error("no punch: no fist reaches " + std::to_string(params.punch_reach) +
                             " of the arm's length from its shoulder");
  std::sort(all.begin(), all.end(),
            [](const Punch& a, const Punch& b) { return a.frame < b.frame; });

  // At each punch the bag's surface is at the fist's front: its axis one bag radius and the
  // fist's beyond the fist, the way the punch was thrown.
  float bottom = std::numeric_limits<float>::infinity(), top = -bottom;
  std::vector<Eigen::Vector3f> centre;
  for (const Punch& p : all) {
    const auto hand = detail::capsulesOf(body, p.hand);
    const auto upper = detail::capsulesOf(body, p.hand.substr(0, p.hand.find(' ')) + " upper arm");
    const Eigen::Vector3f shoulder = body.frames[p.frame][upper.front()].a;
    const Eigen::Vector3f at = fist(body, p.frame, hand, shoulder);
    Eigen::Vector3f thrown = at - shoulder;
    thrown.z() = 0.f;
    float radius = 0.f;
    for (std::size_t c : hand)
      radius = std::max(radius, body.frames[p.frame][c].radius);
    Eigen::Vector3f c = at + thrown.normalized() * (radius + params.bag_radius);
    c.z() = 0.f;
    centre.push_back(c);
    bottom = std::min(bottom, at.z());
    top = std::max(top, at.z());
  }
  bottom = std::max(floor + 0.2f, bottom - params.bag_margin);
  top = std::min(floor + params.rope_top - 0.2f, top + params.bag_margin);
  const std::vector<Rod> parts = {
      {Eigen::Vector3f(0.f, 0.f, bottom), Eigen::Vector3f(0.f, 0.f, top), params.bag_radius},
      {Eigen::Vector3f(0.f, 0.f, top), Eigen::Vector3f(0.f, 0.f, floor + params.rope_top),
       params.rope_radius}};

  // The bag swings from one punch's place to the next (straight, at most bag_speed), still
  // before the first and after the last. A punch is kept, in time order, if the swing to it is
  // not faster than that and takes the bag through the body at no more than
  // max_penetrated_share of the frames from the last punch kept.
  std::vector<std::size_t> kept;
  const auto track = [&](const std::vector<std::size_t>& keys) {
    detail::Offsets out(n, centre[keys.front()]);
    for (std::size_t k = 0; k + 1 < keys.size(); ++k) {
      const std::size_t f0 = all[keys[k]].frame, f1 = all[keys[k + 1]].frame;
      for (std::size_t f = f0; f <= f1; ++f)
        out[f] = centre[keys[k]] + (centre[keys[k + 1]] - centre[keys[k]]) *
                                       (static_cast<float>(f - f0) / static_cast<float>(f1 - f0));
    }
    for (std::size_t f = all[keys.back()].frame; f < n; ++f)
      out[f] = centre[keys.back()];
    return out;
  };
  for (std::size_t i = 0; i < all.size(); ++i) {
    const std::size_t from = kept.empty() ? 0 : all[kept.back()].frame;
    if (!kept.empty()) {
      if (all[i].frame == from)
        continue;
      const double seconds = (all[i].frame - from) * body.frame_time;
      if ((centre[i] - centre[kept.back()]).norm() > params.bag_speed * seconds)
        continue;
    }
    std::vector<std::size_t> trial = kept;
    trial.push_back(i);
    const std::size_t deep =
        detail::penetratedFrames(body, parts, params.penetration, track(trial), from, n - 1);
    if (static_cast<float>(deep) <= params.max_penetrated_share * static_cast<float>(n - from))
      kept = trial;
  }
  if (kept.empty())
    throw std::runtime_error(
        "no place for the bag meets a punch without the body going through it");

  ContactScene scene;
  scene.label = "punch";
  GeneratedObject bag;
  bag.name = "bag";
  bag.mesh = detail::rodsMesh(parts);
  bag.placement = GeneratedObject::Placement::Track;
  const detail::Offsets offsets = track(kept);
  for (const Eigen::Vector3f& o : offsets)
    bag.track.push_back(Eigen::Isometry3f(Eigen::Translation3f(o)));
  scene.objects.push_back(bag);
  for (std::size_t i : kept)
    scene.contacts.push_back({0, all[i].hand, all[i].frame >= 2 ? all[i].frame - 2 : 0,
                              std::min(n - 1, all[i].frame + 2), 0.f});
  detail::measureScene(body, {parts}, params, scene, {offsets});
  return scene;
}

} // namespace ibs
} // namespace pcl
