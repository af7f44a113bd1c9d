#pragma once
/**
 * \file support_claims.h
 * Support relations (X `on_top_of` Y, Y `supports` X) as directed pair labels, from four
 * sources scored side by side by `classify scans` (scan_evaluation.h):
 *
 * - the truth a labelled scan's segmentation implies (findSupportRelations, support_relations.h);
 * - two baselines of geometry alone, over the same candidate pairs as the model: the height rule
 *   (the higher object of a pair is on top of the lower) and "every object is on top of the
 *   table";
 * - a model's claims, gated by contact (gateSupportByContact): X resting on Y touches Y. Each pair
 *   is described alone (as the training pairs are), so the top box of a stack and the table under
 *   the stack look like a box over a table: without the box between them the classifier calls
 *   the pair `on_top_of`. The scene's IBS knows better: its closest samples of the top box and
 *   the table are a box height apart. The contacts are those of the scene hierarchy
 *   (measureInteractions, scene_interactions.h: the closest samples of the two objects within
 *   contact_spacings x the coarser sample spacing), read off the same IBS.
 */
#include <pcl/ibs/analysis/relation_metrics.h>
#include <pcl/ibs/analysis/scene_interactions.h>
#include <pcl/ibs/analysis/support_relations.h>
#include <pcl/ibs/scene.h>

#include <Eigen/Core>

#include <cstdint>
#include <string>
#include <vector>

namespace pcl {
namespace ibs {

/** The class names of the support relations and of what they become without contact. */
struct SupportClassNames {
  std::string on_top_of = "on_top_of";
  std::string supports = "supports";
  /** Thesis table 4.1: above, not touching. */
  std::string above_without_contact = "loosely_above";
  std::string below_without_contact = "loosely_below";
  /** Thesis table 4.1: beside, in contact (what a support claim with level feet becomes,
   * support_level.h). */
  std::string beside_higher = "side_by_side_higher";
  std::string beside_lower = "side_by_side_lower";
  /** Counted, not scored: a table pair called this means a hole in the scan's table. */
  std::string interlocked = "interlocked";
};

/** X on_top_of Y and Y supports X for every X resting on Y in the segmentation. */
PairLabels supportTruth(const Scene& scene, const Eigen::Vector3f& up,
                        const SupportParameters& params = {}, const SupportClassNames& names = {});

/** The height rule: of each candidate pair, the object whose median height along `up` is the
 * larger is on_top_of the other, which supports it (ties: neither). Pairs whose objects the
 * scene lacks or that have no cloud are skipped. */
PairLabels heightRuleClaims(const Scene& scene, const Eigen::Vector3f& up,
                            const std::vector<DirectedPair>& candidates,
                            const SupportClassNames& names = {});

/** Every object of a candidate pair with the table is on_top_of it; the table supports it. */
PairLabels everythingOnTableClaims(std::uint32_t table, const std::vector<DirectedPair>& candidates,
                                   const SupportClassNames& names = {});

/** A support claim the contact gate changed. */
struct ContactGateChange {
  DirectedPair pair;
  std::string from, to;
  double gap = 0.0;     ///< closest samples of the two objects (infinity: no shared IBS)
  double spacing = 0.0; ///< the coarser sample spacing of the two (what the tolerance scales)
};

/** Which support claims of a pair that does not touch the gate keeps. */
enum class SupportGate {
  /** None: every support claim of a pair that does not touch is changed. */
  TouchingOnly,
  /** Every object rests on something: when none of the supports claimed for X touches it (the
   * scan did not see the contact: X's underside hidden, or a gap of a few sample spacings),
   * the claims of X resting on Y are kept unless they are a chain's shortcut, i.e. X is also
   * claimed to rest on some Z that is claimed to rest on Y (X on a box on the table is not on
   * the table). When some support of X touches, only the touching ones are kept, as with
   * TouchingOnly. */
  TouchingOrUnchained,
};

/**
 * The support claims (X on_top_of Y, or Y supports X: both say X rests on Y) of pairs that do
 * not touch in `interactions` become above_without_contact / below_without_contact, except those
 * `gate` keeps; every other label is kept. A pair whose objects `interactions` does not hold is
 * treated as not touching. The chains of TouchingOrUnchained are read from `claims` as given.
 * \returns the changes, in pair order.
 */
std::vector<ContactGateChange> gateSupportByContact(PairLabels& claims,
                                                    const SceneInteractions& interactions,
                                                    const SupportClassNames& names = {},
                                                    SupportGate gate = SupportGate::TouchingOnly);

} // namespace ibs
} // namespace pcl
