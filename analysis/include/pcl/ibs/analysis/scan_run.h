#pragma once
/**
 * \file scan_run.h
 * `pcl_ibs classify scans` one scan at a time: a labelled tabletop scan loaded and prepared, its
 * up the normal of its table's plane, its support truth (from its segmentation, or labels made
 * by hand, checked against its objects), a model's relations scored against it (evaluateScan,
 * scan_evaluation.h) and the time it took; and the run's record, so a library user evaluates
 * scans as the command does.
 */
#include <pcl/ibs/analysis/relation_classifier.h>
#include <pcl/ibs/analysis/scan_evaluation.h>
#include <pcl/ibs/analysis/scene_preparation.h>
#include <pcl/ibs/analysis/scene_relation_pipeline.h>

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace pcl {
namespace ibs {

/** \brief One scan evaluated. */
struct ScanRun {
  Scene scene;               ///< as prepared, up the table's normal
  ScanEvaluation evaluation; ///< the methods' figures on it
  double seconds = 0.0;      ///< wall time: load, IBS, relations, scoring
  /** CPU time of all threads: on a machine shared with other work, cpu / cores is what the
   * scan takes on that many idle cores. */
  double cpu_seconds = 0.0;
};

/** \brief Checks that hand-made labels are of this scan: every label they name is an object.
 * A labels file written for another scan or another label scheme would otherwise score
 * silently wrong.
 * \param[in] truth the scan's labels
 * \param[in] scene the scan's scene
 * \param[in] scan the scan's name, for the message
 * \throws std::runtime_error "--labels: scan 'NAME' has no object L" on the first label that is
 * no object */
void checkSupportLabels(const SupportLabels& truth, const Scene& scene, const std::string& scan);

/** \brief Checks that a model classifies the support relations the scans are scored on.
 * \param[in] model the classifier
 * \param[in] names the support classes' names (on_top_of, supports)
 * \param[in] model_path the model's file, for the message
 * \throws std::runtime_error "model 'PATH' has no class NAME" */
void requireSupportClasses(const RelationClassifier& model, const SupportClassNames& names,
                           const std::string& model_path);

/** \brief What a prepared scan showed: every cloud object's points, labelled, without the
 * `support_added` points completeSupportPlane appended to `support_label`'s cloud
 * (ScenePreparationResult::support_points_added), and the camera at the scan frame's 0.
 * \param[in] scene the prepared scene
 * \param[in] support_label the completed support's label
 * \param[in] support_added how many points the completion appended
 * \return the view hidden_contact.h reads */
ScanView scanView(const Scene& scene, std::uint32_t support_label, std::size_t support_added);

/** \brief Loads, prepares and scores one labelled tabletop scan.
 * \param[in] path the scan (.pcd/.ply with a label field)
 * \param[in] preparation how it is read and prepared (its up is replaced by the table's normal)
 * \param[in] pipeline the relations' pipeline, with its classifier
 * \param[in] model the pipeline's classifier
 * \param[in] hand_truth labels made by hand for this scan (checkSupportLabels), or null: the
 * support relations its segmentation implies (supportTruth)
 * \param[in] params the table's label, the gate, the classes' names
 * \return the scan's scene, evaluation and times
 * \throws SceneError (one line) when the scan cannot be read or has no table plane;
 * std::runtime_error as checkSupportLabels and evaluateScan */
ScanRun evaluateScanFile(const std::string& path, const ScenePreparationParameters& preparation,
                         const SceneRelationPipeline& pipeline, const RelationClassifier& model,
                         const SupportLabels* hand_truth, const ScanEvaluationParameters& params);

/** \brief The record of a run over scans, as `classify scans --output` writes it.
 * \param[in] model_path the model's file
 * \param[in] description the pipeline's description parameters
 * \param[in] truth "segmentation", or the hand labels' file
 * \param[in] params the evaluation's parameters (contact, gate, bootstrap)
 * \param[in] summary summarizeScans of the scans
 * \param[in] scans each scan's scanEvaluationJson (scan_evaluation_report.h)
 * \return {model, descriptor_parameters, truth, contact_spacings, support_gate, bootstrap,
 * table, scans} */
nlohmann::json scanRunJson(const std::string& model_path,
                           const PairDescriptionParameters& description, const std::string& truth,
                           const ScanEvaluationParameters& params,
                           const std::vector<MethodSummary>& summary, const nlohmann::json& scans);

} // namespace ibs
} // namespace pcl
