#include <pcl/ibs/features/scf_convergence.h>

#include <algorithm>
#include <stdexcept>

namespace pcl {
namespace ibs {

namespace {

/** Mean over the points with a signature of |a - b| per row. */
Eigen::VectorXd meanDifference(const Eigen::MatrixXf& a, const Eigen::MatrixXf& b) {
  Eigen::VectorXd sum = Eigen::VectorXd::Zero(a.rows());
  int n = 0;
  for (Eigen::Index i = 0; i < a.cols(); ++i)
    if (a.col(i).allFinite() && b.col(i).allFinite()) {
      sum += (a.col(i) - b.col(i)).cwiseAbs().cast<double>();
      ++n;
    }
  return n ? Eigen::VectorXd(sum / n) : sum;
}

} // namespace

SCFConvergence scfBandConvergence(ShapeCoverage& engine, const ShapeCoverage::Points& points,
                                  SCFParameters scf, const SCFConvergenceParameters& params,
                                  const ProgressCallback& progress) {
  const auto scfAt = [&](int bands) {
    scf.bandwidth = bands;
    Eigen::MatrixXf s;
    if (!engine.setParameters(scf) || !engine.compute(points, s))
      throw std::runtime_error(engine.getLastError());
    return s;
  };
  if (params.step < 1 || params.min_bands < 1 || params.max_bands < params.min_bands)
    throw std::runtime_error("SCF convergence: bandwidths need 1 <= min <= max and a step >= 1");
  SCFConvergence out;
  for (int b = params.min_bands; b <= params.max_bands; b += params.step)
    out.bands.push_back(b);
  const std::size_t total =
      1 + static_cast<std::size_t>(std::count_if(out.bands.begin(), out.bands.end(),
                                                 [&](int b) { return b != params.max_bands; }));
  const Eigen::MatrixXf reference = scfAt(params.max_bands);
  std::size_t done = 1;
  if (progress)
    progress(done, total);
  for (const int b : out.bands) {
    if (b == params.max_bands) {
      out.mean_difference.push_back(Eigen::VectorXd::Zero(reference.rows()));
      continue;
    }
    out.mean_difference.push_back(meanDifference(scfAt(b), reference));
    if (progress)
      progress(++done, total);
  }
  for (Eigen::Index i = 0; i < reference.cols(); ++i)
    if (reference.col(i).allFinite())
      out.value_range = std::max(out.value_range, static_cast<double>(reference.col(i).maxCoeff()));
  return out;
}

} // namespace ibs
} // namespace pcl
