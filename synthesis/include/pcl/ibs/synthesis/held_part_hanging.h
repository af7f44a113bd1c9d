#pragma once
/**
 * \file held_part_hanging.h
 * Hanging a new object on a new holder through the part of the example's holder that held the
 * example's object (SynthesisParameters::hang_through_held_part).
 *
 * In the example the bag hangs on the rack by one part of it: the rack's samples near the bag
 * (heldRegion, combination_adjustment.h) are a short segment of its peg, and the peg passes
 * through the bag's handle along a direction fixed relative to the bag. That part, not the
 * rack's IBS as a whole, is what a new rack must offer: fitted freely, the rack's side of the
 * IBS (a tube about the peg and a sheet along the post) fits a new rack's post as well as its
 * peg, and the posts ended where the example's peg was, through the bag (generated racks, seeds
 * 1-3 and 16-20).
 *
 * So: the held part is fitted onto the new holder on its own (DF-ICP, every original distance
 * 0, rotation free, from starts round the holder: findHolderParts), keeping parts whose axis
 * rises as the example's did (a post is vertical, the example's peg 50 degrees); the new object,
 * upright, is turned about up so that the held part's axis, carried from the example object's
 * upright box to the same place on its own, points along the found part's, moved so the carried
 * part lies on it, and let down onto it (hangOnHolder: lowered to where it rests on the part,
 * free of it, as a bag settles on a peg under its weight): hangThroughHeldPart. Once let down it
 * must go more than half way round the found part somewhere along it within its reach (the
 * carried place is where the example's handle was on its box, at its edge; a generated bag's
 * single handle is over the middle of its depth) (in the upright plane across the part,
 * its samples round the holder's own samples there leave a gap of directions under 180 degrees,
 * and none lies over the part: holder_part_room.h), as the example's bag goes round its peg (the
 * handle's loop and the body: the IBS's loop about the peg); a post the bag only leans on, or a
 * base it stands on, does not hold it through it. The new object's upright box is taken with
 * its horizontal axes in both orders: the example bag's box is square in plan, so which of its
 * axes is the major one says nothing about the new bag's.
 *
 * A segment lies on a post's side at any slope as well as on a peg, so the parts are also asked
 * for the room the example's part had round it (measureHeldPartRoom, holder_part_room.h): the
 * dev seeds 41-45 found parts on posts, and bags stood beside the post passed the older test,
 * which measured the gap round the part's axis line seen along it (it ran into the bag's body).
 */
#include <pcl/ibs/object_surface.h>
#include <pcl/ibs/synthesis/combination_adjustment.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <Eigen/Core>

#include <vector>

namespace pcl {
namespace ibs {

/** The part of the example's holder that held the hung object, as a segment (scene frame). */
struct HeldPart {
  pcl::PointCloud<pcl::PointXYZ>::Ptr points; ///< the held region, at most 64 of it; null: none
  Eigen::Vector3f centre = Eigen::Vector3f::Zero(); ///< the points' mean
  Eigen::Vector3f axis = Eigen::Vector3f::UnitX();  ///< their principal direction (unit)
  float half_length = 0.f;                          ///< largest distance from centre along axis
  float radius = 0.f; ///< its thickness: the points' median distance from the axis line
  /** Share of a ring about it free of the example's holder (holder_part_room.h freeShareRound,
   * ring holdRing(), measured by measureHeldPartRoom); negative: not measured, no part refused
   * for its room. */
  float free_share = -1.f;
  /** The part's own direction (unit): the one the example holder's outward normals at the held
   * points are all across (a peg's axis), when they single one out; zero when not read
   * (describeHeldPart without the holder, or a flat patch whose normals leave two). */
  Eigen::Vector3f run = Eigen::Vector3f::Zero();
};

/** \brief The held region (heldRegion) as a segment; `points` null when it has fewer than 3.
 * With `holder` (the example holder's surface, the region's frame) also HeldPart::run. */
HeldPart describeHeldPart(const pcl::PointCloud<pcl::PointXYZ>& held,
                          const ObjectSurface* holder = nullptr);

/** \brief The radius, from a part's axis, of the ring about it at which a loop must find room
 * to go round it: twice the part's `radius` (one radius out from its surface) plus `clearance`.
 * Each part is asked with its own radius and its own holder's clearance (the example's peg with
 * the example rack's, a part found on a new rack with the thickness measured there and the
 * placed rack's): a peg half as thick offers the same room at half the distance. */
float holdRing(float radius, float clearance);

/** \brief `part.free_share` measured on the example's holder (scene frame) where it held the
 * hung object: the room a new holder's part must offer (findHolderParts). */
void measureHeldPartRoom(HeldPart& part, const ObjectSurface& example_holder, float clearance);

/** Where a new holder has a part like the held one (scene frame). */
struct HolderPart {
  Eigen::Vector3f centre = Eigen::Vector3f::Zero(); ///< the fitted held part's centre
  Eigen::Vector3f axis = Eigen::Vector3f::UnitX();  ///< its axis (the held part's, moved)
  double error = 0.0; ///< mean distance of the fitted points to the holder's surface
  /** HeldPart::run moved as the fitted points were (zero when the held part has none). */
  Eigen::Vector3f run = Eigen::Vector3f::Zero();
  float free_share = 1.f; ///< share of the ring about it free of the holder (freeShareRound)
  /** Its own thickness on the placed holder (partRadiusOn, holder_part_room.h), scene units: the
   * fitted segment carries the example peg's radius, the new peg has its own. */
  float radius = 0.f;
};

/**
 * The parts of `holder` (placed) like `part`: `part` carried from the example holder's upright
 * box (`example_holder`, its surface samples) to the same place on the new holder's, turned
 * about the new holder's vertical centre line to params.hang_part_starts azimuths at 5 heights
 * within params.hang_search of its height, each fitted onto the holder by DF-ICP with rotation
 * free and no scale; kept when its axis's angle to the horizontal (its run's, with
 * params.hang_slope_from_normals and a run) is within params.hang_axis_degrees of the
 * example's, and when the ring about it (holdRing) is free of
 * the holder for at least the share it was about the example's part less
 * params.hang_room_slack (part.free_share, when measured: a peg offers a loop room all round
 * it, a post's side half); fits within the part's half length and 15 degrees of a better one
 * dropped. The best 4 (smallest error) first.
 */
std::vector<HolderPart> findHolderParts(const HeldPart& part,
                                        const pcl::PointCloud<pcl::PointXYZ>& example_holder,
                                        const PlacedCandidate& holder, const Eigen::Vector3f& up,
                                        const SynthesisParameters& params);

/**
 * `placed[hung]` hung on `placed[holder]` through one of `parts` (see the file comment): for
 * each part, both ways round about up, the carried part's centre on the found part's centre or
 * slid by its half length along it either way, and its box's horizontal axes in either order,
 * let down onto it (hangOnHolder), then going more than half way round the holder's own samples
 * somewhere along the part within the object's reach (gapAlongHolderPart, at the found part's
 * own thickness: the part itself in the loop, not its axis line; with params.hang_over_part,
 * something of it straight over the part, as a handle's top on a peg); of those that
 * rest on it free of it (no sample
 * deeper than `depth_tolerance`, at most params.penetration_fraction inside; with
 * params.hang_settle_dense, lifted clear by settleOnHolder when it still goes round the part
 * there), the one whose carried held part lies nearest the holder's surface. \return true with
 * `placed[hung]` moved, its ibs_motion with it, and `error` that mean distance; false when none
 * rests free on any part (placement kept)
 */
bool hangThroughHeldPart(std::vector<PlacedCandidate>& placed, std::size_t hung, std::size_t holder,
                         const HeldPart& part, const std::vector<HolderPart>& parts,
                         const Eigen::Vector3f& up, float contact, float depth_tolerance,
                         const SynthesisParameters& params, float& error);

} // namespace ibs
} // namespace pcl
