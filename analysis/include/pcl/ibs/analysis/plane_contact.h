#pragma once
/**
 * \file plane_contact.h
 * Contact with a scan's table read from its plane as well as from its samples.
 *
 * The contact gate (support_claims.h) says X touches Y when the closest samples of the two are
 * within a few sample spacings (scene_interactions.h). A one-sided scan does not see the table
 * all round an object's foot: behind the object (its shadow) and behind other objects there are
 * no table points, so an object standing on the table can be centimetres from the nearest table
 * sample while its own lowest points are at the table's height (mOSD learn33: object 4's
 * lowest point 2.3 mm above the table's plane, the nearest table point 28 mm away, 2.2 of the
 * table's sample spacings; the gate dropped its support when the table was not completed). The
 * table is a plane, known far better than its sampling: its height is the median of its samples'
 * heights along up. So X also touches the table when X's lowest sample is within
 * contact_spacings x X's own sample spacing of that height (X's lowest surface point lies
 * within about one of X's spacings of its lowest sample, and a scan's noise adds as much; the
 * plane adds no sampling gap of its own). An object on a box stands a box height above the
 * table and does not touch it by this rule either, so the transitive error stays removed; what
 * it cannot tell is an object on a support thinner than its tolerance (a CD case on the table).
 */
#include <pcl/ibs/analysis/scene_interactions.h>

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <Eigen/Core>

#include <cstddef>
#include <cstdint>
#include <map>
#include <optional>

namespace pcl {
namespace ibs {

/** \throws std::runtime_error (one line, starting with `what`) if `up` is not a finite non-zero
 * vector or the contact tolerance of `params` is negative or not finite. */
void checkPlaneContactInputs(const Eigen::Vector3f& up, const InteractionParameters& params,
                             const char* what);

/** The contact tolerance of an object of sample spacing `spacing`: params.contact_distance when
 * set, else params.contact_spacings x spacing. */
double contactTolerance(const InteractionParameters& params, double spacing);

/** The plane's height along the unit `up`: the median height of the samples labelled
 * `plane_label` (they lie on it up to noise, and a few stray ones do not move it); NaN if there
 * are none. */
double planeHeight(const pcl::PointCloud<pcl::PointXYZL>& samples, std::uint32_t plane_label,
                   const Eigen::Vector3f& up);

/** A support plane found in a scene: its index in the interactions, the unit up and the plane's
 * height along it (planeHeight). */
struct PlaneInScene {
  std::size_t index = 0;
  Eigen::Vector3f up = Eigen::Vector3f::UnitZ();
  double height = 0.0;
};

/** The plane labelled `plane_label` in `interactions` and `samples`; nothing if it is not among
 * the interactions or has no samples (the rules that add contact with it then add none). */
std::optional<PlaneInScene> findPlane(const SceneInteractions& interactions,
                                      const pcl::PointCloud<pcl::PointXYZL>& samples,
                                      std::uint32_t plane_label, const Eigen::Vector3f& up);

/** Each label's lowest sample height along the unit `up`. */
std::map<std::uint32_t, double> lowestHeights(const pcl::PointCloud<pcl::PointXYZL>& samples,
                                              const Eigen::Vector3f& up);

/**
 * Marks as touching every object that shares IBS with `plane_label` (a finite gap in
 * `interactions`) and whose lowest sample along `up` is within `params.contact_spacings` x its
 * own sample spacing (or `params.contact_distance`, when that is set) of the plane's height (the
 * median height of its samples). Contacts already marked are kept. \returns the number of pairs
 * newly marked. Nothing changes if the plane has no samples or is not in `interactions`.
 * \throws std::runtime_error (one line) if `up` is not a finite non-zero vector or the
 * tolerance is negative or not finite.
 */
std::size_t addPlaneContacts(SceneInteractions& interactions,
                             const pcl::PointCloud<pcl::PointXYZL>& samples,
                             std::uint32_t plane_label, const Eigen::Vector3f& up,
                             const InteractionParameters& params = {});

} // namespace ibs
} // namespace pcl
