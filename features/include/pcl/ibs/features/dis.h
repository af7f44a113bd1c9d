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
 * Its input is two object clouds and its output two numbers, so it is a plain estimator class
 * rather than a pcl::Feature; as a point type the two values are the DIS slice of
 * RelationSignature274 (RelationDescriptorEstimation computes them through this class).
 */
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <Eigen/Core>

#include <memory>
#include <vector>

namespace pcl {
namespace ibs {

enum class DISReferencePoint {
  BoundingBoxCentre, ///< centre of the up-aligned axis-aligned bounding box (default)
  Centroid           ///< mean of the finite points
};

struct DISFeature {
  float height_displacement = 0.f; ///< |vertical offset| between the objects' reference points
  float radial_separation = 0.f;   ///< horizontal distance between them
};

class DISEstimation {
public:
  using Ptr = std::shared_ptr<DISEstimation>;
  using ConstPtr = std::shared_ptr<const DISEstimation>;
  using Cloud = pcl::PointCloud<pcl::PointXYZ>;

  /** The two objects' points (a is the reference; the result does not depend on the order). */
  void setInputObjects(const Cloud::ConstPtr& a, const Cloud::ConstPtr& b) {
    a_ = a;
    b_ = b;
  }
  /** Scene up axis (default +z); normalised on use. */
  void setUpAxis(const Eigen::Vector3f& up) { up_ = up; }
  const Eigen::Vector3f& getUpAxis() const { return up_; }
  void setReferencePoint(DISReferencePoint r) { reference_ = r; }
  DISReferencePoint getReferencePoint() const { return reference_; }

  /** On bad input (missing or empty object, no finite point, zero up axis) PCL_ERROR is printed,
   * the values are NaN and false is returned. */
  bool compute(DISFeature& out) const;
  /** [height_displacement, radial_separation]; NaN-filled on bad input. */
  bool compute(std::vector<float>& out) const;

  /** The reference point (box centre or centroid) of one cloud, in scene coordinates. */
  bool referencePoint(const Cloud& cloud, Eigen::Vector3f& point) const;

private:
  Cloud::ConstPtr a_, b_;
  Eigen::Vector3f up_ = Eigen::Vector3f::UnitZ();
  DISReferencePoint reference_ = DISReferencePoint::BoundingBoxCentre;
};

} // namespace ibs
} // namespace pcl
