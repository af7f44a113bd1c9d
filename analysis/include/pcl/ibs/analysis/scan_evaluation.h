#pragma once
/**
 * \file scan_evaluation.h
 * A relation model's support relations on labelled tabletop scans, scored with precision,
 * recall and F1 (relation_metrics.h) beside the baselines of support_claims.h, measured the same
 * way over the same candidate pairs: `pcl_ibs classify scans` is this plus option parsing,
 * loading and output.
 *
 * \code
 * pcl::ibs::SceneRelationPipeline pipeline;            // as for classify predict
 * pipeline.setClassifier(model);
 * std::vector<pcl::ibs::ScanEvaluation> scans;
 * for (scene : scans_with_labels) {
 *   scene.up = pcl::ibs::supportPlaneUp(scene, params.table);
 *   const pcl::ibs::SceneRelations r = pipeline.compute(scene);
 *   scans.push_back(pcl::ibs::evaluateScan(r, *model, pcl::ibs::supportTruth(scene, scene.up),
 *                                          params));
 * }
 * for (const auto& m : pcl::ibs::summarizeScans(scans, params)) ... m.total.overall.precision()
 * \endcode
 *
 * Candidate pairs are the ordered pairs that share IBS in the scan (SceneRelations::relations,
 * described or not): the pairs the model is asked about. The baselines are given the same pairs,
 * which helps them (a pair far apart shares no IBS, so the height rule never claims it). True
 * relations outside the candidates count as missed by every method.
 */
#include <pcl/ibs/analysis/hidden_contact.h>
#include <pcl/ibs/analysis/plane_contact.h>
#include <pcl/ibs/analysis/plane_rest.h>
#include <pcl/ibs/analysis/relation_classifier.h>
#include <pcl/ibs/analysis/relation_metrics.h>
#include <pcl/ibs/analysis/scene_relation_pipeline.h>
#include <pcl/ibs/analysis/support_claims.h>
#include <pcl/ibs/analysis/support_level.h>

#include <array>
#include <cstddef>
#include <cstdint>
#include <map>
#include <set>
#include <string>
#include <vector>

namespace pcl {
namespace ibs {

struct ScanEvaluationParameters {
  /** The table's label (1 after the mOSD relabelling). */
  std::uint32_t table = 1;
  /** The contact rule of the gate on the model's support claims (support_claims.h; the scene
   * hierarchy's defaults: 2 sample spacings). */
  InteractionParameters contact;
  /** Which untouching support claims the shipped row's gate keeps (support_claims.h). The
   * unchained rule keeps the true supports a scan hides but more claims the segmentation's
   * truth does not hold (mOSD test scans: precision 72.0 % against 89.7 %, recall 92.3 %
   * against 89.7 %; docs/scan_metrics.md), so touching only is the default. */
  SupportGate gate = SupportGate::TouchingOnly;
  /** Contact with the table also read from its plane (plane_contact.h): an object whose lowest
   * sample is at the table's height touches it even where the scan shows no table around its
   * foot. Off: contact from the closest samples alone, as the scene hierarchy reads it. On by
   * default since the mOSD learn scans (the tuning set) showed the one case it answers (learn33,
   * the table not completed: 28 / 0 / 2 -> 30 / 0 / 0) and changed nothing else there; it has
   * no number of its own (docs/scan_metrics.md). */
  bool table_plane_contact = true;
  /** After the contact gate, support claims whose objects' feet are level become side by side
   * (support_level.h: X rests on Y only if X's lowest sample is above Y's by more than the
   * contact tolerance; the table is exempt). It has no number of its own. The row "model,
   * contact gate only" is the shipped row without it. */
  bool level_rule = true;
  /** Contact with the table also where the scan cannot show the gap under an object
   * (hidden_contact.h: the column under its lowest seen points hidden from the camera, and no
   * other object under it). Needs the scan's seen points and camera (ScanView). The row
   * "model, hidden contact" is the shipped row with it, whatever this says. Off: with the
   * seen-under guard it raised recall on dev seed 101 (92.6 -> 95.2 %, precision 100) and on the
   * unseen seed 2028 (90.6 -> 93.2 %) but cost precision on the mOSD test scans (92.4 -> 85.9 %)
   * and PCL's three (87.5 -> 77.8 %; docs/scan_metrics.md, branch feet39). */
  bool hidden_table_contact = false;
  HiddenContactParameters hidden;
  /** An object whose lowest sample lies on the table's plane with no other object under it is
   * on_top_of the table whatever the model's class (plane_rest.h), before the gate. On by
   * default since it raised recall on the simulated dev seeds (101: 87.3 -> 92.8 % on the 35
   * scans run, precision 100 either way) and on the mOSD test scans (71 / 6 / 7 -> 73 / 6 / 5),
   * with no new false claim on the hand labels or PCL's scans (docs/scan_metrics.md). */
  bool table_rest_claims = true;
  SupportClassNames names;
  /** Bootstrap over scans (relation_metrics.h). */
  std::size_t bootstrap_resamples = 2000;
  std::uint32_t bootstrap_seed = 1;
};

/** The methods of the table, in its row order: the model's claims gated by contact with
 * `ScanEvaluationParameters::gate`, then the level rule when `level_rule` is set (what ships),
 * the same gate without the level rule, the same with SupportGate::TouchingOrUnchained (and the
 * level rule when set), the shipped row with the hidden contacts of hidden_contact.h added
 * (whatever hidden_table_contact says; the shipped row itself when it is set, or without a
 * ScanView),
 * the model's claims as the classifier makes them of each pair alone (the thesis's way), the height
 * rule, everything on the table. */
const std::vector<std::string>& scanMethods();

/** What a scan is scored against: its support relations, and pairs (both directions) whose
 * truth is not known, left out of every method's score. */
struct SupportLabels {
  PairLabels relations;
  std::set<DirectedPair> uncertain;
};

/** What a scan showed before its table was completed: its points, labelled, and the camera's
 * position, in the scene's frame (what hidden_contact.h probes). */
struct ScanView {
  pcl::PointCloud<pcl::PointXYZL>::ConstPtr seen;
  Eigen::Vector3f camera = Eigen::Vector3f::Zero();
};

/** A claim of the row "model, hidden contact" other than the shipped row's (`from`; empty when
 * the shipped row has none). */
struct HiddenContactChange {
  DirectedPair pair;
  std::string from, to;
};

/** One scan, every method. */
struct ScanEvaluation {
  std::string scan;
  std::size_t objects = 0;
  std::vector<DirectedPair> candidates;
  SupportLabels truth;
  /** Method (scanMethods()) -> its labels; the model's hold every class it predicted. */
  std::map<std::string, PairLabels> claims;
  std::map<std::string, RelationScore> scores;
  /** The support claims the shipped row's contact gate changed. */
  std::vector<ContactGateChange> gated;
  /** The support claims the shipped row's level rule then changed. */
  std::vector<LevelRuleChange> levelled;
  /** Pairs with the table the model called interlocked (a hole in a scan's table, see
   * completeSupportPlane). */
  std::size_t table_interlocked = 0;
  /** Pairs with the table that touch by its plane only (ScanEvaluationParameters::
   * table_plane_contact), not by their closest samples. */
  std::size_t plane_contacts = 0;
  /** Pairs with the table that touch because the scan hides their gap (hidden_contact.h): in
   * the row "model, hidden contact", and in every model row when hidden_table_contact is set. */
  std::size_t hidden_contacts = 0;
  /** The claims the row "model, hidden contact" holds other than the shipped row's. */
  std::vector<HiddenContactChange> hidden_changes;
  /** The model's claims on the table that table_rest_claims changed. */
  std::vector<PlaneRestChange> table_rests;
};

/**
 * Scores one scan's relations (SceneRelationPipeline::compute of it, with its IBS) against
 * `truth`. `view` (may be null: then no hidden contact is read) is what the scan showed.
 * \throws std::runtime_error (one line) if the relations hold no IBS.
 */
ScanEvaluation evaluateScan(const std::string& scan, const SceneRelations& relations,
                            const RelationClassifier& model, const SupportLabels& truth,
                            const ScanEvaluationParameters& params = {},
                            const ScanView* view = nullptr);

/** Precision, recall and F1 with their bootstrap intervals over scans. */
struct MetricSummary {
  RelationCounts counts;
  std::array<MetricInterval, 3> intervals; ///< RelationMetric order: precision, recall, F1
};

struct MethodSummary {
  std::string method;
  std::map<std::string, MetricSummary> per_class;
  MetricSummary overall;
};

/** Every method of scanMethods() over all scans. \throws std::runtime_error on no scan. */
std::vector<MethodSummary> summarizeScans(const std::vector<ScanEvaluation>& scans,
                                          const ScanEvaluationParameters& params = {});

/**
 * Support labels made by hand (an independent truth), per scan name (the file's stem):
 *   {"scans": {"mosd_test16": {"rests_on": [[3, 2], [2, 1]], "uncertain": [[4, 2]]}, ...}}
 * each [X, Y] of rests_on meaning X rests on Y (labels after the mOSD relabelling), so X
 * on_top_of Y and Y supports X; "uncertain" (optional) lists pairs left out of the scoring.
 * \throws std::runtime_error (one line) on a missing or malformed file.
 */
std::map<std::string, SupportLabels> readSupportLabels(const std::string& path,
                                                       const SupportClassNames& names = {});

} // namespace ibs
} // namespace pcl
