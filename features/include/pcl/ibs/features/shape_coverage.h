#pragma once
/**
 * \file shape_coverage.h
 * The shape coverage feature (SCF, thesis 6.3) of points in open space, computed for a batch of
 * points against one or more objects. SCFEstimation (scf.h) is the pcl::Feature on top; this
 * class is the point-type-free engine it and the `pcl_ibs scf` command share.
 *
 * For each query point P: 2B x 2B rays on the Driscoll-Healy grid (spherical_harmonic_transform.h),
 * d(i, j) the distance to the nearest surface of any object along each ray (infinite on a miss),
 * the volume diameter function VDF = d_min / d (eq. 6.1: 1 on the nearest ray, 0 on a miss), its
 * spherical-harmonic coefficients a_lm, l < L, and from them one of two signatures:
 *
 *  - PoleMagnitudes (the thesis): |a_lm| for 0 <= m <= l < L, L (L + 1) / 2 values (10 for
 *    L = 4). Invariant under translation and uniform scale of objects and points together (VDF
 *    is a ratio of distances) and under rotation about the pole axis (it only shifts phases of
 *    a_lm); NOT under other rotations, hence the thesis's upright constraint in synthesis.
 *  - DegreeEnergies: sqrt(sum_m |a_lm|^2) for l < L, L values (10 for L = 10). Invariant under
 *    every rotation as well (up to the sampling of the ray grid).
 *
 * A point whose nearest hit is at distance 0 (on a surface) or that is not finite has no SCF:
 * NaN. A point that no ray hits sees VDF = 0 everywhere: all-zero signature.
 */
#include <pcl/ibs/features/spherical_harmonic_transform.h>
#include <pcl/ibs/ray_caster.h>

#include <Eigen/Core>

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace pcl {
namespace ibs {

/** \brief Which SCF values: the thesis's |a_lm|, or rotation-invariant degree energies. */
enum class SCFVariant { PoleMagnitudes, DegreeEnergies };

/** \brief Parameters of the shape coverage feature (thesis 6.3). */
struct SCFParameters {
  /** B of the 2B x 2B ray grid (thesis: 10, 400 rays). */
  int bandwidth = 10;
  /** L: degrees l < L. 0 picks the variant's default: 4 for PoleMagnitudes (thesis, 10 values),
   * 10 for DegreeEnergies (10 values); at most bandwidth. */
  int degrees = 0;
  SCFVariant variant = SCFVariant::PoleMagnitudes; ///< the thesis's
  /** The pole (theta = 0) of the ray grid, e.g. the scene's up; need not be unit. */
  Eigen::Vector3f pole = Eigen::Vector3f::UnitZ();
  /** 0: all cores. */
  unsigned threads = 0;
};

/** What a query point's signature means. */
enum class SCFPointStatus : std::uint8_t {
  Valid,
  /** No ray hit anything: VDF = 0 everywhere, the signature is all zeros. */
  NothingHit,
  /** The nearest surface is at distance 0: NaN signature. */
  OnSurface,
  /** The query point is not finite: NaN signature. */
  NotFinite
};

/** Milliseconds of the last compute: casting rays, the harmonic transform, and both. */
struct SCFTimings {
  double cast_ms = 0.0;      ///< casting rays
  double transform_ms = 0.0; ///< the harmonic transform
  double total_ms = 0.0;     ///< both
};

/** \brief The SCF of query points around an object (the core SCFEstimation runs). */
class ShapeCoverage {
public:
  /** Query points, aligned for Eigen. */
  using Points = std::vector<Eigen::Vector3f, Eigen::aligned_allocator<Eigen::Vector3f>>;

  /** False (getLastError) on an invalid parameter: bandwidth < 1, degrees > bandwidth, a
   * degrees count whose signature would be empty, or a zero pole. */
  bool setParameters(const SCFParameters& parameters);
  /** \brief The value set by setParameters. \return it */
  const SCFParameters& getParameters() const { return parameters_; }
  /** The objects the rays hit (the nearest hit over all of them counts). Not owned. */
  void setObjects(std::vector<RayCaster::ConstPtr> objects) { objects_ = std::move(objects); }

  /** Values per signature: L (L + 1) / 2 or L. */
  int signatureSize() const;
  /** Rays per query point, 4 B^2. */
  int raysPerPoint() const;

  /** signatures (signatureSize() x points.size(), one column per point) and, if given, the
   * status of every point. False (getLastError) without objects or with an empty caster. */
  bool compute(const Points& points, Eigen::MatrixXf& signatures,
               std::vector<SCFPointStatus>* status = nullptr);

  /** \brief Timings of the last compute. \return milliseconds */
  const SCFTimings& getTimings() const { return timings_; }
  /** \brief Why the last call failed. \return one line */
  const std::string& getLastError() const { return error_; }

private:
  /** Builds the transform and the rotated ray directions if the parameters changed. */
  void prepare();
  /** The VDF of one query point into vdf[0 .. raysPerPoint()), and what it means. */
  SCFPointStatus volumeDiameter(const Eigen::Vector3f& origin, float* vdf) const;

  SCFParameters parameters_;
  std::vector<RayCaster::ConstPtr> objects_;
  std::unique_ptr<SphericalHarmonicTransform> transform_;
  RayCaster::Directions directions_; // the transform's, turned so +z goes to the pole, cast order
  std::vector<int> cast_order_;      // directions_[r] is the transform's sample cast_order_[r]
  SCFTimings timings_;
  std::string error_;
};

} // namespace ibs
} // namespace pcl
