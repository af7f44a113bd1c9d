#pragma once
/**
 * \file relation_json.h
 * The JSON of a scene's relations that `pcl_ibs features` and `classify predict` both print:
 * who the pair is, its descriptor and its class, written once so the two outputs compare field by
 * field.
 */
#include <pcl/ibs/analysis/scene_relation_pipeline.h>
#include <pcl/ibs/scene.h>

#include <nlohmann/json.hpp>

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

} // namespace ibs
} // namespace pcl
