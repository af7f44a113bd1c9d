#include <pcl/ibs/analysis/scene_interactions.h>
#include <pcl/ibs/filters/ibs_importance_sampling.h>

#include <pcl/kdtree/kdtree_flann.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <stdexcept>
#include <string>

namespace pcl {
namespace ibs {

std::size_t SceneInteractions::indexOf(std::uint32_t label) const {
  return static_cast<std::size_t>(std::find(labels.begin(), labels.end(), label) - labels.begin());
}

namespace {

/** Median distance from a point to its nearest other point (0 for fewer than two points). */
double medianSpacing(const pcl::PointCloud<pcl::PointXYZ>::Ptr& points) {
  if (points->size() < 2)
    return 0.0;
  pcl::KdTreeFLANN<pcl::PointXYZ> tree;
  tree.setInputCloud(points);
  std::vector<int> index(2);
  std::vector<float> squared(2);
  std::vector<double> nearest;
  nearest.reserve(points->size());
  for (const auto& p : *points)
    if (tree.nearestKSearch(p, 2, index, squared) == 2)
      nearest.push_back(std::sqrt(static_cast<double>(squared[1])));
  if (nearest.empty())
    return 0.0;
  auto middle = nearest.begin() + nearest.size() / 2;
  std::nth_element(nearest.begin(), middle, nearest.end());
  return *middle;
}

void checkParameters(const InteractionParameters& p) {
  if (!(std::isfinite(p.exponent) && p.exponent >= 0.f))
    throw std::runtime_error("interaction weights: the exponent must be finite and >= 0");
  if (!(std::isfinite(p.max_angle) && p.max_angle > 0.f && p.max_angle <= 90.f))
    throw std::runtime_error("interaction weights: the maximum angle must be in (0, 90] degrees");
  if (!(std::isfinite(p.contact_spacings) && p.contact_spacings >= 0.f))
    throw std::runtime_error("contacts: the tolerance in sample spacings must be finite and >= 0");
  if (!(std::isfinite(p.contact_distance) && p.contact_distance >= 0.f))
    throw std::runtime_error("contacts: the contact distance must be finite and >= 0");
}

} // namespace

SceneInteractions measureInteractions(const std::shared_ptr<const IBSMesh>& ibs,
                                      const pcl::PointCloud<pcl::PointXYZL>::ConstPtr& samples,
                                      const InteractionParameters& params) {
  checkParameters(params);
  if (!ibs || !samples)
    throw std::runtime_error("interactions: no IBS or no samples");
  // The objects and their samples, in label order.
  std::map<std::uint32_t, pcl::PointCloud<pcl::PointXYZ>::Ptr> points;
  for (const auto& s : *samples) {
    auto& cloud = points[s.label];
    if (!cloud)
      cloud.reset(new pcl::PointCloud<pcl::PointXYZ>);
    cloud->push_back(pcl::PointXYZ(s.x, s.y, s.z));
  }
  if (points.size() < 2)
    throw std::runtime_error("interactions: the samples hold fewer than two objects");

  SceneInteractions out;
  for (const auto& entry : points) {
    out.labels.push_back(entry.first);
    out.spacing.push_back(medianSpacing(entry.second));
  }
  const std::size_t n = out.labels.size();
  out.weight = Eigen::MatrixXd::Zero(n, n);
  out.gap = Eigen::MatrixXd::Constant(n, n, std::numeric_limits<double>::infinity());
  out.contact = Eigen::MatrixXi::Zero(n, n);

  for (std::size_t k = 0; k < ibs->size(); ++k) {
    const IBSPolygon& info = ibs->info[k];
    const std::size_t i = out.indexOf(info.label_a), j = out.indexOf(info.label_b);
    if (i == n || j == n || info.sample_a >= samples->size() || info.sample_b >= samples->size())
      throw std::runtime_error("interactions: IBS polygon " + std::to_string(k) +
                               " names an object or sample the samples do not have (they are "
                               "not the samples the IBS was computed from)");
    const double d =
        ((*samples)[info.sample_a].getVector3fMap() - (*samples)[info.sample_b].getVector3fMap())
            .cast<double>()
            .norm();
    out.gap(i, j) = out.gap(j, i) = std::min(out.gap(i, j), d);
  }

  // W from each object's side (for the pair's own D, one pair at a time); an object whose
  // triangles all weigh 0 (too far or too oblique) keeps a zero row from its side, and the other
  // side still counts.
  std::vector<Eigen::AlignedBox3f> boxes(n);
  for (std::size_t i = 0; i < n; ++i)
    for (const auto& p : *points.at(out.labels[i]))
      boxes[i].extend(p.getVector3fMap());
  IBSImportanceSampling weigher;
  weigher.setInputIBS(ibs);
  weigher.setInputSamples(samples);
  weigher.setExponent(params.exponent);
  weigher.setMaxAngle(params.max_angle);
  Eigen::MatrixXd from_side = Eigen::MatrixXd::Zero(n, n);
  for (std::size_t i = 0; i < n; ++i) {
    if (!std::isfinite(out.gap.row(i).minCoeff()))
      continue; // shares no IBS: nothing to weigh
    weigher.setReferenceObject(out.labels[i]);
    if (!params.pair_diagonal) {
      weigher.clearOtherObject();
      if (weigher.weigh())
        for (const auto& t : weigher.getTriangles())
          from_side(i, out.indexOf(t.label_b)) += t.raw_weight;
      continue;
    }
    for (std::size_t j = 0; j < n; ++j) {
      if (j == i || !std::isfinite(out.gap(i, j)))
        continue;
      weigher.setOtherObject(out.labels[j]);
      weigher.setSceneDiagonal(boxes[i].merged(boxes[j]).diagonal().norm());
      if (weigher.weigh())
        for (const auto& t : weigher.getTriangles())
          from_side(i, j) += t.raw_weight;
    }
  }
  out.weight = 0.5 * (from_side + from_side.transpose());

  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 1; j < n; ++j) {
      const double tolerance =
          params.contact_distance > 0.f
              ? params.contact_distance
              : params.contact_spacings * std::max(out.spacing[i], out.spacing[j]);
      out.contact(i, j) = out.contact(j, i) = out.gap(i, j) <= tolerance ? 1 : 0;
    }
  return out;
}

} // namespace ibs
} // namespace pcl
