#include <pcl/ibs/registration/axis_similarity.h>

#include <Eigen/Geometry>

#include <cmath>
#include <limits>

namespace pcl {
namespace ibs {

Eigen::Matrix4f similarityAboutAxis(const Eigen::Matrix3Xf& from, const Eigen::Matrix3Xf& to,
                                    const Eigen::Vector3f& axis, bool with_scale,
                                    bool keep_height) {
  const Eigen::Vector3d a = axis.cast<double>().normalized();
  const Eigen::Vector3d from_c = from.cast<double>().rowwise().mean();
  const Eigen::Vector3d to_c = to.cast<double>().rowwise().mean();
  double cross = 0.0, dot = 0.0, spread = 0.0;
  for (Eigen::Index i = 0; i < from.cols(); ++i) {
    const Eigen::Vector3d p = from.col(i).cast<double>() - from_c;
    const Eigen::Vector3d q = to.col(i).cast<double>() - to_c;
    const Eigen::Vector3d p_across = p - a * a.dot(p), q_across = q - a * a.dot(q);
    cross += a.dot(p_across.cross(q_across));
    dot += p_across.dot(q_across);
    spread += p.squaredNorm();
  }
  Eigen::Matrix4f out = Eigen::Matrix4f::Constant(std::numeric_limits<float>::quiet_NaN());
  if (!(spread > 0.0))
    return out;
  const Eigen::Matrix3d rotation = Eigen::AngleAxisd(std::atan2(cross, dot), a).toRotationMatrix();
  double scale = 1.0;
  if (with_scale && !keep_height) {
    double along = 0.0;
    for (Eigen::Index i = 0; i < from.cols(); ++i)
      along +=
          (to.col(i).cast<double>() - to_c).dot(rotation * (from.col(i).cast<double>() - from_c));
    scale = along / spread;
    if (!(scale > 0.0))
      return out; // the best scale would mirror the points
  }
  out.setIdentity();
  out.topLeftCorner<3, 3>() = (scale * rotation).cast<float>();
  Eigen::Vector3d t = to_c - scale * rotation * from_c;
  if (keep_height)
    t -= a * a.dot(t);
  out.topRightCorner<3, 1>() = t.cast<float>();
  return out;
}

Eigen::Matrix4f similarityAboutPlane(const Eigen::Matrix3Xf& from, const Eigen::Matrix3Xf& to,
                                     const Eigen::Vector3f& axis, float height) {
  const Eigen::Vector3d a = axis.cast<double>().normalized();
  const Eigen::Vector3d from_c = from.cast<double>().rowwise().mean();
  const Eigen::Vector3d to_c = to.cast<double>().rowwise().mean();
  // Across the axis about the centroids (the translation across is free); along it about the
  // plane (it stays).
  const auto across = [&](const Eigen::Vector3d& v) { return Eigen::Vector3d(v - a * a.dot(v)); };
  double cross = 0.0, dot = 0.0;
  for (Eigen::Index i = 0; i < from.cols(); ++i) {
    const Eigen::Vector3d p = across(from.col(i).cast<double>() - from_c);
    const Eigen::Vector3d q = across(to.col(i).cast<double>() - to_c);
    cross += a.dot(p.cross(q));
    dot += p.dot(q);
  }
  const Eigen::Matrix3d rotation = Eigen::AngleAxisd(std::atan2(cross, dot), a).toRotationMatrix();
  double along = 0.0, spread = 0.0;
  for (Eigen::Index i = 0; i < from.cols(); ++i) {
    const Eigen::Vector3d p = from.col(i).cast<double>(), q = to.col(i).cast<double>();
    const Eigen::Vector3d pa = across(p - from_c), qa = across(q - to_c);
    const double hp = a.dot(p) - height, hq = a.dot(q) - height;
    along += qa.dot(rotation * pa) + hp * hq;
    spread += pa.squaredNorm() + hp * hp;
  }
  Eigen::Matrix4f out = Eigen::Matrix4f::Constant(std::numeric_limits<float>::quiet_NaN());
  const double scale = along / spread;
  if (!(spread > 0.0) || !(scale > 0.0))
    return out;
  out.setIdentity();
  out.topLeftCorner<3, 3>() = (scale * rotation).cast<float>();
  const Eigen::Vector3d t =
      across(to_c - scale * rotation * from_c) + a * (static_cast<double>(height) * (1.0 - scale));
  out.topRightCorner<3, 1>() = t.cast<float>();
  return out;
}

} // namespace ibs
} // namespace pcl
