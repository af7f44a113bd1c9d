#pragma once
/**
 * \file hidden_contact.h
 * Contact with a scan's table where the scan cannot show the gap: the space under an object's
 * lowest seen points is hidden from the camera.
 *
 * Why. The contact gate (support_claims.h) drops a support claim when the pair's closest
 * samples are more than the tolerance apart, and the plane contact (plane_contact.h) restores
 * it only when the object's lowest sample is at the table's height. A camera looking down at
 * 30-60 degrees often sees neither: an object's foot hidden behind another object in front of
 * it (simulated scans of seed 2027: 24 of the 25 supports the gate dropped were objects on the
 * table, their closest samples 8-99 mm from the table's). Whether a gap is there is a question
 * the scan can answer: a point q under X is seen empty when the camera's ray through q returns
 * a surface farther than q (beyond the sensor's noise at that depth), and hidden when the
 * return is nearer (another object, or X itself, is in front of q) or missing. So: probe the
 * column under X's lowest seen points, down to the plane's height; when most of the probes
 * that have a return are hidden, the gap is not seen, and if no other object could be under X
 * (objectsOverOthers, plane_rest.h: the top of a stack stays off the table), X touches the
 * table. A box 3 cm above the table seen from above is not given contact: the camera sees the
 * table through the gap under its lower edge. What it cannot tell: a rounded object (a bowl, a
 * roll lying down) whose lowest seen points are on its flank, the gap under them seen empty and
 * its contact behind its own silhouette.
 *
 * The noise is Kinect's (Khoshelham and Elberink 2012: sigma_z = 1.5 mm x z^2, z in metres,
 * the form the simulated scans and support_plane.h assume). The probes are read off the seen
 * points (the scan before completeSupportPlane filled the table: a filled point would say the
 * camera saw the table there), in the frame whose origin is the camera.
 */
#include <pcl/ibs/analysis/scene_interactions.h>

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <Eigen/Core>

#include <cstddef>
#include <cstdint>

namespace pcl {
namespace ibs {

struct HiddenContactParameters {
  /** Depth noise: sigma = depth_noise x z^2 (metres; Kinect: 1.5e-3). */
  float depth_noise = 1.5e-3f;
  /** A probe's return differs from its depth when it is more than this many sigmas away. */
  float noise_sigmas = 3.f;
  /** The gap is seen when at least this share of the probes with a return are seen empty. */
  float seen_share = 0.5f;
  /** No hidden contact for X when another object's seen points lie in the gap under X (above
   * the plane beyond X's tolerance, at most X's lowest seen point plus it) inside X's footprint,
   * or round X's foot (X's probed points inside their footprint): X may rest on that object,
   * whose face under X or top round it the camera sees, though the samples show no contact and
   * its top is not level under X (a catalogue across a book, a box on it). Off: only
   * objectsOverOthers keeps X off the table, the rule as first written (it added 4 false pairs
   * on the mOSD test scans, the guard 3; on dev seed 101 and the learn scans it removed no true
   * contact; docs/scan_metrics.md). */
  bool seen_under_guard = true;
};

/**
 * Marks as touching `plane_label` every object X that shares IBS with it (a finite gap), does
 * not touch it yet, is in no objectsOverOthers (plane_rest.h), and whose gap to the plane the
 * camera at `camera` cannot see (and, with `params.seen_under_guard`, under which no other
 * object's seen points lie): of the probes under X's lowest seen points (every `seen`
 * point of X within one sample spacing of X's lowest, probed every sample spacing from there
 * down to the plane's height plus X's contact tolerance), fewer than `params.seen_share` of
 * those whose ray has a return are seen empty. The plane's height and the tolerance are
 * plane_contact.h's; `samples` are the IBS samples, `seen` the scan's points (labelled, before
 * any completion). A ray's return is the seen point whose direction from the camera is nearest
 * the probe's, within 1.5 times the median angle between neighbouring seen points (else no
 * return). \returns the number of pairs newly marked. \throws std::runtime_error (one line) on a
 * bad up, tolerance, camera or noise parameter.
 */
std::size_t addHiddenPlaneContacts(SceneInteractions& interactions,
                                   const pcl::PointCloud<pcl::PointXYZL>& samples,
                                   const pcl::PointCloud<pcl::PointXYZL>& seen,
                                   std::uint32_t plane_label, const Eigen::Vector3f& up,
                                   const Eigen::Vector3f& camera,
                                   const InteractionParameters& contact = {},
                                   const HiddenContactParameters& params = {});

} // namespace ibs
} // namespace pcl
