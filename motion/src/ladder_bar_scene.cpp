// A ladder and a bar around a climbing clip (CMU 01_03: up a ladder, down, then hanging on a
// bar): each placed from the rests of the hands and feet (contact_geometry.h), where the motion
// says the props were. A rung goes under a resting foot (its top at the sole); a rail goes into
// the hands that rest while a foot is on the ladder; the bar goes into
// the hands that rest above the shoulders while the feet are off the ladder, between two posts.
#include "contact_geometry.h"

#include <algorithm>
#include <map>
#include <stdexcept>

namespace pcl {
namespace ibs {
namespace {

using detail::PosedBody;
using detail::Rod;

/** A hand or foot at rest on a prop: the frames and where the prop's axis then is. */
struct Hold {
  std::string effector;
  detail::Rest rest;
  Eigen::Vector3f centre;
};

/** Where the axis of a rod of radius \a radius held by a hand lies: beside the palm, touching
 * the hand's capsules, at each frame of the rest (the median over them). */
Eigen::Vector3f heldAxis(const PosedBody& body, const std::vector<std::size_t>& hand,
                         const detail::Rest& rest, float radius,
                         const ContactSceneParameters& params) {
  std::size_t widest = hand.front();
  for (std::size_t c : hand)
    if (body.frames[0][c].radius > body.frames[0][widest].radius)
      widest = c;
  const float reach = body.frames[0][widest].radius + radius;
  std::vector<Eigen::Vector3f> centres;
  for (std::size_t f = rest.first; f <= rest.last; ++f) {
    const Eigen::Vector3f palm = (body.rotations[f][body.joint[widest]] * params.palm).normalized();
    centres.push_back(detail::midPoint(body, f, hand) + reach * palm);
  }
  return detail::median(centres);
}

/** The mean of the frames' values of \a f over a rest. */
template <typename F>
float meanOver(const detail::Rest& rest, F f) {
  double sum = 0.0;
  for (std::size_t k = rest.first; k <= rest.last; ++k)
    sum += f(k);
  return static_cast<float>(sum / static_cast<double>(rest.last - rest.first + 1));
}

} // namespace

ContactScene ladderAndBarScene(const Motion& motion, const PoseParameters& pose,
                               const BodyModel& body_model, const ContactSceneParameters& params) {
  const PosedBody body = detail::poseBody(motion, pose, body_model);
  const std::size_t n = body.frames.size();
  const float floor = detail::floorHeight(body);
  const Eigen::Vector3f up = Eigen::Vector3f::UnitZ();

  // Feet resting above the floor stand on rungs.
  std::vector<Hold> ladder, bar;
  std::vector<bool> on_ladder(n, false);
  for (const char* foot : {"left foot", "right foot"}) {
    const auto capsules = detail::capsulesOf(body, foot);
    std::vector<Eigen::Vector3f> sole(n);
    for (std::size_t f = 0; f < n; ++f)
      sole[f] = detail::lowestPoint(body, f, capsules);
    for (const detail::Rest& r : detail::rests(sole, body.frame_time, params)) {
      std::vector<Eigen::Vector3f> points(sole.begin() + static_cast<std::ptrdiff_t>(r.first),
                                          sole.begin() + static_cast<std::ptrdiff_t>(r.last) + 1);
      Eigen::Vector3f at = detail::median(points);
      if (at.z() < floor + params.floor_clearance)
        continue;
      // The rung's top at the sole's low fifth, not its median: a foot rests on it, and a sole
      // lower than the rung's top is a foot inside it.
      std::vector<float> heights;
      for (const Eigen::Vector3f& p : points)
        heights.push_back(p.z());
      auto low = heights.begin() + static_cast<std::ptrdiff_t>(heights.size() / 5);
      std::nth_element(heights.begin(), low, heights.end());
      at.z() = *low;
      ladder.push_back({foot, r, at - up * params.rung_radius});
      for (std::size_t f = r.first; f <= r.last; ++f)
        on_ladder[f] = true;
    }
  }
  if (ladder.empty())
    throw std::runtime_error("no foot rests above the floor: nothing to climb");

  // Hands resting while a foot is on the ladder hold a rung; above the shoulder otherwise, the
  // bar.
  for (const char* side : {"left", "right"}) {
    const std::string hand_name = std::string(side) + " hand";
    const auto hand = detail::capsulesOf(body, hand_name);
    const auto upper_arm = detail::capsulesOf(body, std::string(side) + " upper arm");
    std::vector<Eigen::Vector3f> grip(n);
    for (std::size_t f = 0; f < n; ++f)
      grip[f] = detail::midPoint(body, f, hand);
    for (const detail::Rest& r : detail::rests(grip, body.frame_time, params)) {
      const float climbing = meanOver(r, [&](std::size_t f) { return on_ladder[f] ? 1.f : 0.f; });
      const float above = meanOver(
          r, [&](std::size_t f) { return grip[f].z() - body.frames[f][upper_arm.front()].a.z(); });
      if (climbing >= 0.5f)
        ladder.push_back({hand_name, r, heldAxis(body, hand, r, params.rail_radius, params)});
      else if (above > 0.f)
        bar.push_back({hand_name, r, heldAxis(body, hand, r, params.bar_radius, params)});
    }
  }
  if (bar.empty())
    throw std::runtime_error("no hand rests above its shoulder off the ladder: no bar to hang on");

  // The ladder faces the climber: its rungs run across the way the body faces on it.
  const Eigen::Vector3f rest_forward = body_model.parameters().forward.normalized();
  Eigen::Vector3f forward = Eigen::Vector3f::Zero();
  for (const Hold& h : ladder)
    for (std::size_t f = h.rest.first; f <= h.rest.last; ++f)
      forward += body.rotations[f][0] * rest_forward;
  forward.z() = 0.f;
  if (forward.norm() < 1e-6f)
    throw std::runtime_error("the climber faces straight up or down: no way to turn a ladder");
  forward.normalize();
  const Eigen::Vector3f across = up.cross(forward);

  // Rungs: the feet's holds at about one height share one, at their mean place in the
  // (forward, up) plane. The hands hold the rails (a rung at a hand would cross the body's way
  // up: the climber's shins pass where the hands were).
  std::vector<Hold> feet, hands;
  for (const Hold& h : ladder)
    (h.effector.find("foot") != std::string::npos ? feet : hands).push_back(h);
  std::sort(feet.begin(), feet.end(),
            [](const Hold& a, const Hold& b) { return a.centre.z() < b.centre.z(); });
  std::vector<std::vector<std::size_t>> rungs;
  for (std::size_t i = 0; i < feet.size(); ++i)
    if (rungs.empty() ||
        feet[i].centre.z() - feet[rungs.back().back()].centre.z() > params.rung_merge)
      rungs.push_back({i});
    else
      rungs.back().push_back(i);
  std::vector<Eigen::Vector2f> plane; // (forward, up) of each rung's axis and each hand hold
  for (const auto& rung : rungs) {
    Eigen::Vector2f mean = Eigen::Vector2f::Zero();
    for (std::size_t i : rung)
      mean += Eigen::Vector2f(feet[i].centre.dot(forward), feet[i].centre.z());
    plane.push_back(mean / static_cast<float>(rung.size()));
  }
  const std::size_t rung_count = plane.size();
  for (const Hold& h : hands)
    plane.emplace_back(h.centre.dot(forward), h.centre.z());
  // The rails' line forward = s0 + k up: least squares through the rungs and the hands' holds.
  Eigen::Vector2f m = Eigen::Vector2f::Zero();
  for (const auto& p : plane)
    m += p;
  m /= static_cast<float>(plane.size());
  float sxy = 0.f, syy = 0.f;
  for (const auto& p : plane) {
    sxy += (p.x() - m.x()) * (p.y() - m.y());
    syy += (p.y() - m.y()) * (p.y() - m.y());
  }
  const float k = syy > 1e-4f ? sxy / syy : 0.f, s0 = m.x() - k * m.y();
  // Each rail across where its hand held it; without such holds, beyond the feet's.
  float feet_lo = std::numeric_limits<float>::infinity(), feet_hi = -feet_lo;
  for (const Hold& h : feet) {
    feet_lo = std::min(feet_lo, h.centre.dot(across));
    feet_hi = std::max(feet_hi, h.centre.dot(across));
  }
  const auto railAcross = [&](const char* hand, float fallback) {
    float sum = 0.f;
    int count = 0;
    for (const Hold& h : hands)
      if (h.effector == hand) {
        sum += h.centre.dot(across);
        ++count;
      }
    return count > 0 ? sum / static_cast<float>(count) : fallback;
  };
  // across = up x forward points to the climber's left.
  const float left = railAcross("left hand", feet_hi + params.side_margin),
              right = railAcross("right hand", feet_lo - params.side_margin);
  float top = -std::numeric_limits<float>::infinity();
  for (const auto& p : plane)
    top = std::max(top, p.y() + 0.1f);
  const auto onRail = [&](float height, float side) {
    return forward * (s0 + k * height) + up * height + across * side;
  };
  const auto touches = [&](const std::vector<Hold>& holds, const std::string& hand) {
    std::vector<detail::Touch> out;
    for (const Hold& h : holds)
      if (hand.empty() || h.effector == hand)
        out.push_back({detail::capsulesOf(body, h.effector), h.rest.first, h.rest.last});
    return out;
  };
  std::vector<Rod> rails;
  for (const auto& [side, hand] :
       {std::make_pair(left, "left hand"), std::make_pair(right, "right hand")})
    rails.push_back(detail::placeRod(body,
                                     {onRail(floor, side), onRail(top, side), params.rail_radius},
                                     across, forward, touches(hands, hand), params));
  // The rungs run between the rails (their across positions after the placement).
  std::vector<Rod> ladder_parts;
  for (std::size_t r = 0; r < rung_count; ++r) {
    const Eigen::Vector3f c = forward * plane[r].x() + up * plane[r].y();
    ladder_parts.push_back({c + across * rails[1].a.dot(across),
                            c + across * rails[0].a.dot(across), params.rung_radius});
  }
  ladder_parts.insert(ladder_parts.end(), rails.begin(), rails.end());

  // The bar through the hands' mean hold, along the line from the left hand's to the right's.
  Eigen::Vector3f centre = Eigen::Vector3f::Zero();
  std::map<std::string, std::pair<Eigen::Vector3f, int>> per_hand;
  for (const Hold& h : bar) {
    centre += h.centre;
    auto& [sum, count] = per_hand.try_emplace(h.effector, Eigen::Vector3f::Zero(), 0).first->second;
    sum += h.centre;
    ++count;
  }
  centre /= static_cast<float>(bar.size());
  Eigen::Vector3f along = across;
  if (per_hand.size() == 2) {
    const auto mean = [&](const std::string& name) {
      return Eigen::Vector3f(per_hand[name].first / static_cast<float>(per_hand[name].second));
    };
    Eigen::Vector3f d = mean("right hand") - mean("left hand");
    d.z() = 0.f;
    if (d.norm() > 0.05f)
      along = d.normalized();
  }
  float half = 0.f;
  for (const Hold& h : bar)
    half = std::max(half, std::abs((h.centre - centre).dot(along)));
  half += params.side_margin;
  const Rod held =
      detail::placeRod(body, {centre - along * half, centre + along * half, params.bar_radius},
                       up.cross(along), up, touches(bar, ""), params);
  centre = 0.5f * (held.a + held.b);
  std::vector<Rod> bar_parts = {held};
  // A post at each end, moved out along the bar (up to 0.5 m) while the body walks through it.
  const auto allowed = static_cast<std::size_t>(0.01 * static_cast<double>(n));
  for (float sign : {-1.f, 1.f}) {
    Rod post;
    for (float out = half + params.post_radius; out <= half + 0.5f; out += 0.05f) {
      const Eigen::Vector3f end = centre + along * (sign * out);
      post = {Eigen::Vector3f(end.x(), end.y(), floor), end + up * params.bar_radius,
              params.post_radius};
      if (detail::penetratedFrames(body, {post}, params.penetration) <= allowed)
        break;
    }
    bar_parts.push_back(post);
    // The bar reaches its post.
    (sign < 0.f ? bar_parts[0].a : bar_parts[0].b) =
        Eigen::Vector3f(post.a.x(), post.a.y(), bar_parts[0].a.z());
  }

  ContactScene scene;
  scene.label = "climb_hang";
  for (const auto& [name, parts] :
       {std::make_pair("ladder", &ladder_parts), std::make_pair("bar", &bar_parts)}) {
    GeneratedObject o;
    o.name = name;
    o.mesh = detail::rodsMesh(*parts);
    scene.objects.push_back(o);
  }
  for (const Hold& h : ladder)
    scene.contacts.push_back({0, h.effector, h.rest.first, h.rest.last, 0.f});
  for (const Hold& h : bar)
    scene.contacts.push_back({1, h.effector, h.rest.first, h.rest.last, 0.f});
  detail::measureScene(body, {ladder_parts, bar_parts}, params, scene);
  return scene;
}

} // namespace ibs
} // namespace pcl
