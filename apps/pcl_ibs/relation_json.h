#pragma once
// The JSON of a scene's relations that `features` and `classify predict` both print: who the
// pair is, and its descriptor, written once so the two commands' outputs compare field by field.
#include <pcl/ibs/analysis/scene_relation_pipeline.h>
#include <pcl/ibs/scene.h>

#include <nlohmann/json.hpp>

namespace pcl_ibs_cli {

/** {"reference", "other" (object names), "reference_label", "other_label"}. */
nlohmann::json pairJson(const pcl::ibs::SceneRelation& r, const pcl::ibs::Scene& scene);

/** {"shape", "direction", "distance", "betti", "dis"}: the parts of thesis 3.4.3 / 4.1.2. */
nlohmann::json descriptorJson(const pcl::ibs::RelationDescriptor& d);

} // namespace pcl_ibs_cli
