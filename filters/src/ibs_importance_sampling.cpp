#include <pcl/console/print.h>
#include <pcl/ibs/filters/ibs_importance_sampling.h>
#include <pcl/ibs/filters/triangle_sampling.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <limits>

namespace pcl {
namespace ibs {
namespace {

namespace ts = triangle_sampling;
using WeightedTriangle = IBSImportanceSampling::WeightedTriangle;

/** The terms of eq. 3.1-3.3 for t, whose generating sample on the reference object is s_a; a
 * degenerate or non-finite triangle keeps weight 0 and normal 0. */
void weighTriangle(WeightedTriangle& t, const Eigen::Vector3d& s_a, double half_diagonal,
                   double exponent, double max_angle) {
  const double rad_to_deg = 180.0 / M_PI;
  t.normal.setZero();
  const Eigen::Vector3d a = t.v0.cast<double>(), b = t.v1.cast<double>(), c = t.v2.cast<double>();
  const Eigen::Vector3d cross = (b - a).cross(c - a);
  const double len = cross.norm();
  if (!(a.allFinite() && b.allFinite() && c.allFinite() && s_a.allFinite() && len > 0.0 &&
        std::isfinite(len)))
    return;
  const Eigen::Vector3d centre = (a + b + c) / 3.0;
  const Eigen::Vector3d v = s_a - centre;
  Eigen::Vector3d n = cross / len;
  if (n.dot(v) < 0.0)
    n = -n; // toward the reference object's side
  t.normal = n.cast<float>();
  t.area = 0.5 * len;
  t.distance = v.norm();
  t.angle_degrees = std::atan2(v.cross(n).norm(), v.dot(n)) * rad_to_deg;
  const double falloff = std::max(0.0, 1.0 - t.distance / half_diagonal);
  t.weight_distance = std::pow(falloff, exponent);
  t.weight_angle = t.angle_degrees < max_angle ? 1.0 - t.angle_degrees / max_angle : 0.0;
  t.raw_weight = t.area * t.weight_distance * t.weight_angle;
  if (!std::isfinite(t.raw_weight))
    t.raw_weight = 0.0;
}

} // namespace

bool IBSImportanceSampling::validInput() const {
  if (!ibs_ || ibs_->empty()) {
    PCL_ERROR("[pcl::ibs::IBSImportanceSampling::filter] Input IBS is missing or empty.\n");
    return false;
  }
  if (ibs_->info.size() != ibs_->polygons.size()) {
    PCL_ERROR("[pcl::ibs::IBSImportanceSampling::filter] Input IBS has %zu polygons but %zu "
              "polygon records.\n",
              ibs_->polygons.size(), ibs_->info.size());
    return false;
  }
  if (!samples_ || samples_->empty()) {
    PCL_ERROR("[pcl::ibs::IBSImportanceSampling::filter] Input samples are missing or empty.\n");
    return false;
  }
  if (!has_reference_) {
    PCL_ERROR("[pcl::ibs::IBSImportanceSampling::filter] No reference object set.\n");
    return false;
  }
  if (has_other_ && other_ == reference_) {
    PCL_ERROR("[pcl::ibs::IBSImportanceSampling::filter] Other object %u is the reference "
              "object.\n",
              other_);
    return false;
  }
  if (target_samples_ == 0 || target_samples_ > kMaxSamples) {
    PCL_ERROR("[pcl::ibs::IBSImportanceSampling::filter] Target sample count %zu is not in "
              "[1, %zu].\n",
              target_samples_, kMaxSamples);
    return false;
  }
  if (!std::isfinite(exponent_) || exponent_ < 0.f) {
    PCL_ERROR("[pcl::ibs::IBSImportanceSampling::filter] Exponent %g must be finite and >= 0.\n",
              exponent_);
    return false;
  }
  if (!std::isfinite(max_angle_) || !(max_angle_ > 0.f) || max_angle_ > 90.f) {
    PCL_ERROR("[pcl::ibs::IBSImportanceSampling::filter] Maximum angle %g is not in (0, 90] "
              "degrees.\n",
              max_angle_);
    return false;
  }
  if (scene_diagonal_ != 0.f && !(std::isfinite(scene_diagonal_) && scene_diagonal_ > 0.f)) {
    PCL_ERROR("[pcl::ibs::IBSImportanceSampling::filter] Scene diagonal %g must be positive and "
              "finite (or 0 for the samples' bounding box).\n",
              scene_diagonal_);
    return false;
  }
  return true;
}

double IBSImportanceSampling::sceneDiagonal() const {
  if (scene_diagonal_ != 0.f)
    return scene_diagonal_;
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
  Eigen::Vector3d hi = -lo;
  for (const auto& p : *samples_) {
    const Eigen::Vector3d q = p.getVector3fMap().cast<double>();
    if (!q.allFinite())
      continue;
    lo = lo.cwiseMin(q);
    hi = hi.cwiseMax(q);
  }
  const double diagonal = (hi.array() >= lo.array()).all() ? (hi - lo).norm() : 0.0;
  if (!(diagonal > 0.0)) {
    PCL_ERROR("[pcl::ibs::IBSImportanceSampling::filter] The samples' bounding box has no "
              "extent; set the scene diagonal.\n");
    return 0.0;
  }
  return diagonal;
}

std::vector<std::size_t> IBSImportanceSampling::selectPolygons() const {
  std::vector<std::size_t> selected;
  for (std::size_t k = 0; k < ibs_->size(); ++k) {
    const IBSPolygon& info = ibs_->info[k];
    const bool touches = info.label_a == reference_ || info.label_b == reference_;
    const std::uint32_t other = info.label_a == reference_ ? info.label_b : info.label_a;
    if (touches && other != reference_ && (!has_other_ || other == other_))
      selected.push_back(k);
  }
  if (selected.empty()) {
    if (has_other_)
      PCL_ERROR("[pcl::ibs::IBSImportanceSampling::filter] The IBS has no polygon between "
                "objects %u and %u.\n",
                reference_, other_);
    else
      PCL_ERROR("[pcl::ibs::IBSImportanceSampling::filter] The IBS has no polygon between "
                "object %u and another object.\n",
                reference_);
  }
  return selected;
}

bool IBSImportanceSampling::polygonConsistent(std::size_t k) const {
  const IBSPolygon& info = ibs_->info[k];
  const bool ref_is_a = info.label_a == reference_;
  const std::uint32_t s_index = ref_is_a ? info.sample_a : info.sample_b;
  const std::uint32_t o_index = ref_is_a ? info.sample_b : info.sample_a;
  if (s_index >= samples_->size() || o_index >= samples_->size()) {
    PCL_ERROR("[pcl::ibs::IBSImportanceSampling::filter] Polygon %zu names sample %u, but there "
              "are %zu samples: they are not the samples the IBS was computed from.\n",
              k, std::max(s_index, o_index), samples_->size());
    return false;
  }
  const std::uint32_t other_label = ref_is_a ? info.label_b : info.label_a;
  if ((*samples_)[s_index].label != reference_ || (*samples_)[o_index].label != other_label) {
    PCL_ERROR("[pcl::ibs::IBSImportanceSampling::filter] Polygon %zu lies between objects %u "
              "and %u, but its samples are labelled %u and %u: they are not the samples the IBS "
              "was computed from.\n",
              k, reference_, other_label, (*samples_)[s_index].label, (*samples_)[o_index].label);
    return false;
  }
  if (!ts::verticesInRange(ibs_->polygons[k], ibs_->vertices.size())) {
    PCL_ERROR("[pcl::ibs::IBSImportanceSampling::filter] Polygon %zu has a vertex index out of "
              "range (%zu vertices).\n",
              k, ibs_->vertices.size());
    return false;
  }
  return true;
}

bool IBSImportanceSampling::weighTriangles(const std::vector<std::size_t>& selected,
                                           double half_diagonal, double& total) {
  total = 0.0;
  for (const auto k : selected) {
    if (!polygonConsistent(k))
      return false;
    const IBSPolygon& info = ibs_->info[k];
    const bool ref_is_a = info.label_a == reference_;
    const std::uint32_t s_index = ref_is_a ? info.sample_a : info.sample_b;
    const Eigen::Vector3d s_a = (*samples_)[s_index].getVector3fMap().cast<double>();
    ts::forEachCentroidTriangle(ibs_->polygons[k], ibs_->vertices,
                                [&](const auto& v0, const auto& v1, const auto& v2) {
                                  WeightedTriangle t;
                                  t.polygon = k;
                                  t.label_b = ref_is_a ? info.label_b : info.label_a;
                                  t.reference_sample = s_index;
                                  t.v0 = v0;
                                  t.v1 = v1;
                                  t.v2 = v2;
                                  weighTriangle(t, s_a, half_diagonal, exponent_, max_angle_);
                                  total += t.raw_weight;
                                  triangles_.push_back(t);
                                });
  }
  if (!(total > 0.0) || !std::isfinite(total)) {
    PCL_ERROR("[pcl::ibs::IBSImportanceSampling::filter] All %zu triangles of the %zu selected "
              "polygons have weight 0 (every one too oblique to its generating sample, farther "
              "than D = %g from it, or degenerate).\n",
              triangles_.size(), selected.size(), half_diagonal);
    return false;
  }
  return true;
}

bool IBSImportanceSampling::allocateSamples(double total, std::mt19937& rng) {
  // Systematic sampling with one offset of the cumulative count C_i = N (W_1 + .. + W_i) / total,
  // the last positive triangle's C set to N exactly so that N are drawn in all; a triangle with
  // W = 0 owns no interval and gets no sample.
  const double n = static_cast<double>(target_samples_);
  std::size_t last_positive = 0;
  for (std::size_t i = 0; i < triangles_.size(); ++i)
    if (triangles_[i].raw_weight > 0.0)
      last_positive = i;
  ts::SystematicAllocation allocation(rng, ts::SystematicAllocation::Offsets::kOne);
  double prefix = 0.0;
  std::size_t assigned = 0;
  for (std::size_t i = 0; i < triangles_.size(); ++i) {
    auto& t = triangles_[i];
    t.weight = t.raw_weight / total;
    if (!(t.raw_weight > 0.0))
      continue;
    prefix += t.raw_weight;
    const double cumulative = i == last_positive ? n : std::min(n, n * (prefix / total));
    t.samples = static_cast<std::size_t>(allocation.next(cumulative));
    assigned += t.samples;
  }
  if (assigned != target_samples_) { // only if the last slot's position rounds up to N
    PCL_ERROR("[pcl::ibs::IBSImportanceSampling::filter] Internal error: %zu of %zu samples "
              "allocated.\n",
              assigned, target_samples_);
    return false;
  }
  return true;
}

void IBSImportanceSampling::drawSamples(std::mt19937& rng, OutputCloud& out,
                                        std::vector<std::uint32_t>& source_polygon) const {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  out.reserve(target_samples_);
  source_polygon.reserve(target_samples_);
  for (const auto& t : triangles_) {
    if (t.samples == 0)
      continue;
    const Eigen::Vector3d a = t.v0.cast<double>(), b = t.v1.cast<double>(), c = t.v2.cast<double>();
    const Eigen::Vector3d s_a = (*samples_)[t.reference_sample].getVector3fMap().cast<double>();
    for (std::size_t s = 0; s < t.samples; ++s) {
      const double u1 = unit(rng); // drawn in this order: same seed, same samples
      const double u2 = unit(rng);
      const Eigen::Vector3d p = ts::uniformPointInTriangle(a, b, c, u1, u2);
      IBSSample o;
      o.x = static_cast<float>(p.x());
      o.y = static_cast<float>(p.y());
      o.z = static_cast<float>(p.z());
      o.data[3] = 1.f;
      o.normal_x = t.normal.x();
      o.normal_y = t.normal.y();
      o.normal_z = t.normal.z();
      o.data_n[3] = 0.f;
      o.label_a = reference_;
      o.label_b = t.label_b;
      o.weight = static_cast<float>(t.weight);
      o.distance = static_cast<float>((p - s_a).norm());
      out.push_back(o);
      source_polygon.push_back(static_cast<std::uint32_t>(t.polygon));
    }
  }
}

bool IBSImportanceSampling::filter(OutputCloud& out) {
  std::vector<std::uint32_t> source_polygon;
  return filter(out, source_polygon);
}

bool IBSImportanceSampling::filter(OutputCloud& out, std::vector<std::uint32_t>& source_polygon) {
  out.clear();
  out.width = 0;
  out.height = 1;
  out.is_dense = true;
  source_polygon.clear();
  double total = 0.0;
  std::mt19937 rng(seed_);
  if (!weighSelected(total) || !allocateSamples(total, rng)) {
    triangles_.clear();
    effective_diagonal_ = 0.f;
    return false;
  }
  drawSamples(rng, out, source_polygon);

  out.header = samples_->header;
  out.width = static_cast<std::uint32_t>(out.size());
  out.height = 1;
  out.is_dense = true;
  return true;
}

bool IBSImportanceSampling::weigh() {
  double total = 0.0;
  if (!weighSelected(total))
    return false;
  for (auto& t : triangles_)
    t.weight = t.raw_weight / total;
  return true;
}

bool IBSImportanceSampling::weighSelected(double& total) {
  triangles_.clear();
  effective_diagonal_ = 0.f;
  total = 0.0;
  if (!validInput())
    return false;
  const double diagonal = sceneDiagonal(); // D = d_diag / 2 in eq. 3.3
  if (!(diagonal > 0.0))
    return false;
  const std::vector<std::size_t> selected = selectPolygons();
  if (selected.empty() || !weighTriangles(selected, 0.5 * diagonal, total)) {
    triangles_.clear();
    return false;
  }
  effective_diagonal_ = static_cast<float>(diagonal);
  return true;
}

} // namespace ibs
} // namespace pcl
