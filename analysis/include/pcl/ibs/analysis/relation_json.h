#pragma once
/**
 * \file relation_json.h
 * The JSON of a scene's relations that `pcl_ibs features` and `classify predict` both print:
 * who the pair is, its descriptor and its class, written once so the two outputs compare field by
 * field.
 */
#include <pcl/ibs/analysis/scene_relation_pipeline.h>
#include <pcl/ibs/filters/tabletop_segmentation.h>
#include <pcl/ibs/scene.h>

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace pcl {
namespace ibs {

/** \brief Who a relation's pair is.
 * \param[in] r the relation
 * \param[in] scene its scene (for the objects' names)
 * \return {"reference", "other" (object names; the label when unnamed), "reference_label",
 * "other_label"}. */
nlohmann::json pairJson(const SceneRelation& r, const Scene& scene);

/** \brief A relation descriptor's parts (thesis 3.4.3 / 4.1.2).
 * \param[in] d the descriptor
 * \return {"shape", "direction", "distance", "betti", "dis"}. */
nlohmann::json descriptorJson(const RelationDescriptor& d);

/** \brief A classified relation as `classify predict` prints it: who (pairJson), the class with
 * its per-class votes and decision values and the descriptor, or why there is none.
 * \param[in] r the relation (SceneRelationPipeline::compute with a classifier)
 * \param[in] scene its scene
 * \param[in] classifier the classifier that predicted it (for the class names)
 * \return pairJson's fields with {"class_id", "class", "votes", "decision_values",
 * "descriptor"}, or with {"class": null, "error"} when the relation has no descriptor. */
nlohmann::json classifiedRelationJson(const SceneRelation& r, const Scene& scene,
                                      const RelationClassifier& classifier);

/** \brief A scene's described relations as `pcl_ibs features` writes them.
 * \param[in] scene_path the scene's file, as recorded
 * \param[in] scene the scene (its up and objects' names)
 * \param[in] result SceneRelationPipeline::compute (with setKeepImportanceSamples for the
 * sample counts)
 * \param[in] params the description parameters the pipeline used
 * \param[in] timings the run's timings, milliseconds by stage
 * \return {scene, up, descriptor_parameters, relations: [pairJson with ibs_samples and
 * descriptorJson's fields, or with "error" when a relation has no descriptor], timings_ms} */
nlohmann::json describedSceneJson(const std::string& scene_path, const Scene& scene,
                                  const SceneRelations& result,
                                  const PairDescriptionParameters& params,
                                  const nlohmann::json& timings);

/** \brief A scene's classified relations as `classify predict` writes them.
 * \param[in] scene_path the scene's file, as recorded
 * \param[in] model_path the model's file, as recorded
 * \param[in] scene the scene (its up and objects' names)
 * \param[in] result SceneRelationPipeline::compute with `classifier`
 * \param[in] classifier the model
 * \param[in] params the description parameters the pipeline used
 * \param[in] small_clusters an unlabelled scan's small clusters (ScenePreparationResult)
 * \param[in] timings the run's timings, milliseconds by stage
 * \return {scene, model, feature_set, descriptor_parameters, up, small_clusters,
 * support_points_added, relations: [classifiedRelationJson], timings_ms} */
nlohmann::json classifiedSceneJson(const std::string& scene_path, const std::string& model_path,
                                   const Scene& scene, const SceneRelations& result,
                                   const RelationClassifier& classifier,
                                   const PairDescriptionParameters& params,
                                   const std::vector<SmallCluster>& small_clusters,
                                   const nlohmann::json& timings);

} // namespace ibs
} // namespace pcl
