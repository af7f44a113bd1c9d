#pragma once
/**
 * \file ibs_layout.h
 * The layout part of a relation descriptor: where the IBS lies in the up-axis frame of the
 * reference object, from samples spread over the whole IBS rather than its close parts. Not in
 * the thesis; an opt-in part (RelationParameters::layout_samples) beside the parts of 3.4.
 *
 * Why: the importance sampling of thesis 3.4.2 weighs a triangle by (1 - d / D)^20 and by the
 * angle of its generating sample, so the samples sit where the two objects are close. What
 * tells "under a table top" from "under a hole cut in it", or "in a closed box" from "in the
 * same box without its lid", is the IBS *above* the reference: a flat sheet with normals
 * straight down close to it in the first case, a cap rising through the opening, far from both
 * objects and tilted, in the second. That part gets almost no importance samples, so the four
 * parts of 3.4 barely see it (issue 23, the cutout group). The layout part counts samples drawn
 * with a linear distance fall-off and no angle cut-off, and bins them by
 *   zone: the sample's height along up against the reference's extent [low, high]: below
 *         (h < low), beside (low <= h <= high), above (h > high);
 *   direction: angle(normal toward the reference, up) in kLayoutDirectionBins over [0, pi];
 * as a zone x direction histogram, then their distance to the objects in kLayoutDistanceBins
 * over [0, range) (range = the distance histogram's, 0.5 x the pair's diagonal). Both halves
 * are normalised by the sample count, so each sums to 1.
 */
#include <pcl/ibs/point_types.h>

#include <pcl/point_cloud.h>

#include <Eigen/Core>

#include <cstddef>
#include <vector>

namespace pcl {
namespace ibs {

/** Height zones of the layout part: below, beside and above the reference object. */
constexpr int kLayoutZones = 3;
/** Direction bins of the layout part over [0, pi] (coarser than 3.4.3's 10: the samples are
 * split into three zones). */
constexpr int kLayoutDirectionBins = 5;
/** Distance bins of the layout part over [0, range). */
constexpr int kLayoutDistanceBins = 5;
/** Samples of the layout part where a tool needs one and the user named none: the honest
 * benchmark's (scripts/benchmark.sh), half of 3.4.2's importance samples (the part has 20 bins). */
constexpr std::size_t kDefaultLayoutSamples = 500;
/** Values of the layout part: zone x direction, then distance. */
constexpr int kLayoutSize = kLayoutZones * kLayoutDirectionBins + kLayoutDistanceBins;

/**
 * The layout part of `samples` (normals toward the reference object, as IBSSample has them).
 * `low` / `high` are the reference object's lowest and highest point along `up` (unit), `range`
 * the distance range. Samples with a non-finite position, normal or distance, or a zero normal,
 * are skipped. Returns false (out empty, PCL_ERROR) if no sample is usable, low > high or
 * range <= 0.
 */
bool ibsLayoutHistogram(const pcl::PointCloud<IBSSample>& samples, const Eigen::Vector3f& up,
                        float low, float high, float range, std::vector<float>& out);

} // namespace ibs
} // namespace pcl
