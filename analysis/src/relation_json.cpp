#include <pcl/ibs/analysis/relation_extraction.h>
#include <pcl/ibs/analysis/relation_json.h>
#include <pcl/ibs/analysis/scene_ibs_json.h>

#include <string>

namespace pcl {
namespace ibs {

nlohmann::json pairJson(const SceneRelation& r, const Scene& scene) {
  auto name = [&](std::uint32_t label) {
    for (const auto& o : scene.objects)
      if (o.label == label)
        return o.name;
    return std::to_string(label);
  };
  return {{"reference", name(r.reference)},
          {"other", name(r.other)},
          {"reference_label", r.reference},
          {"other_label", r.other}};
}

nlohmann::json descriptorJson(const RelationDescriptor& d) {
  return {{"shape", d.shape},
          {"direction", d.direction},
          {"distance", d.distance},
          {"betti", d.betti},
          {"dis", d.dis}};
}

nlohmann::json classifiedRelationJson(const SceneRelation& r, const Scene& scene,
                                      const RelationClassifier& classifier) {
  nlohmann::json j = pairJson(r, scene);
  if (!r.described()) {
    j["class"] = nullptr;
    j["error"] = r.error;
    return j;
  }
  nlohmann::json votes = nlohmann::json::object(), decision = nlohmann::json::object();
  for (std::size_t k = 0; k < classifier.classes().size(); ++k) {
    const std::string c = classifier.className(classifier.classes()[k]);
    votes[c] = r.prediction.votes[k];
    decision[c] = r.prediction.decision[k];
  }
  j["class_id"] = r.prediction.class_id;
  j["class"] = classifier.className(r.prediction.class_id);
  j["votes"] = votes;
  j["decision_values"] = decision;
  j["descriptor"] = descriptorJson(r.descriptor);
  return j;
}

nlohmann::json describedSceneJson(const std::string& scene_path, const Scene& scene,
                                  const SceneRelations& result,
                                  const PairDescriptionParameters& params,
                                  const nlohmann::json& timings) {
  nlohmann::json relations = nlohmann::json::array();
  for (const auto& r : result.relations) {
    nlohmann::json j = pairJson(r, scene);
    if (!r.described()) {
      j["error"] = r.error;
    } else {
      j["ibs_samples"] = r.importance_samples ? r.importance_samples->size() : 0;
      j.update(descriptorJson(r.descriptor));
    }
    relations.push_back(std::move(j));
  }
  const Eigen::Vector3f& up = scene.up;
  return {{"scene", scene_path},
          {"up", {up.x(), up.y(), up.z()}},
          {"descriptor_parameters", parametersKey(params)},
          {"relations", relations},
          {"timings_ms", timings}};
}

nlohmann::json classifiedSceneJson(const std::string& scene_path, const std::string& model_path,
                                   const Scene& scene, const SceneRelations& result,
                                   const RelationClassifier& classifier,
                                   const PairDescriptionParameters& params,
                                   const std::vector<SmallCluster>& small_clusters,
                                   const nlohmann::json& timings) {
  nlohmann::json relations = nlohmann::json::array();
  for (const auto& r : result.relations)
    relations.push_back(classifiedRelationJson(r, scene, classifier));
  const Eigen::Vector3f& up = scene.up;
  return {{"scene", scene_path},
          {"model", model_path},
          {"feature_set", toString(classifier.getFeatureSet())},
          {"descriptor_parameters", parametersKey(params)},
          {"up", {up.x(), up.y(), up.z()}},
          {"small_clusters", smallClustersJson(small_clusters)},
          {"support_points_added", result.support_points_added},
          {"relations", relations},
          {"timings_ms", timings}};
}

} // namespace ibs
} // namespace pcl
