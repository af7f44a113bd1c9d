#include <pcl/console/print.h>
#include <pcl/ibs/filters/ibs_importance_sampling.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

namespace pcl {
namespace ibs {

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
  triangles_.clear();
  effective_diagonal_ = 0.f;

  // ---- input and parameter checks -------------------------------------------------------------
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

  // ---- D = d_diag / 2 ---------------------------------------------------------------------------
  double diagonal = scene_diagonal_;
  if (diagonal == 0.0) {
    Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
    Eigen::Vector3d hi = -lo;
    for (const auto& p : *samples_) {
      const Eigen::Vector3d q = p.getVector3fMap().cast<double>();
      if (!q.allFinite())
        continue;
      lo = lo.cwiseMin(q);
      hi = hi.cwiseMax(q);
    }
    diagonal = (hi.array() >= lo.array()).all() ? (hi - lo).norm() : 0.0;
    if (!(diagonal > 0.0)) {
      PCL_ERROR("[pcl::ibs::IBSImportanceSampling::filter] The samples' bounding box has no "
                "extent; set the scene diagonal.\n");
      return false;
    }
  }
  const double half_diagonal = 0.5 * diagonal;

  // ---- the polygons of IBS(a, *) or IBS(a, b) ---------------------------------------------------
  const IBSMesh& ibs = *ibs_;
  std::vector<std::size_t> selected;
  for (std::size_t k = 0; k < ibs.size(); ++k) {
    const IBSPolygon& info = ibs.info[k];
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
    return false;
  }

  // ---- triangles and their weights (eq. 3.1-3.3) ------------------------------------------------
  const double max_angle = max_angle_;
  const double exponent = exponent_;
  const double rad_to_deg = 180.0 / M_PI;
  double total = 0.0;
  for (const auto k : selected) {
    const IBSPolygon& info = ibs.info[k];
    const auto& idx = ibs.polygons[k].vertices;
    const bool ref_is_a = info.label_a == reference_;
    const std::uint32_t s_index = ref_is_a ? info.sample_a : info.sample_b;
    const std::uint32_t o_index = ref_is_a ? info.sample_b : info.sample_a;
    if (s_index >= samples_->size() || o_index >= samples_->size()) {
      PCL_ERROR("[pcl::ibs::IBSImportanceSampling::filter] Polygon %zu names sample %u, but there "
                "are %zu samples: they are not the samples the IBS was computed from.\n",
                k, std::max(s_index, o_index), samples_->size());
      triangles_.clear();
      return false;
    }
    const std::uint32_t other_label = ref_is_a ? info.label_b : info.label_a;
    if ((*samples_)[s_index].label != reference_ || (*samples_)[o_index].label != other_label) {
      PCL_ERROR("[pcl::ibs::IBSImportanceSampling::filter] Polygon %zu lies between objects %u "
                "and %u, but its samples are labelled %u and %u: they are not the samples the IBS "
                "was computed from.\n",
                k, reference_, other_label, (*samples_)[s_index].label, (*samples_)[o_index].label);
      triangles_.clear();
      return false;
    }
    if (std::any_of(idx.begin(), idx.end(), [&](pcl::index_t v) {
          return v < 0 || static_cast<std::size_t>(v) >= ibs.vertices.size();
        })) {
      PCL_ERROR("[pcl::ibs::IBSImportanceSampling::filter] Polygon %zu has a vertex index out of "
                "range (%zu vertices).\n",
                k, ibs.vertices.size());
      triangles_.clear();
      return false;
    }
    const Eigen::Vector3d s_a = (*samples_)[s_index].getVector3fMap().cast<double>();

    for (std::size_t i = 1; i + 1 < idx.size(); ++i) {
      WeightedTriangle t;
      t.polygon = k;
      t.label_b = other_label;
      t.reference_sample = s_index;
      t.v0 = ibs.vertices[idx[0]].getVector3fMap();
      t.v1 = ibs.vertices[idx[i]].getVector3fMap();
      t.v2 = ibs.vertices[idx[i + 1]].getVector3fMap();
      t.normal.setZero();
      const Eigen::Vector3d a = t.v0.cast<double>(), b = t.v1.cast<double>(),
                            c = t.v2.cast<double>();
      const Eigen::Vector3d cross = (b - a).cross(c - a);
      const double len = cross.norm();
      if (a.allFinite() && b.allFinite() && c.allFinite() && s_a.allFinite() && len > 0.0 &&
          std::isfinite(len)) {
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
      total += t.raw_weight;
      triangles_.push_back(t);
    }
  }
  if (!(total > 0.0) || !std::isfinite(total)) {
    PCL_ERROR("[pcl::ibs::IBSImportanceSampling::filter] All %zu triangles of the %zu selected "
              "polygons have weight 0 (every one too oblique to its generating sample, farther "
              "than D = %g from it, or degenerate).\n",
              triangles_.size(), selected.size(), half_diagonal);
    triangles_.clear();
    return false;
  }

  // ---- exactly N samples: systematic sampling of the cumulative weights ------------------------
  // Slot j (0 <= j < N) sits at j + u on the cumulative count C (u uniform in [0, 1), one offset
  // for all); triangle i owns the slots in [C_{i-1}, C_i), i.e. ceil(C_i - u) - ceil(C_{i-1} - u)
  // of them: floor or ceil of N w_i, expectation N w_i, and N in all since C ends at N exactly.
  const std::size_t n_samples = target_samples_;
  const double n_double = static_cast<double>(n_samples);
  std::size_t last_positive = 0;
  for (std::size_t i = 0; i < triangles_.size(); ++i)
    if (triangles_[i].raw_weight > 0.0)
      last_positive = i;
  std::mt19937 rng(seed_);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const double u = unit(rng);
  double prefix = 0.0;
  std::size_t owned_before = 0; // ceil(C_{i-1} - u), slots owned by triangles before i
  std::size_t assigned = 0;
  for (std::size_t i = 0; i < triangles_.size(); ++i) {
    auto& t = triangles_[i];
    t.weight = t.raw_weight / total;
    if (!(t.raw_weight > 0.0))
      continue;
    prefix += t.raw_weight;
    const double cumulative =
        i == last_positive ? n_double : std::min(n_double, n_double * (prefix / total));
    const auto owned =
        static_cast<std::size_t>(std::min(n_double, std::max(0.0, std::ceil(cumulative - u))));
    t.samples = owned > owned_before ? owned - owned_before : 0;
    owned_before = std::max(owned_before, owned);
    assigned += t.samples;
  }
  if (assigned != n_samples) { // cannot happen: C ends at N and ceil(N - u) = N
    PCL_ERROR("[pcl::ibs::IBSImportanceSampling::filter] Internal error: %zu of %zu samples "
              "allocated.\n",
              assigned, n_samples);
    triangles_.clear();
    return false;
  }

  // ---- uniform positions inside each triangle ---------------------------------------------------
  out.reserve(n_samples);
  source_polygon.reserve(n_samples);
  for (const auto& t : triangles_) {
    if (t.samples == 0)
      continue;
    const Eigen::Vector3d a = t.v0.cast<double>(), b = t.v1.cast<double>(), c = t.v2.cast<double>();
    const Eigen::Vector3d s_a = (*samples_)[t.reference_sample].getVector3fMap().cast<double>();
    for (std::size_t s = 0; s < t.samples; ++s) {
      // sqrt trick: (1 - r) a + r (1 - q) b + r q c, r = sqrt(u1), q = u2 is uniform in T.
      const double r = std::sqrt(unit(rng));
      const double q = unit(rng);
      const Eigen::Vector3d p = (1.0 - r) * a + r * (1.0 - q) * b + r * q * c;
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

  out.header = samples_->header;
  out.width = static_cast<std::uint32_t>(out.size());
  out.height = 1;
  out.is_dense = true;
  effective_diagonal_ = static_cast<float>(diagonal);
  return true;
}

} // namespace ibs
} // namespace pcl
