#pragma once
/**
 * \file scene_relation_pipeline.h
 * The relations of a scene's objects, end to end (thesis 3.2-4.1): scene -> (segmentation of an
 * unlabelled scan) -> samples -> IBS of the whole scene, which says which objects interact (they
 * share a bisector) -> for each such ordered pair, the descriptor of the two objects alone (as
 * the training pairs of pair_dataset.h are described; describeScenePair says why) -> its class,
 * if a classifier is given. Pairs are processed in parallel. `pcl_ibs classify predict` and
 * `pcl_ibs features` are this class plus option parsing and output (features without a model),
 * so the two commands and a C++ user describe a pair the same way:
 *
 *   pcl::ibs::RelationClassifier::Ptr model(new pcl::ibs::RelationClassifier);
 *   model->load("relations.yml");              // also reads the descriptor parameters
 *   pcl::ibs::SceneRelationPipeline pipeline;
 *   pipeline.setClassifier(model);              // describe scenes as the training pairs were
 *   const pcl::ibs::SceneRelations r = pipeline.compute(pcl::ibs::loadScene("scene.json"));
 *   for (const auto& rel : r.relations)
 *     if (rel.described())
 *       std::cout << model->className(rel.prediction.class_id) << "\n";
 */
#include <pcl/ibs/analysis/relation_classifier.h>
#include <pcl/ibs/analysis/relation_extraction.h>
#include <pcl/ibs/analysis/scene_ibs.h>
#include <pcl/ibs/analysis/scene_preparation.h>
#include <pcl/ibs/filters/tabletop_segmentation.h>
#include <pcl/ibs/progress.h>
#include <pcl/ibs/scene.h>

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace pcl {
namespace ibs {

/** One ordered pair: the relation of `reference` with respect to `other`. */
struct SceneRelation {
  std::uint32_t reference = 0;
  std::uint32_t other = 0;
  /** Its descriptor (parts empty when it could not be computed). */
  RelationDescriptor descriptor;
  /** Its class (class_id 0 when there is no classifier or no descriptor). */
  RelationPrediction prediction;
  /** The importance samples the descriptor was computed on (normals toward the reference), when
   * SceneRelationPipeline::setKeepImportanceSamples(true); else null. */
  pcl::PointCloud<IBSSample>::Ptr importance_samples;
  /** Why there is no descriptor (e.g. every IBS triangle of the pair has zero importance for the
   * reference: too far apart, or facing away); empty when there is one. */
  std::string error;
  bool described() const { return error.empty(); }
};

struct SceneRelations {
  /** The scene as described: segmented into table and clusters if it was an unlabelled scan. */
  Scene scene;
  /** The IBS of the whole scene, from which the interacting pairs were read. */
  SceneIBS ibs;
  /** Every ordered pair of objects that share IBS polygons (only those of the reference object
   * if one was set), in the scene's object order. */
  std::vector<SceneRelation> relations;
  /** Clusters of an unlabelled scan too small to be objects (merged or dropped). */
  std::vector<SmallCluster> small_clusters;
  /** Points added to the support's plane (setSupportCompletion). */
  std::size_t support_points_added = 0;
  double segment_ms = 0.0;  ///< segmentation of an unlabelled scan (0 otherwise)
  double describe_ms = 0.0; ///< the pairs' IBS, descriptors and classes
};

class SceneRelationPipeline {
public:
  using Ptr = std::shared_ptr<SceneRelationPipeline>;
  using ConstPtr = std::shared_ptr<const SceneRelationPipeline>;

  /** Sampling, IBS and descriptor parameters; the scene-wide IBS uses the same sampling and IBS
   * parameters as the pairs. Defaults: PairDescriptionParameters's. */
  void setParameters(const PairDescriptionParameters& params) { params_ = params; }
  const PairDescriptionParameters& getParameters() const { return params_; }

  /** Classify each described pair with this model. Also adopts the model's description
   * parameters (what it was trained on); call setParameters afterwards to override them. */
  void setClassifier(const RelationClassifier::ConstPtr& classifier);
  const RelationClassifier::ConstPtr& getClassifier() const { return classifier_; }

  /** Only the relations of this object (label) with respect to the others. */
  void setReferenceObject(std::uint32_t label) { reference_ = label; }
  /** All ordered pairs again (the default). */
  void clearReferenceObject() { reference_.reset(); }

  /** With a reference object: only its relation with respect to this object (label), if the
   * two share IBS in the scene. */
  void setOtherObject(std::uint32_t label) { other_ = label; }
  void clearOtherObject() { other_.reset(); }

  /** How compute prepares its scene (prepareScene: segmentation of an unlabelled scan, support
   * completion, up axis); its load options are not used, compute takes a loaded scene. Default:
   * ScenePreparationParameters's (segment, no completion, the scene's up). */
  void setPreparation(const ScenePreparationParameters& preparation) { preparation_ = preparation; }
  const ScenePreparationParameters& getPreparation() const { return preparation_; }

  /** Before the IBS, complete the plane of this object (a scan's table: completeSupportPlane,
   * scene_segmentation.h) under and behind the objects, where the sensor did not see it. */
  void setSupportCompletion(std::uint32_t label) { preparation_.support_label = label; }
  void clearSupportCompletion() { preparation_.support_label.reset(); }

  /** Keep each pair's importance samples in SceneRelation::importance_samples (default off). */
  void setKeepImportanceSamples(bool keep) { keep_importance_samples_ = keep; }
  bool getKeepImportanceSamples() const { return keep_importance_samples_; }

  /** Pairs processed in parallel; 0 (default) = all cores. */
  void setNumberOfThreads(unsigned threads) { threads_ = threads; }
  unsigned getNumberOfThreads() const { return threads_; }

  /** Called with (pairs done, pairs in all) as pairs finish. */
  void setProgressCallback(const ProgressCallback& progress) { progress_ = progress; }

  /**
   * The relations of the scene's objects (up axis: scene.up).
   * \throws SceneError (fewer than two objects, a reference or other label the scene does not
   * have, an other object without a reference, an object without samples) or std::runtime_error
   * (the scene's IBS could not be computed), with a one-line reason. A pair that cannot be
   * described is not an error: its SceneRelation says why, and the others go on.
   */
  SceneRelations compute(const Scene& scene) const;

private:
  PairDescriptionParameters params_;
  RelationClassifier::ConstPtr classifier_;
  std::optional<std::uint32_t> reference_;
  std::optional<std::uint32_t> other_;
  ScenePreparationParameters preparation_;
  bool keep_importance_samples_ = false;
  unsigned threads_ = 0;
  ProgressCallback progress_;
};

/** \brief Every relation's importance samples in one cloud, in the relations' order: what
 * `pcl_ibs features --ibs-cloud` writes (each sample keeps its pair's label_a and label_b).
 * \param[in] relations what SceneRelationPipeline::compute returned with
 * setKeepImportanceSamples(true)
 * \return the samples of every relation, concatenated.
 * \throws std::runtime_error with a relation's error if one has no descriptor, or naming the
 * pair if its samples were not kept. */
pcl::PointCloud<IBSSample> gatherImportanceSamples(const SceneRelations& relations);

} // namespace ibs
} // namespace pcl
