#pragma once
/**
 * \file dis.h
 * The DIS baseline of thesis 4.1.2: the two features Fisher and Hanrahan [2010] use to compare
 * the spatial relationship of two objects, "absolute height displacement" and "absolute radial
 * separation".
 *
 * The thesis names the two quantities but not the points they are measured between. We measure
 * both between the centres of the objects' bounding boxes, taken in the up-aligned frame:
 *   height = | (c_a - c_b) . up |,  radial = | (c_a - c_b) - ((c_a - c_b) . up) up |.
 * Reason: Fisher and Hanrahan's context search compares a user-placed query *bounding box* with
 * the database objects, so their relationship features can only depend on boxes, and the box
 * centre is the one point of a box that is invariant to which face one calls the bottom. The
 * centroid of the points (DISReferencePoint::Centroid) is offered for comparison; it depends on
 * how densely each part of an object is sampled, which the box centre does not.
 *
 * The bounding box is axis-aligned in a frame (e1, e2, up): for up = +z that is the scene's own
 * x, y, z box; for another up, e1 is the scene axis least aligned with up projected onto the
 * horizontal plane, e2 = up x e1.
 *
 * Both values are absolute, so DIS is symmetric: DIS of a w.r.t. b equals DIS of b w.r.t. a
 * (one reason it cannot tell "above" from "below", which the IBS direction feature can).
 * DISEstimation<PointT> is a one-point pcl::Feature (see whole_set_feature.h) whose input cloud
 * is the reference object a (setIndices restricts it) and whose other object b is given with
 * setOtherObject; the output is one DISSignature2, the DIS slice of RelationSignature274.
 */
#include <pcl/ibs/features/signature_types.h>
#include <pcl/ibs/features/whole_set_feature.h>

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <Eigen/Core>

#include <memory>

namespace pcl {
namespace ibs {

/** \brief Which point of each object DIS measures from. */
enum class DISReferencePoint {
  BoundingBoxCentre, ///< centre of the up-aligned axis-aligned bounding box (default)
  Centroid           ///< mean of the finite points
};

namespace detail {
/** Rows e1, e2, up (unit up): maps scene coordinates to the up-aligned frame of the file comment.
 */
Eigen::Matrix3f upAlignedFrame(const Eigen::Vector3f& up);
} // namespace detail

/** Any point type with xyz: instantiated for pcl::PointXYZ, PointXYZL, PointXYZRGB, PointNormal. */
template <typename PointInT>
class DISEstimation : public WholeSetFeature<PointInT, DISSignature2> {
public:
  using Ptr = std::shared_ptr<DISEstimation<PointInT>>; ///< shared pointer
  using ConstPtr = std::shared_ptr<const DISEstimation<PointInT>>; ///< shared pointer to const
  using PointCloudOut = typename WholeSetFeature<PointInT, DISSignature2>::PointCloudOut; ///< the output cloud type
  using Cloud = pcl::PointCloud<PointInT>; ///< an object's points

  DISEstimation() { this->feature_name_ = "DISEstimation"; }

  /** Object b; the input cloud is object a (the result does not depend on the order). A missing
   * or empty b is bad input (empty output). */
  void setOtherObject(const typename Cloud::ConstPtr& other) { other_ = other; }
  /** setInputCloud(a) and setOtherObject(b). */
  void setInputObjects(const typename Cloud::ConstPtr& a, const typename Cloud::ConstPtr& b) {
    this->setInputCloud(a);
    setOtherObject(b);
  }
  /** Scene up axis (default +z); normalised on use. A zero or non-finite axis is bad input. */
  void setUpAxis(const Eigen::Vector3f& up) { up_ = up; }
  /** \brief The value set by setUpAxis. \return it */
  const Eigen::Vector3f& getUpAxis() const { return up_; }
  /** \brief The point of each object measured from. \param r bounding-box centre (default) or
   * centroid */
  void setReferencePoint(DISReferencePoint r) { reference_ = r; }
  /** \brief The value set by setReferencePoint. \return it */
  DISReferencePoint getReferencePoint() const { return reference_; }

protected:
  /** \brief Checks the inputs before computing (pcl::Feature). \return false, with a reason, when they cannot be described */
  bool initCompute() override;
  /** NaN if an object has no finite point. */
  void computeSignature(DISSignature2& signature) override;

private:
  /** The reference point (box centre or centroid) of cloud[indices] (all if null), in scene
   * coordinates; false if no point is finite. */
  bool referencePoint(const Cloud& cloud, const pcl::Indices* indices, const Eigen::Vector3f& up,
                      Eigen::Vector3f& point) const;

  typename Cloud::ConstPtr other_;
  Eigen::Vector3f up_ = Eigen::Vector3f::UnitZ();
  DISReferencePoint reference_ = DISReferencePoint::BoundingBoxCentre;
};

} // namespace ibs
} // namespace pcl

#ifdef PCL_NO_PRECOMPILE
#include <pcl/ibs/features/impl/dis.hpp>
#endif
