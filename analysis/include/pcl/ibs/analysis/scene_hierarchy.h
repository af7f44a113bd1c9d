#pragma once
/**
 * \file scene_hierarchy.h
 * The hierarchy of a scene's objects by how much IBS they share (thesis 4.2, Algorithm 1), and
 * the stability of hierarchies under the threshold (appendix C, Goodman-Kruskal gamma).
 *
 * \code
 * pcl::ibs::SceneHierarchy builder;                 // parameters: SceneHierarchyParameters
 * const pcl::ibs::SceneHierarchyResult r = builder.compute(pcl::ibs::loadScene("room.json"));
 * for (std::size_t level = 0; level < r.hierarchy.levels.size(); ++level)
 *   for (const auto& node : r.hierarchy.levels[level])
 *     ... node.members (object labels), node.closeness ...
 * \endcode
 *
 * Algorithm 1, as implemented (buildHierarchy). Level 1 holds every object alone. While a level
 * has more than one node: for every pair of nodes (communities) g_x, g_y,
 *   R_c(x, y) = R_ratio(x, y) + R_ratio(y, x),  R_ratio(x, y) = W(g_x, g_y) / W(g_x, G \ g_x)
 * (eq. 4.1-4.2, W of scene_interactions.h summed over the members; ClosenessRule::Min takes
 * 2 min(R_ratio(x, y), R_ratio(y, x)) instead), M2(x, y) = 1 if any member of g_x touches any
 * member of g_y; M3 = M1 .* M2 if some pair of nodes touches, else M1. Every pair with
 * M3 > tau whose M3 is also at least partner_ratio (0.75) x the largest M3 of each of its two
 * nodes is joined, transitively (a merge can combine more than two nodes: a shelf and all its
 * books), and the joined and the unjoined nodes together make the next level.
 *
 * Where this departs from the thesis's pseudo-code, and why:
 * - A pair joins only near both nodes' closest partner (partner_ratio; 0 is the thesis's rule,
 *   every pair over tau). Why: with joins over a threshold alone (single linkage), a hub that
 *   touches everything, the floor, passes tau with each piece of furniture on it, and at a low
 *   tau chains a room into one community in one level, while at a higher tau the same objects
 *   first join their own supports. So the order in which object pairs join flipped with tau:
 *   Goodman-Kruskal gamma over tau 0.1 ... 0.5 was 0.814 mean, -0.16 lowest on the generated
 *   rooms of seed 7 (eq. 4.1), and 0.935 / 0.64 with ClosenessRule::Min, which weakens the hub
 *   but leaves a book on a desk joining the desk only by forced joins (the desk commits little
 *   to it), 24 levels up at tau 0.5 against 2 at tau 0.1. With partner_ratio 0.75 and eq. 4.1:
 *   0.998 / 0.983 on seed 7, 1.000 / 1.000 on seed 1 and on the 12 mOSD scans (every gamma
 *   defined; 5-8 levels). 0.75 was chosen on those (1.0, a matching of mutual closest pairs,
 *   merges two nodes at a time: 0.995 / 0.925; 0.5 lets the hub chain again: 0.984 / 0.855).
 *   The floor still gathers what stands on it alone (a free chair, a box); a desk first gathers
 *   what stands on it, a dining table its plates and then its chairs.
 * - While the contact gate is on, R_ratio is taken among the nodes each node touches
 *   (contact_commitments; false is the thesis's R_ratio over all of the node's IBS). Why: the
 *   gate lets only touching nodes join, but the thesis's denominator still counts the weight a
 *   node shares with what it does not touch. A monitor on a desk 15 cm in front of a wall
 *   shares 90 % of its weight with the wall (its whole back), so it committed 0.08 to the desk
 *   (R_c 0.11, generated room seed 23 scene_0003): it joined its desk at level 3 under
 *   tau = 0.1 and at the root under tau = 0.5, and such low-closeness joins, early under a low
 *   tau and last under a high one, were what lowered gamma over tau (0.775 on that room).
 *   Among contacts it commits wholly to the desk and joins it at level 2 under every tau.
 *   Gamma over tau 0.1 ... 0.5, mean / lowest over 6 rooms: seed 23 0.952 / 0.543 -> 0.987 /
 *   0.807, seed 41 0.936 / 0.531 -> 0.962 / 0.706 (docs/hierarchy_and_retrieval.md).
 * - Nodes that join nothing are carried to the next level unchanged. The pseudo-code builds G'
 *   from merged groups only, which would drop those objects from every higher level.
 * - Joining is transitive (union-find). The pseudo-code adds g_j to the group holding g_i, and so
 *   may leave a node in two groups when g_i and g_j already sit in different ones.
 * - When no pair passes tau, the pseudo-code loops forever (G' stays G). Here the pair with the
 *   largest M3 is joined alone (the node marked `forced`); if every M3 is 0 (no two nodes share
 *   IBS), all nodes are joined into the root. So every level has at least one node fewer than the
 *   one below, and the loop ends after at most n - 1 levels.
 */
#include <pcl/ibs/analysis/relation_extraction.h>
#include <pcl/ibs/analysis/scene_ibs.h>
#include <pcl/ibs/analysis/scene_interactions.h>
#include <pcl/ibs/progress.h>
#include <pcl/ibs/scene.h>

#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

namespace pcl {
namespace ibs {

/** How two communities' commitments combine into their closeness. */
enum class ClosenessRule {
  /** R_c = R_ratio(x, y) + R_ratio(y, x), eq. 4.1 as the thesis writes it. */
  Sum,
  /** 2 min(R_ratio(x, y), R_ratio(y, x)): both must commit. The default before the partner
   * ratio (SceneHierarchyParameters::partner_ratio), as a floor that every object touches
   * commits little to any one of them, while under Sum each object's own commitment to it
   * sufficed to chain a room into one community at level 2 (24 of 26 objects in a generated
   * room). On seed 7 (6 rooms, partner ratio 0): gamma over tau 0.935 mean, 0.64 lowest (Sum:
   * 0.814, -0.16); retrieval precision at 50 % recall 0.39 at depth 1 (Sum: 0.38). With the
   * partner ratio it is less stable (0.954 / 0.643 at 0.75) than Sum (0.998 / 0.983). */
  Min
};

/** One community of a level. */
struct HierarchyNode {
  /** Object labels, ascending. */
  std::vector<std::uint32_t> members;
  /** Nodes of the level below it is made of (empty at level 1). */
  std::vector<std::size_t> children;
  /** The largest M3 (closeness, contact-gated) among the node pairs joined to make it; 0 for a
   * leaf or a node carried up unchanged. */
  double closeness = 0.0;
  /** Made by the no-pair-passes-tau rule (see the file comment), not by closeness > tau. */
  bool forced = false;
};

/** A hierarchy: levels[0] is the thesis's level 1 (one node per object), the last level holds a
 * single node with every object. Each level's nodes partition the objects. */
struct Hierarchy {
  std::vector<std::vector<HierarchyNode>> levels;

  /** The node of `level` (0-based) holding `label`, or the level's size if none does. */
  std::size_t nodeOf(std::size_t level, std::uint32_t label) const;
  /** The thesis's rank r(h, p) (appendix C): the 1-based level at which a and b first share a
   * node (>= 2 for a != b); 0 if they never do (a label the hierarchy does not have). */
  std::size_t rank(std::uint32_t a, std::uint32_t b) const;
  /** Every object label, ascending. */
  std::vector<std::uint32_t> objects() const;
};

/** R_c (eq. 4.1, or the rule given) of every pair of single objects (index as
 * interactions.labels), not gated by contact: what level 1 of Algorithm 1 compares before M2. */
Eigen::MatrixXd objectCloseness(const SceneInteractions& interactions,
                                ClosenessRule rule = ClosenessRule::Sum);

/** Algorithm 1 on the interaction matrices (see the file comment); tau in [0, 2] (R_c <= 2).
 * \throws std::runtime_error (one line) on tau out of range or fewer than one object. */
Hierarchy buildHierarchy(const SceneInteractions& interactions, double tau = 0.32,
                         ClosenessRule rule = ClosenessRule::Sum, double partner_ratio = 0.75,
                         bool contact_commitments = true);

/**
 * Goodman-Kruskal gamma between two hierarchies of the same objects (appendix C, eq. C.1-C.2):
 * over all pairs of object pairs (p_i, p_j), (concordant - discordant) / (concordant +
 * discordant), where a pair of pairs is concordant if both hierarchies order r(p_i), r(p_j) the
 * same way, discordant if they order them oppositely, and tied (left out) if either ranks them
 * equally. NaN when no pair of pairs is untied in both (e.g. either hierarchy has only the leaves
 * and the root): the orders then say nothing.
 * \throws std::runtime_error if the hierarchies do not hold the same objects.
 */
double goodmanKruskalGamma(const Hierarchy& h1, const Hierarchy& h2);

/** Stability of one scene's hierarchy under tau (thesis 4.2.3): gamma of every pair of the
 * hierarchies built with the given thresholds, its mean and minimum (NaN pairs left out). */
struct HierarchyStability {
  std::vector<double> taus;
  std::vector<double> gammas; ///< one per pair (i < j) of taus, in order
  double mean = 0.0;
  double minimum = 0.0;
  std::size_t undefined = 0; ///< pairs whose gamma is NaN (left out of mean and minimum)
};
/** Default thresholds: 0.1, 0.2, ..., 0.5 (thesis 4.2.3). */
HierarchyStability hierarchyStability(const SceneInteractions& interactions,
                                      const std::vector<double>& taus = {0.1, 0.2, 0.3, 0.4, 0.5},
                                      ClosenessRule rule = ClosenessRule::Sum,
                                      double partner_ratio = 0.75, bool contact_commitments = true);

struct SceneHierarchyParameters {
  /** Grouping threshold tau of Algorithm 1 (thesis: 0.32). */
  double tau = 0.32;
  /** How commitments combine (Sum, eq. 4.1; see ClosenessRule). */
  ClosenessRule closeness = ClosenessRule::Sum;
  /** A pair of nodes joins only if its M3 is at least this fraction of each node's largest M3
   * (its closest partner's); 0 joins every pair over tau (the thesis). See the file comment. */
  double partner_ratio = 0.75;
  /** While some nodes touch (the contact gate of M3 is on), R_ratio over the touching nodes'
   * weights only (true), or over all (false, the thesis). See the file comment. */
  bool contact_commitments = true;
  /** Weights and contacts (scene_interactions.h). */
  InteractionParameters interactions;
  /** Sampling and IBS of the whole scene; the defaults are PairDescriptionParameters's (1000
   * samples per object, refinement on, the scene-diagonal contact rule), so the descriptors of
   * retrieval see the same IBS. */
  PairDescriptionParameters description;
};

struct SceneHierarchyResult {
  /** The IBS of the whole scene the matrices were read from. */
  SceneIBS ibs;
  SceneInteractions interactions;
  Hierarchy hierarchy;
  double hierarchy_ms = 0.0; ///< matrices and Algorithm 1 (the IBS's time is in ibs)
};

/** Scene -> one IBS -> interaction matrices -> hierarchy. */
class SceneHierarchy {
public:
  using Ptr = std::shared_ptr<SceneHierarchy>;
  using ConstPtr = std::shared_ptr<const SceneHierarchy>;

  void setParameters(const SceneHierarchyParameters& params) { params_ = params; }
  const SceneHierarchyParameters& getParameters() const { return params_; }
  /** Called with (steps done, steps in all): the IBS, then the matrices. */
  void setProgressCallback(const ProgressCallback& progress) { progress_ = progress; }

  /** \throws SceneError (fewer than two objects, an unlabelled scan) or std::runtime_error
   * (the IBS could not be computed), with a one-line reason. */
  SceneHierarchyResult compute(const Scene& scene) const;
  /** The same from an IBS already computed (its surface's IBS and samples). */
  SceneHierarchyResult compute(SceneIBS ibs) const;

private:
  SceneHierarchyParameters params_;
  ProgressCallback progress_;
};

} // namespace ibs
} // namespace pcl
