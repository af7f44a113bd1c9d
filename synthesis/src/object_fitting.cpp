#include <pcl/common/centroid.h>
#include <pcl/common/common.h>
#include <pcl/conversions.h>
#include <pcl/ibs/progress.h>
#include <pcl/ibs/registration/similarity_scale.h>
#include <pcl/ibs/synthesis/mesh_heights.h>
#include <pcl/ibs/synthesis/object_fitting.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>

namespace pcl {
namespace ibs {
namespace {

/** The candidate points (thesis 6.4.1 (b)): the union of each feature point's n nearest
 * open-space points in SCF space; also the early-rejection figure and the feature distance
 * under which a candidate and a feature point vote together. */
struct CandidatePoints {
  pcl::PointCloud<pcl::PointXYZ>::Ptr points{new pcl::PointCloud<pcl::PointXYZ>};
  pcl::PointCloud<SCFSignature> signatures;
  float mismatch = 0.f;
  float feature_threshold = 0.f;
};

CandidatePoints selectCandidates(const ExampleObject& object, const CandidateOpenSpace& open,
                                 std::size_t per_point) {
  CandidatePoints out;
  const int k = static_cast<int>(std::min(per_point, open.points->size()));
  std::vector<char> chosen(open.points->size(), 0);
  std::vector<float> kth;
  pcl::Indices indices;
  std::vector<float> squared;
  double nearest = 0.0, norms = 0.0;
  for (const auto& signature : *object.signatures) {
    if (open.signature_tree.nearestKSearch(signature, k, indices, squared) < 1)
      continue;
    for (const auto i : indices)
      chosen[i] = 1;
    nearest += std::sqrt(squared.front());
    kth.push_back(std::sqrt(squared.back()));
    norms += Eigen::Map<const Eigen::VectorXf>(signature.histogram, SCFSignature::descriptorSize())
                 .norm();
  }
  for (std::size_t i = 0; i < chosen.size(); ++i)
    if (chosen[i]) {
      out.points->push_back((*open.points)[i]);
      out.signatures.push_back((*open.signatures)[i]);
    }
  out.mismatch = norms > 0.0 ? static_cast<float>(nearest / norms) : 1.f;
  // The typical feature point's distance to its n-th candidate: with the caller's slack, the
  // SCF distance under which a feature point and a candidate vote together (each feature point
  // keeps about its own n).
  if (!kth.empty()) {
    std::nth_element(kth.begin(), kth.begin() + kth.size() / 2, kth.end());
    out.feature_threshold = kth[kth.size() / 2];
  }
  return out;
}

/** The candidate's up axis carried into the scene by the placement (unit). */
Eigen::Vector3f placedUp(const Eigen::Matrix4f& placement, const Eigen::Vector3f& candidate_up) {
  return (placement.topLeftCorner<3, 3>() / similarityScale(placement) * candidate_up).normalized();
}

/** The rotation `rotation` about the point `centre`. */
template <typename Rotation>
Eigen::Matrix4f rotationAbout(const Eigen::Vector3f& centre, const Rotation& rotation) {
  const Eigen::Affine3f turn =
      Eigen::Translation3f(centre) * rotation * Eigen::Translation3f(-centre);
  return turn.matrix();
}

/** A rotation by `angle` about the axis through `centre` along `axis` (unit). */
Eigen::Matrix4f turnAbout(const Eigen::Vector3f& centre, const Eigen::Vector3f& axis,
                          double angle) {
  return rotationAbout(centre, Eigen::AngleAxisf(static_cast<float>(angle), axis));
}

/** The placement turned about `centre` by the least rotation that brings the candidate's up,
 * placed, onto the scene's up. */
Eigen::Matrix4f straightened(const Eigen::Matrix4f& placement, const Eigen::Vector3f& candidate_up,
                             const Eigen::Vector3f& scene_up, const Eigen::Vector3f& centre) {
  return rotationAbout(centre, Eigen::Quaternionf::FromTwoVectors(placedUp(placement, candidate_up),
                                                                  scene_up)) *
         placement;
}

std::string format(const char* pattern, double value, double limit) {
  char text[160];
  std::snprintf(text, sizeof text, pattern, value, limit);
  return text;
}

} // namespace

float tiltDegrees(const Eigen::Matrix4f& placement, const Eigen::Vector3f& candidate_up,
                  const Eigen::Vector3f& scene_up) {
  return std::acos(
             std::clamp(placedUp(placement, candidate_up).dot(scene_up.normalized()), -1.f, 1.f)) *
         static_cast<float>(180.0 / M_PI);
}

float nominalScale(const ExampleObject& object, const CandidateObject& candidate,
                   const SynthesisParameters& params) {
  const float ratio = object.diagonal / candidate.diagonal();
  if (params.scale_prior != SynthesisParameters::ScalePrior::RealSize)
    return ratio;
  if (candidate.metresPerUnit() > 0.f)
    return candidate.metresPerUnit();
  // The unit guessed from the heights (along each one's up: a turn about up changes the
  // bounding box's diagonal, not the height), among units 10 x apart, so that a new object
  // within sqrt(10) = 3.16 x the example object's height is read in its own unit. Inches (2.54
  // x a centimetre) are not guessed: a stool in centimetres, 0.54 of the example chair's
  // height, is nearer to a 1.1 m chair in inches than to itself (the diagonals read 9 of 500
  // generated shapes of seeds 1-20 so, each in centimetres; docs/synthesis.md, ninth pass).
  const float heights =
      object.height > 0.f && candidate.height() > 0.f ? object.height / candidate.height() : ratio;
  static const float units[] = {0.001f, 0.01f, 1.f};
  float best = 1.f;
  for (const float u : units)
    if (std::abs(std::log(heights / u)) < std::abs(std::log(heights / best)))
      best = u;
  return best;
}

FeaturePointHashing::Ptr hashFeaturePoints(const ExampleObject& object,
                                           const SynthesisParameters& params) {
  // Feature points nearer the object than the open space's clearance can have no candidate
  // near them (a lamp's base on a desk: 1 mm): they would only dilute the votes. DF-ICP still
  // fits all of them.
  auto points = std::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
  pcl::PointCloud<SCFSignature> signatures;
  const float clearance = params.open_space_clearance * object.diagonal;
  for (std::size_t i = 0; i < object.distances.size(); ++i)
    if (object.distances[i] >= clearance) {
      points->push_back((*object.feature_points)[i]);
      signatures.push_back((*object.signatures)[i]);
    }
  if (points->size() < 3) { // all in contact: hash them all rather than none
    *points = *object.feature_points;
    signatures = *object.signatures;
  }
  auto hashing = std::make_shared<FeaturePointHashing>();
  hashing->setInputTarget(points);
  hashing->setTargetFeatures(signatures);
  return hashing;
}

float openSpaceMarginFor(const SynthesisExample& example) {
  float ratio = 0.f;
  for (const auto& o : example.objects)
    for (const float d : o.distances)
      ratio = std::max(ratio, d / o.diagonal);
  return std::clamp(1.25f * ratio, 0.1f, 1.f);
}

ObjectFit fitObject(const ExampleObject& object, FeaturePointHashing& hashing,
                    CandidateObject& candidate, const Eigen::Vector3f& up, float margin_factor,
                    const SynthesisParameters& params) {
  const auto start = std::chrono::steady_clock::now();
  ObjectFit fit;
  fit.object = object.name;
  fit.candidate = candidate.id();
  fit.feature_points = object.feature_points->size();
  for (const float d : object.distances)
    fit.original_distance += d;

  const bool cached = candidate.hasOpenSpace(margin_factor);
  const CandidateOpenSpace& open = candidate.openSpace(margin_factor, params);
  if (!cached) {
    fit.ms.open_space = open.sampling_ms;
    fit.ms.scf = open.scf_ms;
  }

  auto stage = std::chrono::steady_clock::now();
  const CandidatePoints candidates = selectCandidates(object, open, params.candidates_per_point);
  fit.candidate_points = candidates.points->size();
  fit.scf_mismatch = candidates.mismatch;
  fit.ms.candidates = millisecondsSince(stage);
  if (candidates.mismatch > params.max_scf_mismatch) {
    fit.reason = format("open space unlike the example's (SCF mismatch %.3f > %.3f)",
                        candidates.mismatch, params.max_scf_mismatch);
    fit.ms.total = millisecondsSince(start);
    return fit;
  }

  hashing.setInputSource(candidates.points);
  hashing.setSourceFeatures(candidates.signatures);
  hashing.setFeatureDistanceThreshold(candidates.feature_threshold * params.feature_slack);
  hashing.setShapeTolerance(params.basis_shape_tolerance);
  hashing.setVerifiedCandidates(params.verified_basis_pairs);
  // Inliers: a candidate lies within one open-space spacing of its feature point at best (the
  // spacing carried to the example's scale by the diagonals), not within the feature points'
  // own, much finer spacing (the hashing's default).
  hashing.setMaxCorrespondenceDistance(open.relative_spacing * object.diagonal);
  hashing.setMinInlierFraction(0.05f);
  const float nominal_scale = nominalScale(object, candidate, params);
  const float scale_change = params.scale_prior == SynthesisParameters::ScalePrior::RealSize
                                 ? params.max_real_size_change
                                 : params.max_scale_change;
  hashing.setScaleRange(nominal_scale / scale_change, nominal_scale * scale_change);
  auto& icp = candidate.icp();
  icp.setInputSource(object.feature_points);
  icp.setOriginalDistances(object.distances);
  icp.setNumberOfThreads(params.threads);
  // Hashing's scale comes from candidates on a lattice: let the refinement correct it a little.
  icp.setEstimateScale(params.refine_scale);
  // A real size is kept by every refinement, not only by hashing's range (each DF-ICP may move a
  // start's scale by its reach, 0.8-1.25, and a stood refinement follows a free one: lamps
  // ended at 2.5 x their size): each align() may scale its start only as far as the window
  // [s0 / max_real_size_change, s0 x max_real_size_change] is left. Refined within it rather
  // than clamped after: the pose and its eq. 6.2 error stay the ones DF-ICP converged to. Every
  // start is within it (hashing's range, the stood and upright starts at s0, a refined pose).
  const bool real_size = params.scale_prior == SynthesisParameters::ScalePrior::RealSize;
  const float reach_low = icp.getMinScaleFactor(), reach_high = icp.getMaxScaleFactor();
  const auto scaleWithinWindow = [&](const Eigen::Matrix4f& start_placement) {
    if (!real_size || !params.refine_scale)
      return;
    // DF-ICP moves the scene's points onto the candidate: its scale is 1 / the placement's, so
    // a factor f on it gives the placement start / f.
    const float start = similarityScale(start_placement);
    icp.setEstimateScale(true, std::max(reach_low, start / (nominal_scale * scale_change)),
                         std::min(reach_high, start * scale_change / nominal_scale));
  };
  icp.setRotationAxis(Eigen::Vector3f::Zero()); // free, whatever an earlier fit left
  pcl::PointCloud<pcl::PointXYZ> aligned;
  Eigen::Vector4f centroid;
  pcl::compute3DCentroid(*object.feature_points, centroid);
  const Eigen::Vector3f scene_up = up.normalized();

  // DF-ICP from one start (candidate -> scene); the best upright and the best tilted result
  // are kept.
  struct Pose {
    bool found = false;
    Eigen::Matrix4f placement;
    float scale = 1.f, tilt = 0.f;
    double error = 0.0;
    std::size_t inliers = 0;
    Eigen::Matrix4f carry = Eigen::Matrix4f::Identity(); ///< see ObjectFit::carry
  } upright_pose, tilted_pose;
  // The pose DF-ICP's last align() gives.
  auto refined = [&] {
    Pose pose;
    pose.found = true;
    pose.placement = icp.getFinalTransformation().inverse();
    pose.scale = similarityScale(pose.placement);
    pose.tilt = tiltDegrees(pose.placement, candidate.up(), scene_up);
    pose.error = icp.getDistanceFieldError() * pose.scale; // candidate units -> scene units
    pose.inliers = hashing.getInliers().size();
    return pose;
  };
  // Standing: on the floor, or resting on another example object (its replacement is put on
  // that object's replacement per combination; here at the example's contact height).
  const bool on_floor = params.stand_on_floor && object.on_floor;
  const bool stands = on_floor || (params.rest_on_support && object.rests_on >= 0);
  const float stand_height = on_floor ? object.floor_height : object.rest_height;
  // Its lowest point's height along its up in its own frame: the floor, seen from the object.
  const float floor_in_candidate = lowestHeight(*candidate.mesh(), candidate.up());
  // Something hangs on it: stood carrying its free fit's IBS (SynthesisParameters::
  // carry_hung_objects), not refined against the IBS where the example had it.
  const bool carries = stands && params.carry_hung_objects && object.holds;
  // From a start: DF-ICP free, then (standing objects) stood; a start already stood
  // (`stood_start`) goes straight to the standing refinement.
  auto refineFrom = [&](const Eigen::Matrix4f& start_pose, bool stood_start) {
    Pose pose;
    if (stood_start) {
      pose.found = true;
      pose.placement = start_pose;
    } else {
      stage = std::chrono::steady_clock::now();
      scaleWithinWindow(start_pose);
      // DF-ICP moves the feature points about the candidate: it starts from the inverse.
      icp.align(aligned, start_pose.inverse());
      fit.ms.icp += millisecondsSince(stage);
      if (!icp.hasConverged()) {
        if (!upright_pose.found && !tilted_pose.found)
          fit.reason = "distance-field ICP failed: " + icp.getLastError();
        return;
      }
      pose = refined();
    }
    // Standing: stood fully upright, its lowest point put on the floor (or at its contact
    // height), and refined turning about its up and sliding across that plane only
    // (SynthesisParameters::stand_on_floor, rest_on_support).
    if (stands && pose.tilt <= params.upright_degrees) {
      Eigen::Matrix4f stood =
          straightened(pose.placement, candidate.up(), scene_up, centroid.head<3>());
      const float lift = stand_height - lowestHeight(*candidate.mesh(), scene_up, stood);
      stood.topRightCorner<3, 1>() += lift * scene_up;
      if (carries && !stood_start) {
        pose.carry = stood * pose.placement.inverse();
        pose.placement = stood;
        pose.tilt = 0.f;
        Pose& best = upright_pose;
        if (!best.found || pose.error < best.error)
          best = pose;
        return;
      }
      const Eigen::Vector3f free_axis = icp.getRotationAxis();
      icp.setRotationAxis(candidate.up());
      icp.setKeepHeight(true);
      // Its size too, about the floor (SynthesisParameters::scale_on_floor): stood, a fit
      // whose height was set by lifting it (the free fit's cheaper move) can only correct it so.
      icp.setScaleAboutPlane(params.scale_on_floor && params.refine_scale, floor_in_candidate);
      scaleWithinWindow(stood);
      stage = std::chrono::steady_clock::now();
      icp.align(aligned, stood.inverse());
      fit.ms.icp += millisecondsSince(stage);
      icp.setScaleAboutPlane(false);
      icp.setKeepHeight(false);
      icp.setRotationAxis(free_axis);
      if (!icp.hasConverged())
        return; // not standing on the floor: no pose
      pose = refined();
    }
    Pose& best = pose.tilt <= params.upright_degrees ? upright_pose : tilted_pose;
    if (!best.found || pose.error < best.error)
      best = pose;
  };

  for (int attempt = 0; attempt < std::max(1, params.match_attempts); ++attempt) {
    if (upright_pose.found && upright_pose.error < params.good_fit_error * fit.original_distance)
      break; // nothing better to find
    ++fit.attempts;
    // A new seed draws new bases: its hash table is built once and kept for the next candidates.
    const unsigned seed = params.seed + 7919u * static_cast<unsigned>(attempt);
    if (hashing.getSeed() != seed)
      hashing.setSeed(seed);
    stage = std::chrono::steady_clock::now();
    hashing.align(aligned);
    fit.ms.hashing += millisecondsSince(stage);
    if (!hashing.hasConverged()) {
      if (!upright_pose.found && !tilted_pose.found)
        fit.reason = "geometric hashing found no match: " + hashing.getLastError();
      continue;
    }
    // The hashed pose, and turned about the up axis through the feature points' centre in
    // params.refinement_turns steps: the distance error has a minimum for every place the
    // object's side of the IBS also fits (the knee space of a desk seen from the front or the
    // back), and hashing, whose SCF keeps only |a_lm| about the pole, cannot tell those turns
    // apart.
    const int turns = std::max(1, params.refinement_turns);
    const Eigen::Matrix4f hashed = hashing.getFinalTransformation();
    auto refineTurns = [&](const Eigen::Matrix4f& pose) {
      for (int k = 0; k < turns; ++k)
        refineFrom(turnAbout(centroid.head<3>(), scene_up, 2.0 * M_PI * k / turns) * pose, false);
    };
    refineTurns(hashed);
    // Tilted, and no upright fit yet: stood upright, DF-ICP turning about the candidate's up
    // only, so that it stays upright.
    if (params.straighten_tilted_matches && !upright_pose.found &&
        tiltDegrees(hashed, candidate.up(), scene_up) > params.upright_degrees) {
      icp.setRotationAxis(candidate.up());
      refineTurns(straightened(hashed, candidate.up(), scene_up, centroid.head<3>()));
      icp.setRotationAxis(Eigen::Vector3f::Zero());
    }
  }
  // A standing object without an upright fit: started stood on its plane under the feature
  // points' centre (SynthesisParameters::floor_starts), its bounding box's centre there, at
  // every turn.
  // Starts stood on its plane, its bounding box's centre over `centre` (a point on the plane
  // through the origin), at `turns` turns; `stood_start`: refined as standing objects are,
  // else freely first (a holder's, which is then stood carrying its IBS).
  // The candidate upright at `scale`, its bounding box's centre at `centre`, turned about up
  // by the k-th of `turns` turns.
  auto uprightAt = [&](const Eigen::Vector3f& centre, int k, int turns, float scale) {
    pcl::PointCloud<pcl::PointXYZ> vertices;
    pcl::fromPCLPointCloud2(candidate.mesh()->cloud, vertices);
    Eigen::Vector4f lo, hi;
    pcl::getMinMax3D(vertices, lo, hi);
    const Eigen::Vector3f middle = 0.5f * (lo + hi).head<3>();
    Eigen::Matrix4f stood = Eigen::Matrix4f::Identity();
    stood.topLeftCorner<3, 3>() =
        scale * Eigen::Quaternionf::FromTwoVectors(candidate.up(), scene_up).matrix();
    stood.topRightCorner<3, 1>() = centre - stood.topLeftCorner<3, 3>() * middle;
    return Eigen::Matrix4f(turnAbout(centre, scene_up, 2.0 * M_PI * k / turns) * stood);
  };
  auto stoodStarts = [&](const Eigen::Vector3f& centre, int turns, bool stood_start, float scale) {
    for (int k = 0; k < turns; ++k) {
      Eigen::Matrix4f start = uprightAt(centre, k, turns, scale);
      start.topRightCorner<3, 1>() +=
          (stand_height - lowestHeight(*candidate.mesh(), scene_up, start)) * scene_up;
      refineFrom(start, stood_start);
    }
  };
  const auto onPlane = [&](const Eigen::Vector3f& p) {
    return Eigen::Vector3f(p - scene_up.dot(p) * scene_up);
  };
  // How much worse than the best tilted fit the best upright one is, in d_original (0 unless
  // both were found).
  const auto forced = [&] {
    return upright_pose.found && tilted_pose.found && fit.original_distance > 0.0
               ? (upright_pose.error - tilted_pose.error) / fit.original_distance
               : 0.0;
  };
  // A standing object without an upright fit, or whose upright fit would be rejected as
  // forced: started stood on its plane under the feature points' centre
  // (SynthesisParameters::floor_starts). A hashed upright pose that ended in a wrong minimum
  // must not keep the plane's starts from being tried before the object is declared to fit
  // only tilted (mOSD test16's bottom box, docs/synthesis.md).
  if (stands && params.floor_starts &&
      (!upright_pose.found || forced() > params.upright_error_margin))
    stoodStarts(onPlane(centroid.head<3>()), std::max(1, params.refinement_turns), true,
                nominal_scale);
  // A standing object also started stood at its nominal scale where the example's object stood
  // (SynthesisParameters::nominal_stood_starts): hashing's scale can be far from the right one
  // (the household desk: 0.44-0.64 where it fits at 0.82-0.86), beyond what one refinement
  // changes (0.8-1.25 of its start's). The diagonal's nominal scale is only a guess, so also a
  // refinement's reach smaller and larger (nominal_stood_scale_factor): from the nominal 0.71
  // the household desk ends at 0.73 on seed 13, from 0.89 at 0.86. Not for a real-size prior:
  // there the nominal scale is the object's own size.
  if (stands && params.nominal_stood_starts) {
    Eigen::Vector4f lo, hi;
    pcl::getMinMax3D(object.samples, lo, hi);
    const Eigen::Vector3f where = onPlane(0.5f * (lo + hi).head<3>());
    const int turns = std::max(1, params.refinement_turns);
    stoodStarts(where, turns, true, nominal_scale);
    const float factor = std::min(params.nominal_stood_scale_factor, scale_change);
    if (factor > 1.f && params.scale_prior == SynthesisParameters::ScalePrior::Diagonal)
      for (const float scale : {nominal_scale / factor, nominal_scale * factor})
        stoodStarts(where, turns, true, scale);
  }
  // A standing object also started upright at its nominal scale where the example's object
  // stood (SynthesisParameters::prior_starts), turned about up only until stood.
  if (stands && params.prior_starts) {
    Eigen::Vector4f lo, hi;
    pcl::getMinMax3D(object.samples, lo, hi);
    const Eigen::Vector3f free_axis = icp.getRotationAxis();
    icp.setRotationAxis(candidate.up());
    stoodStarts(onPlane(0.5f * (lo + hi).head<3>()), std::max(1, params.refinement_turns), false,
                nominal_scale);
    icp.setRotationAxis(free_axis);
  }
  // A holder: also started where the example's object stood (SynthesisParameters::
  // holder_starts), the feature points about its peg fitting any of its cylinders (its post).
  if (carries && params.holder_starts > 0) {
    Eigen::Vector4f lo, hi;
    pcl::getMinMax3D(object.samples, lo, hi);
    stoodStarts(onPlane(0.5f * (lo + hi).head<3>()), params.holder_starts, false, nominal_scale);
  }
  // An object hung through the part that held it (SynthesisParameters::hang_fit_scale_only):
  // its fit gives only its scale. Without an upright fit it is started upright where the
  // example's object was, refined turning about its up only.
  const bool scale_only = params.hang_through_held_part && params.hang_fit_scale_only &&
                          !params.carry_hung_objects && object.hangs_on >= 0;
  if (scale_only && !upright_pose.found) {
    Eigen::Vector4f lo, hi;
    pcl::getMinMax3D(object.samples, lo, hi);
    icp.setRotationAxis(candidate.up());
    const int turns = std::max(1, params.refinement_turns);
    for (int k = 0; k < turns; ++k)
      refineFrom(uprightAt(0.5f * (lo + hi).head<3>(), k, turns, nominal_scale), false);
    icp.setRotationAxis(Eigen::Vector3f::Zero());
  }
  // The best upright fit, unless one tilted fits far better: then the object fits only tilted
  // (its up axis declared wrong, or it does not belong in this role) and stood upright it was
  // forced. Not asked of an object whose fit gives only its scale (above), nor of one resting
  // on a support (SynthesisParameters::resting_stands_upright): it stands on the support's top
  // upright whatever a tilted fit keeps, and resting stably there is judged per combination.
  const bool rests_stood =
      params.resting_stands_upright && params.rest_on_support && object.rests_on >= 0;
  const double forced_by = forced();
  const bool upright =
      upright_pose.found && (scale_only || rests_stood || forced_by <= params.upright_error_margin);
  const Pose& chosen = upright ? upright_pose : tilted_pose;
  if (chosen.found) {
    fit.placement = chosen.placement;
    fit.scale = chosen.scale;
    fit.tilt_degrees = chosen.tilt;
    fit.distance_error = chosen.error;
    fit.hashing_inliers = chosen.inliers;
    fit.carry = chosen.carry;
    fit.accepted = upright;
    fit.reason.clear(); // an earlier attempt's failure does not explain this fit
    if (!upright)
      fit.reason = format("tilted %.1f degrees from the scene's up (limit %.0f)", chosen.tilt,
                          params.upright_degrees);
    if (!upright && upright_pose.found)
      fit.reason += format("; upright it fits %.2f of d_original worse (limit %.2f)", forced_by,
                           params.upright_error_margin);
  }
  fit.ms.total = millisecondsSince(start);
  return fit;
}

} // namespace ibs
} // namespace pcl
