#pragma once
#include <pcl/common/io.h>
#include <pcl/conversions.h>
#include <pcl/ibs/cloud_blob.h>
#include <pcl/ibs/parallel_for.h>
#include <pcl/ibs/registration/axis_similarity.h>
#include <pcl/ibs/registration/distance_field_icp.h>
#include <pcl/ibs/registration/impl/registered_output.hpp>
#include <pcl/ibs/registration/transformation_change.h>

#include <Eigen/Geometry>

#include <cmath>

namespace pcl {
namespace ibs {

template <typename PointSource, typename PointTarget, typename Scalar>
bool DistanceFieldICP<PointSource, PointTarget, Scalar>::fail(const std::string& reason) {
  error_ = reason;
  stop_ = StopReason::FAILED;
  PCL_ERROR("[pcl::ibs::%s::computeTransformation] %s\n", Base::getClassName().c_str(),
            reason.c_str());
  return false;
}

template <typename PointSource, typename PointTarget, typename Scalar>
void DistanceFieldICP<PointSource, PointTarget, Scalar>::setInputTargetMesh(
    const pcl::PolygonMesh& mesh) {
  const std::string problem = xyzBlobProblem(mesh.cloud);
  if (!problem.empty()) { // PCL's converter would read an empty or short buffer
    error_ = "the mesh's vertices cannot be read: " + problem;
    PCL_ERROR("[pcl::ibs::%s::setInputTargetMesh] %s\n", Base::getClassName().c_str(),
              error_.c_str());
    return;
  }
  // Through PointXYZ: fromPCLPointCloud2 straight into a richer type would warn about each of
  // its fields the mesh lacks.
  pcl::PointCloud<pcl::PointXYZ> xyz;
  pcl::fromPCLPointCloud2(mesh.cloud, xyz);
  auto vertices = pcl::make_shared<PointCloudTarget>();
  pcl::copyPointCloud(xyz, *vertices);
  setInputTarget(vertices);
  mesh_surface_ = ObjectSurface::fromMesh(mesh); // null if no triangle is usable
  if (!mesh_surface_)
    PCL_ERROR("[pcl::ibs::%s::setInputTargetMesh] the mesh has no usable triangle\n",
              Base::getClassName().c_str());
}

template <typename PointSource, typename PointTarget, typename Scalar>
bool DistanceFieldICP<PointSource, PointTarget, Scalar>::prepareField() {
  if (field_)
    return true;
  ObjectSurface::ConstPtr surface = mesh_surface_;
  if (!surface) {
    pcl::PointCloud<pcl::PointXYZ> points;
    pcl::copyPointCloud(*Base::target_, points);
    surface = ObjectSurface::fromPoints(points); // finite points only; null if none
  }
  if (!surface)
    return false;
  auto field = std::make_shared<DistanceField>(surface);
  if (grid_cells_ > 0) {
    Eigen::AlignedBox3f box = surface->bounds();
    const Eigen::Vector3f margin = Eigen::Vector3f::Constant(grid_margin_ * box.diagonal().norm());
    box.extend(box.min() - margin);
    box.extend(box.max() + margin);
    field->buildGrid(box, grid_cells_, threads_);
  }
  field_ = field;
  return true;
}

template <typename PointSource, typename PointTarget, typename Scalar>
void DistanceFieldICP<PointSource, PointTarget, Scalar>::computeTransformation(
    PointCloudSource& output, const Matrix4& guess) {
  error_.clear();
  diff_ = mean_error_ = 0.;
  skipped_ = 0;
  Base::nr_iterations_ = 0;
  Base::correspondences_->clear();
  stop_ = StopReason::NOT_RUN;
  if (original_.size() != Base::input_->size()) {
    fail(std::to_string(original_.size()) + " original distances for " +
         std::to_string(Base::input_->size()) + " source points");
    return;
  }
  // The points used: finite coordinates and original distance (the others are skipped).
  pcl::Indices indices;
  for (const auto i : *Base::indices_)
    if ((*Base::input_)[i].getVector3fMap().allFinite() && std::isfinite(original_[i]))
      indices.push_back(i);
  skipped_ = Base::indices_->size() - indices.size();
  if (indices.size() < 3) {
    fail("need at least 3 source points with finite coordinates and distance (have " +
         std::to_string(indices.size()) + " of " + std::to_string(Base::indices_->size()) + ")");
    return;
  }
  if (!prepareField()) {
    fail("the target has no finite point or usable triangle");
    return;
  }

  // Work in the target frame: the points under the guess, their distances at its scale.
  const Eigen::Matrix4f start = guess.template cast<float>();
  const float scale = similarityScale(start);
  Eigen::Matrix3Xf v(3, indices.size());
  Eigen::VectorXf wanted(indices.size());
  for (std::size_t i = 0; i < indices.size(); ++i) {
    v.col(i) = start.topLeftCorner<3, 3>() * (*Base::input_)[indices[i]].getVector3fMap() +
               start.topRightCorner<3, 1>();
    wanted[i] = scale * original_[indices[i]];
  }
  if (!v.allFinite() || !wanted.allFinite()) {
    fail("the guess is not a finite transformation");
    return;
  }
  const float diagonal = field_->surface()->bounds().diagonal().norm();
  const float min_move = min_update_ * (diagonal > 0.f ? diagonal : 1.f);

  Eigen::Matrix4f motion = Eigen::Matrix4f::Identity();
  float points_scale = scale; // of the points in the target frame, the guess's times the steps'
  Eigen::Matrix3Xf goal(3, indices.size());
  double diff = 0.;
  Eigen::VectorXf error(indices.size());
  const auto measure = [&] { // goals of eq. 6.3 and diff of eq. 6.2 at the current points
    parallelFor(static_cast<std::size_t>(v.cols()), threads_, [&](std::size_t i) {
      const DistanceField::Sample s = field_->at(v.col(i));
      error[i] = s.distance - wanted[i];
      goal.col(i) = v.col(i) - step_ * error[i] * s.gradient;
    });
    diff = error.cwiseAbs().template cast<double>().sum();
  };
  measure();
  stop_ = StopReason::MAX_ITERATIONS;
  while (Base::nr_iterations_ < Base::max_iterations_) {
    if (diff / v.cols() < distance_error_threshold_) {
      stop_ = StopReason::SMALL_DISTANCE_ERROR;
      break;
    }
    // Eq. 6.4-6.5: the rigid motion best taking the points to their goals (SVD; with
    // setEstimateScale, the similarity, and the wanted distances scale with the points).
    const auto fitStep = [&](bool with_scale) {
      if (axis_.isZero())
        return Eigen::Matrix4f(Eigen::umeyama(v, goal, with_scale));
      if (with_scale && keep_height_ && scale_about_plane_)
        return similarityAboutPlane(v, goal, axis_, plane_height_);
      return similarityAboutAxis(v, goal, axis_, with_scale, keep_height_);
    };
    Eigen::Matrix4f step = fitStep(estimate_scale_);
    if (estimate_scale_ && !step.allFinite())
      step = fitStep(false); // no positive scale about the axis: a rigid step
    if (!step.allFinite()) {
      fail("the rigid fit failed (degenerate points)");
      return;
    }
    if (estimate_scale_) {
      const float c = similarityScale(step);
      const float total = points_scale * c;
      if (total < min_scale_ * scale || total > max_scale_ * scale) { // keep within the range
        step = fitStep(false);
      } else {
        points_scale = total;
        wanted *= c;
      }
    }
    const Eigen::Matrix3Xf moved =
        (step.topLeftCorner<3, 3>() * v).colwise() + step.topRightCorner<3, 1>();
    const float largest_move = (moved - v).colwise().norm().maxCoeff();
    v = moved;
    motion = step * motion;
    ++Base::nr_iterations_;
    measure();
    if (largest_move < min_move) {
      stop_ = StopReason::SMALL_UPDATE;
      break;
    }
    // The change between two iterations' transforms (motion_k start) (motion_k-1 start)^-1.
    if (smallTransformationChange(step, Base::transformation_epsilon_,
                                  Base::transformation_rotation_epsilon_)) {
      stop_ = StopReason::SMALL_TRANSFORMATION;
      break;
    }
  }
  diff_ = diff;
  mean_error_ = diff / v.cols();
  Base::transformation_ = motion.cast<Scalar>();
  Base::final_transformation_ = (motion * start).cast<Scalar>();
  // Correspondences at the final pose, through Registration's kd-tree of the target.
  const double max_sqr = Base::corr_dist_threshold_ * Base::corr_dist_threshold_;
  pcl::Indices nn(1);
  std::vector<float> sqr(1);
  for (std::size_t i = 0; i < indices.size(); ++i) {
    PointTarget q{};
    q.x = v(0, i);
    q.y = v(1, i);
    q.z = v(2, i);
    if (Base::tree_->nearestKSearch(q, 1, nn, sqr) == 1 && sqr[0] <= max_sqr)
      Base::correspondences_->emplace_back(indices[i], nn[0], sqr[0]);
  }
  transformRegisteredOutput(output, Base::final_transformation_);
  Base::converged_ = true;
}

} // namespace ibs
} // namespace pcl
