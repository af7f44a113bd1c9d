#include <pcl/ibs/analysis/relation_json.h>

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

} // namespace ibs
} // namespace pcl
