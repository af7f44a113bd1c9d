#include <pcl/ibs/synthesis/peg_linking.h>

#include <pcl/ModelCoefficients.h>
#include <pcl/PointIndices.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/sample_consensus/method_types.h>
#include <pcl/sample_consensus/model_types.h>
#include <pcl/segmentation/sac_segmentation.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <limits>

namespace pcl {
namespace ibs {

namespace {

/** PCL's cylinder distance adds this times the normal's angle (radians) to the distance: a
 * facet's normal is up to 11 degrees off its 16-sided peg's radius (0.2 rad), which must stay
 * well under a millimetre's threshold. */
constexpr double kNormalWeight = 0.002;

/** The axis inside the holder round t = middle, in steps of `step`, within [low, high]. */
bool cutToInside(PegAxis& peg, float middle, float low, float high, float step,
                 const std::function<bool(const Eigen::Vector3f&)>& inside) {
  auto at = [&](float t) { return Eigen::Vector3f(peg.point + t * peg.direction); };
  if (!inside(at(middle)))
    return false; // a fit across parts, not a solid cylinder
  peg.from = peg.to = middle;
  while (peg.to + step <= high && inside(at(peg.to + step)))
    peg.to += step;
  while (peg.from - step >= low && inside(at(peg.from - step)))
    peg.from -= step;
  return true;
}

} // namespace

std::vector<PegAxis> findPegs(const std::vector<Eigen::Vector3f>& points,
                              const std::vector<Eigen::Vector3f>& normals, float distance,
                              float min_radius, float max_radius, std::size_t max_pegs,
                              std::size_t min_inliers,
                              const std::function<bool(const Eigen::Vector3f&)>& inside) {
  std::vector<PegAxis> pegs;
  std::vector<std::size_t> left(points.size());
  for (std::size_t i = 0; i < left.size(); ++i)
    left[i] = i;
  while (pegs.size() < max_pegs && left.size() >= 2 * min_inliers) {
    pcl::PointCloud<pcl::PointXYZ>::Ptr cloud(new pcl::PointCloud<pcl::PointXYZ>);
    pcl::PointCloud<pcl::Normal>::Ptr cloud_normals(new pcl::PointCloud<pcl::Normal>);
    for (const std::size_t i : left) {
      cloud->push_back(pcl::PointXYZ(points[i].x(), points[i].y(), points[i].z()));
      cloud_normals->push_back(pcl::Normal(normals[i].x(), normals[i].y(), normals[i].z()));
    }
    pcl::SACSegmentationFromNormals<pcl::PointXYZ, pcl::Normal> seg;
    seg.setOptimizeCoefficients(true);
    seg.setModelType(pcl::SACMODEL_CYLINDER);
    seg.setMethodType(pcl::SAC_RANSAC);
    seg.setNormalDistanceWeight(kNormalWeight);
    seg.setMaxIterations(2000);
    seg.setDistanceThreshold(distance);
    seg.setRadiusLimits(min_radius, max_radius);
    seg.setInputCloud(cloud);
    seg.setInputNormals(cloud_normals);
    pcl::PointIndices inliers;
    pcl::ModelCoefficients coefficients;
    seg.segment(inliers, coefficients);
    if (inliers.indices.empty() || inliers.indices.size() < min_inliers ||
        coefficients.values.size() != 7)
      break;
    PegAxis peg;
    peg.point =
        Eigen::Vector3f(coefficients.values[0], coefficients.values[1], coefficients.values[2]);
    peg.direction =
        Eigen::Vector3f(coefficients.values[3], coefficients.values[4], coefficients.values[5])
            .normalized();
    peg.radius = coefficients.values[6];
    peg.inliers = inliers.indices.size();
    std::vector<float> t;
    for (const int k : inliers.indices)
      t.push_back(peg.direction.dot(points[left[k]] - peg.point));
    std::nth_element(t.begin(), t.begin() + t.size() / 2, t.end());
    const float middle = t[t.size() / 2];
    float low = std::numeric_limits<float>::max(), high = -low;
    for (const auto& p : points) {
      low = std::min(low, peg.direction.dot(p - peg.point));
      high = std::max(high, peg.direction.dot(p - peg.point));
    }
    const float step = std::max(0.25f * peg.radius, 1e-4f);
    if (cutToInside(peg, middle, low - step, high + step, step, inside))
      pegs.push_back(peg);
    std::vector<bool> used(left.size(), false);
    for (const int k : inliers.indices)
      used[k] = true;
    std::vector<std::size_t> rest;
    for (std::size_t k = 0; k < left.size(); ++k)
      if (!used[k])
        rest.push_back(left[k]);
    left.swap(rest);
  }
  return pegs;
}

PegLink linkWithPeg(const std::vector<Eigen::Vector3f>& hung, const PegAxis& peg,
                    const Eigen::Vector3f& reference, std::size_t bins, float rim_band) {
  PegLink link;
  const Eigen::Vector3f d = peg.direction;
  const Eigen::Vector3f e1 = (reference - reference.dot(d) * d).normalized(), e2 = d.cross(e1);
  const float two_pi = 2.f * float(M_PI);
  std::vector<int> bin(hung.size(), -1);
  std::vector<float> near(hung.size(), 0.f), angles;
  std::vector<float> nearest(bins, std::numeric_limits<float>::max());
  for (std::size_t i = 0; i < hung.size(); ++i) {
    const Eigen::Vector3f w = hung[i] - peg.point, r = w - d.dot(w) * d;
    if (r.norm() < 1e-6f)
      continue;
    // Nearness to the segment, not to its line: the line run on past a kink or an end passes
    // other parts of the object (a bag's second handle, its body), not round the peg.
    const float past = std::max({0.f, peg.from - d.dot(w), d.dot(w) - peg.to});
    near[i] = std::sqrt(r.squaredNorm() + past * past);
    const float angle = std::atan2(e2.dot(r), e1.dot(r)) + float(M_PI); // [0, 2 pi]
    angles.push_back(angle);
    bin[i] = std::min<int>(static_cast<int>(angle / two_pi * bins), static_cast<int>(bins) - 1);
    nearest[bin[i]] = std::min(nearest[bin[i]], near[i]);
  }
  std::sort(angles.begin(), angles.end());
  float gap = angles.empty() ? two_pi : 0.f;
  for (std::size_t i = 0; i < angles.size(); ++i)
    gap = std::max(gap, (i + 1 < angles.size() ? angles[i + 1] : angles[0] + two_pi) - angles[i]);
  link.gap_deg = gap * 180.f / float(M_PI);
  // The rim: per direction, the mean of the samples within rim_band of the nearest.
  std::vector<Eigen::Vector3f> rim(bins, Eigen::Vector3f::Zero());
  std::vector<std::size_t> count(bins, 0);
  for (std::size_t i = 0; i < hung.size(); ++i)
    if (bin[i] >= 0 && near[i] <= nearest[bin[i]] + rim_band) {
      rim[bin[i]] += hung[i];
      ++count[bin[i]];
    }
  link.closed = std::none_of(count.begin(), count.end(), [](std::size_t n) { return n == 0; });
  if (!link.closed)
    return link;
  Eigen::Vector3f apex = Eigen::Vector3f::Zero();
  for (std::size_t k = 0; k < bins; ++k) {
    rim[k] /= static_cast<float>(count[k]);
    apex += rim[k];
  }
  apex /= static_cast<float>(bins);
  // The axis line's crossings of the cone's triangles (Moller-Trumbore, the line unbounded);
  // each counted with its orientation, those on the segment make the linking number.
  bool first = true;
  for (std::size_t k = 0; k < bins; ++k) {
    const Eigen::Vector3f a = rim[k] - apex, b = rim[(k + 1) % bins] - apex;
    const Eigen::Vector3f p = d.cross(b);
    const float det = a.dot(p);
    if (std::abs(det) < 1e-12f)
      continue;
    const Eigen::Vector3f s = peg.point - apex;
    const float u = s.dot(p) / det;
    const Eigen::Vector3f q = s.cross(a);
    const float v = d.dot(q) / det;
    if (u < 0.f || v < 0.f || u + v > 1.f)
      continue;
    const float t = b.dot(q) / det; // peg.point + t d is on the triangle
    if (first) {
      link.crossing = t;
      first = false;
    }
    if (t >= peg.from && t <= peg.to)
      link.linking += det > 0.f ? 1 : -1;
  }
  return link;
}

} // namespace ibs
} // namespace pcl
