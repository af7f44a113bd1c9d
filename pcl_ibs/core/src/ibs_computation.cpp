#include <pcl/common/common.h>
#include <pcl/common/io.h>
#include <pcl/ibs/ibs_computation.h>
#include <pcl/kdtree/kdtree_flann.h>

#include <cmath>
#include <limits>
#include <set>

namespace pcl {
namespace ibs {

namespace {
/** Each reference point's nearest sample (its label and squared distance), kept up to date as
 * samples are added: a new sample can only take points closer to it than their current nearest,
 * so each round queries a tree of the new samples alone instead of all of them. */
class NearestSampleTracker {
public:
  explicit NearestSampleTracker(const pcl::PointCloud<pcl::PointXYZL>& reference)
      : reference_(reference), label_(reference.size(), 0),
        d2_(reference.size(), std::numeric_limits<float>::infinity()) {}

  void add(const pcl::PointCloud<pcl::PointXYZL>& samples, std::size_t from) {
    if (from >= samples.size())
      return;
    // Index xyz only: FLANN must not see the label as a coordinate.
    auto xyz = std::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
    xyz->reserve(samples.size() - from);
    std::vector<std::uint32_t> labels;
    for (std::size_t i = from; i < samples.size(); ++i) {
      xyz->push_back(pcl::PointXYZ(samples[i].x, samples[i].y, samples[i].z));
      labels.push_back(samples[i].label);
    }
    pcl::KdTreeFLANN<pcl::PointXYZ> tree(false);
    tree.setInputCloud(xyz);
    pcl::Indices nn(1);
    std::vector<float> d2(1);
    for (std::size_t i = 0; i < reference_.size(); ++i) {
      const auto& r = reference_[i];
      if (tree.nearestKSearch(pcl::PointXYZ(r.x, r.y, r.z), 1, nn, d2) == 1 && d2[0] < d2_[i]) {
        d2_[i] = d2[0];
        label_[i] = labels[nn[0]];
      }
    }
  }

  /** Reference points whose nearest sample is another object's. A point that coincides with a
   * sample is not inside anything. */
  std::vector<std::size_t> wrong() const {
    std::vector<std::size_t> out;
    for (std::size_t i = 0; i < reference_.size(); ++i)
      if (label_[i] != reference_[i].label && d2_[i] > 0.f)
        out.push_back(i);
    return out;
  }

private:
  const pcl::PointCloud<pcl::PointXYZL>& reference_;
  std::vector<std::uint32_t> label_;
  std::vector<float> d2_;
};
} // namespace

std::vector<std::size_t> findPenetrations(const pcl::PointCloud<pcl::PointXYZL>& samples,
                                          const pcl::PointCloud<pcl::PointXYZL>& reference) {
  if (samples.empty() || reference.empty())
    return {};
  NearestSampleTracker tracker(reference);
  tracker.add(samples, 0);
  return tracker.wrong();
}

std::vector<Eigen::Vector3d> boundingSphereSamples(const pcl::PointCloud<pcl::PointXYZL>& samples,
                                                   float diameter_scale, std::size_t count) {
  pcl::PointXYZL lo, hi;
  pcl::getMinMax3D(samples, lo, hi);
  const Eigen::Vector3d a = lo.getVector3fMap().cast<double>();
  const Eigen::Vector3d b = hi.getVector3fMap().cast<double>();
  const Eigen::Vector3d centre = 0.5 * (a + b);
  const double radius = 0.5 * diameter_scale * std::max((b - a).norm(), 1e-6);
  std::vector<Eigen::Vector3d> out;
  out.reserve(count);
  const double golden = M_PI * (3.0 - std::sqrt(5.0));
  for (std::size_t i = 0; i < count; ++i) {
    const double z = 1.0 - 2.0 * (static_cast<double>(i) + 0.5) / static_cast<double>(count);
    const double r = std::sqrt(std::max(0.0, 1.0 - z * z));
    const double phi = golden * static_cast<double>(i);
    // Exactly cospherical sites make Qhull merge one huge Delaunay facet (quadratic time); a
    // deterministic radial jitter of +-0.1 % removes the degeneracy and leaves the trimming
    // unchanged for any purpose.
    const double jitter = 1.0 + 1e-3 * std::sin(12.9898 * static_cast<double>(i) + 78.233);
    out.emplace_back(centre +
                     radius * jitter * Eigen::Vector3d(r * std::cos(phi), r * std::sin(phi), z));
  }
  return out;
}

bool computeIBS(pcl::PointCloud<pcl::PointXYZL>& samples,
                const pcl::PointCloud<pcl::PointXYZL>* reference, const IBSParameters& params,
                IBSMesh& out, RefinementReport& report, std::vector<std::size_t>& added,
                BisectorStats* stats, std::string* error) {
  out = IBSMesh();
  report = RefinementReport();
  added.clear();
  std::set<std::uint32_t> labels;
  for (const auto& p : samples)
    labels.insert(p.label);
  if (labels.size() < 2) {
    if (error)
      *error = "the samples hold " + std::to_string(labels.size()) +
               " object(s); the IBS needs at least two";
    return false;
  }
  if (!(params.bounding_sphere_scale > 1.0f)) {
    if (error)
      *error = "bounding sphere scale must exceed 1 so the sphere encloses the scene";
    return false;
  }

  // Refinement. Penetrations are found from the samples alone (nearest-sample test, see
  // findPenetrations), so the rounds promote reference points to samples until the samples
  // separate every object, and the Voronoi diagram is then computed once -- the thesis's
  // "refine, recompute, repeat" loop gives the same surface with one Qhull run instead of one per
  // round.
  if (reference && !reference->empty()) {
    report.checked = true;
    std::vector<char> promoted(reference->size(), 0);
    NearestSampleTracker tracker(*reference);
    tracker.add(samples, 0);
    auto wrong = tracker.wrong();
    report.penetrations_initial = wrong.size();
    while (!wrong.empty() && report.rounds < params.max_refinement_rounds) {
      report.per_round.push_back(wrong.size());
      const std::size_t first_new = samples.size();
      std::size_t added_now = 0;
      for (const auto i : wrong)
        if (!promoted[i]) {
          promoted[i] = 1;
          samples.push_back((*reference)[i]);
          added.push_back(i);
          ++added_now;
        }
      ++report.rounds;
      if (added_now == 0)
        break; // what is left cannot be fixed by sampling (coincident points of two objects)
      tracker.add(samples, first_new);
      wrong = tracker.wrong();
    }
    report.penetrations_left = wrong.size();
    report.samples_added = added.size();
  }

  const std::size_t sphere_count = params.bounding_sphere_samples > 0
                                       ? params.bounding_sphere_samples
                                       : std::max<std::size_t>(256, samples.size() / 8);
  const auto sphere = boundingSphereSamples(samples, params.bounding_sphere_scale, sphere_count);
  std::vector<double> xyz;
  std::vector<std::uint32_t> sample_labels;
  xyz.reserve(3 * (samples.size() + sphere.size()));
  sample_labels.reserve(samples.size());
  for (const auto& p : samples) {
    xyz.insert(xyz.end(), {double(p.x), double(p.y), double(p.z)});
    sample_labels.push_back(p.label);
  }
  for (const auto& s : sphere)
    xyz.insert(xyz.end(), {s.x(), s.y(), s.z()});
  return computeVoronoiBisector(xyz, sample_labels, out, stats, error);
}

} // namespace ibs
} // namespace pcl
