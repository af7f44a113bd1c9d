#pragma once
/**
 * \file object_fitting.h
 * One new object fitted to one example object's sides of the example's IBSs (thesis 6.4.1-6.4.2,
 * fig. 6.6 steps 4-6): candidate points by SCF, geometric hashing of the candidates onto the
 * feature points, distance-field ICP of the feature points against the object, upright check.
 */
#include <pcl/ibs/registration/geometric_hashing.h>
#include <pcl/ibs/synthesis/candidate_object.h>
#include <pcl/ibs/synthesis/synthesis_example.h>
#include <pcl/ibs/synthesis/synthesis_parameters.h>

#include <Eigen/Core>

#include <memory>
#include <string>

namespace pcl {
namespace ibs {

/** Milliseconds of each stage of one fit (open space and its SCF are 0 when cached). */
struct ObjectFitTimings {
  double open_space = 0.0; ///< sampling the candidate's open space
  double scf = 0.0;        ///< its SCF
  double candidates = 0.0; ///< choosing candidate points by SCF
  double hashing = 0.0;    ///< geometric hashing
  double icp = 0.0;        ///< distance-field ICP
  double total = 0.0;      ///< the whole fit
};

/** A candidate fitted to an example object. */
struct ObjectFit {
  std::string object;    ///< the example object it replaces
  std::string candidate; ///< CandidateObject::id()
  /** Upright and matched; when false, `reason` says why and the pose (if any) is the best
   * attempt's. */
  bool accepted = false;
  std::string reason; ///< why not accepted; empty when accepted
  /** Candidate's own frame -> scene: a similarity (rotation, uniform scale, translation). */
  Eigen::Matrix4f placement = Eigen::Matrix4f::Identity();
  float scale = 1.f; ///< the placement's uniform scale
  /** For an object something hangs on (SynthesisParameters::carry_hung_objects): the rigid
   * motion from its free fit to `placement` (stood on the floor), which its IBS and what hangs
   * on it follow; the identity otherwise. distance_error is then the free fit's. */
  Eigen::Matrix4f carry = Eigen::Matrix4f::Identity();
  /** Angle between the candidate's up axis, placed, and the scene's up (degrees). */
  float tilt_degrees = 0.f;
  /** Mean SCF distance from a feature point to its nearest candidate point over the feature
   * points' mean SCF norm (the early-rejection figure). */
  float scf_mismatch = 0.f;
  /** eq. 6.2 at the final pose, in scene units: sum over the feature points of |d_current -
   * d_original|, and the sum of d_original it is to be read against. */
  double distance_error = 0.0;
  double original_distance = 0.0;   ///< see distance_error
  std::size_t feature_points = 0;   ///< the example object's feature points
  std::size_t candidate_points = 0; ///< the candidate's open-space points matched to them
  std::size_t hashing_inliers = 0;  ///< votes of the hashing match
  int attempts = 0;                 ///< hashing seeds tried
  ObjectFitTimings ms;              ///< per stage

  /** \brief The fit's eq. 6.2 error relative to the distances it keeps.
   * \return distance_error / original_distance: 0 when the example's distances are kept exactly */
  double relativeError() const {
    return original_distance > 0.0 ? distance_error / original_distance : 0.0;
  }
};

/** Angle between a candidate's up axis (its own frame), carried into the scene by
 * `placement` (a similarity), and the scene's up (degrees). */
float tiltDegrees(const Eigen::Matrix4f& placement, const Eigen::Vector3f& candidate_up,
                  const Eigen::Vector3f& scene_up);

/** The geometric-hashing table of one example object's feature points (their SCF gate the
 * votes), built once and reused for every candidate. */
using FeaturePointHashing = GeometricHashingRegistration<pcl::PointXYZ, pcl::PointXYZ>;
/** \brief The hashing table of an example object's feature points.
 * \param object the example object \param params the synthesis parameters
 * \return the registration, its target hashed */
FeaturePointHashing::Ptr hashFeaturePoints(const ExampleObject& object,
                                           const SynthesisParameters& params);

/** Open-space margin, as a fraction of a candidate's diagonal, that holds the example's feature
 * points of every object: 1.25 x the largest d_original / object diagonal, within [0.1, 1]. */
float openSpaceMarginFor(const SynthesisExample& example);

/** s0 of SynthesisParameters::max_scale_change: scene units (metres) per unit of the
 * candidate's file, by params.scale_prior (the diagonal ratio, or the real size: the
 * candidate's known unit, else the ratio of the example object's height along the scene's up to
 * the candidate's along its up, snapped to the nearest of mm, cm and m in log scale; the
 * diagonals' ratio when a height is 0).
 * \param object the example object the candidate would replace
 * \param candidate the new object
 * \param params the synthesis parameters
 * \return the nominal scale from the candidate's file frame to the scene */
float nominalScale(const ExampleObject& object, const CandidateObject& candidate,
                   const SynthesisParameters& params);

/**
 * Fits `candidate` to `object` of the example, whose scene up is `up`: up to
 * params.match_attempts hashing seeds (fewer once an upright fit is within
 * params.good_fit_error), each refined by DF-ICP from params.refinement_turns turns about up, and
 * a tilted hashed pose also stood upright (params.straighten_tilted_matches); the upright fit
 * (tilt <= params.upright_degrees) with the smallest distance error is kept, unless a tilted one
 * is better by more than params.upright_error_margin (rejected: it fits only tilted).
 * An object that stands on the example's floor (ExampleObject::on_floor, with
 * params.stand_on_floor) has every upright pose stood on that floor before it is compared: fully
 * upright, its lowest vertex at ExampleObject::floor_height, refined by DF-ICP turning about its
 * up and sliding across it (DistanceFieldICP::setKeepHeight).
 * An object that rests on another in the example (ExampleObject::rests_on, with
 * params.rest_on_support) is stood the same way at its contact height (ExampleObject::
 * rest_height); SceneSynthesis then moves it onto its support's replacement. A standing object
 * without an upright fit is also started stood under its feature points' centre
 * (params.floor_starts).
 * Never throws for a candidate that does not fit (accepted = false, reason); throws
 * std::runtime_error only when the candidate's open space cannot be computed.
 */
ObjectFit fitObject(const ExampleObject& object, FeaturePointHashing& hashing,
                    CandidateObject& candidate, const Eigen::Vector3f& up, float margin_factor,
                    const SynthesisParameters& params);

} // namespace ibs
} // namespace pcl
