#include <flann/flann.hpp>
#include <pcl/common/common.h>
#include <pcl/common/io.h>
#include <pcl/ibs/ibs_computation.h>

#include <chrono>
#include <cmath>
#include <limits>
#include <memory>
#include <set>

namespace pcl {
namespace ibs {

namespace {
using FlannIndex = flann::Index<flann::L2_Simple<float>>;

/** Each reference point's nearest sample (its label and squared distance), kept up to date as
 * samples are added. The first pass is one batch k-NN query of all reference points. After that
 * a new sample can only take reference points nearer to it than their current nearest sample,
 * so each round only looks, around each new sample, within the largest such distance: a radius
 * search in a tree of the reference points, built once. */
class NearestSampleTracker {
public:
  explicit NearestSampleTracker(const pcl::PointCloud<pcl::PointXYZL>& reference)
      : reference_(reference), ref_xyz_(xyzOf(reference, 0)), label_(reference.size(), 0),
        d2_(reference.size(), std::numeric_limits<float>::infinity()) {}

  void add(const pcl::PointCloud<pcl::PointXYZL>& samples, std::size_t from) {
    if (from >= samples.size() || reference_.empty())
      return;
    flann::SearchParams params(flann::FLANN_CHECKS_UNLIMITED, 0.f, false);
    params.cores = 0; // all cores, where FLANN was built with OpenMP
    std::vector<float> sample_xyz = xyzOf(samples, from);
    const std::size_t m = samples.size() - from;
    flann::Matrix<float> news(sample_xyz.data(), m, 3);
    if (from == 0) {
      FlannIndex tree(news, flann::KDTreeSingleIndexParams(15));
      tree.buildIndex();
      std::vector<int> nn(reference_.size());
      std::vector<float> d2(reference_.size());
      flann::Matrix<int> nn_m(nn.data(), nn.size(), 1);
      flann::Matrix<float> d2_m(d2.data(), d2.size(), 1);
      tree.knnSearch(refs(), nn_m, d2_m, 1, params);
      for (std::size_t i = 0; i < reference_.size(); ++i)
        if (nn[i] >= 0 && d2[i] < d2_[i])
          d2_[i] = d2[i], label_[i] = samples[static_cast<std::size_t>(nn[i])].label;
      return;
    }
    if (!ref_tree_) {
      ref_tree_ = std::make_unique<FlannIndex>(refs(), flann::KDTreeSingleIndexParams(15));
      ref_tree_->buildIndex();
    }
    float reach = 0.f; // FLANN's L2 radius is a squared distance, like d2_
    for (const float d : d2_)
      if (std::isfinite(d))
        reach = std::max(reach, d);
    std::vector<std::vector<int>> hits;
    std::vector<std::vector<float>> hit_d2;
    ref_tree_->radiusSearch(news, hits, hit_d2, reach, params);
    for (std::size_t j = 0; j < m; ++j)
      for (std::size_t h = 0; h < hits[j].size(); ++h) {
        const auto i = static_cast<std::size_t>(hits[j][h]);
        if (hit_d2[j][h] < d2_[i])
          d2_[i] = hit_d2[j][h], label_[i] = samples[from + j].label;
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
  static std::vector<float> xyzOf(const pcl::PointCloud<pcl::PointXYZL>& c, std::size_t from) {
    std::vector<float> xyz;
    xyz.reserve(3 * (c.size() - std::min(from, c.size())));
    for (std::size_t i = from; i < c.size(); ++i)
      xyz.insert(xyz.end(), {c[i].x, c[i].y, c[i].z});
    return xyz;
  }
  flann::Matrix<float> refs() {
    return flann::Matrix<float>(ref_xyz_.data(), reference_.size(), 3);
  }

  const pcl::PointCloud<pcl::PointXYZL>& reference_;
  std::vector<float> ref_xyz_;
  std::vector<std::uint32_t> label_;
  std::vector<float> d2_;
  std::unique_ptr<FlannIndex> ref_tree_;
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

std::vector<double> voronoiSites(const pcl::PointCloud<pcl::PointXYZL>& samples,
                                 const IBSParameters& params) {
  const std::size_t sphere_count = params.bounding_sphere_samples > 0
                                       ? params.bounding_sphere_samples
                                       : std::max<std::size_t>(256, samples.size() / 8);
  const auto sphere = boundingSphereSamples(samples, params.bounding_sphere_scale, sphere_count);
  std::vector<double> xyz;
  xyz.reserve(3 * (samples.size() + sphere.size()));
  for (const auto& p : samples)
    xyz.insert(xyz.end(), {double(p.x), double(p.y), double(p.z)});
  for (const auto& s : sphere)
    xyz.insert(xyz.end(), {s.x(), s.y(), s.z()});
  return xyz;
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
    const auto t0 = std::chrono::steady_clock::now();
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
    report.milliseconds =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  }

  std::vector<std::uint32_t> sample_labels;
  sample_labels.reserve(samples.size());
  for (const auto& p : samples)
    sample_labels.push_back(p.label);
  const std::vector<double> xyz = voronoiSites(samples, params);
  return computeVoronoiBisector(xyz, sample_labels, out, stats, error);
}

} // namespace ibs
} // namespace pcl
