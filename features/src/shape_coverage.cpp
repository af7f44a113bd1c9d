#include <pcl/ibs/features/shape_coverage.h>
#include <pcl/ibs/parallel_for.h>
#include <pcl/ibs/progress.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

namespace pcl {
namespace ibs {

namespace {

/** Points per round of casting then transforming: the VDF block (400 x 1024 floats, 1.6 MB)
 * stays in cache between the two, and the per-round GEMM is large enough to be efficient. */
constexpr std::size_t kChunk = 1024;
/** Columns per transform job when the round's GEMM is split over threads. */
constexpr Eigen::Index kTransformBlock = 256;

constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();

int defaultDegrees(SCFVariant variant) {
  return variant == SCFVariant::PoleMagnitudes ? 4 : 10;
}

} // namespace

bool ShapeCoverage::setParameters(const SCFParameters& parameters) {
  SCFParameters p = parameters;
  if (p.degrees == 0)
    p.degrees = std::min(defaultDegrees(p.variant), p.bandwidth);
  if (p.bandwidth < 1)
    error_ = "the bandwidth B must be at least 1";
  else if (p.degrees < 1 || p.degrees > p.bandwidth)
    error_ = "the degrees L must be in [1, B] (B = " + std::to_string(p.bandwidth) + ")";
  else if (!p.pole.allFinite() || p.pole.norm() == 0.f)
    error_ = "the pole axis must be a finite non-zero vector";
  else {
    error_.clear();
    parameters_ = p;
    transform_.reset();
    return true;
  }
  return false;
}

int ShapeCoverage::signatureSize() const {
  const int l = parameters_.degrees ? parameters_.degrees : defaultDegrees(parameters_.variant);
  return parameters_.variant == SCFVariant::PoleMagnitudes ? l * (l + 1) / 2 : l;
}

int ShapeCoverage::raysPerPoint() const {
  return 4 * parameters_.bandwidth * parameters_.bandwidth;
}

void ShapeCoverage::prepare() {
  if (transform_)
    return;
  if (parameters_.degrees == 0)
    parameters_.degrees = std::min(defaultDegrees(parameters_.variant), parameters_.bandwidth);
  transform_ =
      std::make_unique<SphericalHarmonicTransform>(parameters_.bandwidth, parameters_.degrees);
  const Eigen::Matrix3f turn =
      Eigen::Quaternionf::FromTwoVectors(Eigen::Vector3f::UnitZ(), parameters_.pole.normalized())
          .toRotationMatrix();
  // Rays are cast in 4 x 4 tiles of the (theta, phi) grid: the 16 rays of one Embree packet
  // then point into one small patch of the sphere and visit few BVH nodes together.
  const int side = 2 * parameters_.bandwidth;
  cast_order_.clear();
  for (int j0 = 0; j0 < side; j0 += 4)
    for (int k0 = 0; k0 < side; k0 += 4)
      for (int j = j0; j < std::min(j0 + 4, side); ++j)
        for (int k = k0; k < std::min(k0 + 4, side); ++k)
          cast_order_.push_back(j * side + k);
  directions_.clear();
  for (const int i : cast_order_)
    directions_.push_back(turn * transform_->directions()[i]);
}

bool ShapeCoverage::compute(const Points& points, Eigen::MatrixXf& signatures,
                            std::vector<SCFPointStatus>* status) {
  timings_ = {};
  const auto start = std::chrono::steady_clock::now();
  if (objects_.empty() || std::any_of(objects_.begin(), objects_.end(),
                                      [](const auto& o) { return !o || o->empty(); })) {
    error_ = objects_.empty() ? "no object to cast rays at" : "an object's ray caster is empty";
    return false;
  }
  error_.clear();
  prepare();
  const Eigen::Index rays = raysPerPoint();
  const std::size_t n = points.size();
  signatures.resize(signatureSize(), static_cast<Eigen::Index>(n));
  std::vector<SCFPointStatus> state(n, SCFPointStatus::Valid);

  Eigen::MatrixXf vdf(rays, static_cast<Eigen::Index>(std::min(n, kChunk)));
  for (std::size_t first = 0; first < n; first += kChunk) {
    const std::size_t count = std::min(kChunk, n - first);
    const auto cast_start = std::chrono::steady_clock::now();
    parallelFor(count, parameters_.threads, [&](std::size_t i) {
      state[first + i] = volumeDiameter(points[first + i], vdf.col(i).data());
    });
    const auto transform_start = std::chrono::steady_clock::now();
    const Eigen::Index columns = static_cast<Eigen::Index>(count);
    const Eigen::Index blocks = (columns + kTransformBlock - 1) / kTransformBlock;
    parallelFor(blocks, parameters_.threads, [&](std::size_t b) {
      const Eigen::Index c0 = static_cast<Eigen::Index>(b) * kTransformBlock;
      const Eigen::Index width = std::min(kTransformBlock, columns - c0);
      Eigen::MatrixXf coefficients;
      transform_->transform(vdf.middleCols(c0, width), coefficients);
      signatures.middleCols(static_cast<Eigen::Index>(first) + c0, width) =
          parameters_.variant == SCFVariant::PoleMagnitudes ? transform_->magnitudes(coefficients)
                                                            : transform_->energies(coefficients);
    });
    const auto transform_end = std::chrono::steady_clock::now();
    timings_.cast_ms +=
        std::chrono::duration<double, std::milli>(transform_start - cast_start).count();
    timings_.transform_ms +=
        std::chrono::duration<double, std::milli>(transform_end - transform_start).count();
  }
  for (std::size_t i = 0; i < n; ++i)
    if (state[i] == SCFPointStatus::OnSurface || state[i] == SCFPointStatus::NotFinite)
      signatures.col(static_cast<Eigen::Index>(i)).setConstant(kNaN);
  if (status)
    *status = std::move(state);
  timings_.total_ms = millisecondsSince(start);
  return true;
}

SCFPointStatus ShapeCoverage::volumeDiameter(const Eigen::Vector3f& origin, float* vdf) const {
  const std::size_t rays = directions_.size();
  if (!origin.allFinite()) {
    std::fill_n(vdf, rays, 0.f);
    return SCFPointStatus::NotFinite;
  }
  thread_local std::vector<float> cast, other; // in cast order
  cast.resize(rays);
  objects_.front()->cast(origin, directions_, cast.data());
  if (objects_.size() > 1) { // the nearest surface over all objects
    other.resize(rays);
    for (std::size_t o = 1; o < objects_.size(); ++o) {
      objects_[o]->cast(origin, directions_, other.data());
      for (std::size_t r = 0; r < rays; ++r)
        cast[r] = std::min(cast[r], other[r]);
    }
  }
  for (std::size_t r = 0; r < rays; ++r)
    vdf[cast_order_[r]] = cast[r];
  const float nearest = *std::min_element(vdf, vdf + rays);
  if (std::isinf(nearest)) {
    std::fill_n(vdf, rays, 0.f);
    return SCFPointStatus::NothingHit;
  }
  if (!(nearest > 0.f)) {
    std::fill_n(vdf, rays, 0.f);
    return SCFPointStatus::OnSurface;
  }
  for (std::size_t r = 0; r < rays; ++r)
    vdf[r] = nearest / vdf[r]; // a miss (infinity) gives 0, eq. 6.1
  return SCFPointStatus::Valid;
}

} // namespace ibs
} // namespace pcl
