#pragma once
/**
 * \file spherical_harmonic_transform.h
 * The discrete spherical-harmonic transform of functions sampled on the equiangular 2B x 2B
 * sphere grid of Driscoll and Healy (thesis 6.3 uses SpharmonicKit, which implements it):
 *
 *   theta_j = pi (2j + 1) / (4B),  phi_k = pi k / B,        j, k = 0 .. 2B-1,
 *   a_lm    = sum_j sum_k  w_j (pi / B) f(theta_j, phi_k) conj(Y_lm(theta_j, phi_k)),
 *   w_j     = (2 / B) sin(theta_j) sum_{i<B} sin((2i + 1) theta_j) / (2i + 1),
 *
 * with Y_lm orthonormal on the unit sphere (Condon-Shortley phase). The quadrature is exact for
 * band-limited functions of degree < B (Driscoll & Healy 1994; Healy et al. 2003), so the
 * transform of Y_lm is 1 at (l, m) and 0 elsewhere.
 *
 * The whole transform is one precomputed real matrix (real and imaginary parts of a_lm, m >= 0,
 * l < L) applied to a batch of functions, one column per function: a GEMM, with no per-sample
 * trigonometry at run time. For real f, a_l,-m = (-1)^m conj(a_lm), so m >= 0 holds everything.
 *
 * Sample order (the rows of a function's column, and directions()): index = j * 2B + k, theta
 * measured from the pole axis (+z of the frame the directions are expressed in).
 */
#include <Eigen/Core>
#include <Eigen/StdVector>

#include <vector>

namespace pcl {
namespace ibs {

/** \brief The spherical harmonic transform of functions on the Driscoll-Healy grid, as one
 * precomputed matrix. */
class SphericalHarmonicTransform {
public:
  /** Grid directions, aligned for Eigen. */
  using Directions = std::vector<Eigen::Vector3f, Eigen::aligned_allocator<Eigen::Vector3f>>;

  /** Bandwidth B >= 1 (a 2B x 2B grid), degrees l < L with 1 <= L <= B. Invalid values are
   * clamped into range; check getBandwidth / getDegrees. */
  SphericalHarmonicTransform(int bandwidth, int degrees);

  /** \brief B of the 2B x 2B grid. \return B */
  int getBandwidth() const { return bandwidth_; }
  /** \brief L: degrees l < L are computed. \return L */
  int getDegrees() const { return degrees_; }
  /** 4 B^2. */
  int numberOfSamples() const { return 4 * bandwidth_ * bandwidth_; }
  /** L (L + 1) / 2: the pairs (l, m) with 0 <= m <= l < L; (l, m) is at l (l + 1) / 2 + m. */
  int numberOfCoefficients() const { return degrees_ * (degrees_ + 1) / 2; }
  /** \brief Where a_lm is among the coefficients.
   * \param l degree \param m order, 0 <= m <= l \return its index */
  static int coefficientIndex(int l, int m) { return l * (l + 1) / 2 + m; }

  /** The unit sample directions, pole = +z, in sample order. */
  const Directions& directions() const { return directions_; }
  /** The quadrature weight w_j of grid row j (they sum to 2, the integral of sin theta). */
  double weight(int j) const { return weights_[j]; }

  /** Coefficients of a batch of sampled functions: `samples` is numberOfSamples() x N, one
   * function per column; `coefficients` becomes 2 numberOfCoefficients() x N, rows
   * [Re a_lm ..., Im a_lm ...] in coefficient order. */
  void transform(const Eigen::Ref<const Eigen::MatrixXf>& samples,
                 Eigen::MatrixXf& coefficients) const;

  /** |a_lm| per coefficient (numberOfCoefficients() x N) from transform()'s output. */
  Eigen::MatrixXf magnitudes(const Eigen::MatrixXf& coefficients) const;
  /** Energy per degree, sqrt(sum over m = -l..l of |a_lm|^2) (L x N), from transform()'s
   * output: invariant under every rotation of the function (degree-l harmonics rotate among
   * themselves by a unitary matrix). */
  Eigen::MatrixXf energies(const Eigen::MatrixXf& coefficients) const;

private:
  int bandwidth_;
  int degrees_;
  std::vector<double> weights_;
  Directions directions_;
  /** 2 numberOfCoefficients() x numberOfSamples(): rows Re then Im of w (pi/B) conj(Y_lm). */
  Eigen::MatrixXf analysis_;
};

} // namespace ibs
} // namespace pcl
