#include <pcl/ibs/features/spherical_harmonic_transform.h>

#include <algorithm>
#include <cmath>

namespace pcl {
namespace ibs {

namespace {

constexpr double kPi = 3.14159265358979323846;

double gridTheta(int j, int bandwidth) {
  return kPi * (2 * j + 1) / (4.0 * bandwidth);
}
double gridPhi(int k, int bandwidth) {
  return kPi * k / bandwidth;
}

/** Driscoll-Healy weight of row j (see the header). */
double quadratureWeight(int j, int bandwidth) {
  const double theta = gridTheta(j, bandwidth);
  double sum = 0.0;
  for (int i = 0; i < bandwidth; ++i)
    sum += std::sin((2 * i + 1) * theta) / (2 * i + 1);
  return 2.0 / bandwidth * std::sin(theta) * sum;
}

} // namespace

SphericalHarmonicTransform::SphericalHarmonicTransform(int bandwidth, int degrees)
    : bandwidth_(std::max(1, bandwidth)), degrees_(std::clamp(degrees, 1, bandwidth_)) {
  const int side = 2 * bandwidth_;
  weights_.resize(side);
  for (int j = 0; j < side; ++j)
    weights_[j] = quadratureWeight(j, bandwidth_);

  directions_.reserve(numberOfSamples());
  for (int j = 0; j < side; ++j)
    for (int k = 0; k < side; ++k) {
      const double theta = gridTheta(j, bandwidth_), phi = gridPhi(k, bandwidth_);
      directions_.emplace_back(static_cast<float>(std::sin(theta) * std::cos(phi)),
                               static_cast<float>(std::sin(theta) * std::sin(phi)),
                               static_cast<float>(std::cos(theta)));
    }

  // conj(Y_lm) = N P_l^m(cos theta) e^{-i m phi}; std::sph_legendre is N P_l^m(cos theta).
  const int n = numberOfCoefficients();
  analysis_.resize(2 * n, numberOfSamples());
  for (int l = 0; l < degrees_; ++l)
    for (int m = 0; m <= l; ++m) {
      const int row = coefficientIndex(l, m);
      for (int j = 0; j < side; ++j) {
        const double legendre = std::sph_legendre(l, m, gridTheta(j, bandwidth_));
        const double scale = weights_[j] * kPi / bandwidth_ * legendre;
        for (int k = 0; k < side; ++k) {
          const double phi = gridPhi(k, bandwidth_);
          analysis_(row, j * side + k) = static_cast<float>(scale * std::cos(m * phi));
          analysis_(n + row, j * side + k) = static_cast<float>(-scale * std::sin(m * phi));
        }
      }
    }
}

void SphericalHarmonicTransform::transform(const Eigen::Ref<const Eigen::MatrixXf>& samples,
                                           Eigen::MatrixXf& coefficients) const {
  coefficients.noalias() = analysis_ * samples;
}

Eigen::MatrixXf SphericalHarmonicTransform::magnitudes(const Eigen::MatrixXf& coefficients) const {
  const int n = numberOfCoefficients();
  return (coefficients.topRows(n).array().square() + coefficients.bottomRows(n).array().square())
      .sqrt()
      .matrix();
}

Eigen::MatrixXf SphericalHarmonicTransform::energies(const Eigen::MatrixXf& coefficients) const {
  const int n = numberOfCoefficients();
  const Eigen::ArrayXXf power =
      coefficients.topRows(n).array().square() + coefficients.bottomRows(n).array().square();
  Eigen::MatrixXf out(degrees_, coefficients.cols());
  for (int l = 0; l < degrees_; ++l) {
    // m = 0 once, m > 0 twice (|a_l,-m| = |a_lm| for a real function).
    Eigen::ArrayXf sum = power.row(coefficientIndex(l, 0)).transpose();
    for (int m = 1; m <= l; ++m)
      sum += 2.f * power.row(coefficientIndex(l, m)).transpose();
    out.row(l) = sum.sqrt().matrix().transpose();
  }
  return out;
}

} // namespace ibs
} // namespace pcl
