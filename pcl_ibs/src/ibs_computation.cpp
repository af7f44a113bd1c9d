#include <flann/flann.hpp>
#include <pcl/common/common.h>
#include <pcl/common/io.h>
#include <pcl/console/print.h>
#include <pcl/ibs/ibs_computation.h>
#include <pcl/ibs/scene_origin.h>

#include "benchmark_baselines.h"
#include "delaunay_bisector.h"
#include "exact_place_hash.h"
#include "surface_refinement.h"

#include <array>
#include <chrono>
#include <cmath>
#include <cstring>
#include <limits>
#include <map>
#include <memory>
#include <set>
#include <unordered_map>
#include <unordered_set>

namespace pcl {
namespace ibs {

namespace {
using FlannIndex = flann::Index<flann::L2_Simple<float>>;

/** Each reference point's nearest sample (its label and squared distance), kept up to date as
 * samples are added: the cheap pre-pass of refinement, which needs no Voronoi diagram. */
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
    // Only the new samples can take a reference point over (the first call: all of them), so
    // one batch 1-NN query of every reference point against a tree of the new samples alone.
    // Memory stays O(reference); a radius search around each new sample (within the farthest
    // nearest-sample distance) made every query huge as soon as a few reference points were far
    // from all samples.
    FlannIndex tree(news, flann::KDTreeSingleIndexParams(15));
    tree.buildIndex();
    std::vector<int> nn(reference_.size());
    std::vector<float> d2(reference_.size());
    flann::Matrix<int> nn_m(nn.data(), nn.size(), 1);
    flann::Matrix<float> d2_m(d2.data(), d2.size(), 1);
    tree.knnSearch(refs(), nn_m, d2_m, 1, params);
    for (std::size_t i = 0; i < reference_.size(); ++i)
      if (nn[i] >= 0 && d2[i] < d2_[i])
        d2_[i] = d2[i], label_[i] = samples[from + static_cast<std::size_t>(nn[i])].label;
  }

  /** Reference points whose nearest sample is another object's, except those marked skip. A
   * point that coincides with a sample is not inside anything. */
  std::vector<std::size_t> wrong(const std::vector<char>& skip) const {
    std::vector<std::size_t> out;
    for (std::size_t i = 0; i < reference_.size(); ++i)
      if (!skip[i] && label_[i] != reference_[i].label && d2_[i] > 0.f)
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
};
} // namespace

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

namespace {
/** The samples' coordinates, in order: the object sites of a Voronoi bisector. */
std::vector<double> objectSites(const pcl::PointCloud<pcl::PointXYZL>& samples,
                                std::size_t reserve_more = 0) {
  std::vector<double> xyz;
  xyz.reserve(3 * (samples.size() + reserve_more));
  for (const auto& p : samples)
    xyz.insert(xyz.end(), {double(p.x), double(p.y), double(p.z)});
  return xyz;
}
} // namespace

std::vector<double> voronoiSites(const pcl::PointCloud<pcl::PointXYZL>& samples,
                                 const IBSParameters& params) {
  const std::size_t sphere_count = params.bounding_sphere_samples > 0
                                       ? params.bounding_sphere_samples
                                       : std::max<std::size_t>(256, samples.size() / 8);
  const auto sphere = boundingSphereSamples(samples, params.bounding_sphere_scale, sphere_count);
  std::vector<double> xyz = objectSites(samples, sphere.size());
  for (const auto& s : sphere)
    xyz.insert(xyz.end(), {s.x(), s.y(), s.z()});
  return xyz;
}

namespace {

/** Point surfaces from a reference cloud (and the samples), for callers that give no meshes. */
ObjectSurfaces pointSurfaces(const pcl::PointCloud<pcl::PointXYZL>& samples,
                             const pcl::PointCloud<pcl::PointXYZL>& reference) {
  std::map<std::uint32_t, pcl::PointCloud<pcl::PointXYZ>> by_label;
  for (const auto* cloud : {&samples, &reference})
    for (const auto& p : *cloud)
      by_label[p.label].push_back(pcl::PointXYZ(p.x, p.y, p.z));
  ObjectSurfaces out;
  for (const auto& [label, points] : by_label)
    out[label] = ObjectSurface::fromPoints(points);
  return out;
}

/** True when q lies within the pair's contact distance of an object other than `label`. */
bool nearOtherObject(const ObjectSurfaces& surfaces, std::uint32_t label, const Eigen::Vector3f& q,
                     const detail::PairContacts& contacts) {
  for (const auto& [other, s] : surfaces) {
    if (other == label || !s)
      continue;
    const float distance = contacts.of(label, other);
    if (!(distance > 0.f))
      continue;
    const Eigen::Vector3f gap =
        (s->bounds().min() - q).cwiseMax(q - s->bounds().max()).cwiseMax(0.f);
    if (gap.norm() <= distance && s->nearest(q, distance).found)
      return true;
  }
  return false;
}

/** Refinement's new samples: none within `floor` of an existing sample of the same object (the
 * floor on the spacing), and per round at most one per object in any cell of a grid whose
 * side is about the candidate's excess (powers of two of the floor). Where the IBS is far
 * off, a few points a round suffice and the next round sees their effect; near the surface,
 * points come as dense as the floor allows. */
class SpacingFloor {
public:
  SpacingFloor(const pcl::PointCloud<pcl::PointXYZL>& samples, const detail::PairContacts& contacts)
      : contacts_(contacts), xyz_(3 * samples.size()) {
    for (std::size_t i = 0; i < samples.size(); ++i)
      for (int a = 0; a < 3; ++a)
        xyz_[3 * i + a] = samples[i].data[a];
    labels_.reserve(samples.size());
    for (const auto& p : samples)
      labels_.push_back(p.label);
    if (!samples.empty()) {
      tree_ = std::make_unique<FlannIndex>(flann::Matrix<float>(xyz_.data(), samples.size(), 3),
                                           flann::KDTreeSingleIndexParams(15));
      tree_->buildIndex();
    }
  }
  bool accept(std::uint32_t label, const Eigen::Vector3f& q, float excess) {
    // Half the smallest contact distance of the object's pairs (see IBSParameters).
    // Without a spacing (no contact distance) only exact copies are refused.
    const float floor_ =
        std::max(0.5f * contacts_.smallestFor(label), std::numeric_limits<float>::min());
    // Levels are bounded before the cast (an excess of 1e30 floors is still level 30).
    const float ratio = std::min(excess / floor_, 1e9f);
    const int level = ratio > 2.f ? std::min(static_cast<int>(std::log2(ratio)), 30) : 0;
    const float side = std::ldexp(floor_, level);
    const auto cell = [&](int a) { return static_cast<std::int64_t>(std::floor(q[a] / side)); };
    if (!cells_.insert({label, level, cell(0), cell(1), cell(2)}).second)
      return false;
    if (!tree_)
      return true;
    float query[3] = {q.x(), q.y(), q.z()};
    constexpr std::size_t k = 8;
    int nn[k];
    float d2[k];
    flann::Matrix<float> qm(query, 1, 3);
    flann::Matrix<int> nm(nn, 1, k);
    flann::Matrix<float> dm(d2, 1, k);
    const std::size_t found = tree_->radiusSearch(
        qm, nm, dm, floor_ * floor_, flann::SearchParams(flann::FLANN_CHECKS_UNLIMITED));
    for (std::size_t j = 0; j < std::min(found, k); ++j)
      if (labels_[static_cast<std::size_t>(nn[j])] == label)
        return false;
    return true;
  }

private:
  const detail::PairContacts& contacts_;
  std::vector<float> xyz_;
  std::vector<std::uint32_t> labels_;
  std::unique_ptr<FlannIndex> tree_;
  std::set<std::array<std::int64_t, 5>> cells_;
};

RefinementRound summarise(const std::vector<detail::SurfaceOffender>& offenders) {
  RefinementRound r;
  std::set<std::uint32_t> offending, inside;
  for (const auto& o : offenders) {
    if (!o.offending)
      continue;
    offending.insert(o.vertex);
    r.max_excess = std::max(r.max_excess, o.excess);
    if (o.inside_solid) {
      inside.insert(o.vertex);
      r.max_depth = std::max(r.max_depth, (o.vertex_position - o.surface_point).norm());
    }
  }
  r.offending_vertices = offending.size();
  r.inside = inside.size();
  return r;
}

/** The Voronoi diagram of the samples near the new ones [first_new, end): what a refinement
 * round changed. Each new point n reaches R(n) = 4 x the distance to its 4th-nearest old
 * sample (a new point changes the cells it lands in, whose size its neighbours tell); the
 * local set is every sample within some R(n) of its n. A vertex of the local diagram is a vertex
 * of the full one when its empty sphere lies inside the reach of one new point (exact()). */
class LocalDiagram {
public:
  LocalDiagram(const pcl::PointCloud<pcl::PointXYZL>& samples, std::size_t first_new,
               float max_radius)
      : max_radius_(max_radius) {
    const std::size_t n = samples.size(), m = n - first_new;
    if (m == 0 || first_new < 4)
      return;
    std::vector<float> all(3 * n);
    for (std::size_t i = 0; i < n; ++i)
      for (int a = 0; a < 3; ++a)
        all[3 * i + a] = samples[i].data[a];
    new_xyz_.assign(all.begin() + 3 * first_new, all.end());
    const flann::SearchParams exact_search(flann::FLANN_CHECKS_UNLIMITED, 0.f, false);
    {
      FlannIndex old(flann::Matrix<float>(all.data(), first_new, 3),
                     flann::KDTreeSingleIndexParams(15));
      old.buildIndex();
      std::vector<int> nn(4 * m);
      std::vector<float> d2(4 * m);
      flann::Matrix<int> nm(nn.data(), m, 4);
      flann::Matrix<float> dm(d2.data(), m, 4);
      old.knnSearch(flann::Matrix<float>(new_xyz_.data(), m, 3), nm, dm, 4, exact_search);
      reach_.resize(m);
      for (std::size_t j = 0; j < m; ++j)
        reach_[j] = 4.f * std::sqrt(d2[4 * j + 3]);
    }
    FlannIndex every(flann::Matrix<float>(all.data(), n, 3), flann::KDTreeSingleIndexParams(15));
    every.buildIndex();
    std::vector<char> in(n, 0);
    std::vector<std::vector<int>> hits;
    std::vector<std::vector<float>> hit_d2;
    for (std::size_t j = 0; j < m; ++j) {
      float q[3] = {new_xyz_[3 * j], new_xyz_[3 * j + 1], new_xyz_[3 * j + 2]};
      every.radiusSearch(flann::Matrix<float>(q, 1, 3), hits, hit_d2, reach_[j] * reach_[j],
                         exact_search);
      for (const int h : hits[0])
        in[static_cast<std::size_t>(h)] = 1;
    }
    for (std::size_t i = 0; i < n; ++i)
      if (in[i]) {
        xyz.insert(xyz.end(), {double(samples[i].x), double(samples[i].y), double(samples[i].z)});
        labels_.push_back(samples[i].label);
      }
    new_tree_ = std::make_unique<FlannIndex>(flann::Matrix<float>(new_xyz_.data(), m, 3),
                                             flann::KDTreeSingleIndexParams(15));
    new_tree_->buildIndex();
  }
  bool compute(VoronoiEngine engine, unsigned threads, bool parallel_triangulation) {
    if (labels_.size() < 5)
      return false;
    BisectorResult local = computeBisector(engine, xyz, labels_, threads, parallel_triangulation);
    mesh = std::move(local.mesh);
    stats = local.stats;
    return local.ok();
  }
  /** Every sample within r of v is in the local set (v and its sphere lie within one new
   * point's reach) -- and, r being under max_radius, no bounding-sphere site is either. */
  bool exact(const Eigen::Vector3f& v, float r) const {
    if (r > max_radius_ || !new_tree_)
      return false;
    constexpr std::size_t k = 8;
    const std::size_t kk = std::min(k, reach_.size());
    float query[3] = {v.x(), v.y(), v.z()};
    int nn[k];
    float d2[k];
    flann::Matrix<float> qm(query, 1, 3);
    flann::Matrix<int> nm(nn, 1, kk);
    flann::Matrix<float> dm(d2, 1, kk);
    new_tree_->knnSearch(qm, nm, dm, kk, flann::SearchParams(flann::FLANN_CHECKS_UNLIMITED));
    for (std::size_t j = 0; j < kk; ++j)
      if (nn[j] >= 0 && std::sqrt(d2[j]) + r <= reach_[static_cast<std::size_t>(nn[j])])
        return true;
    return false;
  }

  std::vector<double> xyz;
  IBSMesh mesh;
  BisectorStats stats;

private:
  float max_radius_;
  std::vector<float> new_xyz_, reach_;
  std::vector<std::uint32_t> labels_;
  std::unique_ptr<FlannIndex> new_tree_;
};

/**
 * What the surface test of a grown diagram can take from the last one's. A vertex of the grown
 * diagram at exactly the place of one of the last one's is the same Voronoi vertex: a new site
 * inside its empty sphere would have moved it. Its test (its position, site distance and the
 * objects it separates against the surfaces) is the same, so only the other vertices, those of
 * the cells the new sites changed, need testing; the last offenders at kept vertices stand,
 * renumbered to the grown mesh.
 */
struct CarriedOver {
  CarriedOver(const IBSMesh& last, const std::vector<detail::SurfaceOffender>& last_offenders,
              const IBSMesh& grown) {
    std::unordered_set<Place, PlaceHash> last_places;
    last_places.reserve(last.vertices.size());
    for (const auto& p : last.vertices)
      last_places.insert(place(p.getVector3fMap()));
    index_.reserve(grown.vertices.size());
    for (std::uint32_t v = 0; v < grown.vertices.size(); ++v) {
      const Place p = place(grown.vertices[v].getVector3fMap());
      if (last_places.count(p))
        index_.emplace(p, v);
    }
    for (const auto& o : last_offenders) {
      const auto it = index_.find(place(o.vertex_position));
      if (it == index_.end())
        continue;
      offenders.push_back(o);
      offenders.back().vertex = it->second;
    }
  }
  bool kept(const Eigen::Vector3f& v) const { return index_.count(place(v)) > 0; }
  std::vector<detail::SurfaceOffender> offenders;

private:
  using Place = std::array<float, 3>;
  using PlaceHash = detail::ExactPlaceHash<float, 3>;

  static Place place(const Eigen::Vector3f& v) { return {v.x(), v.y(), v.z()}; }
  std::unordered_map<Place, std::uint32_t, PlaceHash> index_;
};

IBSResult& finish(IBSResult& res, std::chrono::steady_clock::time_point t0) {
  res.refinement.samples_added =
      res.samples.size() - std::min(res.samples.size(), res.refinement.input_samples);
  res.refinement.milliseconds =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count() -
      res.bisector.qhull_ms - res.bisector.extraction_ms;
  res.samples.width = static_cast<std::uint32_t>(res.samples.size());
  res.samples.height = 1;
  if (res.mesh.empty())
    res.error = "the IBS has no polygon: no two objects share a Voronoi face inside the "
                "bounding sphere";
  return res;
}

} // namespace

IBSResult computeIBS(const pcl::PointCloud<pcl::PointXYZL>& input,
                     const pcl::PointCloud<pcl::PointXYZL>* reference,
                     const ObjectSurfaces* given_surfaces, const IBSParameters& params) {
  IBSResult res;
  std::set<std::uint32_t> labels;
  for (const auto& p : input)
    labels.insert(p.label);
  if (labels.size() < 2) {
    res.error = "the samples hold " + std::to_string(labels.size()) +
                " object(s); the IBS needs at least two";
    return res;
  }
  if (!(params.bounding_sphere_scale > 1.0f)) {
    res.error = "bounding sphere scale must exceed 1 so the sphere encloses the scene";
    return res;
  }
  for (const auto& [value, name] :
       {std::make_pair(params.contact_distance, "contact distance (diagonal fraction)"),
        std::make_pair(params.contact_length, "contact length"),
        std::make_pair(params.contact_spacing_ratio, "contact spacing ratio"),
        std::make_pair(params.bisector_tolerance_ratio, "bisector tolerance ratio"),
        std::make_pair(params.contact_band_ratio, "contact band ratio"),
        std::make_pair(params.relative_tolerance, "relative tolerance")})
    if (!(value >= 0.f) || !std::isfinite(value)) {
      res.error = std::string(name) + " must be a finite number >= 0";
      return res;
    }
  if (!(params.max_added_ratio >= 0.f)) { // +inf is allowed: no limit
    res.error = "added-sample ratio must not be negative";
    return res;
  }
  const auto t0 = std::chrono::steady_clock::now();
  RefinementReport& report = res.refinement;
  report.input_samples = input.size();
  auto& samples = res.samples;
  auto& origin = res.sample_origin;
  samples = input;
  origin.resize(input.size());
  for (std::size_t i = 0; i < input.size(); ++i)
    origin[i] = static_cast<std::int64_t>(i);

  ObjectSurfaces own_surfaces;
  const ObjectSurfaces* surfaces = given_surfaces;
  if ((!surfaces || surfaces->empty()) && reference && !reference->empty()) {
    own_surfaces = pointSurfaces(input, *reference);
    surfaces = &own_surfaces;
  }
  const bool test = surfaces && !surfaces->empty();             // the IBS is measured
  const bool refine = test && params.max_refinement_rounds > 0; // ... and improved
  pcl::PointXYZL lo, hi;
  pcl::getMinMax3D(input, lo, hi);
  const float diagonal = (hi.getVector3fMap() - lo.getVector3fMap()).norm();
  if (!std::isfinite(diagonal)) {
    res.error = "the samples' bounding box is not finite";
    return res;
  }
  // Float samples far from 0 are quantised already (3 cm at x = 4e5): centring here could not
  // bring back what they lost, so say where the cure is.
  const std::string far =
      farFromOriginProblem(Eigen::AlignedBox3f(lo.getVector3fMap(), hi.getVector3fMap()));
  if (!far.empty())
    PCL_WARN("[pcl::ibs::InteractionBisectorSurface::compute] %s\n", far.c_str());
  const detail::PairContacts contacts(input, params.contact_spacing_ratio, params.contact_length,
                                      params.contact_distance, diagonal,
                                      params.bisector_tolerance_ratio, params.contact_band_ratio);
  const float contact = contacts.smallest();
  report.contact_distance = contact;
  report.contact_distance_max = contacts.largest();
  report.contact_rule = contacts.rule();
  report.sample_spacing = contacts.spacing();
  for (auto a = contacts.spacing().begin(); a != contacts.spacing().end(); ++a)
    for (auto b = std::next(a); b != contacts.spacing().end(); ++b) {
      const float c = contacts.of(a->first, b->first);
      report.contact_pairs.push_back({a->first, b->first, c, contacts.tolerance(c)});
    }
  report.checked = test;
  // The product is bounded before the cast: an infinite ratio means no limit.
  const double wanted = double(params.max_added_ratio) * double(input.size());
  const auto budget = wanted >= 1e18 ? std::size_t(1e18) : static_cast<std::size_t>(wanted);
  auto added = [&] { return samples.size() - std::min(samples.size(), input.size()); };

  auto pairContacts = [&](std::size_t from) {
    if (!(contacts.largest() > 0.f))
      return;
    const auto r = detail::pairContactSamples(samples, origin, from, *surfaces, contacts, 0.25f,
                                              params.threads);
    report.contact_paired += r.paired;
    report.contact_moved += r.moved;
    report.contact_dropped += r.dropped;
  };
  if (refine)
    pairContacts(0);

  // Pre-pass: reference points whose nearest sample is another object's become samples. It
  // needs no Voronoi diagram, so it is cheap, and it spares the surface rounds most of their
  // work. Reference points on a contact are left to the pairing.
  if (refine && reference && !reference->empty() && params.reference_rounds > 0) {
    std::vector<char> skip(reference->size(), 0);
    for (std::size_t i = 0; i < reference->size(); ++i)
      skip[i] = nearOtherObject(*surfaces, (*reference)[i].label, (*reference)[i].getVector3fMap(),
                                contacts);
    NearestSampleTracker tracker(*reference);
    tracker.add(samples, 0);
    std::vector<char> promoted(reference->size(), 0);
    for (unsigned round = 0; round < params.reference_rounds && added() < budget; ++round) {
      const std::size_t first_new = samples.size();
      for (const auto i : tracker.wrong(skip))
        if (!promoted[i] && added() < budget) {
          promoted[i] = 1;
          samples.push_back((*reference)[i]);
          origin.push_back(-static_cast<std::int64_t>(i) - 2);
          ++report.reference_promoted;
        }
      if (samples.size() == first_new)
        break;
      tracker.add(samples, first_new);
    }
  }

  // Surface rounds. The first and the last Voronoi diagrams are of all samples, and every
  // vertex of them is tested; the returned IBS is the last. In between, a round adds the nearest
  // surface points of the offenders (paired where they touch another object) and tests only
  // what those points change: the Voronoi diagram of the samples near them, whose vertices are
  // those of the full diagram wherever their empty sphere lies inside the covered region.
  // So refinement costs two full diagrams plus small local ones, not one full diagram a round.
  //
  // On CGAL the diagram grows instead (issue 20): one triangulation, into which every round
  // inserts its new samples, and every round tests the whole IBS extracted from it (a round
  // costs an insertion and an extraction, no local diagram). Its trimming sphere is the first
  // diagram's throughout, so the sites only ever grow.
  const float radius = std::max(1e-6f * diagonal, std::numeric_limits<float>::min());
  const bool grow = params.engine == VoronoiEngine::CGAL;
  detail::IncrementalDelaunayBisector growing(params.threads, params.parallel_triangulation);
  std::vector<double> trimming; // the growing diagram's non-object sites
  using Clock = std::chrono::steady_clock;
  const auto msSince = [](Clock::time_point t) {
    return std::chrono::duration<double, std::milli>(Clock::now() - t).count();
  };
  auto fullDiagram = [&]() -> std::vector<double> {
    const auto t_coincident = Clock::now();
    const std::size_t removed =
        detail::resolveCoincidentSamples(samples, origin, radius, report.coincident);
    report.coincident_removed += removed;
    report.coincident_ms += msSince(t_coincident);
    std::vector<std::uint32_t> sample_labels;
    sample_labels.reserve(samples.size());
    for (const auto& p : samples)
      sample_labels.push_back(p.label);
    std::vector<double> xyz;
    BisectorResult bisector;
    if (grow) {
      if (trimming.empty()) {
        xyz = voronoiSites(samples, params);
        trimming.assign(xyz.begin() + 3 * static_cast<std::ptrdiff_t>(samples.size()), xyz.end());
      } else {
        xyz = objectSites(samples, trimming.size() / 3);
        xyz.insert(xyz.end(), trimming.begin(), trimming.end());
      }
      // A removed coincident sample renumbers the samples after it: triangulate anew.
      bisector =
          removed == 0 ? growing.insert(xyz, sample_labels) : growing.build(xyz, sample_labels);
    } else {
      xyz = voronoiSites(samples, params);
      bisector = computeBisector(params.engine, xyz, sample_labels, params.threads,
                                 params.parallel_triangulation);
    }
    res.mesh = std::move(bisector.mesh);
    res.bisector = bisector.stats;
    report.triangulation_ms += bisector.stats.qhull_ms;
    report.extraction_ms += bisector.stats.extraction_ms;
    if (!bisector.ok()) {
      res.error = bisector.error;
      xyz.clear();
    }
    return xyz;
  };
  auto record = [&](const std::vector<detail::SurfaceOffender>& offenders, bool whole) {
    report.per_round.push_back(summarise(offenders));
    report.per_round.back().whole_ibs = whole;
  };

  std::vector<double> xyz = fullDiagram();
  if (xyz.empty())
    return res;
  if (!test)
    return finish(res, t0);
  // The surface test of a diagram's vertices (those `accept` takes), timed.
  const auto surfaceTest = [&](const IBSMesh& mesh, const std::vector<double>& sites,
                               const detail::VertexFilter* accept) {
    const auto t_test = Clock::now();
    auto found = detail::findSurfaceOffenders(mesh, sites, *surfaces, contacts,
                                              params.relative_tolerance, accept, params.threads);
    report.surface_test_ms += msSince(t_test);
    return found;
  };
  auto offenders = surfaceTest(res.mesh, xyz, nullptr);
  record(offenders, true);
  report.penetrations_initial = report.per_round.back().offending_vertices;
  bool current = true; // res.mesh is the diagram of the current samples, offenders its test
  auto testWhole = [&]() {
    // A grown diagram keeps most vertices of the last one; their test stands (carriedOver).
    IBSMesh previous;
    std::vector<detail::SurfaceOffender> previous_offenders;
    if (grow) {
      previous = std::move(res.mesh);
      previous_offenders = std::move(offenders);
    }
    xyz = fullDiagram();
    if (xyz.empty())
      return false;
    if (grow) {
      const auto t_carry = Clock::now();
      const CarriedOver carried(previous, previous_offenders, res.mesh);
      report.surface_test_ms += msSince(t_carry);
      const detail::VertexFilter changed = [&](const Eigen::Vector3f& v, float) {
        return !carried.kept(v);
      };
      offenders = surfaceTest(res.mesh, xyz, &changed);
      offenders.insert(offenders.end(), carried.offenders.begin(), carried.offenders.end());
    } else {
      offenders = surfaceTest(res.mesh, xyz, nullptr);
    }
    record(offenders, true);
    current = true;
    return true;
  };
  while (refine && !offenders.empty() && report.rounds < params.max_refinement_rounds &&
         added() < budget) {
    SpacingFloor floor(samples, contacts);
    const std::size_t first_new = samples.size();
    // Worst vertices first; every candidate of a vertex is spaced by that vertex's excess.
    std::map<std::uint32_t, float> worst;
    for (const auto& o : offenders)
      worst[o.vertex] = std::max(worst[o.vertex], o.excess);
    std::sort(offenders.begin(), offenders.end(), [&](const auto& a, const auto& b) {
      return std::make_pair(worst[a.vertex], a.excess) > std::make_pair(worst[b.vertex], b.excess);
    });
    // A round spends at most a third of the budget, so a badly undersampled start cannot use
    // it all on its first guess; the worst vertices come first.
    const std::size_t round_limit =
        std::min(budget, added() + std::max<std::size_t>(budget / 3, 1));
    for (const auto& o : offenders)
      if (added() < round_limit && floor.accept(o.label, o.surface_point, worst[o.vertex])) {
        pcl::PointXYZL q;
        q.getVector3fMap() = o.surface_point;
        q.label = o.label;
        samples.push_back(q);
        origin.push_back(-1);
      }
    pairContacts(first_new);
    report.per_round.back().samples_added = samples.size() - first_new;
    if (samples.size() == first_new)
      break; // every offender is at the spacing floor: sampling cannot do better
    ++report.rounds;
    current = false;
    if (report.rounds >= params.max_refinement_rounds || added() >= budget)
      break;    // the final full diagram tests what this round added
    if (grow) { // the new samples go into the diagram; its whole IBS is tested
      if (!testWhole())
        return res;
      continue;
    }
    // The bounding sphere is at least (scale - 1) / 2 diagonals from the samples' box.
    LocalDiagram local(samples, first_new, 0.5f * (params.bounding_sphere_scale - 1.f) * diagonal);
    if (!local.compute(params.engine, params.threads, params.parallel_triangulation))
      break;
    const detail::VertexFilter exact = [&](const Eigen::Vector3f& v, float r) {
      return local.exact(v, r);
    };
    report.triangulation_ms += local.stats.qhull_ms;
    report.extraction_ms += local.stats.extraction_ms;
    offenders = surfaceTest(local.mesh, local.xyz, &exact);
    record(offenders, false);
    // Clean where the new points reach; what they did not reach (offenders left at the floor,
    // or vertices whose empty sphere the local diagram did not cover) only the whole shows.
    if (offenders.empty() && !testWhole())
      return res;
  }
  if (!current && !testWhole())
    return res;
  report.penetrations_left = report.per_round.back().offending_vertices;
  report.max_excess_left = report.per_round.back().max_excess;
  report.inside_solid_left = report.per_round.back().inside;
  report.max_inside_depth_left = report.per_round.back().max_depth;
  return finish(res, t0);
}

} // namespace ibs
} // namespace pcl
