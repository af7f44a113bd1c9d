#include <pcl/ibs/registration/similarity_scale.h>
#include <pcl/ibs/synthesis/held_part_hanging.h>
#include <pcl/ibs/synthesis/holder_part_room.h>
#include <pcl/ibs/synthesis/upright_box.h>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <limits>

namespace pcl {
namespace ibs {
namespace {

/** At most this many points of the held region: each start's DF-ICP queries the exact distance
 * of every point per iteration. */
constexpr std::size_t kHeldPoints = 64;
/** DF-ICP iterations per start: a start is up to a peg's length from its place. */
constexpr int kPartIterations = 50;
/** Heights each way of the holder's (5 in all), as hangOnHeldRegion starts. */
constexpr int kHeights = 2;
/** The best this many distinct parts are tried (a rack has 1-3 pegs): each try lets the object
 * down by hangOnHolder, up to a few dozen penetration tests. */
constexpr std::size_t kMaxParts = 4;

/** Angle of `v` to the plane across the unit `u` (radians). */
float elevation(const Eigen::Vector3f& v, const Eigen::Vector3f& u) {
  return std::asin(std::min(1.f, std::abs(u.dot(v.normalized()))));
}

Eigen::Vector3f across(const Eigen::Vector3f& v, const Eigen::Vector3f& u) {
  return v - u.dot(v) * u;
}

/** Mean distance of `points` moved by `motion` to the placed candidate's surface. */
double meanDistanceTo(const pcl::PointCloud<pcl::PointXYZ>& points, const Eigen::Matrix4f& motion,
                      const PlacedCandidate& to, const SynthesisParameters& params) {
  const CandidateSolid& solid = to.candidate->solid(params);
  const Eigen::Matrix4f into = to.placement.inverse() * motion;
  double sum = 0.0;
  for (const auto& p : points)
    sum += solid.surface->nearest((into * p.getVector3fMap().homogeneous()).head<3>()).distance;
  return sum * similarityScale(to.placement) / std::max<std::size_t>(1, points.size());
}

/** The held part's segment at `centre` along `axis`, as thick as the example's part. */
PartSegment segmentOf(const HeldPart& part, const Eigen::Vector3f& centre,
                      const Eigen::Vector3f& axis) {
  PartSegment s;
  s.centre = centre;
  s.axis = axis;
  s.half_length = part.half_length;
  s.radius = part.radius;
  return s;
}

/** A patch of a peg curves about one direction: its normals' scatter has one eigenvalue this
 * many times under the next. A flat patch (a post's broad side) leaves two near zero. */
constexpr float kRunEigenRatio = 4.f;

/** The direction `holder`'s outward normals at `held` are all across (a peg's axis), signed as
 * `along`; zero when the normals do not single one out (kRunEigenRatio). */
Eigen::Vector3f runAcrossNormals(const pcl::PointCloud<pcl::PointXYZ>& held,
                                 const ObjectSurface& holder, const Eigen::Vector3f& along) {
  Eigen::Matrix3f scatter = Eigen::Matrix3f::Zero();
  for (const auto& p : held) {
    const SurfacePoint s = holder.nearest(p.getVector3fMap());
    if (s.found)
      scatter += s.normal * s.normal.transpose();
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3f> eigen(scatter);
  if (!(kRunEigenRatio * eigen.eigenvalues()(0) < eigen.eigenvalues()(1)))
    return Eigen::Vector3f::Zero();
  const Eigen::Vector3f run = eigen.eigenvectors().col(0).normalized();
  return run.dot(along) < 0.f ? Eigen::Vector3f(-run) : run;
}

/** The hung object must go more than half way round the found part, as the example's goes round
 * the held part (the bag's handle and body round the peg: the IBS's loop about it): a part the
 * object only touches from one side (a post beside the bag) or a base it stands on does not
 * hold it through it. */
constexpr float kMaxGapDegrees = 180.f;

} // namespace

HeldPart describeHeldPart(const pcl::PointCloud<pcl::PointXYZ>& held, const ObjectSurface* holder) {
  HeldPart part;
  if (held.size() < 3)
    return part;
  part.points = std::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
  const std::size_t stride = (held.size() + kHeldPoints - 1) / kHeldPoints;
  for (std::size_t i = 0; i < held.size(); i += stride)
    part.points->push_back(held[i]);
  for (const auto& p : held)
    part.centre += p.getVector3fMap();
  part.centre /= static_cast<float>(held.size());
  Eigen::Matrix3f cov = Eigen::Matrix3f::Zero();
  for (const auto& p : held)
    cov += (p.getVector3fMap() - part.centre) * (p.getVector3fMap() - part.centre).transpose();
  part.axis = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3f>(cov).eigenvectors().col(2);
  for (const auto& p : held)
    part.half_length =
        std::max(part.half_length, std::abs(part.axis.dot(p.getVector3fMap() - part.centre)));
  part.radius = medianDistanceFromLine(held, part.centre, part.axis);
  if (holder)
    part.run = runAcrossNormals(held, *holder, part.axis);
  return part;
}

float holdRing(float radius, float clearance) {
  return 2.f * radius + clearance;
}

void measureHeldPartRoom(HeldPart& part, const ObjectSurface& example_holder, float clearance) {
  if (!part.points)
    return;
  part.free_share = freeShareRound(example_holder, Eigen::Matrix4f::Identity(),
                                   segmentOf(part, part.centre, part.axis),
                                   holdRing(part.radius, clearance), clearance);
}

std::vector<HolderPart> findHolderParts(const HeldPart& part,
                                        const pcl::PointCloud<pcl::PointXYZ>& example_holder,
                                        const PlacedCandidate& holder, const Eigen::Vector3f& up,
                                        const SynthesisParameters& params) {
  std::vector<HolderPart> found;
  if (!part.points || params.hang_part_starts <= 0)
    return found;
  const Eigen::Vector3f u = up.normalized();
  // The held part carried rigidly to the same place on the new holder's upright box, turned
  // as that box is turned from the example holder's.
  const UprightBox from = uprightBox(example_holder, Eigen::Matrix4f::Identity(), u);
  const UprightBox to = uprightBox(holder.candidate->solid(params).samples, holder.placement, u);
  const Eigen::Matrix3f turn = to.axes * from.axes.transpose();
  const Eigen::Affine3f carried = Eigen::Translation3f(carriedBetween(from, to, part.centre)) *
                                  Eigen::Affine3f(turn) * Eigen::Translation3f(-part.centre);
  auto& icp = holder.candidate->icp();
  const int iterations = icp.getMaximumIterations();
  icp.setMaximumIterations(kPartIterations);
  icp.setEstimateScale(false);
  icp.setRotationAxis(Eigen::Vector3f::Zero());
  icp.setKeepHeight(false);
  icp.setInputSource(part.points);
  icp.setOriginalDistances(std::vector<float>(part.points->size(), 0.f));
  const float range = params.hang_search * 2.f * to.half.z();
  const float scale = similarityScale(holder.placement);
  // The slope is the part's own (its run), where the example holder's normals gave one.
  const bool by_run = params.hang_slope_from_normals && !part.run.isZero();
  const Eigen::Vector3f& sloped = by_run ? part.run : part.axis;
  const float elevation0 = elevation(sloped, u);
  const float axis_limit = params.hang_axis_degrees * static_cast<float>(M_PI) / 180.f;
  const float clearance = params.contact_band * holder.candidate->diagonal() * scale;
  const auto& holder_samples = holder.candidate->solid(params).samples;
  pcl::PointCloud<pcl::PointXYZ> aligned;
  for (int h = -kHeights; h <= kHeights; ++h)
    for (int k = 0; k < params.hang_part_starts; ++k) {
      const Eigen::Affine3f move =
          Eigen::Translation3f(range * h / kHeights * u) * Eigen::Translation3f(to.centre) *
          Eigen::AngleAxisf(2.f * static_cast<float>(M_PI) * k / params.hang_part_starts, u) *
          Eigen::Translation3f(-to.centre) * carried;
      icp.align(aligned, holder.placement.inverse() * move.matrix());
      if (!icp.hasConverged())
        continue;
      const Eigen::Matrix4f motion = holder.placement * icp.getFinalTransformation();
      if (std::abs(similarityScale(motion) - 1.f) > 1e-3f)
        continue;
      HolderPart fit;
      fit.axis = (motion.topLeftCorner<3, 3>() * part.axis).normalized();
      if (!part.run.isZero())
        fit.run = (motion.topLeftCorner<3, 3>() * part.run).normalized();
      if (std::abs(elevation(by_run ? fit.run : fit.axis, u) - elevation0) > axis_limit)
        continue; // not the way the held part ran (a post where the example had a peg)
      fit.centre = (motion * part.centre.homogeneous()).head<3>();
      fit.error = icp.getDistanceFieldError() * scale / part.points->size();
      fit.radius = partRadiusOn(holder_samples, holder.placement,
                                segmentOf(part, fit.centre, fit.axis), part.radius);
      if (part.free_share >= 0.f) {
        fit.free_share = freeShareRound(
            *holder.candidate->solid(params).surface, holder.placement.inverse(),
            segmentOf(part, fit.centre, fit.axis), holdRing(fit.radius, clearance), clearance);
        if (fit.free_share < part.free_share - params.hang_room_slack)
          continue; // no room for a loop round it (a post's side, a peg's root)
      }
      found.push_back(fit);
    }
  icp.setRotationAxis(Eigen::Vector3f::Zero());
  icp.setMaximumIterations(iterations);
  std::sort(found.begin(), found.end(),
            [](const HolderPart& a, const HolderPart& b) { return a.error < b.error; });
  // The same part found from several starts: the best fit of it.
  const float same_angle = std::cos(15.f * static_cast<float>(M_PI) / 180.f);
  std::vector<HolderPart> distinct;
  for (const HolderPart& f : found) {
    const bool seen = std::any_of(distinct.begin(), distinct.end(), [&](const HolderPart& d) {
      return (d.centre - f.centre).norm() < part.half_length &&
             std::abs(d.axis.dot(f.axis)) > same_angle;
    });
    if (!seen)
      distinct.push_back(f);
    if (distinct.size() == kMaxParts)
      break;
  }
  return distinct;
}

bool hangThroughHeldPart(std::vector<PlacedCandidate>& placed, std::size_t hung, std::size_t holder,
                         const HeldPart& part, const std::vector<HolderPart>& parts,
                         const Eigen::Vector3f& up, float contact, float depth_tolerance,
                         const SynthesisParameters& params, float& error) {
  if (!part.points || parts.empty() || placed[hung].object->samples.empty())
    return false;
  const Eigen::Vector3f u = up.normalized();
  const auto& samples = placed[hung].candidate->solid(params).samples;
  const auto& holder_samples = placed[holder].candidate->solid(params).samples;
  const Eigen::Matrix4f original = placed[hung].placement;
  // Upright (it hangs from where it is held), and where the held part ran through it: carried
  // from the example object's upright box to the same place on this one's.
  const Eigen::Matrix4f start = stoodUpright(original, placed[hung].candidate->up(), samples, u);
  const UprightBox from = uprightBox(placed[hung].object->samples, Eigen::Matrix4f::Identity(), u);
  // Its box's horizontal axes in either order: the example's major axis need not be the new
  // object's (the example bag's box is square in plan, 12 x 12 cm, so its major axis is any;
  // a generated bag's is its width, across which its handle's hole opens).
  const UprightBox box = uprightBox(samples, start, u);
  UprightBox swapped = box;
  swapped.axes.col(0) = box.axes.col(1);
  swapped.axes.col(1) = -box.axes.col(0);
  swapped.half = Eigen::Vector3f(box.half.y(), box.half.x(), box.half.z());
  // The planes across the part are a loop's thickness apart (the example's part's radius).
  const float slab = std::max(part.radius, contact);
  double best_error = std::numeric_limits<double>::infinity();
  Eigen::Matrix4f best = original;
  for (const UprightBox& to : {box, swapped}) {
    const Eigen::Matrix3f turn = to.axes * from.axes.transpose();
    const Eigen::Vector3f centre = carriedBetween(from, to, part.centre);
    const Eigen::Vector3f axis = turn * part.axis;
    const Eigen::Matrix4f carry =
        (Eigen::Translation3f(centre) * Eigen::Affine3f(turn) * Eigen::Translation3f(-part.centre))
            .matrix();
    for (const HolderPart& found : parts) {
      const Eigen::Vector3f a = across(axis, u), b = across(found.axis, u);
      // How far along the part the object reaches: its box's half diagonal in plan, along a
      // part that rises (at most 60 degrees counted, a steeper part is not followed further).
      const float reach = to.half.head<2>().norm() / std::max(0.5f, b.norm());
      // Turned about up so the carried axis runs along the found one seen from above (either way
      // round: the held part's two ends look alike); a part that runs straight up gives no turn.
      const float turn_to =
          a.norm() > 1e-3f && b.norm() > 1e-3f ? std::atan2(u.dot(a.cross(b)), a.dot(b)) : 0.f;
      for (const float half : {0.f, static_cast<float>(M_PI)}) {
        const Eigen::Matrix3f spin = Eigen::AngleAxisf(turn_to + half, u).toRotationMatrix();
        for (const float along : {0.f, -part.half_length, part.half_length}) {
          const Eigen::Vector3f target = found.centre + along * found.axis;
          placed[hung].placement =
              (Eigen::Translation3f(target) * Eigen::Affine3f(spin) * Eigen::Translation3f(-centre))
                  .matrix() *
              start;
          // Round the holder's own samples somewhere along the part within the object's reach
          // of the carried part's centre: the carried place is only where the example's loop
          // was on the example's object (its handle at its box's edge), not where this one's is.
          const auto through = [&] {
            const Eigen::Vector3f c =
                (placed[hung].placement * start.inverse() * centre.homogeneous()).head<3>();
            PartSegment on = segmentOf(
                part, found.centre + found.axis.dot(c - found.centre) * found.axis, found.axis);
            on.radius = found.radius > 0.f ? found.radius : part.radius;
            // Over the part: within its thickness and a loop's of the vertical through it.
            const float over = params.hang_over_part ? on.radius + slab : 0.f;
            return gapAlongHolderPart(holder_samples, placed[holder].placement, samples,
                                      placed[hung].placement, on, u, slab, reach,
                                      over) < kMaxGapDegrees;
          };
          float shift = 0.f;
          // Through it once let down onto it: placed with the carried part's centre on the
          // found one, the object can lie over the part until the lowering frees it.
          if (!hangOnHolder(placed, hung, holder, u, contact, params, shift) || !through())
            continue;
          const Penetration p =
              mutualPenetration(placed[hung].candidate->solid(params), placed[hung].placement,
                                placed[holder].candidate->solid(params), placed[holder].placement,
                                contact, params.threads);
          if (p.depth > depth_tolerance || p.fraction > params.penetration_fraction)
            continue;
          // Settled with the dense samples, kept lifted only while still round the part.
          float lift = 0.f;
          const Eigen::Matrix4f let_down = placed[hung].placement;
          if (params.hang_settle_dense &&
              (!settleOnHolder(placed, hung, holder, u, contact,
                               found.radius > 0.f ? found.radius : part.radius, params, lift) ||
               !through()))
            placed[hung].placement = let_down;
          // The carried held part moved as the object was: how near the holder it lies.
          const Eigen::Matrix4f motion = placed[hung].placement * start.inverse();
          const double e = meanDistanceTo(*part.points, motion * carry, placed[holder], params);
          if (e < best_error) {
            best_error = e;
            best = placed[hung].placement;
          }
          break; // the first slide along the part that hangs it free
        }
      }
    }
  }
  placed[hung].placement = original;
  if (!std::isfinite(best_error))
    return false;
  placed[hung].ibs_motion = best * original.inverse() * placed[hung].ibs_motion;
  placed[hung].placement = best;
  error = static_cast<float>(best_error);
  return true;
}

} // namespace ibs
} // namespace pcl
