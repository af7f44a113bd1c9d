#pragma once
/**
 * \file peg_linking.h
 * Does a loop of one object go round a peg of another, by geometry alone (the oracle's hanging
 * test; no IBS, nothing of the synthesis)? Two steps:
 *
 * - The pegs: cylinders among the holder's surface samples (PCL's SACSegmentationFromNormals,
 *   SACMODEL_CYLINDER, largest first), each axis kept as far as the holder really goes: from
 *   the inliers' middle both ways while the axis point is inside the holder's solid (so a peg's
 *   free end stops at its end cap, and its root runs on through the post it stands out of).
 * - The loop: seen along the axis, the hung object's samples nearest the axis segment in each
 *   of `bins` directions round it (the mean of those within `rim_band` of the nearest), joined
 *   in order, are the rim of the hole the axis passes through (a ring's inner rim; a bag's
 *   handle above and its body's top below). Nearest the segment, not the line: a bent hook's
 *   piece, run on as a line past its kink, passes other parts of a bag (its second handle, its
 *   body) that are nearer the line than the handle round the piece, and taken for the rim they
 *   put the crossing out there (the shipped coat rack, issue 22's ninth pass). With a sample in
 * every direction, the rim is closed and the cone from its centroid spans it; the Gauss linking
 * number of the rim with the axis segment (closed far from the rim) is the signed count of the
 * segment's crossings of that cone. A ring round the peg links it (1); the same ring hooked over
 * the peg's free end has its rim past the end cap (0); beside the peg the rim is not closed. The
 * rim has one point per direction, so it winds once round the axis line: the count is 0 or
 *   +-1 unless the rim folds back. A rim whose centroid lies on the axis (a ring concentric with
 *   the peg, which a hung ring is not) makes the cone's apex a crossing shared by every triangle,
 *   and the count there depends on rounding; nothing here handles that case.
 */
#include <Eigen/Core>

#include <cstddef>
#include <functional>
#include <vector>

namespace pcl {
namespace ibs {

/** \brief A cylinder of the holder: its axis line and how far the holder goes along it. */
struct PegAxis {
  Eigen::Vector3f point = Eigen::Vector3f::Zero();      ///< on the axis
  Eigen::Vector3f direction = Eigen::Vector3f::UnitX(); ///< unit
  float radius = 0.f;                                   ///< the fitted cylinder's
  float from = 0.f;        ///< the axis inside the holder: point + t direction, t >= from ...
  float to = 0.f;          ///< ... and t <= to
  std::size_t inliers = 0; ///< samples within the fit distance of the cylinder
};

/** \brief What the loop test finds for one peg. */
struct PegLink {
  bool closed = false;   ///< the hung object has samples in every direction round the axis
  int linking = 0;       ///< linking number of its rim with the axis segment [from, to]
  float crossing = 0.f;  ///< t of the axis's crossing of the rim's cone (the first, if several)
  float gap_deg = 360.f; ///< widest direction round the axis with no sample of the hung object
};

/** Up to `max_pegs` cylinders of radius in [min_radius, max_radius] among `points` (with their
 * unsigned `normals`), each with at least `min_inliers` samples within `distance` of it, their
 * axes cut to where `inside` (the holder's solid) holds. */
std::vector<PegAxis> findPegs(const std::vector<Eigen::Vector3f>& points,
                              const std::vector<Eigen::Vector3f>& normals, float distance,
                              float min_radius, float max_radius, std::size_t max_pegs,
                              std::size_t min_inliers,
                              const std::function<bool(const Eigen::Vector3f&)>& inside);

/** The loop test of `hung` (surface samples) round `peg`; `reference` fixes which way round
 * the directions are counted from (any vector not along the axis, e.g. down). */
PegLink linkWithPeg(const std::vector<Eigen::Vector3f>& hung, const PegAxis& peg,
                    const Eigen::Vector3f& reference, std::size_t bins = 36,
                    float rim_band = 0.005f);

} // namespace ibs
} // namespace pcl
