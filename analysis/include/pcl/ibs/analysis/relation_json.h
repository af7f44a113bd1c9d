#pragma once
/**
 * \file relation_json.h
 * The JSON of a scene's relations that `pcl_ibs features` and `classify predict` both print:
 * who the pair is, and its descriptor, written once so the two outputs compare field by field.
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

} // namespace ibs
} // namespace pcl
