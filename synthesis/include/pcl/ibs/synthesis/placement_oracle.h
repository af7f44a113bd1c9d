#pragma once
/**
 * \file placement_oracle.h
 * Is a synthesized scene what its example shows, judged by geometry alone (no IBS, no relation
 * classifier)? The synthesis minimises an IBS distance error, so judging its results by an IBS
 * classifier shares its blind spots; this oracle measures the placement instead:
 *
 * - one floor: two objects whose lowest points are level in the example (within
 *   floor_tolerance) must be level in the result;
 * - no penetration: surface samples of each object inside the other (MeshInsideTest: rays for
 *   watertight meshes, the generalized winding number for open ones), the deepest (distance to
 *   the other's nearest sample) and the share inside;
 * - TuckedUnder(a, b): a's seat, its dominant upward-facing layer (the horizontal 2 cm layer of
 *   its upward-facing surface samples with the most samples, above seat_min_height of its
 *   height: a chair's or an armchair's seat, a stool's top), at least tucked_share of it
 *   vertically under b's top (inside the 2D convex hull of b's dominant upward-facing layer
 *   above top_min_height of its height) and below that top's underside;
 * - HangingOn(a, b): a linking test (peg_linking.h). b's pegs are the cylinders among its
 *   samples within reach of a (PCL's cylinder RANSAC), each axis as far as b's solid goes along
 *   it, those rising more than peg_max_rise_deg left out (a post; a hook bent at kinks is one
 *   cylinder per straight piece); seen along a peg's axis, a's samples nearest the axis segment
 *   in every direction round it are the rim of a hole, and a hangs
 *   when that rim links the peg's axis segment (Gauss linking number, the crossings of the
 *   rim's cone within the segment) and a's centre of mass (area-weighted mean of its surface
 *   samples) is below the crossing. A ring round a peg links it; hooked over the peg's free
 *   end (its rim past the end cap) or beside it, it does not. The earlier test (the top
 *   handle_fraction's gap of directions round the principal axis of b's samples near it) is
 *   reported beside it (gap_rule_valid);
 * - OnTopOf(a, b): a rests on b: a's bottom samples (within contact_tolerance of its lowest
 *   point) that have an upward-facing sample of b within contact_tolerance + sample spacing
 *   span at least contact_area (their 2D convex hull), and a's centre of mass projects inside
 *   the 2D convex hull of b's upward-facing samples at the contact level.
 *
 * Heights are along the scene's up; "horizontal" is the plane normal to it. Everything in
 * scene units (metres after loadScene).
 */
#include <pcl/ibs/scene.h>

#include <cstddef>
#include <string>
#include <vector>

namespace pcl {
namespace ibs {

/** \brief The relations the oracle judges. */
enum class PlacementRelation { TuckedUnder, HangingOn, OnTopOf };

/** "tucked_under", "hanging_on", "on_top_of". */
const char* placementRelationName(PlacementRelation relation);
/** The inverse of placementRelationName; false on an unknown name. */
bool parsePlacementRelation(const std::string& name, PlacementRelation& relation);

/** \brief What judgePlacement measures with (all in metres). */
struct PlacementOracleParameters {
  /** Surface samples per object (uniform by area, MeshSampling), for every measurement. */
  std::size_t samples_per_object = 20000;
  /** Lowest points of two objects on one floor differ by at most this (metres). */
  float floor_tolerance = 0.01f;
  /** Deepest sample of one object inside the other allowed (metres): resting contact and a
   * fit's millimetres, not a box sunk 1 cm into a table. */
  float penetration_depth = 0.005f;
  /** Contact band (metres) for OnTopOf, and the peg's reach around the handle for HangingOn. */
  float contact_tolerance = 0.01f;
  /** Smallest contact area (m^2) for OnTopOf: 2 cm x 2 cm, not a point or an edge. */
  float contact_area = 4e-4f;
  /** Share of the seat's samples under the desk's top for TuckedUnder. */
  float tucked_share = 0.2f;
  /** The seat is searched above this fraction of the lower object's height (over floor bars). */
  float seat_min_height = 0.25f;
  /** The top is searched above this fraction of the upper object's height. */
  float top_min_height = 0.5f;
  /** A surface faces up when its normal is within this angle of up (cosine). */
  float facing_cos = 0.9f;
  /** HangingOn, the earlier gap rule only: its handle is the top fraction of the height. */
  float handle_fraction = 0.25f;
  /** HangingOn: a peg is a cylinder within this of its samples (metres; also its least radius):
   * facets of a 16-sided 1 cm peg are 0.2 mm off its circle. */
  float peg_fit_distance = 0.001f;
  /** HangingOn: at most this many cylinders are looked for, largest first (a post, a base, pegs;
   * a bent hook is one per straight piece: the shipped coat rack's hooks are ten 6-sided pieces
   * each, and the piece a handle was on came as late as tenth within the bag's reach). */
  std::size_t max_pegs = 16;
  /** HangingOn: a cylinder holds at least this many samples. */
  std::size_t peg_min_samples = 30;
  /** HangingOn: a peg rises at most this (degrees): a ring on a vertical post slides down it. */
  float peg_max_rise_deg = 70.f;
  /** OnTopOf on a scan's objects (metres; 0: off, meshes): a scan does not see the faces that
   * touch (a box's bottom, the part of the box under it), so a's bottom as seen is an edge and
   * its contact area is about nothing. With this > 0 the contact is judged by what the scan
   * does see: a's lowest seen point within this of b's upward-facing surface (the gap), and
   * the area of a's plan-view footprint (its samples over the plan-view convex hull of b's
   * upward-facing samples at that level) at least contact_area. `pcl_ibs oracle` sets it for
   * a scanned example only (5 mm: the Kinect's depth noise and quantisation at 1 m are 2-3 mm,
   * ScanExampleParameters::free_space_tolerance); the results' objects are placed surfaces,
   * judged as meshes. */
  float hidden_contact_gap = 0.f;
  /** hidden_contact_gap for a scanned example (see there). */
  static constexpr float kScanContactGap = 0.005f;
  /** Sampling seed. */
  unsigned seed = 1;
};

/** \brief The oracle's verdict on one result, with every measure it checked. */
struct PlacementVerdict {
  bool valid = false; ///< every check passed
  std::string reason; ///< empty when valid, else the first failed check
  // one floor
  bool floor_checked = false; ///< the example had both on one floor
  float floor_offset = 0.f;   ///< lowest(a) - lowest(b) in the result (> 0: a above b)
  // penetration (both ways, the worse)
  float penetration_depth = 0.f; ///< deepest sample inside the other
  float penetration_share = 0.f; ///< share of one's samples inside the other
  // the relation's own measure
  float tucked_share = 0.f;      ///< TuckedUnder: share of a's seat under b's top
  float seat_height = 0.f;       ///< TuckedUnder: height of a's seat
  float top_underside = 0.f;     ///< TuckedUnder: height of b's top's underside
  float hanging_gap_deg = 360.f; ///< HangingOn: widest direction round the peg without a sample
  int linking_number = 0;        ///< HangingOn: of a's rim with the peg's axis segment
  float peg_reach = 0.f;     ///< HangingOn: the crossing's distance inside the axis segment's ends
  float peg_radius = 0.f;    ///< HangingOn: of the peg judged
  float com_below_peg = 0.f; ///< HangingOn: crossing's height - a's centre of mass height
  std::size_t peg_samples = 0;    ///< HangingOn: b's samples within reach of a
  bool gap_rule_valid = false;    ///< HangingOn: the earlier gap rule's verdict on the relation
  float gap_rule_gap_deg = 360.f; ///< HangingOn: the earlier rule's gap (top handle_fraction)
  float contact_area = 0.f;       ///< OnTopOf: area of a's bottom touching b's upward surface
  float contact_gap =
      0.f; ///< OnTopOf: nearest horizontal surface of b to a's bottom (NaN: none in 10 cm)
  bool com_over_support = false; ///< OnTopOf
};

/**
 * Judges one pair of a synthesized scene. `a` and `b` name objects of `result` (SceneObject::
 * name; meshes); `example` (the scene it was synthesized from, the same names) decides whether
 * the one-floor check applies. Returns a verdict whose reason says what failed (also "no object
 * named ..." or "... is not a mesh").
 */
PlacementVerdict judgePlacement(const Scene& result, const Scene& example, const std::string& a,
                                const std::string& b, PlacementRelation relation,
                                const PlacementOracleParameters& params = {});

} // namespace ibs
} // namespace pcl
