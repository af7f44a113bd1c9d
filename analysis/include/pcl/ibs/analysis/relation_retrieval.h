#pragma once
/**
 * \file relation_retrieval.h
 * Relationship-based retrieval (thesis 4.3): how alike two objects are in how they relate to
 * their surroundings, at increasing depth of their scenes' hierarchies.
 *
 *   s_sr(f1, f2)  = delta(b1, b2)^w (1 - d_geo),                                       eq. 4.5
 *   d_geo         = a L1(PFH) + b L1(dir) + c L1(dis)   (a, b, c = 0.1, 0.4, 0.5),      eq. 4.4
 *   K(i, i')      = sum over f1 in profile(i), f2 in profile(i') of s_sr(f1, f2)^p,    eq. 4.8
 *   s_ext_d(i, i') = K(i, i') / max(K(i, i), K(i', i'))   (depth-d profiles),        eq. 4.7, 4.10
 *   s_all(i, i')  = sum_{d = 1}^{d_depth} gamma^(d - 1) s_ext_d(i, i')  (gamma = 0.5),   eq. 4.12
 *
 * The L1 distances are of histograms that each sum to 1 (the PFH part is the mean of the
 * samples' histograms, ibs_shape.h; direction and distance are normalised counts), so they lie
 * in [0, 2] and are halved into [0, 1] as the thesis's footnote says. The thesis mentions inverse
 * variance weighting and then fixes a, b, c; the fixed values are the defaults here. w is a
 * switch (thesis: 1 for data of complex relations, 0 for simple ones, where Betti numbers only
 * add the noise of near-penetrations); indoor scenes are of simple relations, so the default is 0.
 *
 * Kernel power p (thesis: 1). With p = 1 the kernel counts relation pairs more than it weighs
 * how alike they are: s_sr of unrelated relations is rarely below 0.5 (on the generated rooms
 * the distance histogram, c = 0.5 of d_geo, puts all of nearly every relation's samples in its
 * first bin, so its half of d_geo is ~0 for most pairs), so K(i, i') / max(K(i, i), K(i', i'))
 * mostly compares the sizes of the two profiles, and a desk with a monitor on it matches a book
 * on a shelf at 0.84. s_sr^p keeps the thesis's order of every pair of relations and makes the
 * kernel a soft count of the pairs that are alike (as p grows it counts near-equal pairs only);
 * the same p is applied to the baselines' s_sr, so they are still measured the same way.
 *
 * Baselines, measured the same way (same profiles, same kernel, same depths), with only s_sr
 * replaced: DIS (the thesis's comparison: absolute height displacement and radial separation of
 * the two communities' box centres) and BOX (the 16 numbers of box_baseline.h). Their s_sr is
 * 1 - the mean over their numbers of |x1 - x2| / range, range = the spread of that number over
 * the database (FeatureRanges), clamped at 0: a normalised L1 like the IBS's.
 */
#include <pcl/ibs/analysis/scene_contexts.h>
#include <pcl/ibs/features/relation_descriptor.h>

#include <array>
#include <cstddef>
#include <string>
#include <vector>

namespace pcl {
namespace ibs {

enum class RetrievalMeasure { IBS, DIS, Box };

/** How a, b, c of eq. 4.4 are set. Fixed: the parameters' a, b, c (the thesis's 0.1, 0.4, 0.5).
 * InverseVariance: what the thesis says it did to get them ("we apply the Inverse Variance
 * Weighting scheme to the L1 distance of the three features"), on the database at hand: each
 * part weighs 1 / the variance of its half-L1 distance over pairs of the database's relations,
 * the three normalised to sum to 1. The thesis's constants are that scheme's result on its
 * data; on other data (the generated rooms: the distance histogram is nearly always all in its
 * first bin) the same scheme gives other weights. */
enum class PartWeighting { Fixed, InverseVariance };
/** "fixed", "variance". */
const char* toString(PartWeighting weighting);
/** Inverse of toString (case-insensitive); false for anything else. */
bool parsePartWeighting(const std::string& text, PartWeighting& weighting);
/** "ibs", "dis", "box". */
const char* toString(RetrievalMeasure measure);
/** Inverse of toString (case-insensitive); false for anything else. */
bool parseRetrievalMeasure(const std::string& text, RetrievalMeasure& measure);

struct RetrievalParameters {
  RetrievalMeasure measure = RetrievalMeasure::IBS;
  float a = 0.1f; ///< weight of the PFH shape distance (eq. 4.4)
  float b = 0.4f; ///< weight of the direction distance
  float c = 0.5f; ///< weight of the distance-histogram distance
  /** w of eq. 4.5: 1 gates s_sr by equal Betti numbers, 0 ignores them. */
  int betti_switch = 0;
  /** a, b, c as given (Fixed, the thesis's values, the default) or from the database
   * (InverseVariance, FeatureRanges::parts, the thesis's procedure; see PartWeighting). */
  PartWeighting weighting = PartWeighting::Fixed;
  float gamma = 0.5f; ///< depth discount of eq. 4.12
  /** d_depth of eq. 4.12 (2 as in the thesis's fig. 4.5; with kernel_power 16 and
   * InverseVariance, 1 measured best on the generated rooms, docs). */
  std::size_t depth = 2;
  /** p: the kernel of eq. 4.8 sums s_sr^p (the thesis's 1 by default; 16, with
   * InverseVariance at depth 1, measured best on the generated rooms, chosen among 1, 4, 8, 16,
   * 32 on seeds 23 and 7; see the file comment and docs/hierarchy_and_retrieval.md). */
  double kernel_power = 1.0;
};

/** What the measures need to know of a database: the spread (max - min) of each DIS and BOX
 * number, for the baselines' s_sr, and the inverse-variance weights of the IBS parts. */
struct FeatureRanges {
  std::vector<float> dis; ///< 2
  std::vector<float> box; ///< 16
  /** a, b, c by inverse variance (PartWeighting::InverseVariance); the thesis's until computed. */
  std::array<double, 3> parts{{0.1, 0.4, 0.5}};
};
/** The variances are of the half-L1 distances of every pair of at most `variance_sample`
 * relations (evenly strided over the database, so the result is deterministic). */
FeatureRanges featureRanges(const std::vector<SceneContexts>& database,
                            std::size_t variance_sample = 400);

/** s_sr of eq. 4.5 (or a baseline's, by params.measure), in [0, 1]. */
double relationSimilarity(const RelationDescriptor& f1, const RelationDescriptor& f2,
                          const RetrievalParameters& params, const FeatureRanges& ranges);

/** s_all of two objects (eq. 4.12; s_ext_d of an empty profile pair is 0). */
double objectSimilarity(const SceneContexts& scene1, std::size_t object1,
                        const SceneContexts& scene2, std::size_t object2,
                        const RetrievalParameters& params, const FeatureRanges& ranges);

struct RetrievalResult {
  std::size_t scene = 0;  ///< index into the database
  std::size_t object = 0; ///< index into that scene's objects
  double score = 0.0;
};

/** Every object of the database but the query itself, best first (ties in database order);
 * at most `top` of them when top > 0. */
std::vector<RetrievalResult> retrieve(const std::vector<SceneContexts>& database,
                                      std::size_t query_scene, std::size_t query_object,
                                      const RetrievalParameters& params,
                                      const FeatureRanges& ranges, std::size_t top = 0);

} // namespace ibs
} // namespace pcl
