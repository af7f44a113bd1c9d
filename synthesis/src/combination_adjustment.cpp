#include <pcl/conversions.h>
#include <pcl/ibs/registration/similarity_scale.h>
#include <pcl/ibs/synthesis/combination_adjustment.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

namespace pcl {
namespace ibs {
namespace {

Eigen::Matrix4f shiftedBy(const Eigen::Matrix4f& placement, const Eigen::Vector3f& shift) {
  Eigen::Matrix4f out = placement;
  out.topRightCorner<3, 1>() += shift;
  return out;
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
    const Penetration p = mutualPenetration(
        placed[hung].candidate->solid(params), shiftedBy(start, t * u),
        placed[holder].candidate->solid(params), placed[holder].placement, contact, params.threads);
    return p.depth <= contact;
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

} // namespace ibs
} // namespace pcl
