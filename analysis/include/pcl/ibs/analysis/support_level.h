#pragma once
/**
 * \file support_level.h
 * A support claim whose two objects stand with their feet level is not a support.
 *
 * The contact gate (support_claims.h) keeps every support claim of a pair that touches. Two
 * objects standing side by side on the table touch too, and described alone such a pair can
 * look like one box on another to the classifier (mOSD test60: two boxes on the table, 1.7 mm
 * apart, claimed one on the other). Physics tells them apart without a classifier: X resting on
 * Y stands on Y's top, so X's lowest point is above Y's lowest by Y's height; side by side on
 * one support, their lowest points are at the same height. So a support claim X on Y is kept
 * only when X's lowest sample is higher than Y's lowest by more than the contact tolerance (the
 * gate's: contact_spacings x the coarser sample spacing of the two, or contact_distance when
 * set): each lowest sample lies within about a spacing of its object's lowest surface point,
 * and a scan's noise adds as much. No number of its own.
 *
 * What it cannot tell: X on a support thinner than the tolerance (a cup on a CD case; the same
 * limit as the plane contact of plane_contact.h). The support plane itself (the table) is such
 * a support by construction, a plate seen from above whose lowest samples are its top's
 * noise, so a claim of X on the plane is never changed here; contact with it is the plane
 * contact's job.
 */
#include <pcl/ibs/analysis/relation_metrics.h>
#include <pcl/ibs/analysis/scene_interactions.h>
#include <pcl/ibs/analysis/support_claims.h>

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <Eigen/Core>

#include <cstdint>
#include <string>
#include <vector>

namespace pcl {
namespace ibs {

/** A support claim the level rule changed. */
struct LevelRuleChange {
  DirectedPair pair;
  std::string from, to;
  double rise = 0.0;      ///< the upper object's lowest sample minus the lower's, along up
  double tolerance = 0.0; ///< what the rise had to exceed
};

/**
 * Every claim X on_top_of Y or Y supports X (X rests on Y) in `claims` where Y is not
 * `plane_label` and X's lowest sample along `up` is not higher than Y's by more than the
 * tolerance becomes names.beside_higher (X to Y) or names.beside_lower (Y to X). Claims of
 * objects that `samples` or `interactions` lack are kept. \returns the changes, in pair order.
 * \throws std::runtime_error (one line) if `up` is not a finite non-zero vector or the
 * tolerance is negative or not finite.
 */
std::vector<LevelRuleChange>
gateSupportByLevel(PairLabels& claims, const pcl::PointCloud<pcl::PointXYZL>& samples,
                   const SceneInteractions& interactions, std::uint32_t plane_label,
                   const Eigen::Vector3f& up, const InteractionParameters& params = {},
                   const SupportClassNames& names = {});

} // namespace ibs
} // namespace pcl
