#pragma once
/**
 * \file signature_types.h
 * The descriptor point types of pcl_ibs, registered with PCL the way pcl::VFHSignature308 is:
 * one float array field, a DefaultPointRepresentation that exposes every float (PCL's generic
 * one stops at 3), so pcl::KdTreeFLANN searches all dimensions, and PCD I/O keeps every value.
 * pcl::KdTreeFLANN is instantiated for each of them in pcl_ibs_features. PCD I/O needs nothing
 * more: pcl/io/pcd_io.h's savePCDFile* / loadPCDFile templates compile for any registered type
 * (array fields are written with COUNT = size and read back bit for bit).
 *
 *   IBSShapeSignature250     IBSShapeEstimation     per-bin mean (125), then per-bin std (125)
 *   IBSDirectionSignature10  IBSDirectionEstimation 10 bins of angle(normal, up) over [0, pi]
 *   IBSDistanceSignature10   IBSDistanceEstimation  10 bins of distance over [0, 0.5 diagonal)
 *   DISSignature2            DISEstimation          height displacement, radial separation [m]
 *   SCFSignature             SCFEstimation          shape coverage feature of a point (10 values)
 *   RelationSignature274     RelationDescriptorEstimation   all parts one after the other:
 *
 *     offset  size  part
 *          0   250  shape       (RelationSignature274::kShapeOffset, kShapeSize)
 *        250    10  direction   (kDirectionOffset, kDirectionSize)
 *        260    10  distance    (kDistanceOffset, kDistanceSize)
 *        270     2  Betti b1, b2 of IBS(a, b)          (kBettiOffset, kBettiSize)
 *        272     2  DIS height, radial separation [m]  (kDISOffset, kDISSize)
 *
 * so the feature sets of thesis table 4.2 are slices of it: P = [0, 250), PDI = [0, 260),
 * PDD = [0, 270), PDDB = [0, 272), DIS = [272, 274) (featureSetSlice in relation_descriptor.h).
 * The parts are raw values (histograms in [0, 1], Betti counts, DIS in metres); a kd-tree over
 * the whole signature therefore weighs DIS and Betti by their units. Scale them, or search a
 * slice, if that matters for the application (the classifier scales each part, thesis 4.1.2).
 */
#include <pcl/point_representation.h>
#include <pcl/point_types.h>
#include <pcl/register_point_struct.h>

#include <ostream>

namespace pcl {
namespace ibs {

/** Whole-set IBS shape descriptor (thesis 3.4.3, b = 5): per-bin mean, then per-bin population
 * std, of the samples' 125-bin pair-feature histograms. */
struct IBSShapeSignature250 {
  float histogram[250] = {0.f}; ///< the values
  /** \brief Number of values (PCL's feature representation). \return the histogram's length */
  static constexpr int descriptorSize() { return 250; }
  /** \brief Prints the values. \param os the stream \param p the signature \return os */
  friend std::ostream& operator<<(std::ostream& os, const IBSShapeSignature250& p);
};

/** IBS direction histogram (thesis 3.4.3): 10 bins over [0, pi] of angle(normal toward the
 * reference object, up); sums to 1. */
struct IBSDirectionSignature10 {
  float histogram[10] = {0.f}; ///< the values
  /** \brief Number of values (PCL's feature representation). \return the histogram's length */
  static constexpr int descriptorSize() { return 10; }
  /** \brief Prints the values. \param os the stream \param p the signature \return os */
  friend std::ostream& operator<<(std::ostream& os, const IBSDirectionSignature10& p);
};

/** IBS distance histogram (thesis 3.4.3): 10 bins over [0, 0.5 x the objects' bounding-box
 * diagonal) of the samples' distance to the objects; sums to 1. */
struct IBSDistanceSignature10 {
  float histogram[10] = {0.f}; ///< the values
  /** \brief Number of values (PCL's feature representation). \return the histogram's length */
  static constexpr int descriptorSize() { return 10; }
  /** \brief Prints the values. \param os the stream \param p the signature \return os */
  friend std::ostream& operator<<(std::ostream& os, const IBSDistanceSignature10& p);
};

/** The DIS baseline (thesis 4.1.2): [absolute height displacement, absolute radial separation]
 * of the two objects, in metres. Not a histogram: the array is named `histogram` like every other
 * signature's so that generic code (PCL's DefaultFeatureRepresentation, WholeSetFeature) treats
 * all descriptors alike. */
struct DISSignature2 {
  float histogram[2] = {0.f}; ///< the values
  /** \brief Number of values (PCL's feature representation). \return the histogram's length */
  static constexpr int descriptorSize() { return 2; }
  /** \brief Prints the values. \param os the stream \param p the signature \return os */
  friend std::ostream& operator<<(std::ostream& os, const DISSignature2& p);
};

/** The shape coverage feature of one point in open space (thesis 6.3, shape_coverage.h): the
 * thesis's |a_lm|, 0 <= m <= l < 4, at l (l + 1) / 2 + m, or with SCFVariant::DegreeEnergies the
 * energies of degrees l < 10. Dimensionless (a ratio of distances). */
struct SCFSignature {
  float histogram[10] = {0.f}; ///< the values
  /** \brief Number of values (PCL's feature representation). \return the histogram's length */
  static constexpr int descriptorSize() { return 10; }
  /** \brief Prints the values. \param os the stream \param p the signature \return os */
  friend std::ostream& operator<<(std::ostream& os, const SCFSignature& p);
};

/** The full relation descriptor of an object pair (layout in the file comment). */
struct RelationSignature274 {
  static constexpr int kShapeOffset = 0; ///< where the shape part starts
  static constexpr int kShapeSize = IBSShapeSignature250::descriptorSize(); ///< its length
  static constexpr int kDirectionOffset = kShapeOffset + kShapeSize; ///< the direction part
  static constexpr int kDirectionSize = IBSDirectionSignature10::descriptorSize(); ///< its length
  static constexpr int kDistanceOffset = kDirectionOffset + kDirectionSize; ///< the distance part
  static constexpr int kDistanceSize = IBSDistanceSignature10::descriptorSize(); ///< its length
  static constexpr int kBettiOffset = kDistanceOffset + kDistanceSize; ///< b1, b2
  static constexpr int kBettiSize = 2;                                 ///< their count
  static constexpr int kDISOffset = kBettiOffset + kBettiSize;         ///< the DIS part
  static constexpr int kDISSize = DISSignature2::descriptorSize();     ///< its length

  float histogram[274] = {0.f}; ///< the values
  /** \brief Number of values (PCL's feature representation). \return the histogram's length */
  static constexpr int descriptorSize() { return 274; }
  /** \brief Prints the values. \param os the stream \param p the signature \return os */
  friend std::ostream& operator<<(std::ostream& os, const RelationSignature274& p);
};
static_assert(RelationSignature274::kDISOffset + RelationSignature274::kDISSize ==
                  RelationSignature274::descriptorSize(),
              "the parts must fill the relation signature exactly");

} // namespace ibs
} // namespace pcl

POINT_CLOUD_REGISTER_POINT_STRUCT(pcl::ibs::IBSShapeSignature250,
                                  (float[250], histogram, ibs_shape))
POINT_CLOUD_REGISTER_POINT_STRUCT(pcl::ibs::IBSDirectionSignature10,
                                  (float[10], histogram, ibs_direction))
POINT_CLOUD_REGISTER_POINT_STRUCT(pcl::ibs::IBSDistanceSignature10,
                                  (float[10], histogram, ibs_distance))
POINT_CLOUD_REGISTER_POINT_STRUCT(pcl::ibs::DISSignature2, (float[2], histogram, dis))
POINT_CLOUD_REGISTER_POINT_STRUCT(pcl::ibs::SCFSignature, (float[10], histogram, scf))
POINT_CLOUD_REGISTER_POINT_STRUCT(pcl::ibs::RelationSignature274,
                                  (float[274], histogram, ibs_relation))

namespace pcl {
// PCL's generic DefaultPointRepresentation exposes only the first 3 floats; these expose all.
template <>
class DefaultPointRepresentation<ibs::IBSShapeSignature250>
    : public DefaultFeatureRepresentation<ibs::IBSShapeSignature250> {};
template <>
class DefaultPointRepresentation<ibs::IBSDirectionSignature10>
    : public DefaultFeatureRepresentation<ibs::IBSDirectionSignature10> {};
template <>
class DefaultPointRepresentation<ibs::IBSDistanceSignature10>
    : public DefaultFeatureRepresentation<ibs::IBSDistanceSignature10> {};
template <>
class DefaultPointRepresentation<ibs::DISSignature2>
    : public DefaultFeatureRepresentation<ibs::DISSignature2> {};
template <>
class DefaultPointRepresentation<ibs::SCFSignature>
    : public DefaultFeatureRepresentation<ibs::SCFSignature> {};
template <>
class DefaultPointRepresentation<ibs::RelationSignature274>
    : public DefaultFeatureRepresentation<ibs::RelationSignature274> {};

} // namespace pcl
