#pragma once
/**
 * \file feature_vectors.h
 * Per-point features of any PCL point type, flattened through its pcl::PointRepresentation so a
 * registration can compare them without being a template on the feature type.
 */
#include <pcl/point_cloud.h>
#include <pcl/point_representation.h>

#include <cstddef>
#include <cstdint>
#include <vector>

namespace pcl {
namespace ibs {

/** One feature vector per point (row-major, `dimensions` floats each). */
struct FeatureVectors {
  int dimensions = 0;
  std::vector<float> values;
  std::vector<std::uint8_t> valid; ///< 0 where the representation called the feature invalid

  std::size_t size() const { return valid.size(); }
  bool empty() const { return valid.empty(); }
  const float* row(std::size_t i) const {
    return values.data() + i * static_cast<std::size_t>(dimensions);
  }

  /** The features of `cloud` as `representation` sees them (the default representation of
   * FeatureT when null). */
  template <typename FeatureT>
  static FeatureVectors
  of(const pcl::PointCloud<FeatureT>& cloud,
     typename pcl::PointRepresentation<FeatureT>::ConstPtr representation = nullptr) {
    if (!representation)
      representation.reset(new pcl::DefaultPointRepresentation<FeatureT>);
    FeatureVectors f;
    f.dimensions = representation->getNumberOfDimensions();
    f.values.resize(cloud.size() * static_cast<std::size_t>(f.dimensions));
    f.valid.resize(cloud.size());
    for (std::size_t i = 0; i < cloud.size(); ++i) {
      f.valid[i] = representation->isValid(cloud[i]);
      if (f.valid[i]) {
        float* row = f.values.data() + i * f.dimensions;
        representation->vectorize(cloud[i], row);
      }
    }
    return f;
  }
};

/** Squared Euclidean distance between feature i of a and feature j of b (same dimensions). */
inline float squaredFeatureDistance(const FeatureVectors& a, std::size_t i, const FeatureVectors& b,
                                    std::size_t j) {
  const float* x = a.row(i);
  const float* y = b.row(j);
  float d = 0.f;
  for (int k = 0; k < a.dimensions; ++k)
    d += (x[k] - y[k]) * (x[k] - y[k]);
  return d;
}

} // namespace ibs
} // namespace pcl
