#include <pcl/ibs/scene_origin.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace pcl {
namespace ibs {

namespace {
double largestCoordinate(const Eigen::AlignedBox3d& bounds) {
  return std::max(bounds.min().cwiseAbs().maxCoeff(), bounds.max().cwiseAbs().maxCoeff());
}
} // namespace

bool isFarFromOrigin(const Eigen::AlignedBox3d& bounds, double beyond_diagonals) {
  if (bounds.isEmpty() || !bounds.min().allFinite() || !bounds.max().allFinite())
    return false;
  // A scene of one point has no size for a float's spacing to spoil (and no IBS): kept as is.
  const double diagonal = bounds.diagonal().norm();
  return diagonal > 0.0 && largestCoordinate(bounds) > beyond_diagonals * diagonal;
}

Eigen::Vector3d sceneOriginFor(const Eigen::AlignedBox3d& bounds, double beyond_diagonals) {
  if (!isFarFromOrigin(bounds, beyond_diagonals))
    return Eigen::Vector3d::Zero();
  const double diagonal = bounds.diagonal().norm();
  // A round number is what a user reads back from a summary; any origin near the centre does.
  const double step = diagonal > 0.0 ? std::pow(10.0, std::floor(std::log10(diagonal))) : 1.0;
  const Eigen::Vector3d centre = bounds.center();
  return (centre / step).array().round().matrix() * step;
}

std::string farFromOriginProblem(const Eigen::AlignedBox3f& bounds) {
  const Eigen::AlignedBox3d box(bounds.min().cast<double>(), bounds.max().cast<double>());
  if (!isFarFromOrigin(box, kCentreBeyondDiagonals))
    return "";
  const float largest = static_cast<float>(largestCoordinate(box));
  const float spacing = std::nextafter(largest, std::numeric_limits<float>::infinity()) - largest;
  char line[400];
  std::snprintf(line, sizeof(line),
                "the samples lie up to %.6g from the origin, %.0f times their diagonal (%.3g): a "
                "float's spacing there is %.3g, so they are already quantised; subtract an origin "
                "in double before making the float cloud (pcl::ibs::loadScene does, "
                "Scene::origin)",
                static_cast<double>(largest), largestCoordinate(box) / box.diagonal().norm(),
                box.diagonal().norm(), static_cast<double>(spacing));
  return line;
}

} // namespace ibs
} // namespace pcl
