#pragma once
/**
 * \file plane_rest.h
 * An object resting on a scan's table told by geometry: its lowest sample lies on the table's
 * plane, and nothing it could rest on instead lies under it.
 *
 * Why. The model describes each object-table pair from its IBS, and an object standing on the
 * completed table can still be called `interlocked` (a loop of the IBS round its foot where the
 * completion leaves a gap) or `loosely_above` (mOSD test55's tin; 64 of the 114 misses of the
 * simulated scans of seed 2027, docs/scan_metrics.md). Whether X stands on the table is a claim
 * about contact, which the samples can support without the descriptor: X's lowest sample is at
 * the plane's height within the contact tolerance (plane_contact.h), and no other object is
 * under X (an object whose top is not above X's lowest sample by more than the tolerance and
 * whose footprint on the plane overlaps X's: a book X lies on, the lower box of a stack). Then
 * the scan shows X on the table whatever the model's class, and the claim X on_top_of table /
 * table supports X replaces it. A thin support under X (a CD case, thinner than the tolerance)
 * is not told apart; the guard keeps it from being skipped only when it is a scene object.
 */
#include <pcl/ibs/analysis/relation_metrics.h>
#include <pcl/ibs/analysis/scene_interactions.h>
#include <pcl/ibs/analysis/support_claims.h>

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <Eigen/Core>

#include <cstdint>
#include <set>
#include <string>
#include <vector>

namespace pcl {
namespace ibs {

/** The objects (labels, the plane's excepted) that could rest on another object than the
 * plane: some object Z (not the plane) either has its highest sample at most X's lowest sample
 * plus the two objects' contact tolerances (`params`: contact_spacings x the object's spacing,
 * or contact_distance) and a footprint that overlaps X's (the convex hulls of their samples
 * projected along `up`), or touches X (`interactions`) with its lowest sample lower than X's by
 * more than the two tolerances. \throws std::runtime_error (one line) on a zero or non-finite up or
 * a negative tolerance. */
std::set<std::uint32_t> objectsOverOthers(const pcl::PointCloud<pcl::PointXYZL>& samples,
                                          const SceneInteractions& interactions,
                                          std::uint32_t plane_label, const Eigen::Vector3f& up,
                                          const InteractionParameters& params = {});

/** One claim claimPlaneRests changed. */
struct PlaneRestChange {
  DirectedPair pair;
  std::string from, to;
  double height = 0.0; ///< the object's lowest sample above the plane's height, along up
};

/**
 * For every object X that shares IBS with `plane_label`, whose lowest sample along `up` is
 * within the contact tolerance of the plane's height (planeHeight, plane_contact.h) and which
 * is in no objectsOverOthers: a claim of the pair (X, plane) that is not on_top_of becomes
 * on_top_of, a claim of (plane, X) that is not supports becomes supports. Only pairs that hold
 * a claim are changed (a pair the model did not describe stays undescribed). \returns the
 * changes. \throws std::runtime_error as objectsOverOthers.
 */
std::vector<PlaneRestChange> claimPlaneRests(PairLabels& claims,
                                             const pcl::PointCloud<pcl::PointXYZL>& samples,
                                             const SceneInteractions& interactions,
                                             std::uint32_t plane_label, const Eigen::Vector3f& up,
                                             const InteractionParameters& params = {},
                                             const SupportClassNames& names = {});

} // namespace ibs
} // namespace pcl
