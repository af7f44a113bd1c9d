#pragma once
/**
 * \file distance_field_icp.h
 * Refinement of a pose by the distances its points should keep from an object (thesis 6.4.2):
 * the IBS feature points keep, around a new object, the distances they had to the example's
 * object.
 */
#include <pcl/PolygonMesh.h>
#include <pcl/ibs/object_surface.h>
#include <pcl/ibs/registration/distance_field.h>
#include <pcl/ibs/registration/similarity_scale.h>
#include <pcl/registration/registration.h>

#include <memory>
#include <string>
#include <vector>

namespace pcl {
namespace ibs {

/**
 * Distance-field ICP. Target: an object, a point cloud (setInputTarget) or a mesh
 * (setInputTargetMesh, whose vertices become the target cloud). Source: points, each with the
 * distance it should have from the object (setOriginalDistances; for IBS samples, their
 * `distance` field). PCL 1.13's Registration::align compiles only with one point type for both
 * sides; precompiled: PointXYZ, PointNormal, IBSSample.
 *
 * Each iteration moves every point along the distance field's gradient by its distance error,
 * v' = v + (d_original - d_current) g(v) (eq. 6.3: toward the object where it is too far, away
 * where too near), fits the rigid motion taking the points to their goals (eq. 6.4-6.5, SVD) and
 * applies it. It stops when no point moves more than setMinUpdate x the object's bounding
 * diagonal, when the mean distance error falls under setDistanceErrorThreshold, when the change
 * of the transform between two iterations is under setTransformationEpsilon (squared
 * translation, and setTransformationRotationEpsilon as a cosine, PCL's ICP test; 0, the
 * default, turns it off), or after setMaximumIterations rounds (default 100).
 * getDistanceFieldError() is diff(d_current, d_original) of eq. 6.2, the sum of |d_current -
 * d_original| over the points, at the final pose; getFitnessScore(max_range) stays
 * Registration's (mean squared distance to the nearest target point), the same number through
 * a pcl::Registration pointer or this class.
 *
 * Source points with a non-finite coordinate or original distance are skipped (left out of the
 * fit and of eq. 6.2; moved, as NaN, into the output); at least 3 must remain.
 * getCorrespondences() holds, for each point used, its nearest target point at the final pose
 * when within setMaxCorrespondenceDistance (default: any), through Registration's kd-tree, the
 * one kd-tree of the target (a cloud target also gets the distance field's own hierarchy).
 *
 * The guess of align(output, guess) may be a similarity (geometric hashing's result): its scale
 * stays fixed, the original distances are scaled with it, and the motion found is composed with
 * it, so getFinalTransformation() maps the source into the target with the guess's scale.
 *
 * Distances: exact queries by default (ObjectSurface: point-triangle distance through a BVH, or
 * a kd-tree for point clouds). setGridResolution(n) precomputes a regular grid of exact
 * distances over the object's bounds plus a margin and interpolates trilinearly inside it
 * (exact outside); it pays off only when many poses are refined against one object.
 */
template <typename PointSource, typename PointTarget, typename Scalar = float>
class DistanceFieldICP : public pcl::Registration<PointSource, PointTarget, Scalar> {
public:
  using Base = pcl::Registration<PointSource, PointTarget, Scalar>;
  using typename Base::Matrix4;
  using typename Base::PointCloudSource;
  using typename Base::PointCloudTarget;
  using PointCloudTargetConstPtr = typename PointCloudTarget::ConstPtr;
  using Ptr = std::shared_ptr<DistanceFieldICP<PointSource, PointTarget, Scalar>>;
  using ConstPtr = std::shared_ptr<const DistanceFieldICP<PointSource, PointTarget, Scalar>>;

  /** Why the last align() stopped. */
  enum class StopReason {
    NOT_RUN,
    SMALL_UPDATE,
    SMALL_DISTANCE_ERROR,
    SMALL_TRANSFORMATION, ///< setTransformationEpsilon's test
    MAX_ITERATIONS,
    FAILED
  };

  DistanceFieldICP() {
    Base::reg_name_ = "DistanceFieldICP";
    Base::max_iterations_ = 100;
  }

  /** The object as points (distances to the nearest point); an empty cloud is refused (PCL_ERROR,
   * as by Registration) and the previous target kept. */
  void setInputTarget(const PointCloudTargetConstPtr& cloud) override {
    Base::setInputTarget(cloud);
    if (Base::target_ != cloud)
      return;
    mesh_surface_.reset();
    field_.reset();
  }
  /** The object as a mesh (distances to its triangles); its vertices are the target cloud. A
   * mesh whose vertices cannot be read (no points, no float x/y/z, short data: xyzBlobProblem)
   * is refused before any PCL converter sees it: PCL_ERROR, getLastError() says why, the
   * previous target is kept (as Registration::setInputTarget does with an empty cloud). */
  void setInputTargetMesh(const pcl::PolygonMesh& mesh);
  /** The distance field of the last align() (null before). */
  const DistanceField::ConstPtr& getDistanceField() const { return field_; }

  /** d_original: one distance per source point (as many as the source cloud). */
  void setOriginalDistances(std::vector<float> distances) { original_ = std::move(distances); }
  const std::vector<float>& getOriginalDistances() const { return original_; }

  /** 0 (default): exact distance queries; n > 0: a grid of n cells along the longest side. */
  void setGridResolution(int cells) {
    grid_cells_ = cells;
    field_.reset();
  }
  int getGridResolution() const { return grid_cells_; }
  /** Margin of the grid around the object's bounds, as a fraction of their diagonal (0.25). */
  void setGridMargin(float fraction) {
    grid_margin_ = fraction;
    field_.reset();
  }
  float getGridMargin() const { return grid_margin_; }

  /** Threads for the distance queries and the grid (0, the default: all cores). */
  void setNumberOfThreads(unsigned threads) { threads_ = threads; }
  unsigned getNumberOfThreads() const { return threads_; }

  /** The move parameter |a_i| per unit of distance error (eq. 6.3; default 1). */
  void setStepSize(float step) { step_ = step; }
  float getStepSize() const { return step_; }
  /** Fit a similarity, not a rigid motion, in each step (default false, the thesis's rigid
   * eq. 6.4-6.5): the guess's scale may then change by a factor within [min_factor,
   * max_factor] (a step that would leave it is taken without its scaling), and the original
   * distances change with it. For a guess whose scale is only roughly right (geometric
   * hashing on sampled candidates). */
  void setEstimateScale(bool estimate, float min_factor = 0.8f, float max_factor = 1.25f) {
    estimate_scale_ = estimate;
    min_scale_ = min_factor;
    max_scale_ = max_factor;
  }
  bool getEstimateScale() const { return estimate_scale_; }
  /** setEstimateScale's range of factors on the guess's scale. */
  float getMinScaleFactor() const { return min_scale_; }
  float getMaxScaleFactor() const { return max_scale_; } ///< see getMinScaleFactor
  /** Turn only about `axis` (target frame; its length is ignored): each step's rotation is the
   * best one about the axis (closed form: the angle whose tangent is the summed cross over the
   * summed dot products of the centred points, projected across the axis), so the angle between
   * the axis and the source's frame stays as the guess set it. An object stood upright stays
   * upright: the axis is its up. A zero axis (the default) frees the rotation again. */
  void setRotationAxis(const Eigen::Vector3f& axis) {
    axis_ = axis.squaredNorm() > 0.f ? axis.normalized() : Eigen::Vector3f::Zero();
  }
  const Eigen::Vector3f& getRotationAxis() const { return axis_; }
  /** With a rotation axis set: also keep every point's height along it (turn about it, slide
   * across it, no scale; default false). An object stood on the floor stays on it, its height
   * fixed by the floor and not by the distance error. Without an axis it does nothing. */
  void setKeepHeight(bool keep) { keep_height_ = keep; }
  bool getKeepHeight() const { return keep_height_; }
  /** With a rotation axis, setKeepHeight and setEstimateScale: the motion scales about the
   * plane {x : axis . x = height} (target frame; similarityAboutPlane) instead of not at all, so
   * an object stood on the floor may change its size while it stays on the floor (default off).
   * The scale stays within setEstimateScale's range of the guess's. */
  void setScaleAboutPlane(bool scale, float height = 0.f) {
    scale_about_plane_ = scale;
    plane_height_ = height;
  }
  bool getScaleAboutPlane() const { return scale_about_plane_; }
  /** Stop when no point moves more than this fraction of the object's diagonal (1e-5). */
  void setMinUpdate(float fraction) { min_update_ = fraction; }
  float getMinUpdate() const { return min_update_; }
  /** Stop when the mean |d_current - d_original| is under this (target units; default 0). */
  void setDistanceErrorThreshold(float d) { distance_error_threshold_ = d; }
  float getDistanceErrorThreshold() const { return distance_error_threshold_; }

  /** diff(d_current, d_original) of eq. 6.2 at the final pose (sum over the points used), the
   * error DF-ICP minimises. Registration::getFitnessScore(max_range), the mean squared distance
   * to target points, says nothing about distances that are meant to be non-zero. */
  double getDistanceFieldError() const { return diff_; }
  /** diff / number of points used. */
  double getMeanDistanceError() const { return mean_error_; }
  /** Source points left out of the last align() (non-finite coordinates or distance). */
  std::size_t getSkippedPoints() const { return skipped_; }
  /** For each point used, its nearest target point at the final pose within
   * setMaxCorrespondenceDistance (distance squared, as PCL's CorrespondenceEstimation). */
  const pcl::Correspondences& getCorrespondences() const { return *Base::correspondences_; }
  int getIterations() const { return Base::nr_iterations_; }
  StopReason getStopReason() const { return stop_; }
  /** Why the last align() failed (empty if it did not). */
  const std::string& getLastError() const { return error_; }

protected:
  void computeTransformation(PointCloudSource& output, const Matrix4& guess) override;

private:
  bool fail(const std::string& reason);
  bool estimate_scale_ = false;
  float min_scale_ = 0.8f, max_scale_ = 1.25f;
  Eigen::Vector3f axis_ = Eigen::Vector3f::Zero();
  bool keep_height_ = false;
  bool scale_about_plane_ = false;
  float plane_height_ = 0.f;
  /** The field of the current target, built on first use. */
  bool prepareField();

  std::vector<float> original_;
  ObjectSurface::ConstPtr mesh_surface_; ///< set by setInputTargetMesh
  DistanceField::ConstPtr field_;
  int grid_cells_ = 0;
  float grid_margin_ = 0.25f;
  unsigned threads_ = 0;
  float step_ = 1.f;
  float min_update_ = 1e-5f;
  float distance_error_threshold_ = 0.f;
  double diff_ = 0., mean_error_ = 0.;
  std::size_t skipped_ = 0;
  StopReason stop_ = StopReason::NOT_RUN;
  std::string error_;
};

} // namespace ibs
} // namespace pcl

#ifdef PCL_NO_PRECOMPILE
#include <pcl/ibs/registration/impl/distance_field_icp.hpp>
#endif
