#include <pcl/ibs/analysis/box_baseline.h>
#include <pcl/ibs/features/dis.h>

#include <pcl/common/point_tests.h>
#include <pcl/console/print.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>

namespace pcl {
namespace ibs {
namespace {

/** The up-aligned box of the finite points; empty box if there is none. */
Eigen::AlignedBox3f upAlignedBox(const pcl::PointCloud<pcl::PointXYZ>& cloud,
                                 const Eigen::Matrix3f& frame) {
  Eigen::AlignedBox3f box;
  for (const auto& p : cloud)
    if (pcl::isFinite(p))
      box.extend(frame * p.getVector3fMap());
  return box;
}

bool boxesOf(const pcl::PointCloud<pcl::PointXYZ>& a, const pcl::PointCloud<pcl::PointXYZ>& b,
             const Eigen::Vector3f& up, Eigen::AlignedBox3f& ba, Eigen::AlignedBox3f& bb,
             const char* method) {
  const Eigen::Matrix3f frame = detail::upAlignedFrame(up.normalized());
  ba = upAlignedBox(a, frame);
  bb = upAlignedBox(b, frame);
  if (ba.isEmpty() || bb.isEmpty()) {
    PCL_ERROR("[pcl::ibs::%s] An object has no finite point.\n", method);
    return false;
  }
  return true;
}

} // namespace

std::vector<float> boxFeatures(const pcl::PointCloud<pcl::PointXYZ>& a,
                               const pcl::PointCloud<pcl::PointXYZ>& b, const Eigen::Vector3f& up) {
  Eigen::AlignedBox3f A, B;
  if (!boxesOf(a, b, up, A, B, "boxFeatures"))
    return {};
  const Eigen::Vector3f sa = A.sizes(), sb = B.sizes();
  if (!(sa.z() > 0.f) || !(sb.z() > 0.f)) {
    PCL_ERROR("[pcl::ibs::boxFeatures] An object is flat along up (no height ratio).\n");
    return {};
  }
  const float u = (sa.norm() + sb.norm()) / 2;
  std::vector<float> f;
  f.push_back((sa.z() - sb.z()) / (sa.z() + sb.z()));
  f.push_back(std::log(sa.z() / sb.z()));
  f.push_back((A.min().z() - B.max().z()) / u);
  f.push_back((B.min().z() - A.max().z()) / u);
  const Eigen::Vector3f offset = (A.center() - B.center()) / u;
  f.insert(f.end(), offset.data(), offset.data() + 3);
  Eigen::Vector3f overlap;
  for (int k = 0; k < 3; ++k)
    overlap[k] = std::min(A.max()[k], B.max()[k]) - std::max(A.min()[k], B.min()[k]);
  // A box thin along an axis (a plate, a scan's table seen edge on) must not divide by zero.
  auto share = [](float x, float of) { return of > 0.f ? x / of : (x >= 0.f ? 1.f : -1.f); };
  for (int k = 0; k < 3; ++k)
    f.push_back(share(overlap[k], std::min(sa[k], sb[k])));
  for (int k = 0; k < 3; ++k)
    f.push_back(share(std::max(0.f, overlap[k]), sa[k]));
  for (int k = 0; k < 3; ++k)
    f.push_back(share(std::max(0.f, overlap[k]), sb[k]));
  return f;
}

std::vector<float> signedDIS(const pcl::PointCloud<pcl::PointXYZ>& a,
                             const pcl::PointCloud<pcl::PointXYZ>& b, const Eigen::Vector3f& up) {
  Eigen::AlignedBox3f A, B;
  if (!boxesOf(a, b, up, A, B, "signedDIS"))
    return {};
  const float u = (A.sizes().norm() + B.sizes().norm()) / 2;
  if (!(u > 0.f)) {
    PCL_ERROR("[pcl::ibs::signedDIS] Both objects are single points.\n");
    return {};
  }
  const Eigen::Vector3f d = A.center() - B.center();
  return {d.z() / u, d.head<2>().norm() / u};
}

} // namespace ibs
} // namespace pcl
