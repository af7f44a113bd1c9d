#pragma once
/**
 * \file relation_retrieval.h
 * Relationship-based retrieval (thesis 4.3): how alike two objects are in how they relate to
 * their surroundings, at increasing depth of their scenes' hierarchies.
 *
 *   s_sr(f1, f2)  = delta(b1, b2)^w (1 - d_geo),                                       eq. 4.5
 *   d_geo         = a L1(PFH) + b L1(dir) + c L1(dis)   (a, b, c = 0.1, 0.4, 0.5),      eq. 4.4
 *   K(i, i')      = sum over f1 in profile(i), f2 in profile(i') of s_sr(f1, f2),      eq. 4.8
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
 * Baselines, measured the same way (same profiles, same kernel, same depths), with only s_sr
 * replaced: DIS (the thesis's comparison: absolute height displacement and radial separation of
 * the two communities' box centres) and BOX (the 16 numbers of box_baseline.h). Their s_sr is
 * 1 - the mean over their numbers of |x1 - x2| / range, range = the spread of that number over
 * the database (FeatureRanges), clamped at 0: a normalised L1 like the IBS's.
 */
#include <pcl/ibs/analysis/scene_contexts.h>
#include <pcl/ibs/features/relation_descriptor.h>

#include <cstddef>
#include <string>
#include <vector>

namespace pcl {
namespace ibs {

enum class RetrievalMeasure { IBS, DIS, Box };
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
  float gamma = 0.5f;    ///< depth discount of eq. 4.12
  std::size_t depth = 2; ///< d_depth of eq. 4.12
};

/** Spread (max - min) of each DIS and BOX number over a database, for the baselines' s_sr. */
struct FeatureRanges {
  std::vector<float> dis; ///< 2
  std::vector<float> box; ///< 16
};
FeatureRanges featureRanges(const std::vector<SceneContexts>& database);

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
