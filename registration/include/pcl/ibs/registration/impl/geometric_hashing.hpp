#pragma once
#include <pcl/ibs/registration/geometric_hashing.h>
#include <pcl/ibs/registration/impl/registered_output.hpp>

namespace pcl {
namespace ibs {

/** The normals of the points (all of them, or those of `indices`, in its order); empty for point
 * types without normals. */
template <typename PointT>
std::vector<Eigen::Vector3f> normalsOf(const pcl::PointCloud<PointT>& cloud,
                                       const pcl::Indices* indices = nullptr) {
  std::vector<Eigen::Vector3f> normals;
  if constexpr (pcl::traits::has_normal_v<PointT>) {
    const std::size_t n = indices ? indices->size() : cloud.size();
    normals.resize(n);
    for (std::size_t i = 0; i < n; ++i)
      normals[i] = cloud[indices ? (*indices)[i] : i].getNormalVector3fMap();
  }
  return normals;
}
template <typename PointT>
std::vector<Eigen::Vector3f> normalsOf(const pcl::PointCloud<PointT>& cloud,
                                       const pcl::Indices& indices) {
  return normalsOf(cloud, &indices);
}

template <typename PointSource, typename PointTarget, typename Scalar>
bool GeometricHashingRegistration<PointSource, PointTarget, Scalar>::fail(
    const std::string& reason) {
  error_ = reason;
  PCL_ERROR("[pcl::ibs::%s::computeTransformation] %s\n", Base::getClassName().c_str(),
            reason.c_str());
  return false;
}

template <typename PointSource, typename PointTarget, typename Scalar>
const GeometricHashTable&
GeometricHashingRegistration<PointSource, PointTarget, Scalar>::getHashTable() const {
  static const GeometricHashTable none;
  const auto it = tables_.find(params_.seed);
  return it == tables_.end() ? none : it->second;
}

template <typename PointSource, typename PointTarget, typename Scalar>
const GeometricHashTable*
GeometricHashingRegistration<PointSource, PointTarget, Scalar>::prepareTarget() {
  if (neighbours_tree_ != Base::tree_) { // a new target or search method: new neighbours
    tables_.clear();
    const PointCloudTarget& target = *Base::target_;
    std::vector<Eigen::Vector3f> points(target.size());
    for (std::size_t i = 0; i < target.size(); ++i)
      points[i] = target[i].getVector3fMap();
    // Registration's kd-tree, which align() has just built on the target: the target is
    // indexed once (it skips non-finite points and answers with target indices).
    const typename Base::KdTreePtr tree = Base::tree_;
    const bool built = neighbours_.build(
        points, [tree](const Eigen::Vector3f& q, int k, pcl::Indices& nn, std::vector<float>& sqr) {
          PointTarget p{};
          p.x = q.x();
          p.y = q.y();
          p.z = q.z();
          return tree->nearestKSearch(p, k, nn, sqr);
        });
    if (!built)
      return nullptr;
    neighbours_.setNormals(normalsOf(target));
    neighbours_tree_ = tree;
  }
  if (params_.seeded_candidates > 0) { // each basis pair is hashed when seen: no table
    static const GeometricHashTable none;
    return &none;
  }
  auto it = tables_.find(params_.seed);
  if (it == tables_.end()) {
    constexpr std::size_t kMaxCachedTables = 8; // seeds kept per target
    if (tables_.size() >= kMaxCachedTables)
      tables_.clear();
    it = tables_.emplace(params_.seed, hashTarget(neighbours_.points(), params_)).first;
    ++table_builds_;
  }
  return it->second.empty() ? nullptr : &it->second;
}

template <typename PointSource, typename PointTarget, typename Scalar>
void GeometricHashingRegistration<PointSource, PointTarget, Scalar>::computeTransformation(
    PointCloudSource& output, const Matrix4& guess) {
  error_.clear();
  match_ = GeometricHashingMatch();
  inliers_.clear();
  Base::correspondences_->clear();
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

  const GeometricHashTable* table = prepareTarget();
  if (!table) {
    fail("the target has no usable basis (too few finite points or all triangles degenerate)");
    return;
  }

  // The core sees the source points in the order of indices_; features by original index.
  std::vector<Eigen::Vector3f> source(indices.size());
  for (std::size_t i = 0; i < indices.size(); ++i)
    source[i] = (*Base::input_)[indices[i]].getVector3fMap();
  const auto source_normals = normalsOf(*Base::input_, indices);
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
                   target.size(), params_.feature_neighbours);

  GeometricHashingParameters params = params_;
  params.inlier_distance = static_cast<float>(Base::corr_dist_threshold_);
  params.max_source_bases = static_cast<std::size_t>(std::max(0, Base::max_iterations_));
  params.transformation_epsilon = Base::transformation_epsilon_;
  params.transformation_rotation_epsilon = Base::transformation_rotation_epsilon_;
  // The guess is the first hypothesis unless it is the identity (SAC-IA's test).
  const Eigen::Matrix4f start = guess.template cast<float>();
  const bool scored = !guess.isApprox(Matrix4::Identity(), static_cast<Scalar>(0.01));
  match_ = matchGeometricHashing(neighbours_, *table, source, compatible, params,
                                 scored ? &start : nullptr, &source_normals);
  Base::nr_iterations_ = static_cast<int>(match_.source_bases);
  if (!match_.found) {
    fail(match_.error);
    return;
  }
  for (auto& pair : match_.inliers) {
    const float sqr = (match_.transform.topLeftCorner<3, 3>() * source[pair.first] +
                       match_.transform.topRightCorner<3, 1>() - neighbours_.points()[pair.second])
                          .squaredNorm();
    pair.first = indices[pair.first];
    inliers_.push_back(pair.first);
    Base::correspondences_->emplace_back(pair.first, pair.second, sqr);
  }
  Base::final_transformation_ = Base::transformation_ = match_.transform.template cast<Scalar>();
  transformRegisteredOutput(output, Base::final_transformation_);
  Base::converged_ = true;
}

} // namespace ibs
} // namespace pcl
