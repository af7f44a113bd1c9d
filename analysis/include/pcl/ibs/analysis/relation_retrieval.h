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
 * The L1 distances are normalised into [0, 1] as the thesis's footnote says. Direction and
 * distance are histograms that each sum to 1, so their L1 lies in [0, 2] and is halved. The PFH
 * feature is the thesis's 250 values (3.4.3: the per-bin mean of the samples' 125-bin histograms,
 * then the per-bin standard deviation; ibs_shape.h); its L1 is divided by the two features' own
 * L1 norms summed, sum |x - y| / (sum x + sum y), which is half the L1 for the mean alone.
 * RetrievalParameters::shape_deviation = false compares the 125 means only (the earlier rule):
 * the deviations tell a bisector that is one flat patch (every sample's histogram alike) from
 * one that is flat here and bent there with the same mean histogram. The thesis applies inverse
 * variance weighting and then fixes the a, b, c it got; here the weights come from the same
 * scheme on the database at hand (the default; the thesis's values are PartWeighting::Fixed). w is
 * a switch (thesis: 1 for data of complex relations, 0 for simple ones, where Betti numbers only
 * add the noise of near-penetrations); indoor scenes are of simple relations, so the default is 0.
 *
 * Defaults: the best-validated setting on the generated rooms (inverse-variance weights, kernel
 * power 16, depth 1, the 250-value PFH; docs/hierarchy_and_retrieval.md). The thesis's own
 * constants: weighting Fixed, kernel_power 1, depth 2 (its fig. 4.5 example), shape_deviation
 * true (its 250-value feature), kernel Sum, context_weight 0 (also the default).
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

/** How two profiles (sets of relations) are compared at one depth.
 * Sum: eq. 4.7-4.8, K(i, i') = the sum of s_sr^p over every pair of relations, over
 * max(K(i, i), K(i', i')) (the thesis, after the graph kernel of Fisher et al. 2011).
 * BestMatch: each relation of one profile is matched with its most alike relation of the other,
 * s_sr^p averaged over the relations of each profile, and the two directions averaged. The sum
 * counts a profile's relations as much as it weighs them: a book between two books (two
 * book-book relations and one with the shelf board) against a book at the end of the row (one
 * book-book relation and the shelf) has K = 3 of a self-kernel 5 (0.6) although every relation
 * of either has its like in the other; BestMatch scores that 1, and still scores an unlike
 * relation low whichever profile it is in. */
enum class ProfileKernel { Sum, BestMatch };

/** How the direction histograms of eq. 4.4 are compared. L1: the thesis's normalised L1 (half
 * the L1 of two histograms summing to 1). EarthMover: the 1-D earth mover's distance over the
 * ordered bins, sum_k |C1(k) - C2(k)| of the cumulative histograms over bins - 1, in [0, 1].
 * Why: the 10 bins of [0, pi] have an edge at pi / 2, so the horizontal normals of every
 * vertical contact (a picture on its wall, a book beside a book) fall on both sides of it by
 * sampling noise alone: two pictures on walls had 0.96 of their samples in one bin against 0.47
 * (seed 83), a half L1 of 0.49, as far apart as a contact from above is from one from the side.
 * Moved mass costs by how far it moves, so a split across the edge costs a tenth of that. */
enum class HistogramDistance { L1, EarthMover };
/** "l1", "emd". */
const char* toString(HistogramDistance distance);
/** Inverse of toString (case-insensitive); false for anything else. */
bool parseHistogramDistance(const std::string& text, HistogramDistance& distance);
/** "sum", "match". */
const char* toString(ProfileKernel kernel);
/** Inverse of toString (case-insensitive); false for anything else. */
bool parseProfileKernel(const std::string& text, ProfileKernel& kernel);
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
  /** a, b, c from the database (InverseVariance, FeatureRanges::parts, the thesis's procedure;
   * the default, best measured) or as given (Fixed: the thesis's resulting 0.1, 0.4, 0.5). */
  PartWeighting weighting = PartWeighting::InverseVariance;
  float gamma = 0.5f; ///< depth discount of eq. 4.12
  /** d_depth of eq. 4.12: 1 (s_local alone) measured best on the generated rooms with
   * kernel_power 16 and InverseVariance (docs/hierarchy_and_retrieval.md); the thesis's
   * example of fig. 4.5 is 2. */
  std::size_t depth = 1;
  /** p: the kernel of eq. 4.8 sums s_sr^p. 16 (the default; with InverseVariance at depth 1)
   * measured best on the generated rooms, chosen among 1, 4, 8, 16, 32 on seeds 23 and 7; the
   * thesis's is 1. See the file comment and docs/hierarchy_and_retrieval.md. */
  double kernel_power = 16.0;
  /** The PFH part of eq. 4.4 over the thesis's whole PFH feature, means and per-bin
   * deviations (true), or over the 125 means only (false, the earlier rule). */
  bool shape_deviation = true;
  /** How the profiles of one depth are compared (the thesis's Sum by default). */
  ProfileKernel kernel = ProfileKernel::Sum;
  /** How the direction part of eq. 4.4 is compared (the thesis's L1 by default). */
  HistogramDistance direction_distance = HistogramDistance::L1;
  /** InverseVariance needs a database: with fewer described relations than this the thesis's
   * a, b, c are used. Over a handful of relations one part can vary hundreds of times less than
   * the others and take all the weight (three scenes of boxes stacked on a table, 10
   * relations: the distance histogram 0.997, so s_sr is near 1 for every pair and a table
   * matches a box resting on a box). Not tuned: every generated-room index has over 280. */
  std::size_t variance_min_relations = 30;
  /** Weight of the partners' context: s_all + context_weight * s_ctx, where s_ctx compares
   * (with the same s_sr, kernel and normalisation as s_local) the context profiles of the two
   * objects (contextProfile: how the communities each object joins first relate to their own
   * partners). 0 (the default) is the thesis's s_all alone. 0.05 was the best of 0, 0.02, 0.05,
   * 0.1, 0.25 by the mean precision at 50 % recall over the development seeds 131, 83 and 41
   * (0.617 -> 0.635; BOX with the same term 0.593 -> 0.598; seed 173, unseen, 0.67 -> 0.68), a
   * gain well inside the intervals, for about four times the ranking time (each candidate's
   * context self-kernel; `retrieval report` on seed 131 0.86 -> 3.4 s of CPU), which would
   * likely take the 48 ms query against 1,000 rooms past the 100 ms (not measured):
   * an option, not the default. Small weights let s_local decide and the context order objects
   * whose own relations are alike (kernel power 16 leaves many near 1); at 0.25 it outweighs them
   * (0.609). Why: roles that share an object's own relation differ in what it rests on (a cushion
   * on a sofa or on a bed, a box on the floor or a book on a desk: one flat contact from above),
   * and its partner's relations tell the supports apart without going up to depth 2, where the
   * community is often most of the room. */
  double context_weight = 0.0;
};

/** What the measures need to know of a database: the spread (max - min) of each DIS and BOX
 * number, for the baselines' s_sr, and the inverse-variance weights of the IBS parts. */
struct FeatureRanges {
  std::vector<float> dis; ///< 2
  std::vector<float> box; ///< 16
  /** a, b, c by inverse variance (PartWeighting::InverseVariance); the thesis's until computed. */
  std::array<double, 3> parts{{0.1, 0.4, 0.5}};
};
/** The variances are of the normalised L1 distances (as params compares the PFH part) of
 * every pair of at most `variance_sample` relations (evenly strided over the database, so the
 * result is deterministic); the thesis's a, b, c when the database holds fewer than
 * params.variance_min_relations relations. */
FeatureRanges featureRanges(const std::vector<SceneContexts>& database,
                            const RetrievalParameters& params = {},
                            std::size_t variance_sample = 400);

/** The context profile of object `object` (RetrievalParameters::context_weight): every
 * relation of the scene whose reference community is one of the object's depth-1 partners (the
 * `to` of its depth-1 relations), i.e. the partner's own relations with what it joined,
 * the reverse of the object's own among them; relation indices, ascending. Empty when the
 * object has no depth-1 profile. */
std::vector<std::size_t> contextProfile(const SceneContexts& scene, std::size_t object);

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
