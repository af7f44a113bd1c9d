#include <pcl/ibs/synthesis/outside_cells.h>

#include <algorithm>
#include <cmath>

namespace pcl {
namespace ibs {

void OutsideCells::build(const MeshInsideTest& inside, const ObjectSurface& surface,
                         const pcl::PointCloud<pcl::PointXYZ>& points, int resolution) {
  outside_.clear();
  count_.setZero();
  if (!inside.hasInside() || inside.byWindingNumber() || points.empty() || resolution < 1)
    return;
  box_ = Eigen::AlignedBox3f();
  for (const auto& p : points)
    box_.extend(p.getVector3fMap());
  const float side = box_.sizes().maxCoeff() / static_cast<float>(resolution);
  if (!(side > 0.f))
    return;
  for (int a = 0; a < 3; ++a) {
    count_[a] = std::max(1, static_cast<int>(std::ceil(box_.sizes()[a] / side)));
    cell_[a] = box_.sizes()[a] > 0.f ? box_.sizes()[a] / count_[a] : side;
  }
  const float half_diagonal = 0.5f * cell_.norm();
  outside_.assign(static_cast<std::size_t>(count_.prod()), 0);
  std::size_t index = 0;
  for (int z = 0; z < count_.z(); ++z)
    for (int y = 0; y < count_.y(); ++y)
      for (int x = 0; x < count_.x(); ++x, ++index) {
        const Eigen::Vector3f centre =
            box_.min() +
            (Eigen::Vector3f(x, y, z) + Eigen::Vector3f::Constant(0.5f)).cwiseProduct(cell_);
        const SurfacePoint s = surface.nearest(centre);
        // A margin of 1 % of the half diagonal for the distance's rounding.
        outside_[index] = s.found && s.distance > 1.01f * half_diagonal && !inside.isInside(centre);
      }
}

bool OutsideCells::surelyOutside(const Eigen::Vector3f& q) const {
  if (outside_.empty())
    return false;
  const Eigen::Vector3f t = (q - box_.min()).cwiseQuotient(cell_);
  if (!(t.minCoeff() >= 0.f))
    return false; // outside the box (or not finite): the inside test's own bounds decide
  const Eigen::Vector3i c = t.cast<int>();
  if ((c.array() >= count_.array()).any())
    return false;
  return outside_[(static_cast<std::size_t>(c.z()) * count_.y() + c.y()) * count_.x() + c.x()] != 0;
}

float OutsideCells::outsideShare() const {
  if (outside_.empty())
    return 0.f;
  return static_cast<float>(std::count(outside_.begin(), outside_.end(), 1)) / outside_.size();
}

} // namespace ibs
} // namespace pcl
