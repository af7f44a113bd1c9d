#pragma once
/**
 * \file relation_extraction.h
 * From a scene to the relationship descriptor of one object with respect to another (thesis
 * 3.4): sample the objects, compute the IBS (with penetration refinement), importance-sample
 * IBS(a, b) and estimate its descriptors. The `features` and `classify` commands, and the data
 * set feature extraction, all go through here, so a descriptor means the same everywhere.
 */
#include <pcl/ibs/analysis/scene_ibs.h>
#include <pcl/ibs/features/relation_descriptor.h>
#include <pcl/ibs/filters/scene_sampler.h>
#include <pcl/ibs/ibs_computation.h>
#include <pcl/ibs/ibs_mesh.h>
#include <pcl/ibs/point_types.h>
#include <pcl/ibs/scene.h>

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <Eigen/Core>

#include <cstddef>
#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <utility>

namespace pcl {
namespace ibs {

/** Importance sampling and descriptor settings of one relation. */
struct RelationParameters {
  /** Importance samples on IBS(a, b) (thesis 3.4.2); the descriptors are computed on them. */
  std::size_t ibs_samples = 1000;
  /** Seed of the importance sampling. */
  unsigned seed = 1;
  /** Range of the distance histogram: false, 0.5 x the diagonal of both objects' box (thesis
   * 3.4.3); true, of the reference object's box alone. Why the option: a community relation
   * (scene_contexts.h) often has a whole room on its other side, whose diagonal puts every
   * sample of a chair under a desk into the first bin; measured from the reference, the
   * histogram says how far the surroundings are at the reference's own scale, and it differs
   * between the two directions of a relation. */
  bool distance_from_reference = false;
  /** d_diag of eq. 3.3 in the importance weights (1 - d / D)^20: false, the diagonal of both
   * objects' box (as for a pair described alone); true, of the reference object's box alone.
   * Why the option: with a wall or a floor on the other side D is metres, so the weights stay
   * high far from the contact and the samples spread over the bisector's sheet beyond the
   * reference's edges, whose extent is set by the rest of the room: two pictures on walls,
   * one 17 cm from a corner, had PFH means half an L1 apart (seed 83). Measured from the
   * reference, the samples stay where it meets the other side, at its own scale. */
  bool importance_from_reference = false;
  /** Samples of the layout part (features/ibs_layout.h): 0 (default), no layout part, and the
   * descriptors are those of thesis 3.4 alone. N > 0: N more samples on IBS(a, b), drawn with
   * a linear distance fall-off ((1 - d / D)^1) and no angle cut-off (90 degrees) instead of
   * 3.4.2's (1 - d / D)^20 and 45 degrees, so the far parts of the IBS (the cap through a hole
   * in a table top, through an open lid) get samples; they give RelationDescriptor::layout and
   * change no other part. */
  std::size_t layout_samples = 0;
  /** Betti numbers weighted by cycle size (features/betti_holes.h): a hole of IBS(a, b) whose
   * rim is shorter than this many times its distance from the objects is not counted in b1.
   * 0 (default): the thesis's Betti numbers (3.4.1), every loop counted. The rule's value is
   * kHoleRimRatio = 2 pi: no material of the two objects can pass through such a hole. */
  float betti_hole_rim_ratio = 0.f;
  /** Threads of the shape descriptor's pair loop (0 = all cores). Set 1 when pairs are
   * themselves processed in parallel. */
  unsigned shape_threads = 0;
};

/** Everything from a scene to a descriptor. The defaults are stated here once: object sampling
 * 1000 per object (the descriptor's own sample count is RelationParameters::ibs_samples, so
 * the IBS need not be finer than that), the IBS's own parameters as IBSParameters has them
 * except the contact rule (see `ibs`). */
struct PairDescriptionParameters {
  SceneSamplingParameters sampling = [] {
    SceneSamplingParameters s;
    s.samples_per_object = 1000;
    return s;
  }();
  /** The IBS's parameters, with the scene-diagonal contact rule (IBSParameters::
   * contact_distance = 2e-3) that the relation models, the scan figures, the hierarchy and
   * retrieval were tuned and measured with. With the core's spacing rule at these 1,000
   * samples an object, the mOSD hand-label recall of `classify scans` fell from 89 % to 57 %
   * (objects on the table called tucked under it) and a table's best match in
   * test_relation_retrieval was a box on top (docs/contact.md). contact_distance = 0 gives
   * the core's rule. */
  IBSParameters ibs = [] {
    IBSParameters p;
    p.contact_distance = 2e-3f;
    return p;
  }();
  RelationParameters relation;

  /** The object sampling and IBS part, as computeSceneIBS takes it. */
  SceneIBSParameters sceneIBS() const { return {sampling, ibs}; }
};

/** A short text naming every parameter value that changes a descriptor; equal keys mean equal
 * descriptors (used to key caches). Threads are left out: they change no value. */
std::string parametersKey(const PairDescriptionParameters& params);

/** The parameters as key/value text (what a model file stores, RelationClassifier::save), and
 * back: keys that are missing keep the defaults. \throws std::runtime_error (one line) on a
 * value that is not a number. */
std::map<std::string, std::string> toKeyValues(const PairDescriptionParameters& params);
PairDescriptionParameters descriptionFromKeyValues(const std::map<std::string, std::string>& kv);

/** The points of `samples` with label `label`. */
pcl::PointCloud<pcl::PointXYZ>::Ptr pointsWithLabel(const pcl::PointCloud<pcl::PointXYZL>& samples,
                                                    std::uint32_t label);

/**
 * The descriptor of object `reference` with respect to `other`, from an IBS and the samples it
 * was computed from (InteractionBisectorSurface::getSamples()). `up` is the scene's up axis
 * (unit). The two objects' samples give DIS and the distance range. If importance_samples is not
 * null it receives the samples the descriptors were computed on (normals toward the reference).
 *
 * \throws std::runtime_error (one-line message) if the two objects share no IBS or a descriptor
 * part cannot be computed.
 */
RelationDescriptor describeRelation(const std::shared_ptr<const IBSMesh>& ibs,
                                    const pcl::PointCloud<pcl::PointXYZL>::ConstPtr& samples,
                                    std::uint32_t reference, std::uint32_t other,
                                    const Eigen::Vector3f& up, const RelationParameters& params,
                                    pcl::PointCloud<IBSSample>* importance_samples = nullptr);

/** The scene with objects `a` and `b` only, in the scene's order (up, unit and source kept).
 * \throws SceneError if either is missing or a == b. */
Scene isolatePair(const Scene& scene, std::uint32_t a, std::uint32_t b);

/**
 * The whole pipeline for one ordered pair of a scene, and the one description of a pair that
 * `features`, `classify predict` and the data sets share: the two objects alone (isolatePair:
 * the scene's other objects are left out) are sampled, their IBS computed and `reference`
 * described with respect to `other`, with the scene's up axis. Why the pair alone and not the
 * scene-wide IBS restricted to the pair: the training pairs of pair_dataset.h are two objects
 * alone, so a model only knows that description; and a relation should not change with what
 * else stands nearby (a third object takes a part of the pair's bisector in the scene-wide IBS,
 * which changes its area, its Betti numbers and its importance samples). The scene-wide IBS
 * only says which pairs interact (SceneRelationPipeline). If importance_samples is not null it
 * receives the samples the descriptors were computed on (as describeRelation).
 *
 * \throws SceneError or std::runtime_error (one-line messages) on failure.
 */
RelationDescriptor describeScenePair(const Scene& scene, std::uint32_t reference,
                                     std::uint32_t other, const PairDescriptionParameters& params,
                                     pcl::PointCloud<IBSSample>* importance_samples = nullptr);

/** {a w.r.t. b, b w.r.t. a} from one IBS: the same as describeScenePair(scene, a, b, params)
 * and describeScenePair(scene, b, a, params), for the price of one IBS; the importance samples
 * of each direction go where samples_ab / samples_ba point, if they are not null. */
std::pair<RelationDescriptor, RelationDescriptor>
describeScenePairBothWays(const Scene& scene, std::uint32_t a, std::uint32_t b,
                          const PairDescriptionParameters& params,
                          pcl::PointCloud<IBSSample>* samples_ab = nullptr,
                          pcl::PointCloud<IBSSample>* samples_ba = nullptr);

} // namespace ibs
} // namespace pcl
