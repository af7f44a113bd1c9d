#include <pcl/conversions.h>
#include <pcl/ibs/registration/similarity_scale.h>
#include <pcl/ibs/synthesis/combination_adjustment.h>
#include <pcl/ibs/synthesis/support_contact.h>
#include <pcl/ibs/synthesis/upright_box.h>
#include <pcl/kdtree/kdtree_flann.h>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

namespace pcl {
namespace ibs {
namespace {

/** DF-ICP iterations of each hanging start: the held region is small, a start a peg's
 * width from its place converges in a few. */
constexpr int kHangIterations = 30;

Eigen::Matrix4f shiftedBy(const Eigen::Matrix4f& placement, const Eigen::Vector3f& shift) {
  Eigen::Matrix4f out = placement;
  out.topRightCorner<3, 1>() += shift;
  return out;
}

/** What of `placed[support]` an object can rest on: its dense samples (own frame) on faces
 * within acos(params.level_facing_cos) of level at its placement (all with 0). A desk's top's
 * edge and its legs' sides are at the top's height too, and widened the hull the centre of
 * mass was tested against past the top's own outline. */
pcl::PointCloud<pcl::PointXYZ> levelSamples(PlacedCandidate& support, const Eigen::Vector3f& up,
                                            const SynthesisParameters& params) {
  const CandidateSolid& solid = support.candidate->denseSolid(params);
  if (!(params.level_facing_cos > 0.f))
    return solid.samples;
  // Normals turn with the placement's rotation (a similarity: its scale divided out).
  const Eigen::Vector3f own_up =
      (support.placement.topLeftCorner<3, 3>().transpose() * up).normalized();
  pcl::PointCloud<pcl::PointXYZ> level;
  for (std::size_t i = 0; i < solid.samples.size(); ++i)
    if (std::abs(solid.normals[i].dot(own_up)) >= params.level_facing_cos)
      level.push_back(solid.samples[i]);
  return level;
}

/** restsStably on `level` (levelSamples of the support) with the synthesis's band. */
bool stableOn(const PlacedCandidate& object, const Eigen::Matrix4f& placement,
              const pcl::PointCloud<pcl::PointXYZ>& level, const PlacedCandidate& support,
              const Eigen::Vector3f& up, const SynthesisParameters& params) {
  const float band = params.stability_band > 0.f ? params.stability_band : params.rest_tolerance;
  return restsStably(object.candidate->solid(params).samples, placement, level, support.placement,
                     up, params.footprint_cell, band);
}

} // namespace

double distanceErrorAt(const PlacedCandidate& placed, const SynthesisParameters& params) {
  const CandidateSolid& solid = placed.candidate->solid(params);
  const Eigen::Matrix4f to_candidate = placed.placement.inverse() * placed.ibs_motion;
  const float scale = similarityScale(placed.placement);
  double error = 0.0;
  const auto& points = *placed.object->feature_points;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const Eigen::Vector3f q = (to_candidate * points[i].getVector3fMap().homogeneous()).head<3>();
    error += std::abs(solid.surface->nearest(q).distance * scale - placed.object->distances[i]);
  }
  return error;
}

Penetration penetrationWithOthers(std::vector<PlacedCandidate>& placed, std::size_t i,
                                  float contact, const SynthesisParameters& params) {
  Penetration worst;
  for (std::size_t j = 0; j < placed.size(); ++j) {
    if (j == i)
      continue;
    const Penetration p = mutualPenetration(placed[i].candidate->solid(params), placed[i].placement,
                                            placed[j].candidate->solid(params), placed[j].placement,
                                            contact, params.threads);
    worst.depth = std::max(worst.depth, p.depth);
    worst.fraction = std::max(worst.fraction, p.fraction);
  }
  return worst;
}

bool clearPenetration(std::vector<PlacedCandidate>& placed, std::size_t mover, float depth,
                      const Eigen::Vector3f& up, float contact, float depth_tolerance,
                      const SynthesisParameters& params) {
  const float limit = params.max_clearing_shift * placed[mover].candidate->diagonal() *
                      similarityScale(placed[mover].placement);
  const Eigen::Vector3f e1 = up.unitOrthogonal(), e2 = up.cross(e1);
  const Eigen::Matrix4f start = placed[mover].placement;
  constexpr int kDirections = 16;
  // Shifts across up, and along it for an object that stands on nothing (a bag on a peg hung a
  // centimetre too low or too high: its handle through the peg, or the peg through its body).
  std::vector<Eigen::Vector3f> directions;
  for (int k = 0; k < kDirections; ++k) {
    const double angle = 2.0 * M_PI * k / kDirections;
    directions.push_back(static_cast<float>(std::cos(angle)) * e1 +
                         static_cast<float>(std::sin(angle)) * e2);
  }
  const ExampleObject& object = *placed[mover].object;
  const bool standing = (params.stand_on_floor && object.on_floor) ||
                        (params.rest_on_support && object.rests_on >= 0);
  // An object resting on a support stays resting stably on it (slide_keeps_resting).
  const bool keep_resting = params.slide_keeps_resting && params.rest_on_support &&
                            params.max_support_slide > 0.f && object.rests_on >= 0 &&
                            static_cast<std::size_t>(object.rests_on) < placed.size();
  pcl::PointCloud<pcl::PointXYZ> level;
  if (keep_resting)
    level = levelSamples(placed[object.rests_on], up.normalized(), params);
  if (!standing) {
    directions.push_back(up.normalized());
    directions.push_back(-up.normalized());
  }
  for (const float factor : {1.f, 1.5f, 2.f, 3.f}) {
    const float length = factor * depth;
    if (length > limit)
      break;
    // Of the shifts of this length that clear it, the one that keeps the example's distances
    // best.
    double best_error = std::numeric_limits<double>::infinity();
    Eigen::Matrix4f best = start;
    for (const Eigen::Vector3f& direction : directions) {
      placed[mover].placement = shiftedBy(start, length * direction);
      const Penetration p = penetrationWithOthers(placed, mover, contact, params);
      if (p.depth > depth_tolerance || p.fraction > params.penetration_fraction)
        continue;
      if (keep_resting && !stableOn(placed[mover], placed[mover].placement, level,
                                    placed[object.rests_on], up.normalized(), params))
        continue;
      const double error = distanceErrorAt(placed[mover], params);
      if (error < best_error) {
        best_error = error;
        best = placed[mover].placement;
      }
    }
    if (std::isfinite(best_error)) {
      placed[mover].placement = best;
      return true;
    }
  }
  placed[mover].placement = start;
  return false;
}

bool restOnSupport(std::vector<PlacedCandidate>& placed, std::size_t object, std::size_t support,
                   const Eigen::Vector3f& up, const SynthesisParameters& params, float& lift,
                   float& slide) {
  const Eigen::Vector3f u = up.normalized();
  const auto& samples = placed[object].candidate->solid(params).samples;
  const auto& under_samples = placed[support].candidate->solid(params).samples;
  const Eigen::Matrix4f start = placed[object].placement;
  const Eigen::Matrix4f& held = placed[support].placement;
  const pcl::PointCloud<pcl::PointXYZ> level = params.max_support_slide > 0.f
                                                   ? levelSamples(placed[support], u, params)
                                                   : pcl::PointCloud<pcl::PointXYZ>();
  // Shifted by `shift` across up and lowered or lifted onto the support's surface under it;
  // `stable`: it rests stably there.
  const auto restedAt = [&](const Eigen::Vector3f& shift, bool& stable) {
    Eigen::Matrix4f p = shiftedBy(start, shift);
    stable = false;
    const float under =
        supportHeightUnder(samples, p, under_samples, held, u, params.footprint_cell);
    if (!std::isfinite(under))
      return p;
    p.topRightCorner<3, 1>() += (under - lowestSample(samples, p, u)) * u;
    // The dense samples: a desk's 3,000 are 2-3 cm apart, as wide as a lamp's base.
    stable = params.max_support_slide <= 0.f ||
             stableOn(placed[object], p, level, placed[support], u, params);
    return p;
  };
  const auto finish = [&](const Eigen::Matrix4f& p) {
    const Eigen::Vector3f d = p.topRightCorner<3, 1>() - start.topRightCorner<3, 1>();
    lift = u.dot(d);
    slide = (d - lift * u).norm();
    placed[object].placement = p;
    return true;
  };
  bool stable = false;
  const Eigen::Matrix4f here = restedAt(Eigen::Vector3f::Zero(), stable);
  if (stable)
    return finish(here);
  const float limit =
      params.max_support_slide * placed[support].candidate->diagonal() * similarityScale(held);
  if (!(limit > 0.f))
    return false;
  constexpr int kDirections = 16, kSteps = 32;
  const Eigen::Vector3f e1 = u.unitOrthogonal(), e2 = u.cross(e1);
  for (int step = 1; step <= kSteps; ++step) {
    const float length = limit * static_cast<float>(step) / kSteps;
    double best_error = std::numeric_limits<double>::infinity();
    Eigen::Matrix4f best = start;
    for (int k = 0; k < kDirections; ++k) {
      const double angle = 2.0 * M_PI * k / kDirections;
      const Eigen::Vector3f direction =
          static_cast<float>(std::cos(angle)) * e1 + static_cast<float>(std::sin(angle)) * e2;
      placed[object].placement = restedAt(length * direction, stable);
      if (!stable)
        continue;
      const double error = distanceErrorAt(placed[object], params);
      if (error < best_error) {
        best_error = error;
        best = placed[object].placement;
      }
    }
    placed[object].placement = start;
    if (std::isfinite(best_error))
      return finish(best);
  }
  return false;
}

pcl::PointCloud<pcl::PointXYZ>::Ptr heldRegion(const pcl::PointCloud<pcl::PointXYZ>& hung,
                                               const pcl::PointCloud<pcl::PointXYZ>& holder,
                                               float reach) {
  auto held = std::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
  if (hung.empty() || !(reach > 0.f))
    return held;
  pcl::KdTreeFLANN<pcl::PointXYZ> tree;
  tree.setInputCloud(hung.makeShared());
  pcl::Indices index;
  std::vector<float> squared;
  for (const auto& p : holder)
    if (tree.radiusSearch(p, reach, index, squared, 1) > 0)
      held->push_back(p);
  return held;
}

bool hangOnHeldRegion(std::vector<PlacedCandidate>& placed, std::size_t hung, std::size_t holder,
                      const pcl::PointCloud<pcl::PointXYZ>::ConstPtr& held,
                      const Eigen::Vector3f& up, float contact, float depth_tolerance,
                      const SynthesisParameters& params, float& error) {
  if (!held || held->size() < 3 || params.hang_starts <= 0 || placed[hung].object->samples.empty())
    return false;
  const Eigen::Vector3f u = up.normalized();
  const PlacedCandidate& rack = placed[holder];
  const auto& samples = placed[hung].candidate->solid(params).samples;
  // Hung upright (it hangs from its handle), turned about its centre.
  const Eigen::Matrix4f start =
      stoodUpright(placed[hung].placement, placed[hung].candidate->up(), samples, u);
  // Where it is held, carried from the example's object to this one by their upright boxes
  // (the same place on the box, along its longer and its shorter side, at the same share of
  // its height): its fit to the IBS places it only roughly (generated bags, seed 16: 0.33 of
  // d_original off, tilted 15 degrees, the example's peg through the new bag's body). Both
  // ways along the longer side (its front and back look alike).
  const UprightBox from = uprightBox(placed[hung].object->samples, Eigen::Matrix4f::Identity(), u);
  const UprightBox to = uprightBox(samples, start, u);
  // At most kHeldPoints of it, evenly through it: each start's DF-ICP queries the exact
  // distance of every point per iteration (a few hundred starts a combination).
  constexpr std::size_t kHeldPoints = 64;
  const std::size_t stride = (held->size() + kHeldPoints - 1) / kHeldPoints;
  std::vector<pcl::PointCloud<pcl::PointXYZ>::Ptr> variants;
  for (const float side : {1.f, -1.f}) {
    variants.push_back(std::make_shared<pcl::PointCloud<pcl::PointXYZ>>());
    for (std::size_t i = 0; i < held->size(); i += stride) {
      pcl::PointXYZ p;
      p.getVector3fMap() = carriedBetween(from, to, (*held)[i].getVector3fMap(), side);
      variants.back()->push_back(p);
    }
  }
  // The held region fitted onto the holder's surface: every original distance 0, turning about
  // the holder's up only (the hung object stays upright), no scale.
  auto& icp = rack.candidate->icp();
  const int iterations = icp.getMaximumIterations();
  icp.setMaximumIterations(kHangIterations);
  icp.setEstimateScale(false);
  icp.setRotationAxis(rack.candidate->up());
  icp.setKeepHeight(false);
  // Starts: turned about the holder's vertical centre line, at heights within hang_search of
  // its height (a new holder's pegs are higher or lower than the example's).
  const auto& rack_samples = rack.candidate->solid(params).samples;
  const UprightBox rack_box = uprightBox(rack_samples, rack.placement, u);
  const float range = params.hang_search * 2.f * rack_box.half.z();
  const float rack_scale = similarityScale(rack.placement);
  double best_error = std::numeric_limits<double>::infinity();
  Eigen::Matrix4f best = Eigen::Matrix4f::Identity();
  bool best_within = false;
  float best_out = 0.f;
  pcl::PointCloud<pcl::PointXYZ> aligned;
  constexpr int kHeights = 2; // each way: 5 heights
  for (const auto& points : variants) {
    icp.setInputSource(points);
    icp.setOriginalDistances(std::vector<float>(points->size(), 0.f));
    for (int h = -kHeights; h <= kHeights; ++h)
      for (int k = 0; k < params.hang_starts; ++k) {
        const Eigen::Affine3f move =
            Eigen::Translation3f(range * h / kHeights * u) * Eigen::Translation3f(rack_box.centre) *
            Eigen::AngleAxisf(2.f * static_cast<float>(M_PI) * k / params.hang_starts, u) *
            Eigen::Translation3f(-rack_box.centre);
        icp.align(aligned, rack.placement.inverse() * move.matrix());
        if (!icp.hasConverged())
          continue;
        const Eigen::Matrix4f motion = rack.placement * icp.getFinalTransformation();
        const double e = icp.getDistanceFieldError() * rack_scale / points->size();
        if (std::abs(similarityScale(motion) - 1.f) > 1e-3f ||
            (!best_within && !(e < best_error)) || (best_within && e > depth_tolerance))
          continue;
        const Penetration p = mutualPenetration(placed[hung].candidate->solid(params),
                                                motion * start, rack.candidate->solid(params),
                                                rack.placement, contact, params.threads);
        if (p.depth > depth_tolerance || p.fraction > params.penetration_fraction)
          continue;
        // Of the fits within the depth tolerance, the one hanging farthest out from the holder's
        // centre line (a peg holds it along its length; near the post, the post is in the
        // handle's way); else the closest fit.
        const Eigen::Vector3f c = uprightBox(samples, motion * start, u).centre - rack_box.centre;
        const float out = (c - u.dot(c) * u).norm();
        const bool within = e <= depth_tolerance;
        if (within && best_within && out <= best_out)
          continue;
        if (!within && best_within)
          continue;
        best_within = within;
        best_out = out;
        best_error = e;
        best = motion;
      }
  }
  icp.setRotationAxis(Eigen::Vector3f::Zero());
  icp.setMaximumIterations(iterations);
  if (!std::isfinite(best_error))
    return false;
  placed[hung].ibs_motion =
      best * start * placed[hung].placement.inverse() * placed[hung].ibs_motion;
  placed[hung].placement = best * start;
  error = static_cast<float>(best_error);
  return true;
}

bool hangOnHolder(std::vector<PlacedCandidate>& placed, std::size_t hung, std::size_t holder,
                  const Eigen::Vector3f& up, float contact, const SynthesisParameters& params,
                  float& shift) {
  const Eigen::Vector3f u = up.normalized();
  const Eigen::Matrix4f start = placed[hung].placement;
  const auto& samples = placed[hung].candidate->solid(params).samples;
  float low = std::numeric_limits<float>::infinity(), high = -low;
  for (const auto& s : samples) {
    const float h = u.dot((start * s.getVector3fMap().homogeneous()).head<3>());
    low = std::min(low, h);
    high = std::max(high, h);
  }
  const float range = params.hang_search * (high - low);
  if (!(range > 0.f) || !(contact > 0.f))
    return false;
  const float step = std::max(contact, range / 16.f);
  const int steps = static_cast<int>(std::ceil(range / step));
  const auto isFree = [&](float t) {
    return clearOf(placed[hung].candidate->solid(params), shiftedBy(start, t * u),
                   placed[holder].candidate->solid(params), placed[holder].placement, contact);
  };
  std::map<int, bool> free; // by step, tried outward from the fit's height
  const auto freeAt = [&](int k) {
    const auto it = free.find(k);
    return it != free.end() ? it->second : (free[k] = isFree(k * step));
  };
  // Held heights: free here, not a step lower; the nearest to where the fit put it.
  float best = std::numeric_limits<float>::infinity();
  for (int d = 0; d <= steps && !std::isfinite(best); ++d)
    for (const int k : {-d, d}) {
      if (k <= -steps || !freeAt(k) || freeAt(k - 1))
        continue;
      float lo = (k - 1) * step, hi = k * step; // lo penetrates, hi is free
      while (hi - lo > 0.25f * contact) {
        const float mid = 0.5f * (lo + hi);
        (isFree(mid) ? hi : lo) = mid;
      }
      if (std::abs(hi) < std::abs(best))
        best = hi;
    }
  if (!std::isfinite(best))
    return false;
  placed[hung].placement = shiftedBy(start, best * u);
  shift = best;
  return true;
}

bool settleOnHolder(std::vector<PlacedCandidate>& placed, std::size_t hung, std::size_t holder,
                    const Eigen::Vector3f& up, float contact, float max_lift,
                    const SynthesisParameters& params, float& lift) {
  const Eigen::Vector3f u = up.normalized();
  const Eigen::Matrix4f start = placed[hung].placement;
  const CandidateSolid& a = placed[hung].candidate->denseSolid(params);
  const CandidateSolid& b = placed[holder].candidate->denseSolid(params);
  const auto isFree = [&](float t) {
    return clearOf(a, shiftedBy(start, t * u), b, placed[holder].placement, contact);
  };
  lift = 0.f;
  if (isFree(0.f))
    return true;
  if (!(max_lift > 0.f) || !(contact > 0.f) || !isFree(max_lift))
    return false;
  float lo = 0.f, hi = max_lift; // lo sunk, hi clear
  while (hi - lo > 0.25f * contact) {
    const float mid = 0.5f * (lo + hi);
    (isFree(mid) ? hi : lo) = mid;
  }
  placed[hung].placement = shiftedBy(start, hi * u);
  lift = hi;
  return true;
}

} // namespace ibs
} // namespace pcl
