#include <pcl/ibs/analysis/relation_retrieval.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <initializer_list>
#include <limits>

namespace pcl {
namespace ibs {

const char* toString(RetrievalMeasure measure) {
  switch (measure) {
  case RetrievalMeasure::IBS:
    return "ibs";
  case RetrievalMeasure::DIS:
    return "dis";
  case RetrievalMeasure::Box:
    return "box";
  }
  return "?";
}

namespace {

/** The value among `values` whose toString is `text`, ignoring case. */
template <typename Enum>
bool parseName(const std::string& text, std::initializer_list<Enum> values, Enum& out) {
  std::string lower = text;
  std::transform(lower.begin(), lower.end(), lower.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  for (const auto v : values)
    if (lower == toString(v)) {
      out = v;
      return true;
    }
  return false;
}

} // namespace

bool parseRetrievalMeasure(const std::string& text, RetrievalMeasure& measure) {
  return parseName(text, {RetrievalMeasure::IBS, RetrievalMeasure::DIS, RetrievalMeasure::Box},
                   measure);
}

const char* toString(PartWeighting weighting) {
  return weighting == PartWeighting::Fixed ? "fixed" : "variance";
}

bool parsePartWeighting(const std::string& text, PartWeighting& weighting) {
  return parseName(text, {PartWeighting::Fixed, PartWeighting::InverseVariance}, weighting);
}

const char* toString(ProfileKernel kernel) {
  return kernel == ProfileKernel::Sum ? "sum" : "match";
}

bool parseProfileKernel(const std::string& text, ProfileKernel& kernel) {
  return parseName(text, {ProfileKernel::Sum, ProfileKernel::BestMatch}, kernel);
}

const char* toString(HistogramDistance distance) {
  return distance == HistogramDistance::L1 ? "l1" : "emd";
}

bool parseHistogramDistance(const std::string& text, HistogramDistance& distance) {
  return parseName(text, {HistogramDistance::L1, HistogramDistance::EarthMover}, distance);
}

namespace {

/** The 1-D earth mover's distance of two histograms over the same ordered bins, each summing
 * to 1: the L1 of their cumulative sums over the first n - 1 bins, divided by n - 1 (all mass
 * in the first bin against all in the last is 1). */
double earthMover(const std::vector<float>& x, const std::vector<float>& y) {
  const std::size_t n = std::min(x.size(), y.size());
  if (n < 2)
    return 0.0;
  double cx = 0.0, cy = 0.0, sum = 0.0;
  for (std::size_t k = 0; k + 1 < n; ++k) {
    cx += x[k];
    cy += y[k];
    sum += std::abs(cx - cy);
  }
  return std::min(1.0, sum / static_cast<double>(n - 1));
}

/** Half the L1 distance of the first n values (histograms summing to 1: in [0, 1]). */
double halfL1(const std::vector<float>& x, const std::vector<float>& y, std::size_t n) {
  n = std::min({n, x.size(), y.size()});
  double sum = 0.0;
  for (std::size_t k = 0; k < n; ++k)
    sum += std::abs(static_cast<double>(x[k]) - y[k]);
  return std::min(1.0, 0.5 * sum);
}

/** sum |x - y| / (sum x + sum y) of non-negative values, in [0, 1] (0 when both are 0). */
double normalisedL1(const std::vector<float>& x, const std::vector<float>& y) {
  const std::size_t n = std::min(x.size(), y.size());
  double difference = 0.0, norm = 0.0;
  for (std::size_t k = 0; k < n; ++k) {
    difference += std::abs(static_cast<double>(x[k]) - y[k]);
    norm += std::abs(static_cast<double>(x[k])) + std::abs(static_cast<double>(y[k]));
  }
  return norm > 0.0 ? std::min(1.0, difference / norm) : 0.0;
}

/** 1 - mean |x - y| / range over the numbers, at least 0 (a number with no spread adds 0). */
double rangeSimilarity(const std::vector<float>& x, const std::vector<float>& y,
                       const std::vector<float>& range) {
  const std::size_t n = std::min({x.size(), y.size(), range.size()});
  if (n == 0)
    return 0.0;
  double sum = 0.0;
  for (std::size_t k = 0; k < n; ++k)
    if (range[k] > 0.f)
      sum += std::min(1.0, std::abs(static_cast<double>(x[k]) - y[k]) / range[k]);
  return std::max(0.0, 1.0 - sum / static_cast<double>(n));
}

void widen(std::vector<float>& lo, std::vector<float>& hi, const std::vector<float>& v) {
  if (lo.empty()) {
    lo = v;
    hi = v;
    return;
  }
  for (std::size_t k = 0; k < std::min(v.size(), lo.size()); ++k) {
    lo[k] = std::min(lo[k], v[k]);
    hi[k] = std::max(hi[k], v[k]);
  }
}

/** s_sr^p of every relation of p1 (rows) with every relation of p2 (columns). */
std::vector<double> powered(const SceneContexts& s1, const std::vector<std::size_t>& p1,
                            const SceneContexts& s2, const std::vector<std::size_t>& p2,
                            const RetrievalParameters& params, const FeatureRanges& ranges) {
  std::vector<double> m;
  m.reserve(p1.size() * p2.size());
  for (const auto r1 : p1)
    for (const auto r2 : p2) {
      const double s = relationSimilarity(s1.relations[r1].descriptor, s2.relations[r2].descriptor,
                                          params, ranges);
      m.push_back(params.kernel_power == 1.0 ? s : std::pow(s, params.kernel_power));
    }
  return m;
}

/** K of eq. 4.8 between two profiles (s_sr raised to the kernel power). */
double kernel(const SceneContexts& s1, const std::vector<std::size_t>& p1, const SceneContexts& s2,
              const std::vector<std::size_t>& p2, const RetrievalParameters& params,
              const FeatureRanges& ranges) {
  double k = 0.0;
  for (const double s : powered(s1, p1, s2, p2, params, ranges))
    k += s;
  return k;
}

/** ProfileKernel::BestMatch of two non-empty profiles: the mean over p1's relations of their
 * best s_sr^p in p2, and the same from p2's side, averaged. */
double bestMatch(const SceneContexts& s1, const std::vector<std::size_t>& p1,
                 const SceneContexts& s2, const std::vector<std::size_t>& p2,
                 const RetrievalParameters& params, const FeatureRanges& ranges) {
  const std::vector<double> m = powered(s1, p1, s2, p2, params, ranges);
  std::vector<double> row(p1.size(), 0.0), column(p2.size(), 0.0);
  for (std::size_t i = 0; i < p1.size(); ++i)
    for (std::size_t j = 0; j < p2.size(); ++j) {
      row[i] = std::max(row[i], m[i * p2.size() + j]);
      column[j] = std::max(column[j], m[i * p2.size() + j]);
    }
  double from1 = 0.0, from2 = 0.0;
  for (const double v : row)
    from1 += v;
  for (const double v : column)
    from2 += v;
  return 0.5 * (from1 / static_cast<double>(p1.size()) + from2 / static_cast<double>(p2.size()));
}

const std::vector<std::size_t>& profileAt(const ObjectContext& o, std::size_t depth) {
  static const std::vector<std::size_t> none;
  return depth < o.profile.size() ? o.profile[depth] : none;
}

/** The three normalised L1 distances of eq. 4.4 (PFH, direction, distance). The PFH feature's
 * first half is the mean histogram, its second the per-bin deviation (ibs_shape.h): both, or
 * the mean alone without shape_deviation. */
std::array<double, 3> partDistances(const RelationDescriptor& f1, const RelationDescriptor& f2,
                                    const RetrievalParameters& params) {
  return {params.shape_deviation ? normalisedL1(f1.shape, f2.shape)
                                 : halfL1(f1.shape, f2.shape, f1.shape.size() / 2),
          params.direction_distance == HistogramDistance::EarthMover
              ? earthMover(f1.direction, f2.direction)
              : halfL1(f1.direction, f2.direction, f1.direction.size()),
          halfL1(f1.distance, f2.distance, f1.distance.size())};
}

/** Inverse-variance weights of the three parts over pairs of the given relations, normalised
 * to sum to 1; the thesis's a, b, c where fewer than two relations or a part never varies. */
std::array<double, 3> inverseVarianceWeights(const std::vector<const RelationDescriptor*>& rs,
                                             const RetrievalParameters& params) {
  std::array<double, 3> sum{}, sum2{};
  double n = 0.0;
  for (std::size_t i = 0; i < rs.size(); ++i)
    for (std::size_t j = i + 1; j < rs.size(); ++j) {
      const auto d = partDistances(*rs[i], *rs[j], params);
      for (int k = 0; k < 3; ++k) {
        sum[k] += d[k];
        sum2[k] += d[k] * d[k];
      }
      n += 1.0;
    }
  std::array<double, 3> w{{0.1, 0.4, 0.5}};
  if (n < 1.0)
    return w;
  double total = 0.0;
  for (int k = 0; k < 3; ++k) {
    const double variance = sum2[k] / n - (sum[k] / n) * (sum[k] / n);
    if (!(variance > 1e-12))
      return {{0.1, 0.4, 0.5}};
    w[k] = 1.0 / variance;
    total += w[k];
  }
  for (auto& x : w)
    x /= total;
  return w;
}

} // namespace

FeatureRanges featureRanges(const std::vector<SceneContexts>& database,
                            const RetrievalParameters& params, std::size_t variance_sample) {
  std::vector<float> dis_lo, dis_hi, box_lo, box_hi;
  for (const auto& scene : database)
    for (const auto& r : scene.relations) {
      widen(dis_lo, dis_hi, r.descriptor.dis);
      widen(box_lo, box_hi, r.descriptor.box);
    }
  std::vector<const RelationDescriptor*> all;
  for (const auto& scene : database)
    for (const auto& r : scene.relations)
      if (!r.descriptor.shape.empty())
        all.push_back(&r.descriptor);
  std::vector<const RelationDescriptor*> sample;
  const std::size_t stride =
      std::max<std::size_t>(1, (all.size() + std::max<std::size_t>(variance_sample, 1) - 1) /
                                   std::max<std::size_t>(variance_sample, 1));
  for (std::size_t k = 0; k < all.size(); k += stride)
    sample.push_back(all[k]);
  FeatureRanges ranges;
  if (all.size() >= params.variance_min_relations)
    ranges.parts = inverseVarianceWeights(sample, params);
  for (std::size_t k = 0; k < dis_lo.size(); ++k)
    ranges.dis.push_back(dis_hi[k] - dis_lo[k]);
  for (std::size_t k = 0; k < box_lo.size(); ++k)
    ranges.box.push_back(box_hi[k] - box_lo[k]);
  return ranges;
}

double relationSimilarity(const RelationDescriptor& f1, const RelationDescriptor& f2,
                          const RetrievalParameters& params, const FeatureRanges& ranges) {
  switch (params.measure) {
  case RetrievalMeasure::DIS:
    return rangeSimilarity(f1.dis, f2.dis, ranges.dis);
  case RetrievalMeasure::Box:
    return rangeSimilarity(f1.box, f2.box, ranges.box);
  case RetrievalMeasure::IBS:
    break;
  }
  if (params.betti_switch != 0 && f1.betti != f2.betti)
    return 0.0; // delta(b1, b2)^w with w = 1
  const auto d = partDistances(f1, f2, params);
  const std::array<double, 3> w = params.weighting == PartWeighting::Fixed
                                      ? std::array<double, 3>{{params.a, params.b, params.c}}
                                      : ranges.parts;
  const double d_geo = w[0] * d[0] + w[1] * d[1] + w[2] * d[2];
  return std::max(0.0, 1.0 - d_geo);
}

std::vector<std::size_t> contextProfile(const SceneContexts& s, std::size_t o) {
  const auto& own = profileAt(s.objects.at(o), 0);
  std::vector<std::size_t> out;
  for (std::size_t r = 0; r < s.relations.size(); ++r)
    for (const auto q : own)
      if (s.relations[r].from == s.relations[q].to) {
        out.push_back(r);
        break;
      }
  return out;
}

namespace {

/** One object's side of a comparison: its profiles up to d_depth (and its context profile when
 * context_weight > 0) with their self-kernels K(i, i) of eq. 4.8 (0 where a profile is empty;
 * not needed, so not computed, by BestMatch). A query compares its side with every object of
 * the database, so it is built once, not once a candidate. */
struct Side {
  /** Depth 1 ... d_depth, pointing into the scene (a query builds one side per candidate, so
   * no copies), and the context profile when context_weight > 0. */
  std::vector<const std::vector<std::size_t>*> depths;
  std::vector<std::size_t> context;
  std::vector<double> self; ///< one per depth, then the context's
  std::size_t size() const { return self.size(); }
  /** Profile k: a depth, or (k == depths.size()) the context. */
  const std::vector<std::size_t>& profile(std::size_t k) const {
    return k < depths.size() ? *depths[k] : context;
  }
};

Side sideOf(const SceneContexts& s, std::size_t o, const RetrievalParameters& params,
            const FeatureRanges& ranges) {
  Side side;
  for (std::size_t d = 0; d < params.depth; ++d)
    side.depths.push_back(&profileAt(s.objects.at(o), d));
  if (params.context_weight > 0.0)
    side.context = contextProfile(s, o);
  const std::size_t n = side.depths.size() + (params.context_weight > 0.0 ? 1 : 0);
  for (std::size_t k = 0; k < n; ++k) {
    const auto& p = side.profile(k);
    side.self.push_back(params.kernel == ProfileKernel::Sum ? kernel(s, p, s, p, params, ranges)
                                                            : 0.0);
  }
  return side;
}

/** s_ext of one pair of profiles (eq. 4.7 / 4.10, or BestMatch); 0 if either is empty. */
double profileSimilarity(const SceneContexts& s1, const std::vector<std::size_t>& p1, double self1,
                         const SceneContexts& s2, const std::vector<std::size_t>& p2, double self2,
                         const RetrievalParameters& params, const FeatureRanges& ranges) {
  if (p1.empty() || p2.empty())
    return 0.0;
  if (params.kernel == ProfileKernel::BestMatch)
    return bestMatch(s1, p1, s2, p2, params, ranges);
  const double norm = std::max(self1, self2);
  return norm > 0.0 ? kernel(s1, p1, s2, p2, params, ranges) / norm : 0.0;
}

/** s_all (eq. 4.12), plus context_weight x s_ctx, with the query's side given. */
double similarityTo(const SceneContexts& s1, const Side& side1, const SceneContexts& s2,
                    std::size_t o2, const RetrievalParameters& params,
                    const FeatureRanges& ranges) {
  const Side side2 = sideOf(s2, o2, params, ranges);
  double total = 0.0, discount = 1.0;
  for (std::size_t d = 0; d < side1.size(); ++d) {
    const double weight = d < params.depth ? discount : params.context_weight;
    total += weight * profileSimilarity(s1, side1.profile(d), side1.self[d], s2, side2.profile(d),
                                        side2.self[d], params, ranges);
    discount *= params.gamma;
  }
  return total;
}

} // namespace

double objectSimilarity(const SceneContexts& s1, std::size_t o1, const SceneContexts& s2,
                        std::size_t o2, const RetrievalParameters& params,
                        const FeatureRanges& ranges) {
  return similarityTo(s1, sideOf(s1, o1, params, ranges), s2, o2, params, ranges);
}

std::vector<RetrievalResult> retrieve(const std::vector<SceneContexts>& database,
                                      std::size_t query_scene, std::size_t query_object,
                                      const RetrievalParameters& params,
                                      const FeatureRanges& ranges, std::size_t top) {
  const SceneContexts& query = database.at(query_scene);
  const Side side = sideOf(query, query_object, params, ranges);
  std::vector<RetrievalResult> results;
  for (std::size_t s = 0; s < database.size(); ++s)
    for (std::size_t o = 0; o < database[s].objects.size(); ++o)
      if (s != query_scene || o != query_object)
        results.push_back({s, o, similarityTo(query, side, database[s], o, params, ranges)});
  std::stable_sort(
      results.begin(), results.end(),
      [](const RetrievalResult& x, const RetrievalResult& y) { return x.score > y.score; });
  if (top > 0 && results.size() > top)
    results.resize(top);
  return results;
}

} // namespace ibs
} // namespace pcl
