#pragma once
/**
 * \file support_relations.h
 * Who rests on whom in a labelled scan, read from its ground-truth segmentation and geometry
 * alone (no IBS, no classifier): the reference against which `classify scans` scores the
 * support relations (X on_top_of Y, Y supports X) that `classify predict` finds.
 *
 * Object X rests on Y when X's lowest points lie on Y's top: in plan view (the plane normal to
 * up) the scene is cut into square cells; in a cell holding points of both, X's lowest point
 * within `max_gap` above Y's highest (or up to `max_gap` below it: sensor noise) is a contact,
 * provided that point is among X's lowest (within `base_band` of X's base, its
 * `base_percentile` height) and, unless Y is flat (a table: its top within `base_band` of its
 * base), Y's point is not (two objects' feet side by side are no contact). A one-sided scan hides
 * Y's top under X, but X's visible bottom edge stands over the visible top of Y around it, so the
 * cells along X's rim see the contact. X rests on Y if at least `min_contact_cells` cells are
 * contacts, or if Y is flat and X's base is within `max_gap` of Y's median height with X's plan
 * centroid inside Y's plan bounds: a table is a plane under all that stands on it, also where
 * the scan saw no contact (a foot hidden behind another object). A box beside a box fails (its
 * lowest points are at table height, far below the other's top), a box on a box passes, and a box
 * on a box on the table rests on the box only.
 */
#include <pcl/ibs/scene.h>

#include <Eigen/Core>

#include <cstddef>
#include <cstdint>
#include <vector>

namespace pcl {
namespace ibs {

struct SupportParameters {
  float cell_size = 0.01f;       ///< plan-view cell, metres
  float max_gap = 0.015f;        ///< |X's low - Y's high| in a contact cell, metres
  float base_band = 0.02f;       ///< a contact's X point is this close to X's base, metres
  float base_percentile = 0.02f; ///< X's base: this fraction of its points lies lower
  std::size_t min_contact_cells = 3;
};

/** X (`supported`) rests on Y (`support`). */
struct SupportRelation {
  std::uint32_t supported = 0;
  std::uint32_t support = 0;
  std::size_t contact_cells = 0;
};

/**
 * Every pair (X, Y) of cloud objects of `scene` where X rests on Y, with `up` the unit up axis
 * (for a Kinect scan, supportPlaneUp of its table). Mesh objects are ignored (this reads scans).
 */
std::vector<SupportRelation> findSupportRelations(const Scene& scene, const Eigen::Vector3f& up,
                                                  const SupportParameters& params = {});

} // namespace ibs
} // namespace pcl
