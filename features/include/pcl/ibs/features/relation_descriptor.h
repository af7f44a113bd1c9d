#pragma once
/**
 * \file relation_descriptor.h
 * The relationship descriptor of an object pair (thesis 3.4, 4.1.2): IBS shape (PFH mean + std),
 * direction and distance histograms, Betti numbers (b1, b2) of IBS(a, b), and the DIS baseline;
 * and their concatenation into the feature sets the thesis compares (table 4.2):
 *   P    = shape                                   250 floats
 *   PDI  = shape + direction                       260
 *   PDD  = shape + direction + distance            270
 *   PDDB = shape + direction + distance + (b1, b2) 272
 *   DIS  = (height displacement, radial separation) 2
 * and the baselines of issue 8, which look at the two objects' bounding boxes only (computed in
 * the analysis layer, pcl/ibs/analysis/box_baseline.h; not part of RelationSignature274):
 *   BOX  = 16 numbers of the two up-aligned boxes   16
 *   DISN = DIS signed (a's centre minus b's) and normalised by the boxes' mean diagonal 2
 *   PDDBN = PDDB + DISN                            274
 * and the opt-in layout part (ibs_layout.h: where the whole IBS lies in the up-axis frame, which
 * the importance samples of 3.4.2 barely see), with the fusions that measure each part:
 *   PDIL     = PDI + layout                        280
 *   PDDBL    = PDDB + layout                       292
 *   PDDBBOX  = PDDB + BOX                          288
 *   PDDBLBOX = PDDB + layout + BOX                 308
 *
 * Directedness: a descriptor is of the *reference* object a with respect to the other object b
 * (thesis 3.4.3 "spatial relations are unidirectional"). The IBS normals are made to point
 * toward the reference (orientToReference); that changes direction (bin i <-> 9 - i) and shape
 * (f1, f3 change sign), not distance, Betti numbers or DIS, which are symmetric.
 *
 * Two views of the same values: RelationDescriptorEstimation is a pcl::Feature emitting one
 * RelationSignature274 (the parts one after the other, offsets in signature_types.h), to save as
 * PCD and search with pcl::KdTreeFLANN; RelationDescriptor holds the parts as vectors, as the
 * classifier uses them (featureParts / concatenate). toRelationDescriptor / toSignature convert.
 *
 * concatenate() emits the raw values. The thesis then scales each feature type to [0, 1] over
 * the data set before the SVM (4.1.2); that needs the whole training set, so it belongs to the
 * classifier, not here. The histogram parts are already in [0, 1]; Betti numbers are counts and
 * DIS is in metres.
 */
#include <pcl/ibs/betti_numbers.h>
#include <pcl/ibs/features/dis.h>
#include <pcl/ibs/features/ibs_histograms.h>
#include <pcl/ibs/features/ibs_shape.h>
#include <pcl/ibs/features/signature_types.h>
#include <pcl/ibs/features/whole_set_feature.h>
#include <pcl/ibs/ibs_mesh.h>
#include <pcl/ibs/point_types.h>

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <Eigen/Core>

#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace pcl {
namespace ibs {

/** \brief The feature sets of thesis table 4.2 and the benchmark's additions. */
enum class FeatureSet { P, PDI, PDD, PDDB, DIS, BOX, DISN, PDDBN, PDIL, PDDBL, PDDBBOX, PDDBLBOX };

/** Every feature set, in the order above. */
const std::vector<FeatureSet>& allFeatureSets();

/** "P", "PDI", "PDD", "PDDB", "DIS", "BOX", "DISN", "PDDBN", "PDIL", "PDDBL", "PDDBBOX",
 * "PDDBLBOX". */
const char* toString(FeatureSet set);
/** Inverse of toString (case-insensitive; "PDDb" as the thesis's table spells it works too). */
bool parseFeatureSet(const std::string& name, FeatureSet& set);

/** \brief The relation descriptor of an ordered pair as plain vectors, part by part. */
struct RelationDescriptor {
  std::uint32_t reference = 0;   ///< object a: the relation is of a with respect to b
  std::uint32_t other = 0;       ///< object b
  std::vector<float> shape;      ///< 2 b^3 (250): per-bin mean, then per-bin std
  std::vector<float> direction;  ///< 10 bins over [0, pi] of angle(normal toward a, up)
  std::vector<float> distance;   ///< 10 bins over [0, 0.5 diagonal]
  std::vector<float> betti;      ///< {b1, b2} of IBS(a, b)
  std::vector<float> dis;        ///< {absolute height displacement, absolute radial separation}
  std::vector<float> box;        ///< BOX baseline (16), empty unless computed
  std::vector<float> dis_signed; ///< DISN baseline {signed height, radial} / mean diagonal
  /** The layout part (ibs_layout.h, kLayoutSize values); empty unless it was asked for
   * (RelationParameters::layout_samples). */
  std::vector<float> layout;
};

/** One feature type of a descriptor, as a feature set uses it. */
struct FeaturePart {
  const char* name; ///< "shape", "direction", "distance", "Betti", "DIS", "box", "DISN", "layout"
  const std::vector<float>* values; ///< points into the descriptor
};

/** The feature types of `set`, in concatenation order (see the table above). */
std::vector<FeaturePart> featureParts(const RelationDescriptor& d, FeatureSet set);

/**
 * The feature vector of one feature set: its featureParts() one after the other. If a part the set
 * needs is empty or holds a NaN, PCL_ERROR is printed and the result is empty.
 */
std::vector<float> concatenate(const RelationDescriptor& d, FeatureSet set);

/** Where a feature set lies in a RelationSignature274: histogram[offset, offset + size); offset
 * -1 for the sets that are not in the signature (BOX, DISN, PDDBN and the layout and fused
 * sets), with their size. */
struct FeatureSetSlice {
  int offset; ///< first value, -1 when not in the signature
  int size;   ///< number of values
};
/** \brief Where a feature set lies in RelationSignature274.
 * \param set the feature set \return its offset and size */
FeatureSetSlice featureSetSlice(FeatureSet set);

/** Length of concatenate(d, set) for the thesis's bin counts (b = 5, 10, 10). */
std::size_t featureSetSize(FeatureSet set);

/** The parts view of a signature (every part full size; NaN values stay NaN). */
RelationDescriptor toRelationDescriptor(const RelationSignature274& signature,
                                        std::uint32_t reference, std::uint32_t other);

/** The signature of a parts view; an empty part becomes NaN. Returns false (with PCL_ERROR, the
 * part NaN) if a non-empty part does not have its layout size. */
bool toSignature(const RelationDescriptor& d, RelationSignature274& signature);

/**
 * The samples of IBS(reference, other) with normals pointing toward `reference`: a sample with
 * label_a == reference is copied, one with label_a == other and label_b == reference gets its
 * normal negated and its labels swapped, samples of other pairs are dropped. Returns the number
 * of samples kept.
 */
std::size_t orientToReference(const pcl::PointCloud<IBSSample>& in, std::uint32_t reference,
                              std::uint32_t other, pcl::PointCloud<IBSSample>& out);

/** {b1, b2} of IBS(a, b) (core's computeBettiNumbers on the pair's polygons; with
 * hole_rim_ratio > 0, holes too small for material to pass are not counted: betti_holes.h).
 * Returns false (and {NaN, NaN}) with a PCL_ERROR when the pair shares no polygon. */
bool bettiFeature(const IBSMesh& ibs, std::uint32_t a, std::uint32_t b, std::vector<float>& out,
                  double hole_rim_ratio = 0.0);

/**
 * The relation descriptor of `reference` w.r.t. `other` as a pcl::Feature: one
 * RelationSignature274 per compute, like pcl::VFHEstimation (see whole_set_feature.h for the
 * failure contract).
 *
 * Inputs: the IBS samples (setInputCloud; any orientation and may hold other pairs too: the
 * samples input[indices] are oriented and filtered with orientToReference), the IBS mesh for the
 * Betti numbers (setIBS), and the two objects' points (setObjects: they give the DIS feature and
 * the distance range 0.5 x their bounding-box diagonal; setDiagonal overrides the range). A part
 * whose input was not given (no IBS: Betti; no objects: DIS) is NaN without being a failure;
 * a part that cannot be computed is NaN and named by getFailureReason().
 *
 * The part estimators are reachable (shapeEstimator() etc.) to change their parameters
 * (threads); their input clouds are set by compute().
 */
class RelationDescriptorEstimation : public WholeSetFeature<IBSSample, RelationSignature274> {
public:
  using Ptr = std::shared_ptr<RelationDescriptorEstimation>;            ///< shared pointer
  using ConstPtr = std::shared_ptr<const RelationDescriptorEstimation>; ///< shared pointer to const
  using SampleCloud = pcl::PointCloud<IBSSample>;     ///< the importance samples (input)
  using ObjectCloud = pcl::PointCloud<pcl::PointXYZ>; ///< an object's points
  using PointCloudOut =
      WholeSetFeature<IBSSample, RelationSignature274>::PointCloudOut; ///< the output cloud type
  using WholeSetFeature<IBSSample, RelationSignature274>::compute;

  RelationDescriptorEstimation() { feature_name_ = "RelationDescriptorEstimation"; }

  /** \brief The IBS the samples were drawn from (for the Betti numbers). \param ibs the IBS */
  void setIBS(const std::shared_ptr<const IBSMesh>& ibs) { ibs_ = ibs; }
  /** \brief Holes of IBS(a, b) whose rim is shorter than this many times their distance from
   * the objects are not counted in b1 (betti_holes.h, kHoleRimRatio).
   * \param ratio 0 (default): the thesis's Betti numbers */
  void setHoleRimRatio(double ratio) { hole_rim_ratio_ = ratio; }
  /** \brief The two objects (for DIS and the distance range).
   * \param reference object a \param other object b */
  void setObjects(const ObjectCloud::ConstPtr& reference, const ObjectCloud::ConstPtr& other) {
    reference_cloud_ = reference;
    other_cloud_ = other;
  }
  /** The relation computed is of `reference` with respect to `other`. */
  void setLabels(std::uint32_t reference, std::uint32_t other) {
    reference_ = reference;
    other_ = other;
  }
  /** Scene up axis for direction and DIS (default +z). */
  void setUpAxis(const Eigen::Vector3f& up) { up_ = up; }
  /** Bounding-box diagonal for the distance range; overrides the one from setObjects. */
  void setDiagonal(float diagonal) { diagonal_ = diagonal; }

  /** \brief The part estimator, to set its parameters. \return the shape estimator */
  IBSShapeEstimation<IBSSample>& shapeEstimator() { return shape_; }
  /** \brief The part estimator, to set its parameters. \return the direction estimator */
  IBSDirectionEstimation<IBSSample>& directionEstimator() { return direction_; }
  /** \brief The part estimator, to set its parameters. \return the distance estimator */
  IBSDistanceEstimation<IBSSample>& distanceEstimator() { return distance_; }
  /** \brief The part estimator, to set its parameters. \return the DIS estimator */
  DISEstimation<pcl::PointXYZ>& disEstimator() { return dis_; }

  /**
   * The parts view of compute(cloud): true if every part whose input was given is finite. On
   * failure out keeps the parts that could be computed, the failed ones NaN-filled (all empty on
   * bad input); parts whose input was not given are empty.
   */
  bool compute(RelationDescriptor& out);

  /** The oriented samples of the last compute. */
  const SampleCloud::ConstPtr& getOrientedSamples() const { return oriented_; }

protected:
  void computeSignature(RelationSignature274& signature) override;

private:
  /** Run one part estimator on the oriented samples and copy its point to `offset`. */
  template <typename Estimator>
  void computePart(Estimator& estimator, const char* part, RelationSignature274& signature,
                   int offset);

  SampleCloud::ConstPtr oriented_;
  std::shared_ptr<const IBSMesh> ibs_;
  ObjectCloud::ConstPtr reference_cloud_, other_cloud_;
  std::uint32_t reference_ = 0, other_ = 0;
  Eigen::Vector3f up_ = Eigen::Vector3f::UnitZ();
  float diagonal_ = 0.f;
  double hole_rim_ratio_ = 0.0;
  IBSShapeEstimation<IBSSample> shape_;
  IBSDirectionEstimation<IBSSample> direction_;
  IBSDistanceEstimation<IBSSample> distance_;
  DISEstimation<pcl::PointXYZ> dis_;
};

} // namespace ibs
} // namespace pcl
