#pragma once
/**
 * \file combination_adjustment.h
 * What a combination of independently fitted objects still needs before it is judged, besides
 * resting on its supports (support_contact.h); the thesis fits each object alone and keeps a
 * combination only when nothing penetrates.
 *
 * Clearing an overlap. Two fits that overlap deeper than the contact band (a chair's armrest
 * 2 cm into a desk's apron) are a placement away from a valid scene: the smaller object (not a
 * support) is slid across up by the shortest of a few tried shifts (16 directions, and up and
 * down for an object that stands on nothing, such as a bag on a peg; 1-3 x the depth, at most
 * SynthesisParameters::max_clearing_shift of its diagonal) that clears it
 * of every other object, to within the contact band if a shift gets it there, else to within
 * the penetration tolerance; heights stay, so an object on the floor stays on it, and one on a
 * support's flat top stays on it unless slid past its edge (which the oracle's centre-of-mass
 * test of placement_oracle.h then sees; the slide does not check it).
 *
 * Hanging: see hangOnHolder.
 *
 * It moves whole objects; the combination's score is the eq. 6.2 error at the moved poses.
 */
#include <pcl/ibs/synthesis/candidate_object.h>
#include <pcl/ibs/synthesis/placement_penetration.h>
#include <pcl/ibs/synthesis/synthesis_example.h>
#include <pcl/ibs/synthesis/synthesis_parameters.h>

#include <Eigen/Core>

#include <vector>

namespace pcl {
namespace ibs {

/** One object of a combination: the example object it replaces, the candidate, its pose. */
struct PlacedCandidate {
  const ExampleObject* object = nullptr;                   ///< the example object replaced
  CandidateObject* candidate = nullptr;                    ///< the new object
  Eigen::Matrix4f placement = Eigen::Matrix4f::Identity(); ///< its own frame -> scene
  /** Where the example's IBS was carried (ObjectFit::carry of the holder of a hung object, or
   * of the holder itself): its distances are measured to the IBS moved so. */
  Eigen::Matrix4f ibs_motion = Eigen::Matrix4f::Identity();
};

/** eq. 6.2 at `placement`: sum over the example object's feature points of |d_current -
 * d_original|, d_current the exact distance to the placed candidate (scene units). */
double distanceErrorAt(const PlacedCandidate& placed, const SynthesisParameters& params);

/**
 * Penetration of `placed[i]` with every other object (the worst depth and share); `contact` is
 * the band of mutualPenetration.
 */
Penetration penetrationWithOthers(std::vector<PlacedCandidate>& placed, std::size_t i,
                                  float contact, const SynthesisParameters& params);

/**
 * Slides `placed[mover]` across `up` by the shortest tried shift after which it penetrates no
 * other object beyond `depth_tolerance` and params.penetration_fraction (see the file comment);
 * true when one was found (placement updated), false when none clears it (placement kept).
 * `depth` is the current penetration depth, the unit of the tried shifts.
 */
bool clearPenetration(std::vector<PlacedCandidate>& placed, std::size_t mover, float depth,
                      const Eigen::Vector3f& up, float contact, float depth_tolerance,
                      const SynthesisParameters& params);

/**
 * Resting (SynthesisParameters::rest_on_support, max_support_slide): `placed[object]` put on
 * `placed[support]`, its lowest point on the support's surface under it (supportHeightUnder),
 * where its fit put it if it rests stably there (restsStably, on the support's dense samples),
 * else slid across `up` by the shortest tried shift after which it does (see
 * max_support_slide).
 * \return true with `placed[object]` moved (`lift` along up, `slide` across it), false when
 * nothing of the support holds it within the slide (placement kept)
 */
bool restOnSupport(std::vector<PlacedCandidate>& placed, std::size_t object, std::size_t support,
                   const Eigen::Vector3f& up, const SynthesisParameters& params, float& lift,
                   float& slide);

/** The surface samples of `holder` within `reach` of a sample of `hung` (scene coordinates,
 * the example's): where the holder held it (the peg in a bag's handle). */
pcl::PointCloud<pcl::PointXYZ>::Ptr heldRegion(const pcl::PointCloud<pcl::PointXYZ>& hung,
                                               const pcl::PointCloud<pcl::PointXYZ>& holder,
                                               float reach);

/**
 * Hanging by the held region (SynthesisParameters::hang_starts): `placed[hung]` stood upright
 * and moved by the rigid motion about `up` that puts `held` (the example holder's held region,
 * scene coordinates, carried from the example object's upright box, `placed[hung].object->
 * samples`, to the same place on the hung object's, either way round) on `placed[holder]`'s
 * surface, free of the holder
 * (no sample deeper than `depth_tolerance`, at most params.penetration_fraction inside), the
 * best such fit from the tried starts (see hang_starts).
 * \return true with `placed[hung]` moved, its ibs_motion with it, and `error` the mean
 * distance of the moved held region to the holder; false when no start ends free of it
 */
bool hangOnHeldRegion(std::vector<PlacedCandidate>& placed, std::size_t hung, std::size_t holder,
                      const pcl::PointCloud<pcl::PointXYZ>::ConstPtr& held,
                      const Eigen::Vector3f& up, float contact, float depth_tolerance,
                      const SynthesisParameters& params, float& error);

/**
 * Hanging. A hung object (ExampleObject::hangs_on) is held by its holder from below: moved
 * along `up` to the nearest height, within params.hang_search of its height either way, at
 * which it is free of the holder (no sample deeper than `contact` in the other) while a little
 * lower it is not (the rack's peg at the top of the bag's handle, or under its body's top face:
 * which, the oracle judges). Heights are tried outward from the fit's, every `contact` (at
 * least 1/16 of the range: a peg in a handle's loop is free over 1.5-3.5 cm), and the first
 * held one found refined by bisection to a quarter of `contact`.
 * \return true with `placed[hung]` moved and `shift` the distance along up, false when no
 * height in the range is held (placement kept)
 */
bool hangOnHolder(std::vector<PlacedCandidate>& placed, std::size_t hung, std::size_t holder,
                  const Eigen::Vector3f& up, float contact, const SynthesisParameters& params,
                  float& shift);

/**
 * Settling a hung object with the dense samples (SynthesisParameters::hang_settle_dense):
 * `placed[hung]`, let down onto `placed[holder]` by hangOnHolder's sparser samples, is lifted
 * along `up` by the least amount (to a quarter of `contact`) within `max_lift` after which the
 * two objects' denseSolid samples find no sample deeper than `contact` in the other. A thin
 * handle let down between sparse samples can sink into a peg by more than the penetration
 * tolerance.
 * \return true with `placed[hung]` moved and `lift` (0 when already clear), false when even
 * `max_lift` does not clear it (placement kept)
 */
bool settleOnHolder(std::vector<PlacedCandidate>& placed, std::size_t hung, std::size_t holder,
                    const Eigen::Vector3f& up, float contact, float max_lift,
                    const SynthesisParameters& params, float& lift);

} // namespace ibs
} // namespace pcl
