#pragma once
/**
 * \file honest_pair_dataset.h
 * A second pair generator for the 16 relationship classes of thesis table 4.1, built so that a
 * few bounding-box numbers do not give the classes away (issue 8). Beside generatePairDataset
 * (pair_dataset.h), which it leaves unchanged.
 *
 * What differs from the thesis generator:
 * - Parameters are drawn across the class boundaries and the label follows from the measured
 *   geometry by the rules below (kHonestBoundaries), not from the band the draw came from.
 * - Objects may touch and mildly interpenetrate (resting gaps from -1 % of the pair's size up).
 * - Real meshes (the mesh folder's classic, household, furniture, hanging meshes) appear in every
 *   class but interlocked (5, two procedural rings), beside the procedural families, and most
 *   classes have several constructions.
 * - Hard negatives: groups of pairs whose two objects have the same bounding boxes in the same
 *   places (so the 16 box numbers of box_baseline.h are equal) but different relations: an
 *   object in a closed box vs in the same box without its lid, a pole through a ring vs the same
 *   pole in the same ring cut open towards it, linked vs unlinked rings, a chair under a table
 *   top vs under a cut-out in it. Each group's distinctive shape (cut torus, holed table, open
 *   and closed box) also appears in plain pairs under several relations (PairSample::shape_a),
 *   so the shape alone does not give a group's relation away.
 * - Every pair records its group (a pair and its mirrored twin, or a hard-negative group: keep
 *   a group on one side of a split), its shape family and its size factor (PairSample).
 *
 * The rules (a is the reference object, b the other, heights and gaps of their bounding boxes;
 * z up):
 * - side by side (both on the floor, beside each other, neither under nor in the other): by
 *   ratio = height(a) / height(b): ratio >= kHigherRatio -> 9 higher, ratio <= 1 / kHigherRatio
 *   -> 10 lower, else 6 similar. Ratios are drawn log-uniformly from [1/2.5, 2.5].
 * - a over b's top (footprints overlapping): gap = (bottom(a) - top(b)) / height(a), 0 with
 *   probability 0.15, else drawn from [-0.01, 0.35]; gap <= on_top_gap -> 13 on top of, else
 *   11 loosely above.
 * - a on the floor under a table b: the share of a's footprint under the table top drawn from
 *   [0, 1]; share >= kTuckedShare -> 7 tucked under, else side by side by the ratio rule.
 * - a in an open container b: the share of a's height below b's rim drawn from
 *   [kPartialDepthMin, 1] (1: wholly below the rim, the open-box twin of an enclosure) -> 15.
 * - a in a closed container b (touching its floor or not) -> 1; a pole a through a ring b -> 3;
 *   two linked rings -> 5.
 * Mirrored twins (b w.r.t. a) take the mirrored class (2k <-> 2k-1; 5 and 6 stay).
 */
#include <pcl/ibs/generators/pair_dataset.h>

#include <cstddef>
#include <string>
#include <vector>

namespace pcl {
namespace ibs {

/** The class boundaries of the honest generator's labelling rules (see the file comment). Gaps
 * side by side are shares of the larger bounding-box diagonal, drawn 0 with probability 0.15,
 * else from [-max_interpenetration, 0.4]. */
struct HonestBoundaries {
  float higher_ratio;         ///< side by side: height ratio from which a is "higher"
  float on_top_gap;           ///< gap / height(a) up to which a resting over b is "on top"
  float tucked_share;         ///< footprint share under the top from which a is "tucked under"
  float partial_depth_min;    ///< least share of a's height below the rim that is drawn
  float max_interpenetration; ///< deepest drawn overlap, as a share of the gap's unit
};
/** \brief The boundaries the honest generator labels by (docs/relations.md states them). */
inline constexpr HonestBoundaries kHonestBoundaries = {1.4f, 0.08f, 0.3f, 0.1f, 0.01f};

/** \brief What generateHonestPairDataset draws. */
struct HonestDatasetParameters {
  /** Plain pairs at least (twins included; each draw makes a pair and its mirrored twin). */
  std::size_t count = 1000;
  /** Hard-negative groups at least (each 2 or 4 pairs), shared evenly by the four kinds. */
  std::size_t hard_groups = 100;
  unsigned seed = 1; ///< of the one std::mt19937 everything is drawn from
  /** The real-mesh folder (holding classic/, household/, furniture/, hanging/). */
  std::string mesh_dir;
};

/**
 * Generate the data set: the plain pairs first (ids "pair_00000", ...), then the hard-negative
 * groups. Reproducible for a seed and the same mesh files (raw std::mt19937 output, as
 * generatePairDataset).
 *
 * \throws std::runtime_error (one line) if the mesh folder lacks a mesh the generator uses or a
 * mesh cannot be read.
 */
std::vector<PairSample> generateHonestPairDataset(const HonestDatasetParameters& params);

/** The class of the mirrored twin: 2k-1 <-> 2k, 5 and 6 unchanged. */
int mirroredClass(int class_id);

} // namespace ibs
} // namespace pcl
