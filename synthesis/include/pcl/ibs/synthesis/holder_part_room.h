#pragma once
/**
 * \file holder_part_room.h
 * Whether a part of a holder can pass through a hung object's loop, and whether it does
 * (held_part_hanging.h).
 *
 * A segment fitted onto a holder lies as well on a post's side, at any slope, as on a peg; what
 * tells them apart is the room round them. A peg has open space all round it at a loop's
 * distance from its axis (a handle can go round it); a post's side has the post itself across
 * half of that ring. freeShareRound measures that share of the ring on the example's holder at
 * the held part, and on a new holder at a found part: the same measure asked of both.
 *
 * And a loop goes round the part itself, not round a line: gapRoundHolderPart takes the
 * holder's own samples near the part's axis (within the part's thickness), and measures how far
 * the hung object's samples go round their centre in the upright plane across the part, where
 * a hanging loop lies. The axis line of a part found on a post's side runs out of the post into
 * the bag leaning on it, and seen along that line the bag's body was all round it, like a handle
 * round a peg; in the plane across it the post's own samples have the bag on one side only.
 */
#include <pcl/ibs/object_surface.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <Eigen/Core>

namespace pcl {
namespace ibs {

/** A part of a holder as a segment with a thickness (scene frame). */
struct PartSegment {
  Eigen::Vector3f centre = Eigen::Vector3f::Zero(); ///< the segment's middle
  Eigen::Vector3f axis = Eigen::Vector3f::UnitX();  ///< its direction (unit)
  float half_length = 0.f;                          ///< half its length along axis
  float radius = 0.f;                               ///< the part's thickness about the axis
};

/** \brief Median distance of `points` from the line through `centre` along the unit `axis` (a
 * peg's samples: its radius). 0 when `points` is empty. */
float medianDistanceFromLine(const pcl::PointCloud<pcl::PointXYZ>& points,
                             const Eigen::Vector3f& centre, const Eigen::Vector3f& axis);

/**
 * Share (0-1) of the points of rings about `part`'s axis, at its centre and both ends, of
 * radius `ring`, that are free of `surface`: outside it (by its outward normal at the nearest
 * point) and farther than `clearance` from it. `to_surface` takes scene points into the
 * surface's frame, a similarity (its scale divides the distances back into the scene's unit).
 */
float freeShareRound(const ObjectSurface& surface, const Eigen::Matrix4f& to_surface,
                     const PartSegment& part, float ring, float clearance);

/**
 * Largest gap of directions (degrees) that `hung` samples leave round the centre of the `holder`
 * samples lying within 2 part.radius of the part's segment (the part's own samples), in the
 * upright plane across the part's axis there (normal: the axis's horizontal direction; up `up`):
 * under 180, the hung object's loop goes more than half way round the part itself, as a handle
 * hanging from a peg does. Only hung samples within `slab` of that plane count, so what the
 * axis runs into further along it (a bag's body leaning on a post) is not round it. Both clouds
 * are placed by their placements. 360 when fewer than 3 holder samples lie there (no part
 * there), fewer than 3 hung samples lie in the slab, or one of them lies within part.radius of
 * that centre in the plane (the hole not free: a body over the part, as a bag's side pressed
 * against a post). With `over` > 0, also 360 when no hung sample there lies above the centre
 * within `over` of the vertical through it: the object is not over the part (two handles
 * either side of a part running between them).
 */
float gapRoundHolderPart(const pcl::PointCloud<pcl::PointXYZ>& holder,
                         const Eigen::Matrix4f& holder_placement,
                         const pcl::PointCloud<pcl::PointXYZ>& hung,
                         const Eigen::Matrix4f& hung_placement, const PartSegment& part,
                         const Eigen::Vector3f& up, float slab, float over = 0.f);

/**
 * The smallest gapRoundHolderPart over the upright planes across `part`'s axis at steps of
 * `slab` within `reach` of part.centre along it, each taken about the holder's own samples
 * within `slab` of that place along the part (a short segment there, part.radius thick).
 * A loop may go round the part anywhere along it: a bag's single handle over the middle of its
 * depth lies a few centimetres along the part from where the example's handle lay (at its bag's
 * edge), so one plane at the carried place misses it. A plane counts only where the holder's
 * samples near the axis line go on at least 2 `slab`s past it both ways, measured across the
 * upright planes (the part continues through the loop): a loop hooked over a peg's end cap is
 * round the part's tip, not on it. `over` as gapRoundHolderPart's.
 */
float gapAlongHolderPart(const pcl::PointCloud<pcl::PointXYZ>& holder,
                         const Eigen::Matrix4f& holder_placement,
                         const pcl::PointCloud<pcl::PointXYZ>& hung,
                         const Eigen::Matrix4f& hung_placement, const PartSegment& part,
                         const Eigen::Vector3f& up, float slab, float reach, float over = 0.f);

/**
 * The thickness of the holder's part along `part`'s axis: the median distance from the axis of
 * the holder's samples (placed by `holder_placement`) within 2 part.radius of the segment (its
 * own samples, as gapRoundHolderPart takes them). `fallback` when fewer than 3 lie there.
 */
float partRadiusOn(const pcl::PointCloud<pcl::PointXYZ>& holder,
                   const Eigen::Matrix4f& holder_placement, const PartSegment& part,
                   float fallback);

} // namespace ibs
} // namespace pcl
