#pragma once
#include <pcl/ibs/registration/geometric_hashing.h>
#include <pcl/ibs/registration/impl/registered_output.hpp>

namespace pcl {
namespace ibs {

template <typename PointSource, typename PointTarget, typename Scalar>
bool GeometricHashingRegistration<PointSource, PointTarget, Scalar>::fail(
    const std::string& reason) {
  error_ = reason;
  PCL_ERROR("[pcl::ibs::%s::computeTransformation] %s\n", Base::getClassName().c_str(),
            reason.c_str());
  return false;
}

template <typename PointSource, typename PointTarget, typename Scalar>
void GeometricHashingRegistration<PointSource, PointTarget, Scalar>::computeTransformation(
    PointCloudSource& output, const Matrix4& guess) {
  // The hashed basis pairs are the start: a guess has no use here (as in SAC-IA).
  (void)guess;
  error_.clear();
  match_ = GeometricHashingMatch();
  inliers_.clear();
  const auto& indices = *Base::indices_;
  const PointCloudTarget& target = *Base::target_;
  if (indices.size() < 3 || target.size() < 3) {
    fail("need at least 3 source and 3 target points (have " + std::to_string(indices.size()) +
         " and " + std::to_string(target.size()) + ")");
    return;
  }
  if (source_features_.empty() != target_features_.empty()) {
    fail("features were given for one side only");
    return;
  }
  if (!source_features_.empty() && (source_features_.size() != Base::input_->size() ||
                                    target_features_.size() != target.size() ||
                                    source_features_.dimensions != target_features_.dimensions)) {
    fail("features do not match the clouds (" + std::to_string(source_features_.size()) +
         " source features for " + std::to_string(Base::input_->size()) + " points, " +
         std::to_string(target_features_.size()) + " target features for " +
         std::to_string(target.size()) + ", dimensions " +
         std::to_string(source_features_.dimensions) + " and " +
         std::to_string(target_features_.dimensions) + ")");
    return;
  }

  if (!table_ready_) {
    std::vector<Eigen::Vector3f> points(target.size());
    for (std::size_t i = 0; i < target.size(); ++i)
      points[i] = target[i].getVector3fMap();
    if (!target_table_.build(points, params_)) {
      fail("the target has no usable basis (too few finite points or all triangles degenerate)");
      return;
    }
    table_ready_ = true;
  }

  // The core sees the source points in the order of indices_; features by original index.
  std::vector<Eigen::Vector3f> source(indices.size());
  for (std::size_t i = 0; i < indices.size(); ++i)
    source[i] = (*Base::input_)[indices[i]].getVector3fMap();
  FeatureVectors selected;
  if (!source_features_.empty()) {
    selected.dimensions = source_features_.dimensions;
    for (const auto i : indices) {
      selected.valid.push_back(source_features_.valid[i]);
      selected.values.insert(selected.values.end(), source_features_.row(i),
                             source_features_.row(i) + selected.dimensions);
    }
  }
  FeatureCompatibility compatible;
  compatible.build(selected, target_features_, params_.feature_distance, source.size(),
                   target.size());

  GeometricHashingParameters params = params_;
  params.inlier_distance = static_cast<float>(Base::corr_dist_threshold_);
  match_ = matchGeometricHashing(target_table_, source, compatible, params);
  if (!match_.found) {
    fail(match_.error);
    return;
  }
  for (auto& pair : match_.inliers) {
    pair.first = indices[pair.first];
    inliers_.push_back(pair.first);
  }
  Base::final_transformation_ = Base::transformation_ = match_.transform.template cast<Scalar>();
  transformRegisteredOutput(output, Base::final_transformation_);
  Base::converged_ = true;
}

} // namespace ibs
} // namespace pcl
