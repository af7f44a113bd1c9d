#include <pcl/ibs/parallel_for.h>
#include <pcl/ibs/registration/distance_field.h>

#include <algorithm>
#include <cmath>

namespace pcl {
namespace ibs {

DistanceField::Sample DistanceField::exact(const Eigen::Vector3f& q) const {
  Sample s;
  if (!surface_)
    return s;
  const SurfacePoint nearest = surface_->nearest(q);
  if (!nearest.found)
    return s;
  s.valid = true;
  s.distance = nearest.distance;
  const Eigen::Vector3f away = q - nearest.point;
  // On the surface the direction away is undefined: the outward normal where the mesh has one.
  s.gradient = away.norm() > 0.f ? Eigen::Vector3f(away.normalized()) : nearest.normal;
  return s;
}

void DistanceField::buildGrid(const Eigen::AlignedBox3f& bounds, int cells, unsigned threads) {
  values_.clear();
  dims_.setZero();
  if (cells <= 0 || !surface_ || bounds.isEmpty())
    return;
  cell_ = bounds.sizes().maxCoeff() / static_cast<float>(cells);
  for (int a = 0; a < 3; ++a)
    dims_[a] = static_cast<int>(std::ceil(bounds.sizes()[a] / cell_)) + 1;
  bounds_ = Eigen::AlignedBox3f(
      bounds.min(), bounds.min() + cell_ * (dims_ - Eigen::Vector3i::Ones()).cast<float>());
  values_.resize(static_cast<std::size_t>(dims_.prod()));
  parallelFor(static_cast<std::size_t>(dims_[2]), threads, [&](std::size_t k) {
    for (int j = 0; j < dims_[1]; ++j)
      for (int i = 0; i < dims_[0]; ++i) {
        const Eigen::Vector3f q =
            bounds_.min() + cell_ * Eigen::Vector3f(static_cast<float>(i), static_cast<float>(j),
                                                    static_cast<float>(k));
        values_[(k * dims_[1] + j) * dims_[0] + i] = surface_->nearest(q).distance;
      }
  });
}

DistanceField::Sample DistanceField::at(const Eigen::Vector3f& q) const {
  if (!hasGrid() || !bounds_.contains(q))
    return exact(q);
  const Eigen::Vector3f u = (q - bounds_.min()) / cell_;
  Eigen::Vector3i c;
  Eigen::Vector3f t;
  for (int a = 0; a < 3; ++a) {
    c[a] = std::clamp(static_cast<int>(std::floor(u[a])), 0, dims_[a] - 2);
    t[a] = u[a] - static_cast<float>(c[a]);
  }
  // Trilinear value and its exact derivative along each axis.
  float d = 0.f;
  Eigen::Vector3f g = Eigen::Vector3f::Zero();
  for (int corner = 0; corner < 8; ++corner) {
    const Eigen::Vector3i o((corner & 1), (corner >> 1) & 1, (corner >> 2) & 1);
    const float v = node(c[0] + o[0], c[1] + o[1], c[2] + o[2]);
    Eigen::Vector3f w;
    for (int a = 0; a < 3; ++a)
      w[a] = o[a] ? t[a] : 1.f - t[a];
    d += v * w.prod();
    g[0] += v * (o[0] ? 1.f : -1.f) * w[1] * w[2];
    g[1] += v * (o[1] ? 1.f : -1.f) * w[0] * w[2];
    g[2] += v * (o[2] ? 1.f : -1.f) * w[0] * w[1];
  }
  Sample s;
  s.valid = true;
  s.distance = d;
  const float n = g.norm();
  s.gradient = n > 0.f ? Eigen::Vector3f(g / n) : Eigen::Vector3f::Zero();
  return s;
}

} // namespace ibs
} // namespace pcl
