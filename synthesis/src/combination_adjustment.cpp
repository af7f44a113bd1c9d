#include <pcl/conversions.h>
#include <pcl/ibs/registration/similarity_scale.h>
#include <pcl/ibs/synthesis/combination_adjustment.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <limits>

namespace pcl {
namespace ibs {
namespace {

/** The candidate's vertices placed in the scene. */
std::vector<Eigen::Vector3f> placedVertices(const PlacedCandidate& p) {
  std::vector<Eigen::Vector3f> out;
  const auto& mesh = *p.candidate->mesh();
  if (mesh.cloud.data.empty())
    return out;
  pcl::PointCloud<pcl::PointXYZ> vertices;
  pcl::fromPCLPointCloud2(mesh.cloud, vertices);
  for (const auto& v : vertices)
    if (v.getVector3fMap().allFinite())
      out.push_back((p.placement * v.getVector3fMap().homogeneous()).head<3>());
  return out;
}

Eigen::Matrix4f shiftedBy(const Eigen::Matrix4f& placement, const Eigen::Vector3f& shift) {
  Eigen::Matrix4f out = placement;
  out.topRightCorner<3, 1>() += shift;
  return out;
}

} // namespace

double distanceErrorAt(const PlacedCandidate& placed, const SynthesisParameters& params) {
  const CandidateSolid& solid = placed.candidate->solid(params);
  const Eigen::Matrix4f to_candidate = placed.placement.inverse();
  const float scale = similarityScale(placed.placement);
  double error = 0.0;
  const auto& points = *placed.object->feature_points;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const Eigen::Vector3f q = (to_candidate * points[i].getVector3fMap().homogeneous()).head<3>();
    error += std::abs(solid.surface->nearest(q).distance * scale - placed.object->distances[i]);
  }
  return error;
}

float restOnSupport(PlacedCandidate& top, PlacedCandidate& support, const Eigen::Vector3f& up,
                    const SynthesisParameters& params) {
  const std::vector<Eigen::Vector3f> vertices = placedVertices(top);
  if (vertices.empty())
    return 0.f;
  float low = std::numeric_limits<float>::infinity(), high = -low;
  for (const auto& v : vertices) {
    low = std::min(low, up.dot(v));
    high = std::max(high, up.dot(v));
  }
  const Eigen::Vector3f e1 = up.unitOrthogonal(), e2 = up.cross(e1);
  Eigen::AlignedBox2f footprint;
  for (const auto& v : vertices)
    if (up.dot(v) <= low + params.floor_tolerance)
      footprint.extend(Eigen::Vector2f(e1.dot(v), e2.dot(v)));
  const float reach = 0.5f * (high - low);
  float surface = -std::numeric_limits<float>::infinity();
  for (const auto& s : support.candidate->solid(params).samples) {
    const Eigen::Vector3f p = (support.placement * s.getVector3fMap().homogeneous()).head<3>();
    const float h = up.dot(p);
    if (h >= low - reach && h <= low + reach &&
        footprint.contains(Eigen::Vector2f(e1.dot(p), e2.dot(p))))
      surface = std::max(surface, h);
  }
  if (!std::isfinite(surface))
    return 0.f;
  const float lift = surface - low;
  top.placement = shiftedBy(top.placement, lift * up);
  return lift;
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
  for (const float factor : {1.f, 1.5f, 2.f, 3.f}) {
    const float length = factor * depth;
    if (length > limit)
      break;
    // Of the shifts of this length that clear it, the one that keeps the example's distances
    // best.
    double best_error = std::numeric_limits<double>::infinity();
    Eigen::Matrix4f best;
    for (int k = 0; k < kDirections; ++k) {
      const double angle = 2.0 * M_PI * k / kDirections;
      placed[mover].placement =
          shiftedBy(start, length * (static_cast<float>(std::cos(angle)) * e1 +
                                     static_cast<float>(std::sin(angle)) * e2));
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

} // namespace ibs
} // namespace pcl
