#include <pcl/ibs/registration/similarity_scale.h>
#include <pcl/ibs/synthesis/upright_box.h>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>

#include <algorithm>
#include <vector>

namespace pcl {
namespace ibs {

UprightBox uprightBox(const pcl::PointCloud<pcl::PointXYZ>& samples,
                      const Eigen::Matrix4f& placement, const Eigen::Vector3f& u) {
  const Eigen::Vector3f e1 = u.unitOrthogonal(), e2 = u.cross(e1);
  std::vector<Eigen::Vector3f> points;
  Eigen::Vector2f mean = Eigen::Vector2f::Zero();
  for (const auto& s : samples) {
    points.push_back((placement * s.getVector3fMap().homogeneous()).head<3>());
    mean += Eigen::Vector2f(e1.dot(points.back()), e2.dot(points.back()));
  }
  mean /= static_cast<float>(std::max<std::size_t>(1, points.size()));
  Eigen::Matrix2f cov = Eigen::Matrix2f::Zero();
  for (const auto& p : points) {
    const Eigen::Vector2f d = Eigen::Vector2f(e1.dot(p), e2.dot(p)) - mean;
    cov += d * d.transpose();
  }
  const Eigen::Vector2f major =
      Eigen::SelfAdjointEigenSolver<Eigen::Matrix2f>(cov).eigenvectors().col(1);
  UprightBox box;
  box.axes.col(0) = major.x() * e1 + major.y() * e2;
  box.axes.col(1) = u.cross(box.axes.col(0));
  box.axes.col(2) = u;
  Eigen::AlignedBox3f local;
  for (const auto& p : points)
    local.extend(box.axes.transpose() * p);
  box.centre = box.axes * local.center();
  box.half = (0.5f * local.sizes()).cwiseMax(1e-6f);
  return box;
}

Eigen::Matrix4f stoodUpright(const Eigen::Matrix4f& placement, const Eigen::Vector3f& object_up,
                             const pcl::PointCloud<pcl::PointXYZ>& samples,
                             const Eigen::Vector3f& u) {
  const Eigen::Vector3f placed_up =
      (placement.topLeftCorner<3, 3>() / similarityScale(placement) * object_up).normalized();
  const Eigen::Vector3f c = uprightBox(samples, placement, u).centre;
  const Eigen::Affine3f straighten = Eigen::Translation3f(c) *
                                     Eigen::Quaternionf::FromTwoVectors(placed_up, u) *
                                     Eigen::Translation3f(-c);
  return straighten.matrix() * placement;
}

Eigen::Vector3f carriedBetween(const UprightBox& from, const UprightBox& to,
                               const Eigen::Vector3f& p, float side) {
  Eigen::Matrix3f axes = to.axes;
  axes.col(0) *= side;
  axes.col(1) *= side;
  const Eigen::Vector3f local =
      (from.axes.transpose() * (p - from.centre)).cwiseQuotient(from.half).cwiseProduct(to.half);
  return to.centre + axes * local;
}

} // namespace ibs
} // namespace pcl
